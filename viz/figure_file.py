"""Writing a viz/ script's figure: by default next to the file it was drawn from, at one
resolution for all the scripts, and the path printed so that a caller can pick it up.
"""
import os


def save(fig, output, beside, name):
    """Writes `fig` to `output`, or to `name` in the folder of the file `beside`; prints the path."""
    fig.tight_layout()
    out = output or os.path.join(os.path.dirname(os.path.abspath(beside)), name)
    fig.savefig(out, dpi=120)
    print(out)
    return out

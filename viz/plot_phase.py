#!/usr/bin/env python3
"""Phase plot of a sloshwing run: pitch angle against pitch rate (or any two history quantities).

    viz/plot_phase.py output/isogai_linear_flutter/history.h5 -o phase.png
    viz/plot_phase.py run.h5 --x structure/h --y structure/h_rate --skip 0.5

A decaying response spirals in, a limit cycle closes on itself, a growing one spirals out.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figure_file  # noqa: E402
import pyenv  # noqa: E402

pyenv.require("h5py", "numpy", "matplotlib")

import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def scalar(h, name):
    role, _, key = name.partition("/")
    try:
        return h["history/scalars"][role][key][:]
    except KeyError:
        sys.exit(f"no quantity '{name}' in the history")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("history")
    ap.add_argument("--x", default="structure/alpha")
    ap.add_argument("--y", default="structure/alpha_rate")
    ap.add_argument("--skip", type=float, default=0.0, help="fraction of the record left out at the start")
    ap.add_argument("--until", type=float, metavar="SECONDS",
                    help="the record up to this time only (the part `sloshwing analyze --until` judged)")
    ap.add_argument("-o", "--output")
    args = ap.parse_args()
    with h5py.File(args.history, "r") as h:
        x, y = scalar(h, args.x), scalar(h, args.y)
        if args.until is not None:
            kept = int((h["history/t"][:] <= args.until).sum())
            x, y = x[:kept], y[:kept]
    start = int(args.skip * len(x))
    fig, ax = plt.subplots(figsize=(5.5, 5))
    ax.plot(x[start:], y[start:], lw=0.6)
    ax.plot(x[start], y[start], "o", ms=4, label="start")
    ax.plot(x[-1], y[-1], "s", ms=4, label="end")
    ax.set_xlabel(args.x)
    ax.set_ylabel(args.y)
    ax.grid(alpha=0.3)
    ax.legend()
    figure_file.save(fig, args.output, args.history, "phase.png")


if __name__ == "__main__":
    main()

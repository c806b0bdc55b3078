"""Finds a Python that has the modules a viz/ script needs.

The `python3` first on PATH is not always Debian's interpreter, and Debian's python3-h5py,
python3-matplotlib and python3-numpy are installed for /usr/bin/python3 only. A script calls
require() before importing them; if they are missing it re-runs itself under that interpreter, or
under the one the environment variable SLOSHWING_PYTHON names (as the sloshwing command does).
"""
import importlib.util
import os
import sys

DEBIAN_PYTHON = os.environ.get("SLOSHWING_PYTHON") or "/usr/bin/python3"


def require(*modules):
    missing = [m for m in modules if importlib.util.find_spec(m) is None]
    if not missing:
        return
    if os.path.realpath(sys.executable) != os.path.realpath(DEBIAN_PYTHON) and os.path.exists(DEBIAN_PYTHON):
        os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON] + sys.argv)
    packages = " ".join("python3-" + m for m in missing)
    sys.exit(f"{os.path.basename(sys.argv[0])}: needs {', '.join(missing)}; "
             f"install with `sudo apt-get install {packages}` (or run core/scripts/install-deps.sh)")

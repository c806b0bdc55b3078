#!/usr/bin/env python3
"""Plots time histories from a sloshwing history.h5.

    viz/plot_history.py output/isogai_free_vibration/history.h5 -o history.png
    viz/plot_history.py run.h5 -q structure/alpha -q structure/h -q fuel/energy
    viz/plot_history.py run.h5 --list
    viz/plot_history.py output/isogai_fuel_internal_40/history.h5 --follow 10   # while the run goes

A quantity is a motion component (x, y, theta, vx, vy, omega, ax, ay, alpha: the angular
acceleration, not the pitch angle of the section's scalars), a load
(loads/<role>/fx|fy|mz), a coupling column (iterations, residual) or a plugin scalar
(<role>/<name>). Without -q, the structure's scalars are plotted, else y and theta.

--follow SECONDS redraws the image every SECONDS while the run that writes the history goes (it
holds the lock file .sloshwing.lock of its output directory), and once more when it has ended:
open the PNG in an image viewer that reloads it to watch the run. The run writes its history
without HDF5's file lock and flushes every row, so it can be read at any time.
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figure_file  # noqa: E402
import history_file  # noqa: E402
import pyenv  # noqa: E402

pyenv.require("h5py", "numpy", "matplotlib")

import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

def available(h):
    return history_file.quantities(h)


def series(h, name):
    try:
        return history_file.series(h, name)
    except KeyError as e:
        sys.exit(str(e).strip("'\""))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("history", help="history.h5 written by sloshwing run")
    ap.add_argument("-q", "--quantity", action="append", help="quantity to plot (repeatable)")
    ap.add_argument("-o", "--output", help="image file (default: next to the history, history.png)")
    ap.add_argument("--list", action="store_true", help="list the quantities in the file and exit")
    ap.add_argument("--follow", type=float, metavar="SECONDS",
                    help="redraw every SECONDS while the run writes the history, and once when it has ended")
    args = ap.parse_args()
    if not os.path.exists(args.history):
        sys.exit(f"{args.history}: no such file")
    if args.list:
        with h5py.File(args.history, "r") as h:
            print("\n".join(available(h)))
        return
    if args.follow is None:
        plot(args)
        return
    while True:
        running = history_file.run_is_writing(args.history)
        plot(args)
        if not running:
            return
        time.sleep(args.follow)


def plot(args):
    with h5py.File(args.history, "r") as h:
        t = h["history/t"][:]
        quantities = args.quantity
        if not quantities:
            scalars = h["history"].get("scalars")
            if scalars is not None and "structure" in scalars:
                quantities = [f"structure/{n}" for n in scalars["structure"] if n != "speed_index"][:4]
            else:
                quantities = ["y", "theta"]
        fig, axes = plt.subplots(len(quantities), 1, sharex=True, figsize=(8, 2.2 * len(quantities)), squeeze=False)
        for ax, name in zip(axes[:, 0], quantities):
            y = series(h, name)
            n = min(len(t), len(y))  # a row being appended may not be in every dataset yet
            ax.plot(t[:n], y[:n], lw=0.8)
            ax.set_ylabel(name)
            ax.grid(alpha=0.3)
        axes[-1, 0].set_xlabel("t [s]")
        case = os.path.basename(os.path.dirname(os.path.abspath(args.history)))
        fig.suptitle(f"{case}: {len(t) - 1} steps to t = {t[-1]:.4g} s")
        figure_file.save(fig, args.output, args.history, "history.png")
    plt.close(fig)


if __name__ == "__main__":
    main()

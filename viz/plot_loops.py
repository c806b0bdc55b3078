#!/usr/bin/env python3
"""Load loops of forced-motion runs: cl and cm against the pitch angle over the last period,
several runs overlaid (for time-step and grid convergence).

    viz/plot_loops.py output/naca64a010_pitching/history.h5 -o loops.png
    viz/plot_loops.py a/history.h5 b/history.h5 --label "dt" --label "dt/2" -o loops.png

The number of periods in each record comes from its case (`[simulation] periods`, stored in the
history file); --periods overrides it. Pitch is the section's nose-up angle in degrees.
"""
import argparse
import os
import sys
import tomllib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figure_file  # noqa: E402
import pyenv  # noqa: E402
import history_file  # noqa: E402

pyenv.require("h5py", "numpy", "matplotlib")

import h5py  # noqa: E402
import matplotlib  # noqa: E402
import numpy as np  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def last_period(path, periods):
    with h5py.File(path, "r") as h:
        if periods is None:
            case = tomllib.loads(h.attrs["case_text"])
            periods = case.get("simulation", {}).get("periods")
            if periods is None:
                sys.exit(f"{path}: the case gives no [simulation] periods; pass --periods")
        t = h["history/t"][:]
        pitch = np.degrees(history_file.series(h, "theta"))
        try:
            cl = h["history/scalars/aerodynamics/cl"][:]
            cm = h["history/scalars/aerodynamics/cm"][:]
        except KeyError:
            sys.exit(f"{path}: no aerodynamics/cl and cm in the history")
    start = t[-1] * (1 - 1.0 / periods)
    keep = t >= start - 1e-12
    return pitch[keep], cl[keep], cm[keep]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("histories", nargs="+")
    ap.add_argument("--label", action="append", default=[], help="one per history, in order")
    ap.add_argument("--periods", type=float, help="periods in each record (default: from its case)")
    ap.add_argument("-o", "--output")
    args = ap.parse_args()
    if args.label and len(args.label) != len(args.histories):
        sys.exit("give one --label per history, or none")
    fig, (ax_l, ax_m) = plt.subplots(1, 2, figsize=(10, 4.5))
    for k, path in enumerate(args.histories):
        label = args.label[k] if args.label else os.path.basename(os.path.dirname(os.path.abspath(path)))
        pitch, cl, cm = last_period(path, args.periods)
        ax_l.plot(pitch, cl, lw=1.0, label=label)
        ax_m.plot(pitch, cm, lw=1.0, label=label)
    for ax, name in ((ax_l, "cl"), (ax_m, "cm (about the elastic axis)")):
        ax.set_xlabel("pitch [deg]")
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    ax_l.legend()
    ax_l.set_title("lift over the last period")
    ax_m.set_title("moment over the last period")
    figure_file.save(fig, args.output, args.histories[0], "loops.png")


if __name__ == "__main__":
    main()

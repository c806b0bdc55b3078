#!/usr/bin/env python3
"""Surface pressure coefficient of an aerofoil from the HDF5 history: -Cp against x/c, upper and
lower surfaces, at one or more output steps (the rows of /profiles/aerodynamics/surface_cp).

    viz/plot_surface_cp.py output/naca64a010_steady/history.h5 -o cp.png
    viz/plot_surface_cp.py output/naca64a010_pitching/history.h5 --step 40 --step 80 -o cp.png

Without --step the last output step is plotted. --list prints the output steps in the file.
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
import numpy as np  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

GROUP = "profiles/aerodynamics"


def read_profiles(path):
    with h5py.File(path, "r") as h:
        if GROUP + "/surface_cp" not in h:
            sys.exit(f"{path}: no {GROUP}/surface_cp (the run's aerodynamics plugin writes no surface "
                     "pressure, or the run had no output steps: [simulation] vtk_every = 0)")
        return (h["profiles/step"][:], h["profiles/t"][:], h[GROUP + "/surface_cp"][:],
                h[GROUP + "/surface_x_over_c"][:], h[GROUP + "/surface_y_over_c"][:])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("history")
    ap.add_argument("--step", type=int, action="append", default=[], help="an output step (repeatable)")
    ap.add_argument("--list", action="store_true", help="print the output steps and exit")
    ap.add_argument("-o", "--output")
    args = ap.parse_args()
    steps, times, cp, x, y = read_profiles(args.history)
    if args.list:
        for s, t in zip(steps, times):
            print(f"step {s}  t = {t:.6g} s")
        return
    wanted = args.step or [int(steps[-1])]
    rows = []
    for s in wanted:
        found = np.nonzero(steps == s)[0]
        if len(found) == 0:
            sys.exit(f"{args.history}: step {s} is not an output step; they are {', '.join(map(str, steps))}")
        rows.append(int(found[0]))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for row in rows:
        for side, keep, style in (("upper", y[row] >= 0, "-"), ("lower", y[row] < 0, "--")):
            order = np.argsort(x[row][keep])
            ax.plot(x[row][keep][order], -cp[row][keep][order], style, lw=1.0,
                    label=f"step {steps[row]} (t = {times[row]:.4g} s), {side}")
    ax.set_xlabel("x / c")
    ax.set_ylabel("-Cp")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("surface pressure coefficient")
    figure_file.save(fig, args.output, args.history, "surface_cp.png")


if __name__ == "__main__":
    main()

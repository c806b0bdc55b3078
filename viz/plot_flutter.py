#!/usr/bin/env python3
"""Plots a p-k flutter sweep written by `sloshwing flutter`: damping ratio and frequency ratio of
each mode against the speed index V = U/(b w_alpha), with the flutter point marked.

    viz/plot_flutter.py output/hodges_pierce_pk/flutter.csv -o flutter.png
    viz/plot_flutter.py flutter.csv --flutter 2.1839 0.6490

The CSV has the columns V, V_f, then zeta_<m>, omega_ratio_<m> for each mode m = 1, 2, ...
Without --flutter, the flutter point is interpolated from the rows: the first speed above zero at
which a mode's damping ratio goes from positive to negative (the rule the command uses before it
refines the point by bisection).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figure_file  # noqa: E402
import pyenv  # noqa: E402

pyenv.require("numpy", "matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_sweep(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    if data.dtype.names is None or "V" not in data.dtype.names or data.ndim != 1 or data.size < 2:
        sys.exit(f"{path}: not a flutter sweep (expected a header V,V_f,zeta_1,omega_ratio_1,... and 2 rows or more)")
    modes = []
    m = 1
    while f"zeta_{m}" in data.dtype.names and f"omega_ratio_{m}" in data.dtype.names:
        modes.append((data[f"zeta_{m}"], data[f"omega_ratio_{m}"]))
        m += 1
    if not modes:
        sys.exit(f"{path}: no zeta_1/omega_ratio_1 columns")
    return data, modes


def interpolated_flutter(v, modes):
    """The lowest (V, w/w_a) where a damping ratio crosses from > 0 to <= 0, linearly interpolated."""
    best = None
    for zeta, omega in modes:
        for i in range(1, len(v)):
            if v[i - 1] > 0 and zeta[i - 1] > 0 and zeta[i] <= 0:
                t = zeta[i - 1] / (zeta[i - 1] - zeta[i])
                point = (v[i - 1] + t * (v[i] - v[i - 1]), omega[i - 1] + t * (omega[i] - omega[i - 1]))
                if best is None or point[0] < best[0]:
                    best = point
                break
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv", help="flutter.csv written by sloshwing flutter")
    ap.add_argument("-o", "--output", help="image file (default: the CSV's name with .png)")
    ap.add_argument("--flutter", nargs=2, type=float, metavar=("V", "OMEGA_RATIO"),
                    help="the flutter point to mark (default: interpolated from the rows)")
    args = ap.parse_args()
    if not os.path.exists(args.csv):
        sys.exit(f"{args.csv}: no such file")
    data, modes = read_sweep(args.csv)
    v = data["V"]
    point = tuple(args.flutter) if args.flutter else interpolated_flutter(v, modes)

    fig, (ax_damping, ax_frequency) = plt.subplots(2, 1, sharex=True, figsize=(8, 6.5))
    for m, (zeta, omega) in enumerate(modes, start=1):
        ax_damping.plot(v, zeta, lw=1.2, label=f"mode {m}")
        ax_frequency.plot(v, omega, lw=1.2, label=f"mode {m}")
    ax_damping.axhline(0.0, color="k", lw=0.6)
    ax_damping.set_ylabel(r"damping ratio $\zeta = -\mathrm{Re}\,p/|p|$")
    ax_frequency.set_ylabel(r"frequency ratio $\omega/\omega_\alpha$")
    ax_frequency.set_xlabel(r"speed index $V = U/(b\,\omega_\alpha)$")
    positive = v > 0
    if positive.any():
        # V / V_f = sqrt(mu) on every row, so the top axis can show V_f as well.
        sqrt_mu = float(v[positive][0] / data["V_f"][positive][0])
        top = ax_damping.secondary_xaxis("top", functions=(lambda x: x / sqrt_mu, lambda x: x * sqrt_mu))
        top.set_xlabel(r"$V_f = V/\sqrt{\mu}$")
    if point is not None:
        v_f, omega_f = point
        for ax in (ax_damping, ax_frequency):
            ax.axvline(v_f, color="r", ls="--", lw=0.8)
        ax_damping.plot([v_f], [0.0], "ro")
        ax_frequency.plot([v_f], [omega_f], "ro", label=f"flutter: V = {v_f:.4f}, $\\omega/\\omega_\\alpha$ = {omega_f:.4f}")
        title = f"p-k flutter at V = {v_f:.4f}"
    else:
        title = f"p-k sweep: no flutter for V in [{v[0]:.4g}, {v[-1]:.4g}]"
    for ax in (ax_damping, ax_frequency):
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    fig.suptitle(f"{os.path.basename(args.csv)}: {title}")
    figure_file.save(fig, args.output, args.csv, os.path.splitext(os.path.basename(args.csv))[0] + ".png")


if __name__ == "__main__":
    main()

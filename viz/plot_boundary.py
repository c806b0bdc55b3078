#!/usr/bin/env python3
"""Plots the flutter boundaries written by `sloshwing boundary`: the onset (speed index where the
response stops decaying) against Mach number, with the band of limit cycles above it shaded up to
where growth begins.

    viz/plot_boundary.py output/isogai_boundary/boundary.csv -o boundary.png
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import figure_file  # noqa: E402
import pyenv  # noqa: E402

pyenv.require("matplotlib")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("-o", "--output")
    args = ap.parse_args()
    with open(args.csv) as f:
        rows = [r for r in csv.DictReader(f) if r["found"] == "1" and r["mach"] not in ("", "nan")]
    if not rows:
        sys.exit(f"{args.csv}: no boundary points with a Mach number to plot")
    rows.sort(key=lambda r: float(r["mach"]))
    mach = [float(r["mach"]) for r in rows]
    speed = [float(r["speed_index"]) for r in rows]
    # band_end is empty when the limit cycles reach the top of the searched interval.
    end = [float(r["band_end"]) if r.get("band_end") else float("nan") for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(mach, speed, "o-", label="onset")
    if any(e > s for e, s in zip(end, speed)):
        ax.fill_between(mach, speed, end, alpha=0.25, label="limit cycles")
        ax.legend()
    ax.set_xlabel("Mach number")
    ax.set_ylabel("flutter speed index")
    ax.grid(alpha=0.3)
    ax.set_title("flutter boundary (time marching)")
    figure_file.save(fig, args.output, args.csv, "boundary.png")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Coupling iterations per step of the fuelled flutter scenes, against the fill and the relaxation
method, measured: each scene run for a few pitch periods with each method, one run each.

    /usr/bin/python3 tests/bench/coupling_table.py --sloshwing build/bin/sloshwing --out output/coupling
    /usr/bin/python3 tests/bench/coupling_table.py --periods 2 --methods aitken,iqn_ils

Scenes: the internal tank of cases/isogai_fuel_internal_40.toml at 0 % (no fuel: the same
section and flow without the [fuel] table), 40 %, 67 % and 90 % fill, and the external tank of
cases/isogai_fuel_external_30.toml. Methods ([coupling] relaxation): Aitken over residuals scaled
per group (the default), Aitken over the raw SI residuals, IQN-ILS, IQN-ILS keeping the columns of
the last 4 steps. Writes OUT/coupling.md and OUT/coupling.csv: mean and largest iterations per
step, steps not converged, and the wall time of the run (2 threads unless OMP_NUM_THREADS says
otherwise; compare times within one table, the machine's speed drifts).
"""
import argparse
import csv
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pyenv  # noqa: E402

pyenv.require("h5py", "numpy")

from sloshwing_runs import run_case  # noqa: E402

import h5py  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

METHODS = {
    "aitken": ("Aitken, residuals scaled per group", ['coupling.relaxation="aitken"', 'coupling.relaxation_scaling="groups"']),
    "aitken_si": ("Aitken, raw SI residuals", ['coupling.relaxation="aitken"', 'coupling.relaxation_scaling="none"']),
    "iqn_ils": ("IQN-ILS", ['coupling.relaxation="iqn_ils"', "coupling.iqn_reuse_steps=0"]),
    "iqn_ils_reuse": ("IQN-ILS, columns of 4 steps kept", ['coupling.relaxation="iqn_ils"', "coupling.iqn_reuse_steps=4"]),
}

# (label, case file, --set overrides, drop the [fuel] tables)
SCENES = [
    ("internal, 0 % (no fuel)", "isogai_fuel_internal_40.toml", ['structure.section_properties="dry"'], True),
    ("internal, 40 %", "isogai_fuel_internal_40.toml", [], False),
    ("internal, 67 %", "isogai_fuel_internal_40.toml", ["fuel.fill=0.67"], False),
    ("internal, 90 %", "isogai_fuel_internal_40.toml", ["fuel.fill=0.9"], False),
    ("external, 30 %", "isogai_fuel_external_30.toml", [], False),
]


def without_fuel(case_path, out_dir):
    """A copy of the case without its [fuel] tables (they come last in the shipped cases)."""
    text = open(case_path).read()
    cut = re.search(r"^\[fuel\]", text, re.M)
    path = os.path.join(out_dir, "no_fuel_" + os.path.basename(case_path))
    with open(path, "w") as f:
        f.write(text[: cut.start()] if cut else text)
    return path


def run(sloshwing, case, sets, out_dir):
    _, wall = run_case(sloshwing, case, out_dir, sets, "coupling_table")
    with h5py.File(os.path.join(out_dir, "history.h5"), "r") as h:
        iterations = h["history/iterations"][1:]
        converged = h["history/converged"][1:]
    return {"mean": float(np.mean(iterations)), "max": int(np.max(iterations)),
            "not_converged": int(np.sum(converged == 0)), "wall": wall}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"))
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "coupling"))
    ap.add_argument("--periods", type=float, default=1.0, help="pitch periods per run (default 1)")
    ap.add_argument("--methods", default=",".join(METHODS), help="comma-separated: " + ", ".join(METHODS))
    args = ap.parse_args()
    methods = [m for m in args.methods.split(",") if m]
    for m in methods:
        if m not in METHODS:
            ap.error(f"unknown method {m!r}; choose from {', '.join(METHODS)}")
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for label, case, sets, drop_fuel in SCENES:
        path = os.path.join(ROOT, "cases", case)
        if drop_fuel:
            path = without_fuel(path, args.out)
        for m in methods:
            tag = re.sub(r"[^a-z0-9]+", "_", f"{label}_{m}".lower()).strip("_")
            r = run(args.sloshwing, path, sets + METHODS[m][1] + [f"simulation.periods={args.periods}",
                                                                  "simulation.vtk_every=0"],
                    os.path.join(args.out, tag))
            rows.append({"scene": label, "method": METHODS[m][0], **r})
            print(f"{label:26s} {METHODS[m][0]:36s} {r['mean']:5.2f} per step (max {r['max']}), "
                  f"{r['not_converged']} not converged, {r['wall']:.1f} s", flush=True)
    with open(os.path.join(args.out, "coupling.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(args.out, "coupling.md"), "w") as f:
        f.write("| scene | method | iterations per step | largest | not converged | wall time [s] |\n|---|---|---|---|---|---|\n")
        for r in rows:
            f.write(f"| {r['scene']} | {r['method']} | {r['mean']:.2f} | {r['max']} | {r['not_converged']} | {r['wall']:.1f} |\n")
    print("wrote", os.path.join(args.out, "coupling.md"))


if __name__ == "__main__":
    main()

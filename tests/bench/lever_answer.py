#!/usr/bin/env python3
"""Does a speed lever change the answer? The 40 % internal tank at M 0.825, V_f 0.95 (the case as
shipped otherwise: SPH dx 4 cm) run with the reference settings and with each lever's, for
--periods (30) periods, and compared by the tolerances of docs/speed.md's levers:

- the growth rate before the slams within 1 % of the reference's: the slope of a least-squares
  line through log(peak |pitch|) of periods 1 to 5. At dx 4 cm (the last substep's loads) the tank
  floor's downward acceleration first passes gravity in period 5 and the amplitude saturates from period 7, so
  periods 6 to 10 already hold slams, where runs part at round-off; the slope over periods 1 to 10
  is printed beside it;
- after the slams, where two runs part at round-off, the statistics of the amplitude envelope
  within 5 %: the mean and the largest peak |pitch| per period over periods 10 to 30.

Also the cost: coupling iterations and fuel passes per step (the history's coupling.fuel_passes)
and the wall time of each run. Runs go side by side (--jobs, default 2) on one thread each, so
that two runs share the machine fairly; their wall times are comparable with each other, not with
runs on an idle machine. Every run's directory under --out is kept; a run whose history already
has its steps is not run again, so the table can be made again or extended with a lever.

    /usr/bin/python3 tests/bench/lever_answer.py                      # the reference and every lever
    /usr/bin/python3 tests/bench/lever_answer.py --dx 0.08 --periods 30
    /usr/bin/python3 tests/bench/lever_answer.py --set 'fuel.fuel_sph.loads="last_substep"' --out OUT2

--set adds an override to every run, before each lever's own settings (which win where both name
a key). A run is reused only if it was made with the same overrides; a folder of runs made with
others is refused, so that one table never mixes two scenes.

Prints a Markdown table and writes it to OUT/levers.md.
"""
import argparse
import concurrent.futures
import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pyenv  # noqa: E402

pyenv.require("h5py", "numpy")

import h5py  # noqa: E402
import numpy as np  # noqa: E402

import history_file  # noqa: E402
from sloshwing_runs import run_case  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
# The settings every run shares: the decisive experiment's (docs/study/attractor.md), whose levers
# Courant 0.45 and IQN-ILS reuse 2 were measured against the case as shipped (docs/speed.md, "Time to an
# answer").
COMMON = ["reference.mach=0.825", "structure.speed_index=0.95", "fuel.fuel_sph.courant=0.45",
          "coupling.iqn_reuse_steps=2", "simulation.vtk_every=0", "structure.limit_alpha_deg=25"]
LEVERS = {
    "reference": [],
    # The convergence measure's tolerance against each quantity's change in the step's first
    # iteration, as before it was taken against the change over the step (coupling/convergence.hpp).
    "first_iteration_scale": ['coupling.tolerance_scale="first_iteration"'],
    # The step held by the motion alone (the structure's answer against its guess), the load
    # models' quantities not measured ([coupling] measure = "motion").
    "motion_measure": ['coupling.measure="motion"'],
    "rigid_inertia": ['coupling.fuel_in_iterations="rigid_inertia"'],
    "kept_pairs": ["fuel.fuel_sph.neighbour_skin=0.1"],
    "rigid_inertia+kept_pairs": ['coupling.fuel_in_iterations="rigid_inertia"', "fuel.fuel_sph.neighbour_skin=0.1"],
    "rigid_inertia+kept_pairs+first_iteration_scale": ['coupling.fuel_in_iterations="rigid_inertia"',
                                                       "fuel.fuel_sph.neighbour_skin=0.1",
                                                       'coupling.tolerance_scale="first_iteration"'],
    # The same started 1e-6 of the start's pitch rate above and below the case's (0.01): after the
    # slams runs part at round-off, and these show how far the envelope's statistics then scatter
    # with nothing changed in the model, the floor under which no lever's effect can be seen.
    "rigid_inertia+kept_pairs+start_1e-6_above": ['coupling.fuel_in_iterations="rigid_inertia"',
                                                  "fuel.fuel_sph.neighbour_skin=0.1",
                                                  "structure.initial_alpha_rate=0.01000001"],
    "rigid_inertia+kept_pairs+start_1e-6_below": ['coupling.fuel_in_iterations="rigid_inertia"',
                                                  "fuel.fuel_sph.neighbour_skin=0.1",
                                                  "structure.initial_alpha_rate=0.00999999"],
    "rigid_inertia+kept_pairs+motion_measure": ['coupling.fuel_in_iterations="rigid_inertia"',
                                                "fuel.fuel_sph.neighbour_skin=0.1", 'coupling.measure="motion"'],
    "rigid_inertia+kept_pairs+structure_predictor": ['coupling.fuel_in_iterations="rigid_inertia"',
                                                     "fuel.fuel_sph.neighbour_skin=0.1",
                                                     'coupling.predictor="structure"'],
    "rigid_inertia+kept_pairs+structure_predictor+inner_drop_2.5": ['coupling.fuel_in_iterations="rigid_inertia"',
                                                                    "fuel.fuel_sph.neighbour_skin=0.1",
                                                                    'coupling.predictor="structure"',
                                                                    "aerodynamics.inner_residual_drop=2.5"],
}


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"))
    p.add_argument("--case", default=os.path.join(ROOT, "cases", "isogai_fuel_internal_40.toml"))
    p.add_argument("--out", default=os.path.join(ROOT, "output", "lever_answer"))
    p.add_argument("--dx", type=float, default=0.04, help="SPH spacing [m]")
    p.add_argument("--periods", type=int, default=30)
    p.add_argument("--levers", default=",".join(LEVERS), help="comma-separated: " + ", ".join(LEVERS))
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--set", action="append", default=[], dest="sets", metavar="TABLE.KEY=VALUE",
                   help="an override for every run, before each lever's own (repeatable)")
    return p.parse_args()


def peaks_per_period(h):
    """Largest |pitch| [deg] in each whole reference period of the record."""
    t = history_file.series(h, "t")
    pitch = np.degrees(np.abs(history_file.series(h, "theta")))
    period = float(h.attrs["reference_period"])
    whole = int(t[-1] / period + 1e-9)
    return np.array([pitch[(t > k * period) & (t <= (k + 1) * period)].max() for k in range(whole)])


def growth_over(peaks, periods):
    """Slope of the least-squares line through log(peak) of periods 1 to `periods` [1/period]."""
    if len(peaks) < periods:
        return float("nan")
    return np.polyfit(np.arange(1, periods + 1), np.log(peaks[:periods]), 1)[0]


def figures(directory):
    with h5py.File(os.path.join(directory, "history.h5"), "r") as h:
        peaks = peaks_per_period(h)
        steps = len(history_file.series(h, "t")) - 1
        iterations = history_file.series(h, "iterations")[1:]
        try:
            passes = history_file.series(h, "coupling/fuel_passes")[1:]
        except KeyError:
            passes = iterations  # a run from before the column: the fuel passed in every iteration
    growth, growth_10 = growth_over(peaks, 5), growth_over(peaks, 10)
    late = peaks[10:30]
    wall = json.load(open(os.path.join(directory, "wall.json")))["wall_seconds"]
    return {"growth": growth, "growth_10": growth_10, "mean": late.mean() if len(late) else float("nan"),
            "largest": late.max() if len(late) else float("nan"), "periods": len(peaks), "steps": steps,
            "iterations": float(np.mean(iterations)), "passes": float(np.nanmean(passes)), "wall": wall}


def run_sets(a, lever):
    """The --set overrides of the lever's run: the scene's, the user's, then the lever's own."""
    return COMMON + [f"fuel.fuel_sph.dx={a.dx}", f"simulation.periods={a.periods}"] + a.sets + LEVERS[lever]


def without_periods(sets):
    return [s for s in sets if not s.startswith("simulation.periods=")]


def run(a, lever):
    directory = os.path.join(a.out, f"dx{a.dx:g}_{lever}")
    history = os.path.join(directory, "history.h5")
    sets = run_sets(a, lever)
    if os.path.exists(history) and os.path.exists(os.path.join(directory, "wall.json")):
        with h5py.File(history, "r") as h:
            # The record's length aside (a longer --periods runs it again), the same scene; a
            # history from before the overrides were recorded cannot say, and is taken as it is.
            made_with = str(h.attrs["case_overrides"]).splitlines() if "case_overrides" in h.attrs else None
            if made_with is not None and without_periods(made_with) != without_periods(sets):
                raise SystemExit(f"lever_answer: {directory} was made with --set {' --set '.join(made_with)}, not "
                                 f"--set {' --set '.join(sets)}: give another --out")
            if len(peaks_per_period(h)) >= a.periods:
                return directory
    _, wall = run_case(a.sloshwing, a.case, directory, sets, who=f"lever_answer {lever}")
    os.makedirs(directory, exist_ok=True)
    json.dump({"wall_seconds": wall, "threads": 1}, open(os.path.join(directory, "wall.json"), "w"))
    return directory


def relative(x, reference):
    return (x - reference) / abs(reference) if reference else float("nan")


def table(a, results):
    ref = results["reference"]
    lines = [f"40 % tank, M 0.825, V_f 0.95, dx {a.dx * 100:g} cm, {a.periods} periods, one thread per run, "
             f"{a.jobs} runs at a time ({time.strftime('%Y-%m-%d')})", "",
             "| settings | growth, periods 1-5 [1/period] | vs reference (goal 1 %) | growth 1-10 | vs ref. | "
             "mean peak 10-30 [deg] | "
             "vs ref. (5 %) | largest peak 10-30 [deg] | vs ref. (5 %) | iterations / step | fuel passes / step | "
             "wall [min] | wall vs ref. |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for lever, r in results.items():
        lines.append(f"| {lever} | {r['growth']:.5f} | {100 * relative(r['growth'], ref['growth']):+.2f} % | "
                     f"{r['growth_10']:.5f} | {100 * relative(r['growth_10'], ref['growth_10']):+.2f} % | "
                     f"{r['mean']:.3f} | {100 * relative(r['mean'], ref['mean']):+.1f} % | {r['largest']:.3f} | "
                     f"{100 * relative(r['largest'], ref['largest']):+.1f} % | {r['iterations']:.2f} | "
                     f"{r['passes']:.2f} | {r['wall'] / 60:.1f} | {r['wall'] / ref['wall']:.2f} |")
    return "\n".join(lines)


def main():
    a = parse_args()
    levers = ["reference"] + [v for v in a.levers.split(",") if v != "reference"]
    unknown = [v for v in levers if v not in LEVERS]
    if unknown:
        raise SystemExit(f"unknown lever(s) {', '.join(unknown)}; known: {', '.join(LEVERS)}")
    os.environ["OMP_NUM_THREADS"] = "1"  # every run on one thread, --jobs of them side by side
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        directories = dict(zip(levers, pool.map(lambda lever: run(a, lever), levers)))
    results = {lever: figures(d) for lever, d in directories.items()}
    text = table(a, results)
    os.makedirs(a.out, exist_ok=True)
    open(os.path.join(a.out, "levers.md"), "w").write(text + "\n")
    print(text)


if __name__ == "__main__":
    main()

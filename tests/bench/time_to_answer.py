#!/usr/bin/env python3
"""Time to an answer: the wall time of two coupled scenes with their speed levers ("now") and with
the settings the code had before them ("before"), in one run of this script.

- isogai_flutter as shipped (Euler 160 x 48, 10 pitch periods; the case asks for the structure
  predictor). Before: `coupling.predictor = "quadratic"` (each step's first guess the motion
  extrapolated, rather than the structure moved under the loads extrapolated) and
  `aerodynamics.coefficient_refresh = 1` (the Euler plugin's local time steps and smoothing
  factors recomputed at every pseudo-time step). Goal: now under 30 s.
- isogai_fuel_internal_40 for 10 periods (no VTK, no restart files). Now: the levers a user sets
  for it, `fuel.fuel_sph.courant = 0.45` (half the SPH substeps) and `coupling.iqn_reuse_steps = 2`
  (fewer coupling iterations than the case's 4); before: the case with
  `aerodynamics.coefficient_refresh = 1`. The skipping of dry wall particles, which changes no
  result, is in both. Goals: now at most a third of before, and the pitch history within 1 % of
  before's (max over t of |alpha_now - alpha_before| over max |alpha_before|), since a faster run
  is only an answer if it is the same answer. The pitch is compared over the first
  --compare-periods (4) periods: at 4.4 periods (with the last substep's loads) the fuel first
  reaches the tank's top and from there on any two runs part, as runs of a slamming fuel do, even for a change at round-off (with
  coefficient_refresh alone the pitch was 0.005 % apart up to there and 43 % apart by period 10);
  the difference over all periods is printed too.

Both settings of a scene run in one run of this script, one after the other on 2 threads
(OMP_NUM_THREADS=2), so that their ratio is measured on one machine at one time: this machine's
speed drifts between runs (docs/tests-and-benchmarks.md). Run it on an otherwise idle machine. A run
beside another process is slowed far beyond its share, and one that finds the CPUs busy at its
start waits passively (docs/tests-and-benchmarks.md, "Sharing the machine"); the table's last column gives the CPUs other
processes kept busy during each run, and a warning names the runs whose times are not fair ones.

    /usr/bin/python3 tests/bench/time_to_answer.py
    /usr/bin/python3 tests/bench/time_to_answer.py --only fuelled --periods 2 --keep

Prints the machine, a Markdown table (wall time, coupling iterations per step, the Euler plugin's
pseudo-time iterations per step, the ratio now/before, the pitch difference, the goal and whether
it is met, the CPUs other processes used during the run) and each run's split of its coupled
steps' time between the plugins.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pyenv  # noqa: E402

pyenv.require("h5py", "numpy")

from sloshwing_runs import OtherLoad, run_case  # noqa: E402

import h5py  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
THREADS = "2"

# Each scene's overrides for "now" (its levers) and "before" (the settings before them).
SETTINGS = {
    "flutter": {"now": [], "before": ['coupling.predictor="quadratic"', "aerodynamics.coefficient_refresh=1"]},
    "fuelled": {"now": ["fuel.fuel_sph.courant=0.45", "coupling.iqn_reuse_steps=2"],
                "before": ["aerodynamics.coefficient_refresh=1"]},
}

STEPS_PER_PERIOD = 40   # isogai_fuel_internal_40's steps_per_period
FLUTTER_GOAL_S = 30.0   # flutter scene: now under this many seconds
FUELLED_SPEED_UP = 3.0  # fuelled scene: now at most before / this
FUELLED_PITCH = 0.01    # fuelled scene: pitch histories this close, relative to max |alpha_before|
OTHER_LOAD_LIMIT = 0.1  # CPUs other processes may keep busy during a run before its time is suspect


def machine():
    """The CPUs and the load when the script starts: the figures mean little on a busy machine."""
    with open("/proc/loadavg") as f:
        load = f.read().strip()
    return f"machine: nproc {os.cpu_count()}, /proc/loadavg {load}, OMP_NUM_THREADS={THREADS}"


def check_keys(sloshwing):
    """The settings need keys an older build does not have: say so before any run."""
    for plugin, key in (("aero_euler", "coefficient_refresh"), ("fuel_sph", "courant")):
        r = subprocess.run([sloshwing, "plugins", "--keys", plugin], capture_output=True, text=True)
        if r.returncode != 0 or key not in r.stdout:
            raise SystemExit(f"time_to_answer: {sloshwing}'s {plugin} has no key {key} "
                             f"(exit {r.returncode}); rebuild it:\n{r.stdout}{r.stderr}")


def scenes(periods):
    """(scene name, case file, overrides common to both settings) of each scene."""
    return {
        "flutter": ("isogai_flutter", []),
        "fuelled": ("isogai_fuel_internal_40",  # 40 steps per period, as the case sets it
                    [f"simulation.periods={periods:g}", "simulation.vtk_every=0", "simulation.restart_every=0"]),
    }


def run(sloshwing, case, out, sets):
    """One run; returns its wall seconds and the CPUs other processes kept busy meanwhile, on
    average: the machine's busy CPU time less the run's own, over the wall time. A run beside
    another one is slowed far more than its share (its spinning threads wait for descheduled ones),
    so a figure well above 0 means its time is not a fair one.
    run_case runs it with -q, which quiets the console only: the run's own run.log in `out` keeps
    every info line, which log_figures reads."""
    with OtherLoad() as other:
        _, wall = run_case(sloshwing, os.path.join(ROOT, "cases", case + ".toml"), out, sets, "time_to_answer")
    return wall, other.cpus


def mean_after_first(values, step):
    """Mean over the steps from 1 on: step 0 is the initial state, not a coupled step."""
    keep = step >= 1
    return float(np.mean(values[keep])) if keep.any() else float("nan")


def history(out):
    """Time, pitch, coupling iterations per step and the Euler plugin's pseudo-time iterations per
    step (nan when the history has no such scalar) from the run's history.h5."""
    with h5py.File(os.path.join(out, "history.h5"), "r") as f:
        h = f["history"]
        step = h["step"][:]
        inner = "scalars/aerodynamics/inner_iterations_step"
        return {
            "t": h["t"][:],
            "alpha": h["scalars/structure/alpha"][:],
            "steps": int(step.max()) if len(step) else 0,
            "iterations": mean_after_first(h["iterations"][:], step),
            "inner": mean_after_first(h[inner][:], step) if inner in h else float("nan"),
        }


def log_figures(out):
    """From run.log: where the coupled steps' time went, and the note a run logs when it found the
    machine busy and let its threads wait passively (then its time is not a fair one)."""
    with open(os.path.join(out, "run.log")) as f:
        text = f.read()
    split = re.search(r"time in the coupled steps \(([^)]*)\): (.*)", text)
    busy = re.search(r"the machine was busy at the start \(([^)]*)\)", text)
    return {"split": f"{split.group(1)}: {split.group(2).strip()}" if split else "not logged",
            "busy": busy.group(1) if busy else ""}


def pitch_difference(now, before, steps=None):
    """max over t of |alpha_now(t) - alpha_before(t)| / max |alpha_before|, on before's times up to
    its step `steps` (all when None; the two runs take the same steps, and interpolation only
    guards against a run that stopped)."""
    t = before["t"][before["t"] <= now["t"][-1]]
    if steps is not None:
        t = t[: steps + 1]
    a_before = before["alpha"][: len(t)]
    a_now = np.interp(t, now["t"], now["alpha"])
    return float(np.max(np.abs(a_now - a_before)) / max(np.max(np.abs(before["alpha"])), 1e-300))


def measure(sloshwing, scene, case, common, out_root):
    """Runs one scene "before" then "now"; returns {settings: figures}."""
    results = {}
    for name in ("before", "now"):
        out = os.path.join(out_root, f"{scene}_{name}")
        sets = common + SETTINGS[scene][name]
        print(f"{scene} {name}: sloshwing run {case} {' '.join('--set ' + s for s in sets)}", flush=True)
        wall, others = run(sloshwing, case, out, sets)
        results[name] = {"wall": wall, "others": others, **history(out), **log_figures(out)}
        print(f"  {wall:.1f} s, other processes {others:.2f} CPUs on average", flush=True)
    return results


def goal(scene, results, difference, periods):
    """The goal's text and whether it is met."""
    now, before = results["now"]["wall"], results["before"]["wall"]
    if scene == "flutter":
        return f"now < {FLUTTER_GOAL_S:g} s", now < FLUTTER_GOAL_S
    text = f"now <= before / {FUELLED_SPEED_UP:g}, pitch within {100 * FUELLED_PITCH:g} % (before the first slam)"
    if periods != 10:
        text += f" (stated for 10 periods; here {periods:g})"
    return text, now <= before / FUELLED_SPEED_UP and difference <= FUELLED_PITCH


def number(x, form):
    return "n/a" if x != x else format(x, form)


def table(rows):
    """rows: (scene, case, results, pitch difference, goal text, met)."""
    lines = ["| scene | settings | wall s | coupling it/step | inner it/step | ratio now/before "
             "| pitch difference | goal | met | other load, CPUs |", "|---|---|---|---|---|---|---|---|---|---|"]
    for scene, case, results, difference, text, met in rows:
        ratio = results["now"]["wall"] / results["before"]["wall"]
        for name in ("now", "before"):
            r = results[name]
            wall = f"{r['wall']:.1f}" + (f" (busy: {r['busy']} idle)" if r["busy"] else "")
            first = name == "now"
            lines.append(f"| {case} | {name} | {wall} | {number(r['iterations'], '.2f')} | {number(r['inner'], '.1f')} "
                         f"| {f'{ratio:.2f}' if first else ''} | {f'{100 * difference:.3f} %' if first else ''} "
                         f"| {text if first else ''} | {('yes' if met else 'NO') if first else ''} | {r['others']:.2f} |")
    return "\n".join(lines)


def each_run(rows):
    """(case, settings name, figures) of every run, "now" before "before", as the table lists them."""
    for _scene, case, results, *_ in rows:
        for name in ("now", "before"):
            yield case, name, results[name]


def warnings(rows):
    """A line for each run that shared the machine: its time, and the ratio, are not fair ones."""
    return "\n".join(f"warning: {case} {name} shared the machine (other processes {r['others']:.2f} CPUs"
                     f"{', busy at the start: ' + r['busy'] + ' idle' if r['busy'] else ''}); run again alone"
                     for case, name, r in each_run(rows) if r["others"] > OTHER_LOAD_LIMIT or r["busy"])


def splits(rows):
    """Each run's time split, as its log gives it."""
    return "\n".join(f"- {case} {name} ({r['steps']} steps): time in the coupled steps ({r['split']})"
                     for case, name, r in each_run(rows))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"))
    ap.add_argument("--only", choices=["flutter", "fuelled"], help="run one scene only")
    ap.add_argument("--periods", type=float, default=10, help="pitch periods of the fuelled scene (default 10)")
    ap.add_argument("--compare-periods", type=float, default=4,
                    help="periods of the fuelled scene over which the pitch is compared (default 4: before the "
                         "fuel first reaches the tank's top)")
    ap.add_argument("--out", help="directory for the runs, kept (default: a temporary one, removed at the end)")
    ap.add_argument("--keep", action="store_true", help="keep the temporary directory at the end")
    ap.add_argument("--set", action="append", default=[], dest="sets", metavar="TABLE.KEY=VALUE",
                    help="an override for both runs of every scene, before their own settings (repeatable)")
    args = ap.parse_args()

    # Both settings on the same 2 threads; the wait policy is left to sloshwing (spinning when idle).
    os.environ["OMP_NUM_THREADS"] = THREADS
    print(machine(), flush=True)
    check_keys(args.sloshwing)
    out_root = os.path.abspath(args.out) if args.out else tempfile.mkdtemp(prefix="time_to_answer_")
    os.makedirs(out_root, exist_ok=True)
    try:
        rows, notes = [], []
        for scene, (case, common) in scenes(args.periods).items():
            if args.only and scene != args.only:
                continue
            results = measure(args.sloshwing, scene, case, common + args.sets, out_root)
            steps = None if scene == "flutter" else int(round(STEPS_PER_PERIOD * args.compare_periods))
            difference = pitch_difference(results["now"], results["before"], steps)
            text, met = goal(scene, results, difference, args.periods)
            rows.append((scene, case, results, difference, text, met))
            if steps is not None:
                whole = pitch_difference(results["now"], results["before"])
                notes.append(f"{case}: pitch difference over the first {args.compare_periods:g} periods "
                             f"{100 * difference:.3f} %, over all {args.periods:g}: {100 * whole:.3f} %")
        print()
        print(table(rows))
        print()
        print(splits(rows))
        for line in notes:
            print(line)
        if warnings(rows):
            print("\n" + warnings(rows))
    finally:
        # Only the directory this script made is removed; one given with --out is the caller's.
        if args.out or args.keep:
            print(f"\nruns kept in {out_root}")
        else:
            shutil.rmtree(out_root, ignore_errors=True)


if __name__ == "__main__":
    main()

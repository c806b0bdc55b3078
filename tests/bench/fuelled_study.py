#!/usr/bin/env python3
"""The fuelled flutter study (the paper's sections 6 and 7), as resumable runs, with its tables
and figures: flutter boundaries with and without fuel, the band of limit cycles between them,
LCO amplitudes, phase plots, a pre- and post-slam pair, Lyapunov exponents, the external tank's
beating, the trade of fuel models in the flutter loop and the paper's Fig. 5 (substeps).

    /usr/bin/python3 tests/bench/fuelled_study.py --size reduced --out output/study      # ~2 h, 2 cores
    /usr/bin/python3 tests/bench/fuelled_study.py --size full --out output/study_full
    mpirun -n 4 /usr/bin/python3 tests/bench/fuelled_study.py --size full --out /shared/study --tasks-only
    /usr/bin/python3 tests/bench/fuelled_study.py --size full --out /shared/study --report-only
    # two one-thread shares on one 2-core machine, about twice the throughput of one two-thread run:
    for r in 0 1; do /usr/bin/python3 tests/bench/fuelled_study.py --rank $r/2 --threads 1 --tasks-only & done; wait
    /usr/bin/python3 tests/bench/fuelled_study.py --size smoke --out /tmp/study       # the pipeline, minutes

Every run is a point of `sloshwing boundary` or `sloshwing sweep` in OUT, which skip the points
an earlier invocation finished and continue a killed one from its last restart file (every 200
steps in the cases): a killed study goes on where it stopped when run again with the same
arguments. A boundary search says each run's verdict as it ends in its log,
OUT/boundaries/<configuration>/mach_<M>/search.log (`tail -f` it to follow a search of hours).
Under mpirun (Open MPI sets OMPI_COMM_WORLD_RANK and _SIZE) the tasks (one
boundary search per configuration and Mach number, one sweep per group of runs) are dealt out
round robin to the ranks, each run with all of its machine's threads unless --threads says
otherwise; then one --report-only pass on the shared OUT writes the tables and figures.

Sizes (SIZES below): `full` is the cases as shipped (SPH dx 4 cm, 12 particles over the 40 %
tank's depth, 128 x 40 Euler cells, 20 pitch periods a run) at five Mach numbers for every tank;
`reduced` halves the SPH resolution (dx 8 cm, 6 particles over the depth; the first slosh mode is
then 6 % fast, docs/tables/slosh_frequency.md), runs 14 periods, and takes M 0.825 for the three
tanks with M 0.75 and 0.9 for the 40 % tank and for frozen fuel; `converged` takes the reduced
study's scenes at the shipped spacing (dx 4 cm) with 50 periods a run and the measured speed levers
(SIZES below), about 20 hours on one core, so two one-thread shares over several sittings
(measured on a 2-core machine, one thread a run beside one other: a 50-period run takes 3-6 min
with frozen fuel and 6-11 min with the SPH fuel below and at the onset, a search 6-12 runs and
their high starts); its phase plots and Table 1 take records of 140 periods with a pitch limit of
25 deg (phase_sets), so that the flow's 12 deg cycle at V_f 1.1 is recorded and its Lyapunov
exponent has 100 cycles on the attractor, and its slam pair 20 periods with that limit;
`centred` is `converged` with the SPH fuel's loads carried to each step's end from the step's
mean (`loads = "step_centred"`, the fuel plugin's default), where `reduced` and `converged` take the
last substep's as the paper did, which damps the section (docs/study/attractor.md, "The fuel's lag
under forced pitch"); `smoke` is for checking the pipeline only (its numbers mean nothing).

How long a run must be: the classifier (core/src/analysis/response_analysis.hpp) judges the last
three quarters of the record. At 14 periods that is 10.5 T_alpha (about 10.5 s at the scenes'
omega_alpha): two frequencies resolve in it when they differ by 20 % of omega_alpha (4 pi / 10.5 s),
the trend over three whole envelope periods needs 29 %, and a 10 % change of amplitude over it
(the threshold between bounded and growing) is a growth rate of 0.0095 /s, a seventh of the
slowest growth measured in the scenes (0.063 /s).

Writes OUT/study.md (every table, with the figures' names) and OUT/figures/*.png.
"""
import argparse
import csv
import glob
import json
import math
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pyenv  # noqa: E402
import history_file  # noqa: E402

# matplotlib too, for fuelled_study_plots: if anything is missing the script re-runs itself under
# Debian's Python here, once, before it has started any run.
pyenv.require("h5py", "numpy", "matplotlib")

from fuelled_study_plots import plot_beating, plot_boundaries, plot_growth, plot_lco_amplitude, plot_phase  # noqa: E402

import h5py  # noqa: E402
import numpy as np  # noqa: E402

# Responses that left the small amplitudes: growth to the end of the record, or a stop before it.
UNBOUNDED = ("growing", "stopped")

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# Keys of fuel_sph that fuel_frozen and fuel_pendulum do not take: removed from their case copies.
SPH_ONLY = ("dx", "integrator", "delta_sph", "walls", "max_speed", "viscosity")

# Configurations: (case file, extra --set, keys to drop for the plugin swap).
CONFIGURATIONS = {
    "frozen": ("isogai_fuel_internal_40.toml", ['fuel.plugin="fuel_frozen"'], SPH_ONLY),
    "internal_40": ("isogai_fuel_internal_40.toml", [], ()),
    "internal_67": ("isogai_fuel_internal_67.toml", [], ()),
    "external_30": ("isogai_fuel_external_30.toml", [], ()),
    "pendulum_40": ("isogai_fuel_internal_40.toml", ['fuel.plugin="fuel_pendulum"'], SPH_ONLY),
}

# The SPH fuel's own coupling lever in the converged sizes (docs/speed.md): its passes, with the
# load estimated between them by the rigid fuel's inertia.
SPH_PASSES = 'coupling.fuel_in_iterations="rigid_inertia"'

SIZES = {
    "smoke": {
        "sets": ["fuel.fuel_sph.dx=0.12", "simulation.periods=3", "aerodynamics.cells_around=80",
                 "aerodynamics.inner_iterations=30"],
        "external_sets": ["fuel.fuel_sph.dx=0.12"],
        "boundaries": {"frozen": [0.825], "internal_40": [0.825]},
        "speeds": (0.5, 1.4), "scan": 3, "tolerance": 0.2, "max_runs": 4,
        "trade": {"sph_second_dx": 0.15, "models": []},
        "substeps": {"counts": [16, 32], "product": 2880, "periods": 1},
    },
    "reduced": {
        "sets": ["fuel.fuel_sph.dx=0.08", "simulation.periods=14"],
        "external_sets": ["fuel.fuel_sph.dx=0.064"],
        # The records in docs/study/study.md and docs/study/tables/ took the last substep's loads,
        # the default when they were made.
        "sph_sets": ['fuel.fuel_sph.loads="last_substep"'],
        "boundaries": {"frozen": [0.75, 0.825, 0.9], "internal_40": [0.75, 0.825, 0.9],
                       "internal_67": [0.825], "external_30": [0.825]},
        "speeds": (0.5, 1.4), "scan": 7, "tolerance": 0.1, "max_runs": 8,
        "trade": {"sph_second_dx": 0.113, "models": ["pendulum_40"]},
        "substeps": {"counts": [16, 32, 64], "product": 3200, "periods": 4},
    },
    "full": {
        "sets": [],
        "external_sets": [],
        "boundaries": {name: [0.75, 0.8, 0.825, 0.85, 0.9]
                       for name in ("frozen", "internal_40", "internal_67", "external_30")},
        "speeds": (0.4, 1.5), "scan": 12, "tolerance": 0.02, "max_runs": 20,
        "trade": {"sph_second_dx": 0.028, "models": ["pendulum_40"]},
        "substeps": {"counts": [16, 32, 64], "product": 6400, "periods": 10},
    },
    # The study again at the shipped spacing (dx 4 cm) with records long enough for its verdicts
    # (docs/study/attractor.md, "How long a record must be": 50 periods) and the speed levers whose
    # effect on the answer was measured (docs/speed.md): Courant 0.45, IQN-ILS reuse 2, the sound
    # speed for slams up to 15 m/s, the step held by the motion, and for the SPH fuel its passes
    # with the load estimated between them. The trade's second spacing is 5.7 cm, the ladder's rung
    # above 4 cm.
    "converged": {
        "sets": ["simulation.periods=50", "fuel.fuel_sph.courant=0.45", "fuel.fuel_sph.max_speed=15",
                 "coupling.iqn_reuse_steps=2", 'coupling.measure="motion"'],
        # The last substep's loads, as the paper took them (the default when these records were made).
        "sph_sets": [SPH_PASSES, 'fuel.fuel_sph.loads="last_substep"'],
        # The phase plots' and Table 1's records: 140 periods (the Lyapunov exponent's 100 cycles on
        # the attractor after the approach, docs/study/attractor.md) and a pitch limit above the
        # flow's 12 deg cycle, which the case's 8 deg would stop at V_f 1.1.
        "phase_sets": ["simulation.periods=140", "structure.limit_alpha_deg=25"],
        # The slam pair's frames, every other step: 20 periods hold the first slams of the large
        # cycle (reached by period 15 at 4 cm) in 400 frames.
        "slam_sets": ["simulation.periods=20", "structure.limit_alpha_deg=25"],
        "external_sets": [],
        "boundaries": {"frozen": [0.75, 0.825, 0.9], "internal_40": [0.75, 0.825, 0.9],
                       "internal_67": [0.825], "external_30": [0.825]},
        "speeds": (0.5, 1.4), "scan": 7, "tolerance": 0.02, "max_runs": 12,
        "trade": {"sph_second_dx": 0.057, "models": ["pendulum_40"]},
        "substeps": {"counts": [16, 32, 64], "product": 6400, "periods": 10},
    },
}
# The converged study with the SPH fuel's loads carried to each step's end from the step's mean
# (loads = "step_centred", the default): the last substep's loads, which "converged" takes as the
# paper did, sample the fuel's ringing and damp the section (docs/study/attractor.md, "The fuel's
# lag under forced pitch": a damping ratio of 0.05-0.09 against 0.0002-0.0004 centred).
SIZES["centred"] = dict(SIZES["converged"],
                        sph_sets=[SPH_PASSES, 'fuel.fuel_sph.loads="step_centred"'])

# The paper's phase plots (Fig. 20) and time histories (Fig. 21): M 0.825, these speed indices.
PHASE_MACH = 0.825
PHASE_SPEEDS = [0.8, 0.95, 1.1]

# The boundary searches' folders under OUT/boundaries, in the order of the tables.
SEARCHES = ["frozen", "internal_40", "internal_67", "external_30", "pendulum_40", "internal_40_dx2"]


# ---- running ------------------------------------------------------------------------------------

RANK = None  # (rank, ranks) from --rank, else from Open MPI's environment
HIGH_START = None  # --high-start: the searches' second start, "table.key=value"


def mpi_rank():
    if RANK:
        return RANK
    return int(os.environ.get("OMPI_COMM_WORLD_RANK", "0")), int(os.environ.get("OMPI_COMM_WORLD_SIZE", "1"))


def parse_rank(text):
    try:
        rank, ranks = (int(x) for x in text.split("/"))
    except ValueError:
        raise argparse.ArgumentTypeError("expected R/N, e.g. 0/2")
    if not 0 <= rank < ranks:
        raise argparse.ArgumentTypeError("rank R of R/N must be 0 to N-1")
    return rank, ranks


def case_file(name, out):
    """The configuration's case: the shipped file, or a copy without the keys its plugin lacks."""
    case, _, drop = CONFIGURATIONS[name]
    path = os.path.join(ROOT, "cases", case)
    if not drop:
        return path
    os.makedirs(os.path.join(out, "cases"), exist_ok=True)
    copy = os.path.join(out, "cases", name + ".toml")
    with open(path) as src:
        lines = [line for line in src if line.split("=")[0].strip() not in drop]
    with open(copy + ".tmp", "w") as dst:
        dst.writelines(lines)
    os.replace(copy + ".tmp", copy)
    return copy


def sets_for(name, size, extra=()):
    s = SIZES[size]
    sets = list(CONFIGURATIONS[name][1]) + list(s["sets"]) + ["simulation.vtk_every=0"]
    if name == "external_30":
        sets += s["external_sets"]
    if CONFIGURATIONS[name][2]:  # a swapped fuel model has no fuel.dx
        sets = [x for x in sets if not x.startswith("fuel.dx")]
    else:  # the SPH fuel's own coupling levers: the frozen and pendulum fuels are cheap in every iteration
        sets += s.get("sph_sets", [])
    return sets + list(extra)


def sloshwing(args, log):
    """Runs a sloshwing command, its output appended to `log`; returns (exit code, wall seconds)."""
    os.makedirs(os.path.dirname(log), exist_ok=True)
    start = time.monotonic()
    with open(log, "a") as f:
        f.write("$ " + " ".join(args) + "\n")
        f.flush()
        code = subprocess.run(args, stdout=f, stderr=subprocess.STDOUT).returncode
    return code, time.monotonic() - start


def set_arguments(sets):
    out = []
    for s in sets:
        out += ["--set", s]
    return out


def boundary_task(exe, out, size, name, mach, extra=(), label=None):
    s = SIZES[size]
    label = label or name
    folder = os.path.join(out, "boundaries", label)
    args = [exe, "boundary", case_file(name, out), "--out", folder, "--vf", "%g,%g" % s["speeds"], "--scan",
            str(s["scan"]), "--tolerance", str(s["tolerance"]), "--max-runs", str(s["max_runs"]), "--mach",
            "%g" % mach] + set_arguments(sets_for(name, size, extra))
    if HIGH_START:
        args += ["--high-start", HIGH_START]
    return ("boundary %s M %g" % (label, mach), args, os.path.join(folder, "mach_%g" % mach, "search.log"))


def sweep_task(exe, out, size, name, folder, vary, extra=()):
    args = [exe, "sweep", case_file(name, out), "--out", os.path.join(out, folder), "--jobs", "1", "-q"]
    for v in vary:
        args += ["--vary", v]
    args += set_arguments(sets_for(name, size, extra))
    return ("sweep " + folder, args, os.path.join(out, folder, "sweep.log"))


def substep_task(exe, out, size):
    """The paper's Fig. 5: M 0.85, V_f 0.95, 40 %, the SPH substep held fixed and 16, 32 or 64 of
    them per coupled step, so that fewer substeps mean more coupled steps: steps per period x
    substeps = `product`, chosen so that the substep (T_alpha / product) stays within the fuel's
    stable step at the size's dx."""
    s = SIZES[size]["substeps"]
    return [sweep_task(exe, out, size, "internal_40", "substeps/n_%d" % n, ["coupling.fuel_substeps=%d" % n],
                       ["reference.mach=0.85", "structure.speed_index=0.95",
                        "simulation.steps_per_period=%d" % (s["product"] // n), "simulation.periods=%g" % s["periods"]])
            for n in s["counts"]]


def tasks(exe, out, size):
    s = SIZES[size]
    t = []
    for name, machs in s["boundaries"].items():
        for m in machs:
            t.append(boundary_task(exe, out, size, name, m))
    # The phase plots' runs (see phase_run), with the size's phase_sets.
    phase_sets = s.get("phase_sets", [])
    for name in ("internal_40", "internal_67"):
        t.append(sweep_task(exe, out, size, name, "phase/" + name,
                            ["structure.speed_index=" + ",".join("%g" % v for v in PHASE_SPEEDS)],
                            ["reference.mach=%g" % PHASE_MACH] + phase_sets))
    # The pre- and post-slam pair: the 40 % tank at V_f 1.1 with frames every other step.
    t.append(sweep_task(exe, out, size, "internal_40", "slam", ["structure.speed_index=1.1"],
                        ["reference.mach=%g" % PHASE_MACH, "simulation.vtk_every=2"] + s.get("slam_sets", [])))
    # The trade: the same boundary from the cheaper fuel models and SPH at a second spacing.
    for model in s["trade"]["models"] + ["frozen"]:
        if model == "frozen" and PHASE_MACH in s["boundaries"].get("frozen", []):
            continue
        t.append(boundary_task(exe, out, size, model if model != "frozen" else "frozen", PHASE_MACH))
    t.append(boundary_task(exe, out, size, "internal_40", PHASE_MACH, ["fuel.fuel_sph.dx=%g" % s["trade"]["sph_second_dx"]],
                           label="internal_40_dx2"))
    t += substep_task(exe, out, size)
    return t


def run_tasks(exe, out, size, threads):
    rank, ranks = mpi_rank()
    env_threads = str(threads) if threads else str(os.cpu_count() or 1)
    os.environ["OMP_NUM_THREADS"] = env_threads
    all_tasks = tasks(exe, out, size)
    mine = [task for i, task in enumerate(all_tasks) if i % ranks == rank]
    timing_file = os.path.join(out, "timings", "rank_%d.json" % rank)
    timings = json.load(open(timing_file)) if os.path.exists(timing_file) else {}
    for i, (label, args, log) in enumerate(mine):
        print("[rank %d/%d] %d/%d %s" % (rank, ranks, i + 1, len(mine), label), flush=True)
        code, wall = sloshwing(args, log)
        if code != 0:
            print("  exit %d: see %s" % (code, log), flush=True)
        # Wall time of the invocation; a resumed task that found its runs done takes seconds.
        timings[label] = max(wall, timings.get(label, 0.0)) if code == 0 else timings.get(label, 0.0)
        os.makedirs(os.path.dirname(timing_file), exist_ok=True)
        with open(timing_file + ".tmp", "w") as f:
            json.dump(timings, f, indent=1)
        os.replace(timing_file + ".tmp", timing_file)


# ---- reading ------------------------------------------------------------------------------------

def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def boundary_rows(out, label):
    """A search's boundary.csv rows by Mach number (the file holds them in the order they ended)."""
    return sorted(read_csv(os.path.join(out, "boundaries", label, "boundary.csv")), key=lambda r: float(r["mach"]))


def run_rows(out, label):
    return read_csv(os.path.join(out, "boundaries", label, "runs.csv"))


def run_seconds(run_dir):
    """The wall time a finished run recorded (the sweep runner's `finished` file)."""
    try:
        return float(open(os.path.join(run_dir, "finished")).read().split()[1])
    except (OSError, IndexError, ValueError):
        return float("nan")


def search_seconds(out, label, mach):
    return sum(run_seconds(d) for d in glob.glob(os.path.join(out, "boundaries", label, "mach_%g" % mach, "speed_*")))


def phase_run(out, name, speed):
    """The history of `name` at M 0.825 and `speed`: from the phase sweep once its run there has
    finished (its records may be longer than the searches', the size's phase_sets), else from the
    boundary search if it ran there."""
    sweep = os.path.join(out, "phase", name)
    if os.path.exists(os.path.join(sweep, "sweep.txt")):
        # The sweep's points are numbered in the order of its one --vary list.
        text = open(os.path.join(sweep, "sweep.txt")).read()
        values = re.search(r"vary structure.speed_index = (.*)", text).group(1)
        for index, value in enumerate(values.split()):
            p = os.path.join(sweep, "point_%05d" % index)
            done = os.path.exists(os.path.join(p, "finished")) and os.path.exists(os.path.join(p, "history.h5"))
            if abs(float(value) - speed) < 1e-9 and done:
                return os.path.join(p, "history.h5")
    d = os.path.join(out, "boundaries", name, "mach_%g" % PHASE_MACH, "speed_%g" % speed)
    if os.path.exists(os.path.join(d, "finished")) and os.path.exists(os.path.join(d, "history.h5")):
        return os.path.join(d, "history.h5")
    return None


def beating_run(out):
    """The external tank's run to show its beating: the first that beats, else the first with an
    envelope period, else the first that ran to a verdict; as (runs.csv row, history path), or
    (None, None) when there is none."""
    rows = [r for r in run_rows(out, "external_30") if r["response"] in ("limit-cycle", "neutral") + UNBOUNDED]
    beating = [r for r in rows if r["shape"] == "beating"] or [r for r in rows if r["envelope_period"]]
    chosen = (beating or rows or [None])[0]
    if not chosen:
        return None, None
    return chosen, os.path.join(out, "boundaries", "external_30", "mach_%g" % float(chosen["mach"]),
                                "speed_%s" % chosen["speed_index"], "history.h5")


def analyze(exe, history_path, lyapunov=False):
    args = [exe, "analyze", history_path, "-Q", "structure/alpha"] + (["--lyapunov"] if lyapunov else [])
    return subprocess.run(args, capture_output=True, text=True).stdout


# ---- tables and figures ---------------------------------------------------------------------------

def fmt(v, digits=3):
    try:
        v = float(v)
    except (TypeError, ValueError):
        return "-"
    return "-" if not math.isfinite(v) else ("%." + str(digits) + "g") % v


def bounded_and_growing(out, label, mach):
    """The highest bounded run (limit cycle or neutral) below the lowest growing or stopped run
    (a run stopped at its pitch limit, by the flow or by the fuel: it left the small amplitudes),
    and that run, each as (speed index, growth rate up to its end), from the search's runs.csv."""
    rows = [r for r in run_rows(out, label) if abs(float(r["mach"]) - mach) < 1e-9]
    growing = sorted((float(r["speed_index"]), float(r["growth_rate"] or "nan")) for r in rows
                     if r["response"] in UNBOUNDED)
    top = growing[0][0] if growing else math.inf
    bounded = sorted((float(r["speed_index"]), float(r["growth_rate"])) for r in rows
                     if r["response"] in ("limit-cycle", "neutral") and float(r["speed_index"]) < top)
    return (bounded[-1] if bounded else None), (growing[0] if growing else None)


def boundary_table(out, size):
    lines = ["| configuration | Mach | onset V_f | end of LCO band | crossing | highest bounded run: V_f (growth /s) | "
             "lowest growing run: V_f (growth /s) | runs | wall time of the search |",
             "|---|---|---|---|---|---|---|---|---|"]
    for label in SEARCHES:
        for r in boundary_rows(out, label):
            mach = float(r["mach"])
            minutes = search_seconds(out, label, mach) / 60
            # A found boundary's problem: a bracket left wider than the search's tolerance, or
            # limit cycles up to the interval's top.
            onset = ((fmt(r["speed_index"]) + (" (%s)" % r["problem"] if r["problem"] else ""))
                     if r["found"] == "1" else "not found: " + r["problem"])
            bounded, growing = bounded_and_growing(out, label, mach)
            run = lambda x: "%s (%+.3f)" % (fmt(x[0]), x[1]) if x else "-"
            lines.append("| %s | %g | %s | %s | %s | %s | %s | %s | %s min |" % (
                label, mach, onset, fmt(r["band_end"]), r["crossing"] or "-", run(bounded), run(growing),
                r["evaluations"], fmt(minutes)))
    return lines


def trade_table(out, size):
    """The fuel models in the flutter loop at M 0.825, 40 %: each one's boundaries and largest LCO
    amplitude against the finer of the two SPH resolutions', with the wall time of its search."""
    second = SIZES[size]["trade"]["sph_second_dx"]
    study = float(next((x for x in SIZES[size]["sets"] if x.startswith("fuel.fuel_sph.dx=")), "fuel.fuel_sph.dx=0.04").split("=")[1])
    labels = [("internal_40", "SPH, dx %g m" % study), ("internal_40_dx2", "SPH, dx %g m" % second),
              ("pendulum_40", "pendulum"), ("frozen", "frozen")]
    finer = "internal_40" if study < second else "internal_40_dx2"
    found = {}
    for label, _ in labels:
        rows = [r for r in boundary_rows(out, label) if abs(float(r["mach"]) - PHASE_MACH) < 1e-9]
        if rows and rows[0]["found"] == "1":
            found[label] = rows[0]
    reference = found.get(finer)
    lines = ["| fuel model | onset V_f | against the finer SPH | end of LCO band | largest LCO amplitude [rad] | "
             "wall time of the search |", "|---|---|---|---|---|---|"]
    for label, name in labels:
        r = found.get(label)
        if not r:
            continue
        amplitudes = [float(x.split(":")[1]) for x in r["lco_amplitudes"].split()] if r["lco_amplitudes"] else []
        difference = "-"
        if reference and label != finer:
            difference = "%+.1f %%" % (100 * (float(r["speed_index"]) / float(reference["speed_index"]) - 1))
        lines.append("| %s | %s | %s | %s | %s | %s min |" % (
            name, fmt(r["speed_index"]), difference, fmt(r["band_end"]), fmt(max(amplitudes)) if amplitudes else "-",
            fmt(search_seconds(out, label, PHASE_MACH) / 60)))
    return lines


def record_periods(path):
    """A history's length in reference periods (NaN without a reference period)."""
    with h5py.File(path, "r") as f:
        t = f["history/t"]
        period = float(f.attrs["reference_period"]) if "reference_period" in f.attrs else float("nan")
        return float(t[-1]) / period if len(t) and period > 0 else float("nan")


def lyapunov_table(exe, out):
    """Table 1: each phase record's response and largest Lyapunov exponent, with the record it
    rests on (the phase run, or the boundary search's shorter one until the phase run is done)
    and its length: the exponent needs about 100 cycles on the attractor."""
    lines = ["| fill | V_f | response | largest Lyapunov exponent | record [periods] |", "|---|---|---|---|---|"]
    for name in ("internal_40", "internal_67"):
        for v in PHASE_SPEEDS:
            path = phase_run(out, name, v)
            if not path:
                continue
            text = analyze(exe, path, lyapunov=True)
            # The response and how a limit cycle was reached ("from below", two words; "-" for none).
            row = re.search(r"^structure/alpha\s+(\S+)\s+(from below|from above|-)", text, re.M)
            response = (row.group(1) + ("" if row.group(2) == "-" else " " + row.group(2))) if row else "?"
            found = re.search(r"largest Lyapunov exponent.*?: (.*)", text)
            verdict = found.group(1) if found else "?"
            if verdict.startswith("NC"):
                value = "NC"
            else:
                per_tau = re.search(r"= ([-\d.e+]+) per unit tau", verdict)
                value = (per_tau.group(1) + " per unit tau") if per_tau else verdict.split(";")[0]
            source = "phase run" if os.sep + "phase" + os.sep in path else "boundary search"
            lines.append("| %s | %g | %s | %s | %s, %s |" % (name.split("_")[1] + " %", v, response, value, source,
                                                             fmt(record_periods(path))))
    return lines


def substep_table(out, size):
    lines = ["| SPH substeps per coupled step | coupled steps per period | coupling iterations per step | "
             "max alpha [rad] | rms difference of alpha from 64 substeps | wall time |", "|---|---|---|---|---|---|"]
    records = {}
    for n in SIZES[size]["substeps"]["counts"]:
        point = os.path.join(out, "substeps", "n_%d" % n, "point_00000")
        path = os.path.join(point, "history.h5")
        if not os.path.exists(path):
            continue
        with h5py.File(path, "r") as f:
            records[n] = (history_file.series(f, "t"), history_file.series(f, "theta"), history_file.series(f, "iterations"),
                          run_seconds(point))
    finest = max(records) if records else None
    for n, (t, alpha, iterations, seconds) in sorted(records.items()):
        t_ref, a_ref = records[finest][0], records[finest][1]
        diff = np.sqrt(np.mean((np.interp(t_ref, t, alpha) - a_ref) ** 2)) / max(np.abs(a_ref).max(), 1e-300)
        steps = SIZES[size]["substeps"]["product"] // n
        lines.append("| %d | %d | %s | %s | %s | %s s |" % (n, steps, fmt(np.mean(iterations[1:])),
                                                           fmt(np.abs(alpha).max()), fmt(diff), fmt(seconds)))
    return lines


def slam_pair(exe, out, figures):
    """Frames just before and after the first lift-off in the second half of the slam run (where
    the tank's floor first accelerates downwards faster than gravity: `sloshwing analyze --skip
    0.5`), rendered by viz/render_scene.py."""
    point = os.path.join(out, "slam", "point_00000")
    path = os.path.join(point, "history.h5")
    if not os.path.exists(path):
        return []
    text = subprocess.run([exe, "analyze", path, "--skip", "0.5"], capture_output=True, text=True).stdout
    found = re.search(r"first at t = ([-\d.e+]+) s", text)
    if not found:
        return []
    with h5py.File(path, "r") as f:
        t = f["history/t"][:]
        steps = f["history/step"][:]
    k = int(steps[np.searchsorted(t, float(found.group(1)))])
    pvbatch = subprocess.run(["sh", "-c", "command -v pvbatch && command -v xvfb-run"], capture_output=True).returncode
    if pvbatch != 0:
        return []
    frames = os.path.join(out, "slam_frames")
    subprocess.run(["xvfb-run", "-a", "-s", "-noreset -screen 0 1280x1024x24", "pvbatch",
                    os.path.join(ROOT, "viz", "render_scene.py"), point, "--step", "%d,%d" % (max(0, k - 4), k + 4),
                    "--focus", "tank", "--body-frame", "--fuel-color", "speed", "--size", "700x300", "--out", frames],
                   capture_output=True)
    made = sorted(glob.glob(os.path.join(frames, "*.png")))
    names = []
    for tag, src in zip(("pre_slam", "post_slam"), made):
        dst = os.path.join(figures, "%s.png" % tag)
        os.replace(src, dst)
        names.append(dst)
    return names


def report(exe, out, size, command):
    figures = os.path.join(out, "figures")
    boundaries = {label: boundary_rows(out, label) for label in SEARCHES}
    runs = {label: run_rows(out, label) for label in SEARCHES}
    phase = {name: [phase_run(out, name, v) for v in PHASE_SPEEDS] for name in ("internal_40", "internal_67")}
    made = [plot_boundaries(boundaries, SIZES[size]["speeds"][1], figures), plot_growth(runs, PHASE_MACH, figures),
            plot_lco_amplitude(runs, PHASE_MACH, figures), plot_phase(phase, PHASE_SPEEDS, figures),
            plot_beating(*beating_run(out), figures)] + slam_pair(exe, out, figures)
    lines = ["# Fuelled flutter study (%s)" % size, "", "Made by `%s` on %s." % (command, time.strftime("%Y-%m-%d")),
             "", "## Boundaries", ""] + boundary_table(out, size)
    lines += ["", "## Fuel models in the flutter loop (M %g, 40 %%)" % PHASE_MACH, ""] + trade_table(out, size)
    lines += ["", "## Largest Lyapunov exponents (M %g; the paper's Table 1)" % PHASE_MACH, ""] + lyapunov_table(exe, out)
    lines += ["", "## SPH substeps per coupled step (M 0.85, V_f 0.95, 40 %; the paper's Fig. 5)", ""]
    lines += substep_table(out, size)
    lines += ["", "## Figures", ""] + ["- `%s`" % os.path.relpath(p, out) for p in made]
    with open(os.path.join(out, "study.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(os.path.join(out, "study.md"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"))
    ap.add_argument("--size", choices=sorted(SIZES), default="reduced")
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "study"))
    ap.add_argument("--threads", type=int, default=0, help="OpenMP threads per run (default: all)")
    ap.add_argument("--rank", type=parse_rank, metavar="R/N",
                    help="take task share R of N without MPI (e.g. two processes 0/2 and 1/2 on one machine)")
    ap.add_argument("--high-start", metavar="TABLE.KEY=VALUE",
                    help="run the searches' bounded or slowly growing points from this start too, e.g. "
                         "structure.initial_alpha_rate=0.06 (sloshwing boundary --high-start)")
    what = ap.add_mutually_exclusive_group()
    what.add_argument("--tasks-only", action="store_true", help="run this rank's tasks, write no report")
    what.add_argument("--report-only", action="store_true", help="write the report from the runs in OUT")
    args = ap.parse_args()
    global RANK, HIGH_START
    RANK = args.rank
    HIGH_START = args.high_start
    out = os.path.abspath(args.out)
    if not args.report_only:
        run_tasks(args.sloshwing, out, args.size, args.threads)
    if not args.tasks_only and mpi_rank()[0] == 0:
        report(args.sloshwing, out, args.size, " ".join(["tests/bench/fuelled_study.py"] + sys.argv[1:]))


if __name__ == "__main__":
    main()

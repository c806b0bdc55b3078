#!/usr/bin/env python3
"""The fuelled step's speed goals, each beside today's settings, from one run of this script:

1. the 40 % scene (M 0.825, V_f 0.95, the case as shipped otherwise: SPH dx 4 cm) at most 0.09 s
   per coupled step on 2 cores (50 periods in 3 minutes); at dx 2 cm, 50 periods in 15 minutes
   (0.45 s per step);
2. at most 2 fuel passes (SPH solver runs over the step) per coupled step on that scene;
3. the 4 cm fuelled step on 2 threads at least 1.8 times its 1-thread speed;
4. at least 1.5e8 distinct SPH pairs per second per core on the standing-wave benchmark
   (sph_bench, BM_Rates on one thread; the gather and the kept pairs).

Each setting is timed by `sloshwing check --trial-steps N` (the steps after the initialisation, from
the case's small start, without outputs), one after the other, so that their ratios are measured on
one machine at one time (the machine's own speed drifts by up to twice between hours: compare rows
of one run, not runs). The settings: "the case before these levers" (the gather: [fuel.fuel_sph]
neighbour_skin = 0, and the coupling's tolerance against each quantity's change in the step's first
iteration, [coupling] tolerance_scale = "first_iteration"), the yardstick of the goal "five times
cheaper" (docs/speed.md); "shipped" (the case as it is, whose SPH keeps its pairs over substeps, neighbour_skin =
0.1, and measures the tolerance against each quantity's change over the step); "levers" (SPH Courant
0.45 and IQN-ILS reuse 2, the levers of docs/speed.md); "+ rigid_inertia" ([coupling]
fuel_in_iterations = "rigid_inertia": the fuel solver about twice per step); "+ structure predictor"
([coupling] predictor = "structure": the step's first guess is the structure's own answer to the
loads extrapolated in time, so that the flow's second trial starts near the step's answer), also
with the tolerance against the first iteration's change; "+ motion measure" ([coupling] measure =
"motion": the step held by the motion alone, the best settings of the goals' table); "threads bound to the cores"
(OMP_PROC_BIND=close OMP_PLACES=cores, for a run that has the machine to itself: two one-thread runs
bound so would share the first core); "two runs at once": two one-thread runs of the best settings
side by side, the machine's own two-core capacity on this work, against which the 2-thread speed-up
is read (docs/speed.md: on a virtual machine the two cores' speed under sustained load can drift).
The last column gives the CPUs other processes kept busy meanwhile: on a busy machine the times are
not fair ones (docs/tests-and-benchmarks.md, "Sharing the machine").

    /usr/bin/python3 tests/bench/speed_goals.py             # make bench runs it
    /usr/bin/python3 tests/bench/speed_goals.py --steps 10 --no-2cm
"""
import argparse
import os
import re
import subprocess
import sys
import time
from typing import NamedTuple

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sloshwing_runs import OtherLoad  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCENE = ["reference.mach=0.825", "structure.speed_index=0.95"]
# The coupling's tolerance as it then was: against each quantity's change in the step's first
# iteration, not over the step (coupling/convergence.hpp).
FIRST_ITERATION_SCALE = ['coupling.tolerance_scale="first_iteration"']
GATHER = ["fuel.fuel_sph.neighbour_skin=0"] + FIRST_ITERATION_SCALE
LEVERS = ["fuel.fuel_sph.courant=0.45", "coupling.iqn_reuse_steps=2"]
RIGID = LEVERS + ['coupling.fuel_in_iterations="rigid_inertia"']
PREDICTED = RIGID + ['coupling.predictor="structure"']
# The step held by the motion alone, the load models' quantities not measured (coupling/convergence.hpp).
BEST = PREDICTED + ['coupling.measure="motion"']
# The threads bound to the cores, one each (OpenMP's own variables): for a run that has the machine
# to itself. Not a default: two one-thread runs bound so would both sit on the first core.
BOUND = {"OMP_PROC_BIND": "close", "OMP_PLACES": "cores"}
STEPS_50_PERIODS = 2000  # 40 steps per period
GOAL_STEP_4CM = 0.09     # s per coupled step, 2 cores
GOAL_CHEAPER = 5.0       # the fuelled step five times cheaper than the case before these levers (docs/speed.md)
GOAL_50_PERIODS_2CM = 15 * 60.0
GOAL_PASSES = 2.0
GOAL_THREAD_SPEED_UP = 1.8
GOAL_PAIR_RATE = 1.5e8


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"))
    p.add_argument("--sph-bench", default=os.path.join(ROOT, "build", "bin", "sph_bench"))
    p.add_argument("--case", default=os.path.join(ROOT, "cases", "isogai_fuel_internal_40.toml"))
    p.add_argument("--steps", type=int, default=30, help="trial steps at dx 4 cm")
    p.add_argument("--steps-2cm", type=int, default=6)
    p.add_argument("--no-2cm", action="store_true", help="leave out the dx 2 cm trial (about a minute)")
    p.add_argument("--rounds", type=int, default=3, help="times the list is timed, each row's median kept")
    p.add_argument("--set", action="append", default=[], dest="sets", metavar="TABLE.KEY=VALUE",
                   help="an override for every trial, before each row's own (repeatable)")
    return p.parse_args()


class Row(NamedTuple):
    name: str
    sets: list
    threads: int
    steps: int
    env: dict = {}
    copies: int = 1  # 2: two runs of it at once (the machine's two cores busy with two runs)


def trial(a, row):
    """(s per step, coupling iterations per step, fuel passes per step, other CPUs busy), the mean
    over the row's copies run at once."""
    command = [a.sloshwing, "check", a.case, "--trial-steps", str(row.steps)]
    for s in SCENE + a.sets + row.sets:
        command += ["--set", s]
    env = dict(os.environ, OMP_NUM_THREADS=str(row.threads), **row.env)
    pattern = r"trial steps: (\S+) s each, (\S+) coupling iterations per step(?:, (\S+) fuel passes per step)?"
    with OtherLoad() as other:
        runs = [subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
                for _ in range(row.copies)]
        outputs = [r.communicate() for r in runs]
    times = []
    for r, (out, err) in zip(runs, outputs):
        m = re.search(pattern, out)
        if r.returncode != 0 or not m:
            raise SystemExit(f"speed_goals: {' '.join(command)} failed ({r.returncode}):\n{out}{err}")
        times.append(float(m.group(1)))
        iterations = float(m.group(2))
        passes = float(m.group(3)) if m.group(3) else iterations
    return sum(times) / len(times), iterations, passes, other.cpus


def pair_rates(a):
    """Distinct pairs per second on one thread, the gather's and the kept pairs', from sph_bench's
    summary."""
    nan = float("nan")
    if not os.path.exists(a.sph_bench):
        return (nan, nan), f"{a.sph_bench} not built (cmake --build build --target benchmarks)"
    r = subprocess.run([a.sph_bench, "--benchmark_filter=BM_Rates/|BM_Substep/newmark:0"], capture_output=True,
                       text=True)
    gather = re.search(r"pair terms per second per core\s+\S+\s+\((\S+) distinct pairs per second\)", r.stdout)
    kept = re.search(r"with kept pairs \(neighbour_skin \S+\): (\S+) distinct pairs per second per core", r.stdout)
    if not (gather and kept):
        return (nan, nan), "sph_bench printed no pair rates:\n" + r.stdout[-2000:]
    return (float(gather.group(1)), float(kept.group(1))), ""


def mark(met):
    return "met" if met else "not met"


def main():
    a = parse_args()
    with open("/proc/loadavg") as f:
        print(f"machine: nproc {os.cpu_count()}, /proc/loadavg {f.read().strip()}, {time.strftime('%Y-%m-%d %H:%M')}")
    predicted_name = "levers + rigid_inertia + structure predictor"
    best_name = predicted_name + " + motion measure"
    bound = ", threads bound to the cores"
    beside = best_name + ", 1 thread, two runs at once (each)"
    runs = [Row("the case before these levers (gather), 2 threads", GATHER, 2, a.steps),
            Row("shipped (kept pairs), 2 threads", [], 2, a.steps), Row("levers, 2 threads", LEVERS, 2, a.steps),
            Row("levers, 1 thread", LEVERS, 1, a.steps), Row("levers + rigid_inertia, 2 threads", RIGID, 2, a.steps),
            Row(predicted_name + ", tolerance against the first iteration's change, 2 threads",
                PREDICTED + FIRST_ITERATION_SCALE, 2, a.steps),
            Row(predicted_name + ", 2 threads", PREDICTED, 2, a.steps),
            Row(best_name + ", 2 threads", BEST, 2, a.steps),
            Row(best_name + ", 2 threads" + bound, BEST, 2, a.steps, BOUND),
            Row(best_name + ", 1 thread", BEST, 1, a.steps), Row(beside, BEST, 1, a.steps, copies=2)]
    if not a.no_2cm:
        two_cm = BEST + ["fuel.fuel_sph.dx=0.02"]
        runs += [Row("levers, dx 2 cm, 2 threads", LEVERS + ["fuel.fuel_sph.dx=0.02"], 2, a.steps_2cm),
                 Row(best_name + ", dx 2 cm, 2 threads", two_cm, 2, a.steps_2cm),
                 Row(best_name + ", dx 2 cm, 2 threads" + bound, two_cm, 2, a.steps_2cm, BOUND)]
    results = {}
    print("\n| settings (40 % tank, M 0.825, V_f 0.95) | s / step (median, range) | coupling iterations / step | fuel passes / step | "
          "50 periods [min] | other CPUs busy |")
    print("|---|---|---|---|---|---|")
    # The whole list again and again, each row's median taken: the machine's speed drifts within
    # minutes, and rounds that take every row in turn let the drift reach all rows alike.
    rounds = {row.name: [] for row in runs}
    for _ in range(a.rounds):
        for row in runs:
            rounds[row.name].append(trial(a, row))
    for name in rounds:
        times = sorted(r[0] for r in rounds[name])
        _, iterations, passes, _ = rounds[name][-1]
        results[name] = (times[len(times) // 2], iterations, passes, max(r[3] for r in rounds[name]))
        each, other = results[name][0], results[name][3]
        spread = f" ({times[0]:.3f}-{times[-1]:.3f})" if len(times) > 1 else ""
        print(f"| {name} | {each:.3f}{spread} | {iterations:.2f} | {passes:.2f} | {each * STEPS_50_PERIODS / 60:.1f} | "
              f"{other:.2f} |", flush=True)
    (rate, kept_rate), why = pair_rates(a)
    today, best = results["levers, 2 threads"], results[best_name + ", 2 threads"]
    best_bound = results[best_name + ", 2 threads" + bound]
    one_thread = results[best_name + ", 1 thread"][0]
    speed_up_levers = results["levers, 1 thread"][0] / today[0]
    found = results["the case before these levers (gather), 2 threads"][0]
    print(f"\n| goal | today's settings (levers) | {best_name} | the same{bound} | goal | |")
    print("|---|---|---|---|---|---|")

    def goal(what, levers, free, tied, target, met, digits=3):
        print(f"| {what} | {levers:.{digits}f} | {free:.{digits}f} | {tied:.{digits}f} | {target} | "
              f"{mark(met(free))}{'' if met(free) or not met(tied) else ' (met with the threads bound)'} |")

    goal("1. s per step at 4 cm, 2 cores", today[0], best[0], best_bound[0], f"<= {GOAL_STEP_4CM}",
         lambda t: t <= GOAL_STEP_4CM)
    goal("1. times cheaper than the case before these levers", found / today[0], found / best[0],
         found / best_bound[0], f">= {GOAL_CHEAPER:g}", lambda r: r >= GOAL_CHEAPER, 2)
    if not a.no_2cm:
        minutes = [results[n][0] * STEPS_50_PERIODS / 60 for n in
                   ("levers, dx 2 cm, 2 threads", best_name + ", dx 2 cm, 2 threads",
                    best_name + ", dx 2 cm, 2 threads" + bound)]
        goal("1. 50 periods at 2 cm [min]", *minutes, f"<= {GOAL_50_PERIODS_2CM / 60:.0f}",
             lambda m: m <= GOAL_50_PERIODS_2CM / 60, 1)
    goal("2. fuel passes per step", today[2], best[2], best_bound[2], f"<= {GOAL_PASSES:g}",
         lambda p: p <= GOAL_PASSES, 2)
    goal("3. 2-thread speed-up of the 4 cm step", speed_up_levers, one_thread / best[0], one_thread / best_bound[0],
         f">= {GOAL_THREAD_SPEED_UP}", lambda r: r >= GOAL_THREAD_SPEED_UP, 2)
    # What the machine's two cores give together on this work, whatever the code: two one-thread
    # runs at once against one alone. A speed-up above this would be the code beating the machine.
    capacity = 2 * one_thread / results[beside][0]
    print(f"| 3. the machine's two cores together, two 1-thread runs at once against one alone | | {capacity:.2f} | | "
          f"(the ceiling of 3 here) | |")
    print(f"| 4. distinct pairs per second per core | {rate:.3g} (gather) | {kept_rate:.3g} (kept pairs) | | "
          f">= {GOAL_PAIR_RATE:.2g} | {mark(kept_rate >= GOAL_PAIR_RATE)} |")
    if why:
        print(why)
    busy = [n for n, r in results.items() if r[3] > 0.1]
    if busy:
        print(f"\nwarning: other processes kept CPUs busy during {', '.join(busy)}: those times are not fair ones")


if __name__ == "__main__":
    main()

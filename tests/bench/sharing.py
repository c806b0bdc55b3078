#!/usr/bin/env python3
"""Sharing the machine: the wall time of `isogai_flutter` (2 periods, 2 threads) alone and beside
a 2-thread SPH run (standing_wave), with OpenMP's idle threads spinning, waiting passively, and
as sloshwing chooses when no policy is set (run/wait_policy.hpp: spin on an idle machine, wait
passively on a busy one). All figures come from one run of this script, since the machine is
noisy; the ratios to the lone spinning run are what to compare. A fair share beside one other
2-thread run is about twice the time alone.

    /usr/bin/python3 tests/bench/sharing.py --sloshwing build/bin/sloshwing
"""
import argparse
import os
import pathlib
import subprocess
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
FLUTTER = ["--set", "simulation.periods=2", "--set", "simulation.vtk_every=0"]
NEIGHBOUR = ["--set", "simulation.end_time=200", "--set", "simulation.vtk_every=0"]
POLICIES = {"spinning": {"OMP_WAIT_POLICY": "active"}, "passive": {"OMP_WAIT_POLICY": "passive"}, "chosen": {}}


def environment(policy):
    env = {k: v for k, v in os.environ.items() if k not in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT")}
    env.update(POLICIES[policy])
    return env


def flutter_run(sloshwing, out, policy):
    start = time.monotonic()
    subprocess.run([sloshwing, "run", str(ROOT / "cases/isogai_flutter.toml"), "-q", "--no-progress", "--out", out,
                    *FLUTTER], env=environment(policy), check=True, capture_output=True)
    return time.monotonic() - start


def beside_neighbour(sloshwing, out, policy):
    neighbour = subprocess.Popen([sloshwing, "run", str(ROOT / "cases/standing_wave.toml"), "-q", "--no-progress",
                                  "--out", out + "-neighbour", *NEIGHBOUR], env=environment(policy),
                                 stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(3)  # the neighbour is running before the flutter case starts
        return flutter_run(sloshwing, out, policy)
    finally:
        neighbour.kill()
        neighbour.wait()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sloshwing", default=str(ROOT / "build/bin/sloshwing"))
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        alone = {p: flutter_run(args.sloshwing, f"{tmp}/alone-{p}", p) for p in POLICIES}
        beside = {p: beside_neighbour(args.sloshwing, f"{tmp}/beside-{p}", p) for p in POLICIES}
    base = alone["spinning"]
    print(f"isogai_flutter, 2 periods, 2 threads ({os.cpu_count()} CPUs); both runs under the same policy")
    print(f"{'policy':10} {'alone [s]':>10} {'ratio':>6} {'beside [s]':>11} {'ratio':>6}")
    for p in POLICIES:
        print(f"{p:10} {alone[p]:10.1f} {alone[p] / base:6.2f} {beside[p]:11.1f} {beside[p] / base:6.2f}")


if __name__ == "__main__":
    main()

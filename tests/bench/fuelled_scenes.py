#!/usr/bin/env python3
"""The fuelled flutter scenes, run as docs/fuelled-scenes.md documents them and summarised: for each case its
response (sloshwing analyze), coupling iterations per step, wall time, where a step's time goes,
how much of the fuel's moment on the section is high-frequency noise rather than slosh, and one
combined frame (flow, aerofoil, tank, fuel) rendered by viz/render_scene.py.

    /usr/bin/python3 tests/bench/fuelled_scenes.py --out output/fuelled
    /usr/bin/python3 tests/bench/fuelled_scenes.py --cases isogai_fuel_internal_40 --periods 5
    /usr/bin/python3 tests/bench/fuelled_scenes.py --report-only --out output/fuelled   # runs already there

Writes OUT/fuelled_scenes.md (a Markdown table) and OUT/<case>.png (the last output frame,
800 x 450, under xvfb-run and pvbatch when both are installed). The noise measure: the fuel's
moment mz after the first pitch period, its mean removed, split by its spectrum at 5 omega_alpha
(the response and the slosh lie below, the acoustic waves of the weakly compressible fuel far
above): the rms of the part above against the rms of the part below. One run each; wall times on
this machine with nothing else running are comparable within the table.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pyenv  # noqa: E402
import history_file  # noqa: E402

pyenv.require("h5py", "numpy")

from sloshwing_runs import run_case  # noqa: E402

import h5py  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
CASES = ["isogai_fuel_internal_40", "isogai_fuel_internal_67", "isogai_fuel_external_30"]


def run_scene(sloshwing, case, out, sets):
    # Exit code 3: the run went unstable; what it wrote is kept and reported.
    code, wall = run_case(sloshwing, os.path.join(ROOT, "cases", case + ".toml"), out, sets, "fuelled_scenes", (0, 3))
    print(f"{case}: exit {code} after {wall:.0f} s", flush=True)


def log_figures(out):
    """Coupling iterations, steps, wall time and the cost split from the run's log."""
    text = open(os.path.join(out, "run.log")).read()
    done = re.search(r"(?:done|stopped): (\d+) steps in ([\d:]+), ([\d.]+) coupling iterations per step", text)
    cost = re.search(r"time in the coupled steps \(([\d:]+)\): (.*)", text)
    stopped = re.search(r"run stopped at step (\d+)", text)
    return {"steps": done.group(1) if done else (stopped.group(1) if stopped else "?"),
            "wall": done.group(2) if done else "stopped",
            "iterations": done.group(3) if done else "?",
            "cost": cost.group(2).strip() if cost else "?"}


def response(sloshwing, out):
    r = subprocess.run([sloshwing, "analyze", os.path.join(out, "history.h5")], capture_output=True, text=True)
    for line in r.stdout.splitlines():
        if line.startswith("structure/alpha"):
            parts = line.split()
            shape = "" if parts[2] == "-" else f" {parts[2]}"
            return f"{parts[1]}{shape} (growth {float(parts[3]):.3g} /s, amplitude {float(parts[6]):.3g} rad)"
    return "?"


def moment_noise(out):
    with h5py.File(os.path.join(out, "history.h5"), "r") as f:
        t = f["history/t"][:]
        mz = history_file.series(f, "loads/fuel/mz")
        period = float(f.attrs["reference_period"])
    keep = t > period
    t, mz = t[keep], mz[keep] - mz[keep].mean()
    if len(t) < 16:
        return float("nan")
    dt = t[1] - t[0]
    spectrum = np.fft.rfft(mz)
    omega = 2 * np.pi * np.fft.rfftfreq(len(mz), dt)
    cut = 5 * 2 * np.pi / period
    low = np.fft.irfft(np.where(omega <= cut, spectrum, 0), len(mz))
    high = mz - low
    return float(np.sqrt(np.mean(high ** 2)) / max(np.sqrt(np.mean(low ** 2)), 1e-300))


def render(out, png):
    if not (shutil.which("pvbatch") and shutil.which("xvfb-run")):
        print("pvbatch or xvfb-run not installed: no frame rendered")
        return False
    frames = os.path.join(out, "readme_frame")
    r = subprocess.run(["xvfb-run", "-a", "-s", "-noreset -screen 0 1280x1024x24", "pvbatch",
                        os.path.join(ROOT, "viz", "render_scene.py"), out, "--frames", "1", "--size", "800x450",
                        "--out", frames], capture_output=True, text=True)
    if r.returncode != 0:
        print(r.stdout + r.stderr)
        return False
    shutil.copy(os.path.join(frames, "scene_00000.png"), png)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"))
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "fuelled"))
    ap.add_argument("--cases", default=",".join(CASES))
    ap.add_argument("--periods", type=float, help="pitch periods per run (default: the case's)")
    ap.add_argument("--set", action="append", default=[], help="more overrides for every case")
    ap.add_argument("--report-only", action="store_true", help="summarise the runs already in OUT")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    sets = list(args.set) + ([f"simulation.periods={args.periods}"] if args.periods else [])
    rows = []
    for case in [c for c in args.cases.split(",") if c]:
        out = os.path.join(args.out, case)
        if not args.report_only:
            run_scene(args.sloshwing, case, out, sets)
        figures = log_figures(out)
        png = os.path.join(args.out, case + ".png")
        rendered = render(out, png)
        rows.append((case, response(args.sloshwing, out), figures, moment_noise(out), rendered))
    with open(os.path.join(args.out, "fuelled_scenes.md"), "w") as f:
        f.write("| case | response of alpha | steps | coupling iterations per step | wall time | time per part of a step "
                "| fuel moment: high-frequency rms / slosh rms |\n|---|---|---|---|---|---|---|\n")
        for case, resp, fig, noise, _ in rows:
            f.write(f"| {case} | {resp} | {fig['steps']} | {fig['iterations']} | {fig['wall']} | {fig['cost']} | {noise:.3g} |\n")
    print(open(os.path.join(args.out, "fuelled_scenes.md")).read())


if __name__ == "__main__":
    main()

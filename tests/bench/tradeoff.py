#!/usr/bin/env python3
"""The speed-accuracy trade of sloshwing, measured: one scene run at several fidelities, each
with its wall time and its error against the finest, as a table (Markdown and CSV) and a Pareto
plot (error against wall time).

    /usr/bin/python3 tests/bench/tradeoff.py --sloshwing build/bin/sloshwing --out output/tradeoff
    /usr/bin/python3 tests/bench/tradeoff.py --scene flutter      # one scene only

Scenes:
  flutter    Isogai's case A at M = 0.825, V_f = 0.5, released with a pitch rate: linear
             aerodynamics (Prandtl-Glauert is not applied: the incompressible model) at two time
             steps, and the Euler solver on two grids, the finer the reference.
  slosh      the hinged sloshing box: frozen, pendulum and SPH fuel (two resolutions), and SPH
             at 16, 32 and 64 substeps per coupled step (the paper's Fig. 5); the finer SPH
             the reference.
The finest variant of each scene is its reference. Errors: the relative rms difference of the
pitch history from the reference's (interpolated onto its times), and of the response's growth
rate and frequency (from `sloshwing analyze`). Wall times are measured here, one run each, so
ratios within one table are comparable while absolute times depend on the machine.
"""
import argparse
import csv
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
import pyenv  # noqa: E402

pyenv.require("h5py", "numpy", "matplotlib")

import h5py  # noqa: E402
import matplotlib  # noqa: E402
import numpy as np  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# Keys of fuel_sph that the other fuel models do not take: removed from their copy of the case.
SPH_ONLY = ("dx", "viscosity", "integrator", "delta_sph")
# The paper's Fig. 5 study: the SPH substep fixed near its stable limit (0.19 ms here), 16, 32 or
# 64 of them per coupled step, so fewer substeps mean more coupled steps (400, 200, 100 per dry
# period) and more coupling iterations.
# Keys of aero_euler that aero_linear does not take.
EULER_ONLY = ("initial", "cells_around", "cells_normal", "far_field_radius_chords", "inner_iterations",
              "inner_residual_drop")

# (name, case, --set overrides, plugin needed[, keys to drop]). The last of each scene is the
# reference.
SCENES = {
    "flutter": {
        "quantity": "structure/alpha",
        "variants": [
            ("linear aero, 20 steps/period", "isogai_flutter.toml",
             ["aerodynamics.plugin=\"aero_linear\"", "simulation.steps_per_period=20"], "aero_linear", EULER_ONLY),
            ("linear aero, 40 steps/period", "isogai_flutter.toml",
             ["aerodynamics.plugin=\"aero_linear\"", "simulation.steps_per_period=40"], "aero_linear", EULER_ONLY),
            ("Euler 128 x 40", "isogai_flutter.toml",
             ["aerodynamics.cells_around=128", "aerodynamics.cells_normal=40"], "aero_euler"),
            ("Euler 160 x 48", "isogai_flutter.toml", [], "aero_euler"),
        ],
        # Mach 0.825, V_f = 0.5 (below the transonic boundary); two pitch periods.
        "common": ["structure.speed_index=0.5", "simulation.periods=2", "simulation.vtk_every=0"],
    },
    "slosh": {
        "quantity": "structure/angle_deg",
        "variants": [
            ("frozen fuel", "slosh_box.toml", ["fuel.plugin=\"fuel_frozen\""], "fuel_frozen", SPH_ONLY),
            ("pendulum fuel", "slosh_box.toml", ["fuel.plugin=\"fuel_pendulum\""], "fuel_pendulum", SPH_ONLY),
            ("SPH 9.4 mm, 16 substeps", "slosh_box.toml", ["simulation.steps_per_period=400", "coupling.fuel_substeps=16"], "fuel_sph"),
            ("SPH 9.4 mm, 32 substeps", "slosh_box.toml", ["simulation.steps_per_period=200", "coupling.fuel_substeps=32"], "fuel_sph"),
            ("SPH 9.4 mm, 64 substeps", "slosh_box.toml", ["simulation.steps_per_period=100", "coupling.fuel_substeps=64"], "fuel_sph"),
            ("SPH 4.7 mm, auto substeps", "slosh_box.toml", ["fuel.fuel_sph.dx=0.0046875"], "fuel_sph"),
        ],
        # The first swing and a half: long enough for the fuel models to part.
        "common": ["simulation.vtk_every=0", "simulation.end_time=1.0"],
    },
}


def available_plugins(exe):
    out = subprocess.run([exe, "plugins"], capture_output=True, text=True).stdout
    return {line.split()[0] for line in out.splitlines()[1:] if line.strip() and not line.startswith(" ")}


def case_copy(case, drop, out_dir):
    """The case file, or a copy without the keys in `drop` (a line each, as the cases write them)."""
    path = os.path.join(ROOT, "cases", case)
    if not drop:
        return path
    os.makedirs(out_dir, exist_ok=True)
    copy = os.path.join(out_dir, case)
    with open(path) as src, open(copy, "w") as dst:
        for line in src:
            if line.split("=")[0].strip() not in drop:
                dst.write(line)
    return copy


def run(exe, case_path, sets, out_dir):
    args = [exe, "run", case_path, "--out", out_dir, "-q", "--no-progress"]
    for s in sets:
        args += ["--set", s]
    start = time.perf_counter()
    proc = subprocess.run(args, capture_output=True, text=True)
    return proc.returncode, time.perf_counter() - start, proc.stdout + proc.stderr


def analyze(exe, history, quantity):
    out = subprocess.run([exe, "analyze", history, "-Q", quantity], capture_output=True, text=True).stdout
    for line in out.splitlines():
        if line.startswith(quantity):
            f = line.split()
            # quantity, response, shape, growth, damping ratio, frequency, amplitude, peak
            return float(f[3]), float(f[5])
    return float("nan"), float("nan")


def series(history, quantity):
    role, _, name = quantity.partition("/")
    with h5py.File(history, "r") as h:
        return h["history/t"][:], h["history/scalars"][role][name][:]


def study(exe, scene_name, out_root):
    scene = SCENES[scene_name]
    have = available_plugins(exe)
    rows = []
    for name, case, sets, plugin, *drop in scene["variants"]:
        if plugin not in have or not os.path.exists(os.path.join(ROOT, "cases", case)):
            print(f"  {name}: skipped, plugin {plugin} or case {case} not available")
            continue
        out_dir = os.path.join(out_root, scene_name, name.replace(" ", "_").replace(",", "").replace("/", "_"))
        code, seconds, log = run(exe, case_copy(case, drop[0] if drop else (), out_dir), scene["common"] + sets, out_dir)
        history = os.path.join(out_dir, "history.h5")
        print(f"  {name}: exit {code}, {seconds:.1f} s")
        if code not in (0, 3) or not os.path.exists(history):
            print(log[-2000:])
            continue
        growth, frequency = analyze(exe, history, scene["quantity"])
        rows.append({"variant": name, "wall_s": seconds, "exit": code, "history": history,
                     "growth": growth, "frequency": frequency})
    if not rows:
        return []
    ref = rows[-1]
    t_ref, y_ref = series(ref["history"], scene["quantity"])
    scale = np.sqrt(np.mean(y_ref ** 2))
    for r in rows:
        t, y = series(r["history"], scene["quantity"])
        end = min(t[-1], t_ref[-1])
        mask = t_ref <= end
        diff = np.interp(t_ref[mask], t, y) - y_ref[mask]
        r["response_error"] = float(np.sqrt(np.mean(diff ** 2)) / scale) if scale > 0 else float("nan")
        r["growth_error"] = abs(r["growth"] - ref["growth"])
        r["frequency_error"] = abs(r["frequency"] / ref["frequency"] - 1) if ref["frequency"] else float("nan")
        r["speed_up"] = ref["wall_s"] / r["wall_s"]
    return rows


def write_outputs(scene_name, rows, out_root):
    path = os.path.join(out_root, f"{scene_name}.csv")
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant", "wall_s", "speed_up", "response_error", "growth_error_per_s", "frequency_error"])
        for r in rows:
            w.writerow([r["variant"], f"{r['wall_s']:.3f}", f"{r['speed_up']:.2f}", f"{r['response_error']:.3g}",
                        f"{r['growth_error']:.3g}", f"{r['frequency_error']:.3g}"])
    md = [f"| {scene_name}: variant | wall time [s] | speed-up | response error | growth-rate error [1/s] | frequency error |",
          "|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['variant']} | {r['wall_s']:.2f} | {r['speed_up']:.1f}x | {r['response_error']:.2g} | "
                  f"{r['growth_error']:.2g} | {r['frequency_error']:.2g} |")
    with open(os.path.join(out_root, f"{scene_name}.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for r in rows[:-1]:
        ax.loglog(r["wall_s"], max(r["response_error"], 1e-6), "o")
        ax.annotate(r["variant"], (r["wall_s"], max(r["response_error"], 1e-6)), fontsize=7,
                    xytext=(4, 4), textcoords="offset points")
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("relative rms error of the pitch history")
    ax.set_title(f"{scene_name}: speed against accuracy (reference: {rows[-1]['variant']})")
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(os.path.join(out_root, f"{scene_name}_pareto.png"), dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"))
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "tradeoff"))
    ap.add_argument("--scene", choices=sorted(SCENES), action="append")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for scene in args.scene or sorted(SCENES):
        print(f"scene {scene}:")
        rows = study(args.sloshwing, scene, args.out)
        if len(rows) >= 2:
            write_outputs(scene, rows, args.out)
        else:
            print(f"  fewer than two variants ran; no table for {scene}")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The first slosh mode's period in the fuelled scenes' tanks, at the scenes' SPH resolution and
finer, with the energy-exact dynamic walls and with extrapolated walls, against linear theory for
the equivalent rectangle: how far the scenes' slosh frequency is off.

    /usr/bin/python3 tests/bench/slosh_frequency.py --out output/slosh_frequency
    /usr/bin/python3 tests/bench/slosh_frequency.py --tanks internal_40 --spacings 1,0.5

Each run: tests/validation/cases/scene_tank_slosh.toml, the tank held fixed, fuel released with
its free surface tilted as the first mode, for about two periods. The period is that of the
sinusoid (with an offset) that best fits the fluid's sway (fuel/centre_of_mass_x) in least
squares. Linear theory for the equivalent rectangle (the free surface's width L and the liquid's
mean depth h = area / L): w^2 = g k tanh(k h), k = pi / L; the lens-shaped wing tank is shallower
near its ends than the rectangle, so theory is a guide there, and the finest extrapolated-wall run
is the reference of the table's error column. Writes OUT/slosh_frequency.md.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pyenv  # noqa: E402

pyenv.require("h5py", "numpy")

from sloshwing_runs import run_case  # noqa: E402

import h5py  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
CASE = os.path.join(ROOT, "tests", "validation", "cases", "scene_tank_slosh.toml")

# The scenes' tanks: overrides of scene_tank_slosh.toml (the internal tank at 40 %), the scene's dx.
TANKS = {
    "internal_40": ([], 0.04),
    "internal_67": (["fuel.fill=0.67"], 0.04),
    "external_30": (['fuel.tank.kind="pod"', "fuel.tank.centre_chord=[0.35, -0.14]", "fuel.tank.length_chord=0.4",
                     "fuel.tank.height_chord=0.1", "fuel.fill=0.3"], 0.032),
}
# Keys of the aerofoil tank that a pod does not take, and of fuel_sph that fuel_pendulum does not,
# removed from the copies of the case.
AEROFOIL_ONLY = ("from_chord", "to_chord", "skin_chord")
SPH_ONLY = ("dx", "initial_wave_amplitude", "integrator", "delta_sph", "walls")


def case_for(tank, out, drop, name):
    text = open(CASE).read()
    drop = drop + (AEROFOIL_ONLY if tank.startswith("external") else ())
    text = "\n".join(line for line in text.splitlines() if line.split("=")[0].strip() not in drop) + "\n"
    path = os.path.join(out, f"{name}_{tank}.toml")
    with open(path, "w") as f:
        f.write(text)
    return path


def theory_period(sloshwing, tank, sets, out):
    """Linear theory for the equivalent rectangle, as fuel_pendulum builds it for this tank."""
    run_dir = os.path.join(out, f"theory_{tank}")
    run_case(sloshwing, case_for(tank, out, SPH_ONLY, "theory"), run_dir,
             ['fuel.plugin="fuel_pendulum"', "simulation.end_time=0.05"] + sets, "slosh_frequency")
    with h5py.File(os.path.join(run_dir, "history.h5"), "r") as f:
        return 2 * math.pi / float(f["parameters"].attrs["fuel.mode1_frequency"])


def fitted_period(t, y, guess):
    """The period of a + b cos wt + c sin wt fitting y best, searched within 30 % of `guess`."""
    best = (math.inf, guess)
    for w in np.linspace(0.7, 1.3, 3001) * 2 * math.pi / guess:
        A = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
        residual = np.linalg.lstsq(A, y, rcond=None)[1]
        r = residual[0] if len(residual) else 0.0
        if r < best[0]:
            best = (r, 2 * math.pi / w)
    return best[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"))
    ap.add_argument("--out", default=os.path.join(ROOT, "output", "slosh_frequency"))
    ap.add_argument("--tanks", default=",".join(TANKS))
    ap.add_argument("--spacings", default="2,1,0.5", help="dx as multiples of the scene's (default 2,1,0.5)")
    ap.add_argument("--walls", default="dynamic,extrapolated", help="wall treatments (default both)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for tank in [t for t in args.tanks.split(",") if t]:
        sets, scene_dx = TANKS[tank]
        case = case_for(tank, args.out, (), "slosh")
        theory = theory_period(args.sloshwing, tank, sets, args.out)
        results = []
        for factor in [float(f) for f in args.spacings.split(",")]:
            for walls in [w for w in args.walls.split(",") if w]:
                out = os.path.join(args.out, f"{tank}_{walls}_{factor:g}")
                _, wall = run_case(args.sloshwing, case, out,
                                   [f"fuel.fuel_sph.dx={scene_dx * factor:g}", f'fuel.fuel_sph.walls="{walls}"'] + sets, "slosh_frequency")
                with h5py.File(os.path.join(out, "history.h5"), "r") as f:
                    t = f["history/t"][:]
                    sway = f["history/scalars/fuel/centre_of_mass_x"][:]
                    particles = f["parameters"].attrs["fuel.particles"]
                results.append({"dx": scene_dx * factor, "walls": walls, "t": t, "sway": sway, "wall": wall,
                                "particles": int(particles)})
                print(f"{tank} dx = {scene_dx * factor:g} m, {walls}: {int(particles)} particles, {wall:.0f} s", flush=True)
        # The finest extrapolated-wall run is the reference (the finest run without one).
        finest = min((r for r in results if r["walls"] == "extrapolated"), key=lambda r: r["dx"], default=None) or \
            min(results, key=lambda r: r["dx"])
        reference = fitted_period(finest["t"], finest["sway"], theory)
        for r in results:
            period = fitted_period(r["t"], r["sway"], reference)
            rows.append((tank, r["dx"], r["walls"], r["particles"], period, 100 * (period / reference - 1),
                         100 * (period / theory - 1), r["wall"]))
        rows.append((tank, float("nan"), "linear theory, equivalent rectangle", 0, theory,
                     100 * (theory / reference - 1), 0.0, 0.0))
    with open(os.path.join(args.out, "slosh_frequency.md"), "w") as f:
        f.write("| tank | dx [m] | walls | fluid particles | first-mode period [s] | against the finest extrapolated [%] "
                "| against linear theory [%] | wall time [s] |\n|---|---|---|---|---|---|---|---|\n")
        for row in rows:
            f.write("| {} | {:g} | {} | {} | {:.3f} | {:+.1f} | {:+.1f} | {:.0f} |\n".format(*row))
    print(open(os.path.join(args.out, "slosh_frequency.md")).read())


if __name__ == "__main__":
    main()

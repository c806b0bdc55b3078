#!/usr/bin/env python3
"""The 40 % tank alone, forced to pitch about Isogai's axis (cases/isogai_tank_forced_pitch.toml),
per SPH spacing, amplitude and frequency: the moment its fuel puts on the structure against that
of the same fuel held rigid. It asks whether the fuelled section's onset moves with the spacing
because the fuel's own small-amplitude response does (docs/study/attractor.md, the onset ladder).

    /usr/bin/python3 tests/bench/tank_response.py --out output/tank_response
    /usr/bin/python3 tests/bench/tank_response.py --out OUT --spacings 0.057,0.04 --amplitudes 0.1,0.5
    /usr/bin/python3 tests/bench/tank_response.py --out OUT --report-only

How a record is read. Over the last whole periods after --skip (the start rings the slosh modes),
the fuel's moment about the pivot is fitted in least squares by a + b sin wt + c cos wt, the pitch
being theta0 sin wt; so is the moment of the rigid fuel with the run's own mass, centre and
inertia as laid out (the history's fuel.rest_* parameters; toolkit/rigid_fuel_loads.hpp's
formula), whose c is zero. A rigid fuel's b is I w^2 theta0, I its inertia about the pivot. Then
  in phase   b / b_rigid: above 1 the fuel acts as more pitch inertia than rigid fuel, below 1 less;
  lag        -c / b_rigid: the moment in phase with minus the pitch rate, over the rigid one; above
             0 the fuel takes energy from the motion each cycle (pi theta0 c per unit span), as a
             damper of coefficient -c / (theta0 w) would;
  zeta       (for a pure pitch about the pivot; with a plunge or sway beside it, read the fuel's
             work with fuel_work.py instead)
             that damper as a damping ratio of the section's pitch, c_d / (2 I_alpha w), with
             Isogai's case A inertia (mu pi rho b^2 r_alpha^2 b^2 with mu 60, r_alpha^2 3.48, the
             fuelled scenes' totals, which hold whatever the fill): what the fuel adds to the
             section's damping at this motion.
The fit is also made over the first and the second half of the window: their spread says whether
the record has settled. Writes OUT/tank_response.md and OUT/tank_response.csv.
"""
import argparse
import csv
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
CASE = os.path.join(ROOT, "cases", "isogai_tank_forced_pitch.toml")

# Isogai's case A about its elastic axis, for the whole section with its fuel (the fuelled scenes'
# section_properties = "with_fuel"): mu = m / (pi rho b^2) = 60, r_alpha^2 = I_alpha / (m b^2) = 3.48,
# with sea-level air and the fuelled scenes' semichord (g b / c^2 = 5.435e-4 with c = 340.3 m/s).
MASS_RATIO, RADIUS_OF_GYRATION_SQ, AIR_DENSITY = 60.0, 3.48, 1.225
SEMICHORD = 5.435e-4 * 340.3**2 / 9.80665
SECTION_INERTIA = MASS_RATIO * math.pi * AIR_DENSITY * SEMICHORD**2 * RADIUS_OF_GYRATION_SQ * SEMICHORD**2


def run_name(dx, omega, amplitude, steps=None):
    return f"dx{dx:g}_w{omega:g}_a{amplitude:g}" + (f"_n{steps}" if steps else "")


def steps_of_speed_index(speed_index, omega, mach):
    """The coupled steps per forcing period that give the tank the time step of the fuelled scene at
    this speed index: 40 a period of the uncoupled pitch, w_alpha = U / (b V_f sqrt(mu)) with
    U = M c, and the scenes' b, mu and c (the case's [reference])."""
    omega_alpha = mach * 340.3 / (SEMICHORD * speed_index * math.sqrt(MASS_RATIO))
    return max(1, round(40 * omega_alpha / omega))


def rigid_loads(motion, mass, cx, cy, inertia, gravity):
    """The load (fx, fy, nose-up mz about the body's reference point) of rigid fuel (mass, centre
    (cx, cy) in body coordinates, inertia about that centre) at each row of the history's motion,
    as toolkit/rigid_fuel_loads.hpp computes it: F = -m (a_cg + g y), M = r x F - I alpha in
    core/include/sloshwing/motion.hpp's convention (x aft, y up, a nose-up pitch turns the body
    clockwise)."""
    theta, omega, alpha, ax, ay = motion[:, 2], motion[:, 5], motion[:, 8], motion[:, 6], motion[:, 7]
    rx = np.cos(theta) * cx + np.sin(theta) * cy
    ry = -np.sin(theta) * cx + np.cos(theta) * cy
    acx = ax + alpha * ry - omega**2 * rx
    acy = ay - alpha * rx - omega**2 * ry
    fx, fy = -mass * acx, -mass * (acy + gravity)
    return fx, fy, ry * fx - rx * fy - inertia * alpha


def rigid_loads_of(history, motion, mass_properties=None):
    """rigid_loads at `motion` (the open history.h5's, already read) from the history's fuel.rest_*
    parameters, or those of the open history `mass_properties`: a record of the same tank and
    spacing, so of the same lattice. Exits naming the file when they are missing or the lattices
    differ."""
    who = os.path.basename(sys.argv[0])
    source = mass_properties if mass_properties is not None else history
    p = source["parameters"].attrs
    missing = [k for k in ("fuel.rest_mass", "fuel.rest_centre_x", "fuel.rest_centre_y", "fuel.rest_inertia")
               if k not in p]
    if missing:
        raise SystemExit(f"{who}: {source.filename} has no {', '.join(missing)} in /parameters "
                         "(made by a sloshwing before they were written): run it again")
    own_mass = history["parameters"].attrs["fuel.fuel_mass"]
    if mass_properties is not None and abs(p["fuel.rest_mass"] - own_mass) > 1e-9 * p["fuel.rest_mass"]:
        raise SystemExit(f"{who}: {source.filename} holds {p['fuel.rest_mass']:g} kg/m of fuel, "
                         f"{history.filename} {own_mass:g}: not the same lattice")
    return rigid_loads(motion, p["fuel.rest_mass"], p["fuel.rest_centre_x"], p["fuel.rest_centre_y"],
                       p["fuel.rest_inertia"], p["reference.gravity"])


def harmonic_fit(t, y, w):
    """(a, b, c) of a + b sin wt + c cos wt fitting y best in least squares."""
    A = np.column_stack([np.ones_like(t), np.sin(w * t), np.cos(w * t)])
    return np.linalg.lstsq(A, y, rcond=None)[0]


def read_record(path, skip):
    """The record's response: a dict with the pitch amplitude and frequency, the fuel's and the rigid
    fuel's fitted moments, and the same read over each half of the window. None when the record
    holds fewer than two whole periods after `skip`."""
    with h5py.File(os.path.join(path, "history.h5"), "r") as f:
        t = f["history/t"][:]
        motion = f["history/motion"][:]
        moment = f["history/loads/fuel"][:, 2]
        p = f["parameters"].attrs
        rigid = rigid_loads_of(f, motion)[2]
        particles = int(p.get("fuel.particles", 0))
        stopped = f["history"].attrs.get("stop_reason")
        period = float(f.attrs["reference_period"])  # the prescribed pitch's
    w = 2 * math.pi / period
    whole = int(math.floor((t[-1] - skip * period) / period + 1e-9))
    if whole < 2:
        return None
    theta0 = float(math.hypot(*harmonic_fit(t, motion[:, 2], w)[1:]))
    steps = round(period / (t[2] - t[1]))
    start = t[-1] - whole * period - 1e-9
    window = t >= start

    def read(sel):
        # The fuel's moment as a phasor b + i c over the rigid fuel's: for a pure pitch the rigid
        # fuel's c is zero and this is (b + i c) / b_rigid, so lag = -c / b_rigid; with a plunge
        # beside it, it is read against the rigid fuel's own phase.
        _, b, c = harmonic_fit(t[sel], moment[sel], w)
        _, b_r, c_r = harmonic_fit(t[sel], rigid[sel], w)
        z = complex(b, c) / complex(b_r, c_r)
        return z.real, -z.imag, abs(complex(b_r, c_r))

    middle = start + (whole // 2) * period
    in_phase, lag, b_rigid = read(window)
    halves = [read(window & (t < middle)), read(t >= middle)]
    damping = lag * b_rigid / (theta0 * w)  # c_d = -c / (theta0 w), and c = -lag b_rigid
    return {
        "omega": w, "amplitude_deg": math.degrees(theta0), "steps": steps, "periods": whole, "particles": particles,
        "in_phase": in_phase, "lag": lag, "zeta": damping / (2 * SECTION_INERTIA * w),
        "in_phase_spread": abs(halves[0][0] - halves[1][0]), "lag_spread": abs(halves[0][1] - halves[1][1]),
        "rigid_inertia_share": b_rigid / (theta0 * w * w) / SECTION_INERTIA, "stopped": stopped,
    }


def wall_seconds(path):
    try:
        with open(os.path.join(path, "wall_seconds")) as f:
            return float(f.read())
    except (OSError, ValueError):
        return math.nan


def run(args, dx, omega, amplitude, steps):
    path = os.path.join(args.out, run_name(dx, omega, amplitude, steps))
    sets = [f"fuel.fuel_sph.dx={dx}", f"structure.frequency={omega / (2 * math.pi)!r}",
            f"structure.pitch_amplitude_deg={amplitude}", f"simulation.periods={args.periods}"] + args.set
    if steps:
        sets.append(f"simulation.steps_per_period={steps}")
    # A finished run is kept, and read again, only if it was made with the same settings: the
    # folder's name holds the grid's values, not the further --set.
    made_with = os.path.join(path, "sets")
    if os.path.exists(os.path.join(path, "wall_seconds")):
        kept = open(made_with).read().splitlines() if os.path.exists(made_with) else None
        if kept is not None and kept != sets:
            raise SystemExit(f"tank_response: {path} was made with other settings ({made_with}); "
                             "give another --out")
        return path
    print(f"tank_response: {os.path.basename(path)} ...", flush=True)
    # Exit code 3: the run went unstable and stopped; its record is read as far as it goes.
    _, wall = run_case(args.sloshwing, args.case, path, sets, "tank_response", allowed=(0, 3))
    with open(made_with, "w") as f:
        f.write("\n".join(sets) + "\n")
    with open(os.path.join(path, "wall_seconds"), "w") as f:
        f.write(f"{wall:.1f}\n")
    return path


def floats(text):
    return [float(x) for x in text.split(",") if x]


def table(rows):
    lines = ["| dx [cm] | particles | omega [rad/s] | amplitude [deg] | steps a period | periods read | in phase | "
             "lag | zeta (section) | halves differ by (in phase, lag) | wall [s] |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {100 * r['dx']:g} | {r['particles']} | {r['omega']:.2f} | {r['amplitude_deg']:.3g} | "
                     f"{r['steps']}{' (V_f ' + format(r['speed_index'], 'g') + ')' if r['speed_index'] else ''} | "
                     f"{r['periods']} | {r['in_phase']:.4f} | {r['lag']:+.4f} | {r['zeta']:+.5f} | "
                     f"{r['in_phase_spread']:.4f}, {r['lag_spread']:.4f} | {r['wall']:.0f} |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"))
    parser.add_argument("--case", default=CASE)
    parser.add_argument("--out", required=True, help="folder of the runs and the report")
    parser.add_argument("--spacings", type=floats, default=[0.057, 0.04, 0.028], help="SPH dx [m], comma separated")
    parser.add_argument("--amplitudes", type=floats, default=[0.1], help="pitch amplitudes [deg]")
    parser.add_argument("--frequencies", type=floats, default=[6.7], help="pitch frequencies [rad/s]")
    parser.add_argument("--steps", type=floats, default=[],
                        help="coupled steps per forcing period, comma separated (default: the case's)")
    parser.add_argument("--speed-indices", type=floats, default=[],
                        help="instead of --steps: the time steps of the fuelled scene at these V_f (at --mach)")
    parser.add_argument("--mach", type=float, default=0.825, help="for --speed-indices")
    parser.add_argument("--periods", type=int, default=24, help="periods a run")
    parser.add_argument("--skip", type=float, default=8, help="periods left out at the start of each record")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--set", action="append", default=[], help="further --set for every run")
    parser.add_argument("--report-only", action="store_true", help="read the records in OUT, run nothing")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    os.environ["OMP_NUM_THREADS"] = str(args.threads)

    rows = []
    for omega in args.frequencies:
        # (steps a period, the V_f it stands for): the case's own when neither option is given
        grid = ([(steps_of_speed_index(v, omega, args.mach), v) for v in args.speed_indices] or
                [(int(n), None) for n in args.steps] or [(None, None)])
        for amplitude in args.amplitudes:
            for steps, speed_index in grid:
                for dx in args.spacings:
                    path = os.path.join(args.out, run_name(dx, omega, amplitude, steps))
                    if not args.report_only:
                        run(args, dx, omega, amplitude, steps)
                    elif not os.path.exists(os.path.join(path, "history.h5")):
                        continue
                    r = read_record(path, args.skip)
                    if r is None:
                        print(f"tank_response: {path}: fewer than two whole periods after --skip {args.skip:g}")
                        continue
                    r.update(dx=dx, wall=wall_seconds(path), run=os.path.basename(path), speed_index=speed_index)
                    rows.append(r)
    if not rows:
        raise SystemExit(f"tank_response: no records in {args.out}")
    keys = ["run", "dx", "particles", "omega", "amplitude_deg", "steps", "speed_index", "periods", "in_phase", "lag",
            "zeta",
            "in_phase_spread", "lag_spread", "rigid_inertia_share", "stopped", "wall"]
    with open(os.path.join(args.out, "tank_response.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: r[k] for k in keys})
    share = rows[0]["rigid_inertia_share"]
    text = (f"# The 40 % tank forced to pitch about Isogai's axis\n\n"
            f"`{' '.join(os.path.basename(a) if a == sys.argv[0] else a for a in sys.argv)}`\n\n"
            f"The fuel's moment about the pivot against that of the same fuel held rigid (whose inertia is "
            f"{100 * share:.1f} % of the section's I_alpha), read over the last whole periods after the "
            f"first {args.skip:g}: in phase (1 = rigid), lag (> 0: the fuel takes energy from the pitch) "
            f"and the damping ratio that lag adds to the section's pitch.\n\n" + table(rows) + "\n")
    for r in rows:
        if r["stopped"]:
            text += f"\n{r['run']} stopped: {r['stopped']}\n"
    with open(os.path.join(args.out, "tank_response.md"), "w") as f:
        f.write(text)
    print(text, end="")


if __name__ == "__main__":
    main()

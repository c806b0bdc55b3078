#!/usr/bin/env python3
"""Time to accuracy on Martin & Moyce's dam break: sloshwing's fuel_sph against OpenFOAM's
interFoam, side by side, one thread each, in one run of this script.

    /usr/bin/python3 tests/bench/dam_break_race.py [--sloshwing build/bin/sloshwing]
        [--resolutions 10,20,40] [--set fuel.fuel_sph.h_factor=1.5 ...] [--work DIR]

Problem: a water column a wide and 2a high (a = 2.25 in = 0.05715 m, Martin & Moyce's column,
n^2 = 2) at the left wall of a tank 6a long and 2.5a high, released at t = 0 and followed to
T = t sqrt(2 g / a) = 3.4, before the front reaches the right wall. cases/dam_break.toml is the
same problem at a = 0.1 m with the same fuel_sph numerics (symplectic, delta_sph = 0.1); here the
column is Martin & Moyce's own so that both solvers and the experiment share one geometry. A
resolution N means N particles (sloshwing) or N cells (interFoam) across a.

Metric, the same for both solvers: the front Z = x / a against Martin & Moyce's 15 points, as
  raw rms      rms of Z_sim - Z_exp at the experiment's T (Z_sim interpolated, never extrapolated);
  shift        the time shift s in [0, 0.4] (steps of 0.01) that minimises the rms of
               Z_sim(T + s) - Z_exp: their gate took time to open, so every converged simulation
               runs ahead of the measured front by a nearly constant lag in T;
  shifted rms  that minimum;
  speed error  the front speed dZ/dT over T >= 1.6 (least squares) against the experiment's.
Because of that lag the raw error does not fall with resolution (interFoam's stays near 0.23, and
fuel_sph's rises towards it as its numerical dissipation, which slows the front, goes): the
shifted rms and the front speed are what still measure accuracy. A run is "on plateau" when its
shifted rms is at most 0.05 and its speed within 3 %: as close to the measurement as these models
get, so the cheapest run on the plateau is each solver's time to accuracy. The goal is sloshwing's
time to accuracy in at most a third of interFoam's wall time at the coarsest resolution run (20
per a by default, where interFoam is just off the plateau: it reaches it at 40); the ratio at
equal resolution and the one between the two times to accuracy are printed too. Unless --no-fast,
sloshwing also runs with the settings that reach the plateau fastest (FAST_SETS below).

Wall times are measured here, one run at a time (never two at once, so neither slows the other),
and include everything a user waits for: the whole `sloshwing run`, and blockMesh + setFields +
interFoam. The machine line says how busy the machine was; compare times within one table only.

interFoam comes from Debian's `openfoam` package (`apt-get install openfoam`, OpenFOAM v1912),
whose recommended `openfoam-examples` holds the damBreak tutorial the case is built from: its
physical properties, schemes and solver settings unchanged, and the closed box, the column,
the end time and the floor sampling written by interfoam_case.py. Without interFoam only
sloshwing's figures are printed. interFoam's cost grows about tenfold per doubling of the
resolution (4 times the cells, twice the steps): about 3 s at 20 per a, 25 s at 40 and 5 min at
80 on one core of a 2-core EPYC.
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pyenv  # noqa: E402

pyenv.require("h5py", "numpy")

import h5py  # noqa: E402
import numpy as np  # noqa: E402

from dam_break_geometry import A, G, TANK_HEIGHT, TANK_LENGTH, T_END, TSCALE  # noqa: E402
from interfoam_case import interfoam_setup, run_interfoam  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# Surge front of a column with n^2 = 2 (height twice the width), as (T, Z): J. C. Martin and
# W. J. Moyce, "An experimental study of the collapse of liquid columns on a rigid horizontal
# plane", Phil. Trans. R. Soc. Lond. A 244 (1952) 312-324.
MARTIN_MOYCE = np.array([
    (0.41, 1.11), (0.84, 1.22), (1.19, 1.44), (1.43, 1.67), (1.63, 1.89),
    (1.83, 2.11), (1.98, 2.33), (2.20, 2.56), (2.32, 2.78), (2.51, 3.00),
    (2.65, 3.22), (2.83, 3.44), (2.98, 3.67), (3.11, 3.89), (3.33, 4.11),
])

SHIFTS = np.arange(0.0, 0.41, 0.01)   # candidate lags of the experiment's release, in T
SPEED_FROM_T = 1.6                    # after the collapse's acceleration: a steady surge
PLATEAU_RMS = 0.05                    # shifted rms dZ
PLATEAU_SPEED_PERCENT = 3.0           # |front speed error|
GOAL_RATIO = 1.0 / 3.0                # sloshwing wall / interFoam wall
# The settings that reach the plateau fastest (docs/speed.md): 15 particles across the column,
# h = 1.5 dx and substeps at Courant number 0.45 (tests/validation/sph_dam_break_test.cpp checks
# them on cases/dam_break.toml).
FAST_RESOLUTION = 15
FAST_SETS = ["fuel.fuel_sph.h_factor=1.5", "fuel.fuel_sph.courant=0.45"]

# sloshwing: fuel_sph as in cases/dam_break.toml, at Martin & Moyce's scale. The coupled step only
# paces the output (the plugin subcycles at its own stable step), so every step gives a front.
SLOSHWING_CASE = """\
# Martin & Moyce's dam break (n^2 = 2, a = {a} m) in a tank {length:g}a x {height:g}a, to T = {t_end}.
[simulation]
dt = 0.0005
end_time = {end_time:.12g}
vtk_every = 0

[reference]
gravity = {g}

[structure]
plugin = "prescribed"
kind = "fixed"

[fuel]
plugin = "fuel_sph"
column = [{a}, {a2:.12g}]
fuel_density = 1000.0

[fuel.tank]
kind = "rectangle"
width = {width:.12g}
height = {tank_height:.12g}
centre = [{cx:.12g}, {cy:.12g}]

[fuel.fuel_sph]
dx = {dx:.12g}
integrator = "symplectic"
delta_sph = 0.1
"""

INTERFOAM_TIMEOUT = 900.0    # s: a resolution that needs longer is beyond a comparison's budget


# ---------------------------------------------------------------------------------------------
# The metric


def experiment():
    """Martin & Moyce's front: (T, Z) arrays."""
    return MARTIN_MOYCE[:, 0], MARTIN_MOYCE[:, 1]


def rms_error(T, Z):
    """Rms of Z(T) - Z_exp at the experiment's T; nan when the history stops before the last
    measured point (a history is interpolated, never extrapolated)."""
    order = np.argsort(T, kind="stable")
    T, Z = T[order], Z[order]
    Te, Ze = experiment()
    if len(T) < 2 or T[-1] < Te[-1] - 1e-12:
        return float("nan")
    return float(np.sqrt(np.mean((np.interp(Te, T, Z) - Ze) ** 2)))


def best_shift(T, Z):
    """(shift, rms) of the time shift that brings the history closest to the experiment."""
    best = (float("nan"), float("inf"))
    for s in SHIFTS:
        rms = rms_error(T + s, Z)
        if rms < best[1]:
            best = (float(s), rms)
    return best if math.isfinite(best[1]) else (float("nan"), float("nan"))


def speed_error_percent(T, Z):
    """Front speed dZ/dT over T >= 1.6 (up to the last measured point) against the experiment's,
    in percent."""
    Te, Ze = experiment()
    measured = np.polyfit(Te[Te >= SPEED_FROM_T], Ze[Te >= SPEED_FROM_T], 1)[0]
    window = (T >= SPEED_FROM_T) & (T <= Te[-1])
    if window.sum() < 2:
        return float("nan")
    return 100.0 * (np.polyfit(T[window], Z[window], 1)[0] / measured - 1.0)


def front_figures(t, x):
    """The metric of a front history x(t) [s, m from the left wall]."""
    T, Z = np.asarray(t) * TSCALE, np.asarray(x) / A
    shift, shifted = best_shift(T, Z)
    speed = speed_error_percent(T, Z)
    return {"raw_rms": rms_error(T, Z), "shift": shift, "shifted_rms": shifted, "speed": speed,
            "plateau": shifted <= PLATEAU_RMS and abs(speed) <= PLATEAU_SPEED_PERCENT}


# ---------------------------------------------------------------------------------------------
# sloshwing


def sloshwing_case(n):
    """The case file text at n particles across a, and its lattice spacing."""
    dx = A / n
    return SLOSHWING_CASE.format(
        a=A, a2=2 * A, length=TANK_LENGTH, height=TANK_HEIGHT, t_end=T_END, g=G,
        end_time=T_END / TSCALE, width=TANK_LENGTH * A, tank_height=TANK_HEIGHT * A,
        cx=TANK_LENGTH * A / 2, cy=TANK_HEIGHT * A / 2, dx=dx), dx


def sloshwing_environment():
    """One OpenMP thread, waiting passively, so the run takes one core as interFoam does."""
    env = dict(os.environ)
    env.update(OMP_NUM_THREADS="1", OMP_WAIT_POLICY="PASSIVE")
    return env


def sloshwing_front(history, dx):
    """(t, x) of the front: the foremost fluid particle plus half a spacing, its volume's edge
    (so that the front starts at x = a, as the column's edge does in the VOF run)."""
    with h5py.File(history, "r") as f:
        return f["history/t"][:], f["history/scalars/fuel/fluid_x_max"][:] + dx / 2


def run_sloshwing(sloshwing, n, sets, work):
    """Runs fuel_sph at n particles across a; returns (wall s, front figures or None, note)."""
    text, dx = sloshwing_case(n)
    case = os.path.join(work, f"sloshwing_{n}.toml")
    with open(case, "w") as f:
        f.write(text)
    out = os.path.join(work, f"sloshwing_{n}")
    command = [sloshwing, "run", case, "--out", out, "-q", "--no-progress"]
    for s in sets:
        command += ["--set", s]
    start = time.monotonic()
    r = subprocess.run(command, env=sloshwing_environment(), capture_output=True, text=True)
    wall = time.monotonic() - start
    if r.returncode == 2:
        # Bad input (a mistyped --set): every other run would be refused too.
        raise SystemExit(f"sloshwing a/{n}: {' '.join(command)} refused its input:\n{r.stdout}{r.stderr}")
    if r.returncode != 0:
        # An unstable run (exit 3) keeps its history, but that stops short of the metric; the
        # other resolutions and solvers still say something.
        sys.stderr.write(f"sloshwing a/{n}: {' '.join(command)} exited {r.returncode}:\n"
                         f"{r.stdout}{r.stderr}\n")
        return wall, None, f"exit {r.returncode}"
    return wall, front_figures(*sloshwing_front(os.path.join(out, "history.h5"), dx)), ""


# ---------------------------------------------------------------------------------------------
# Report


def machine_line():
    """The cores and how busy they are, since wall times mean little without it."""
    model = ""
    try:
        with open("/proc/cpuinfo") as f:
            model = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), "")
    except OSError:
        pass
    load = " ".join("%.2f" % v for v in os.getloadavg())
    return f"machine: nproc {len(os.sched_getaffinity(0))}{', ' + model if model else ''}; load average {load}"


def number(value, fmt):
    return "-" if value is None or not math.isfinite(value) else fmt % value


def table(rows):
    """The rows as an aligned text table; `ratio` is sloshwing's wall over interFoam's at the same
    resolution."""
    header = ("solver", "res (per a)", "wall s", "raw rms dZ", "shift T", "shifted rms dZ",
              "front speed err % (T>=1.6)", "on plateau", "wall / interFoam", "note")
    lines = [header]
    for r in rows:
        f = r["figures"] or {}
        lines.append((r["solver"], str(r["res"]), number(r["wall"], "%.1f"),
                      number(f.get("raw_rms"), "%.3f"), number(f.get("shift"), "%.2f"),
                      number(f.get("shifted_rms"), "%.3f"), number(f.get("speed"), "%+.1f"),
                      ("yes" if f["plateau"] else "no") if f else "-",
                      number(r.get("ratio"), "%.2f"), r["note"]))
    widths = [max(len(line[i]) for line in lines) for i in range(len(header))]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(line, widths)).rstrip() for line in lines)


def goal_lines(rows):
    """Whether sloshwing met the goal at each resolution where both solvers ran."""
    out = []
    for r in rows:
        if r.get("ratio") is not None:
            met = "met" if r["ratio"] <= GOAL_RATIO else "not met"
            out.append(f"goal sloshwing wall / interFoam wall <= 1/3 ({GOAL_RATIO:.2f}) at "
                       f"{r['res']} per a: {r['ratio']:.2f}, {met}")
    return out


def parse_arguments():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--sloshwing", default=os.path.join(ROOT, "build", "bin", "sloshwing"),
                   help="the sloshwing executable (default: build/bin/sloshwing)")
    p.add_argument("--resolutions", default="20",
                   help="comma-separated particles (cells) per column width a (default: 20)")
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="TABLE.KEY=VALUE",
                   help="a --set override for every sloshwing run (repeatable), e.g. "
                        "fuel.fuel_sph.h_factor=1.5")
    p.add_argument("--no-fast", action="store_true",
                   help=f"skip the run with the fast settings ({FAST_RESOLUTION} per a, "
                        + ", ".join(FAST_SETS) + ")")
    p.add_argument("--work", help="keep the cases and runs in this directory "
                                  "(default: a temporary one, removed at the end)")
    p.add_argument("--interfoam-timeout", type=float, default=INTERFOAM_TIMEOUT,
                   help=f"interFoam's wall-time limit per run, s (default: {INTERFOAM_TIMEOUT:.0f})")
    args = p.parse_args()
    try:
        args.resolutions = [int(v) for v in args.resolutions.split(",") if v.strip()]
    except ValueError:
        p.error(f"--resolutions: integers separated by commas, not {args.resolutions!r}")
    if not args.resolutions or min(args.resolutions) < 2:
        p.error("--resolutions: at least 2 per a")
    if not os.access(args.sloshwing, os.X_OK):
        p.error(f"--sloshwing: {args.sloshwing} is not an executable")
    return args


def race(args, work):
    """Both solvers at each resolution, one run at a time; returns the table's rows."""
    foam, why_not = interfoam_setup()
    if foam is None:
        print(why_not)
    rows = []
    for n in args.resolutions:
        wall, figures, note = run_sloshwing(args.sloshwing, n, args.sets, work)
        sph = {"solver": "sloshwing fuel_sph", "res": n, "wall": wall, "figures": figures, "note": note}
        rows.append(sph)
        if foam is not None:
            wall, front, note = run_interfoam(foam[0], n, work, foam[1], args.interfoam_timeout)
            figures = front_figures(*front) if front is not None else None
            rows.append({"solver": "interFoam", "res": n, "wall": wall, "figures": figures, "note": note})
            if not note and not sph["note"]:
                sph["ratio"] = sph["wall"] / wall
    if not args.no_fast:
        wall, figures, note = run_sloshwing(args.sloshwing, FAST_RESOLUTION, FAST_SETS + args.sets, work)
        rows.append({"solver": "sloshwing fuel_sph, fast settings", "res": FAST_RESOLUTION, "wall": wall,
                     "figures": figures, "note": note})
    return rows


def time_to_accuracy_lines(rows):
    """Each solver's cheapest run on the plateau, and sloshwing's against interFoam's: against
    interFoam's own time to the plateau and against its run at the coarsest resolution here."""
    def cheapest(prefix):
        on = [r for r in rows if r["solver"].startswith(prefix) and r["figures"] and r["figures"]["plateau"]]
        return min(on, key=lambda r: r["wall"]) if on else None
    sph, foam = cheapest("sloshwing"), cheapest("interFoam")
    foam_runs = [r for r in rows if r["solver"] == "interFoam" and not r["note"]]
    out = []
    if sph is None:
        return ["time to accuracy: no sloshwing run reached the plateau"]
    out.append(f"time to accuracy, sloshwing: {sph['wall']:.2f} s ({sph['solver']}, {sph['res']} per a)")
    if foam is not None:
        out.append(f"time to accuracy, interFoam: {foam['wall']:.2f} s ({foam['res']} per a); "
                   f"ratio {sph['wall'] / foam['wall']:.2f}")
    elif foam_runs:
        out.append("time to accuracy, interFoam: not on the plateau at any resolution run here "
                   "(add --resolutions 20,40: it reaches it at 40 per a)")
    if foam_runs:
        coarsest = min(foam_runs, key=lambda r: r["res"])
        ratio = sph["wall"] / coarsest["wall"]
        met = "met" if ratio <= GOAL_RATIO else "not met"
        out.append(f"goal: sloshwing's time to accuracy <= 1/3 of interFoam's wall at {coarsest['res']} per a "
                   f"({coarsest['wall']:.2f} s): {ratio:.2f}, {met}")
    return out


def main():
    args = parse_arguments()
    print(machine_line())
    if args.sets:
        print("sloshwing overrides: " + " ".join(args.sets))
    if args.work:
        os.makedirs(args.work, exist_ok=True)
        rows = race(args, os.path.abspath(args.work))
    else:
        with tempfile.TemporaryDirectory(prefix="dam_break_race_") as work:
            rows = race(args, work)
    print(table(rows))
    for line in goal_lines(rows) + time_to_accuracy_lines(rows):
        print(line)
    print(f"on plateau: shifted rms dZ <= {PLATEAU_RMS} and |front speed error| <= "
          f"{PLATEAU_SPEED_PERCENT:.0f} %")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The work the fuel's load does on the structure beyond what the same fuel held rigid would do,
over windows of a fuelled record: as a damping ratio of the section's pitch, beside the
aerodynamic load's.

    /usr/bin/python3 tests/bench/fuel_work.py output/isogai_fuel_internal_40 [more records] [--window 20]

A rigid fuel (fuel_frozen) only carries its weight and inertia: over a cycle it does no work
beyond them, so the part of the fuel's load beyond the rigid fuel's (tank_response.py's
rigid_loads, from the history's fuel.rest_* parameters) is what the fuel's motion in its tank
gives to the section or takes from it. Over each window the mean power P of that part (and of the
aerodynamic load) on the reference point's motion, P = fx vx + fy vy + mz omega, is read as the
damping ratio

    zeta = -P / (2 w E),   E = I_alpha <omega^2>,

that a damper on the pitch would need to take as much (w the pitch's frequency from its zero
crossings in the window; I_alpha Isogai's case A, as in tank_response.py). zeta > 0: the fuel takes
energy from the section's motion; the aerodynamic zeta < 0 feeds it. Where a record holds a steady
amplitude the two balance.
"""
import argparse
import contextlib
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "viz"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pyenv  # noqa: E402

pyenv.require("h5py", "numpy")

from tank_response import SECTION_INERTIA, SEMICHORD, rigid_loads_of  # noqa: E402

import h5py  # noqa: E402
import numpy as np  # noqa: E402


def power(loads, motion):
    """Power of a load history (fx, fy, mz rows) on the reference point's motion."""
    return loads[:, 0] * motion[:, 3] + loads[:, 1] * motion[:, 4] + loads[:, 2] * motion[:, 5]


def pitch_frequency(t, theta):
    """The pitch's angular frequency from its mean-crossings (nan with fewer than three)."""
    x = theta - theta.mean()
    crossings = t[:-1][np.sign(x[:-1]) != np.sign(x[1:])]
    if len(crossings) < 3:
        return math.nan
    return math.pi * (len(crossings) - 1) / (crossings[-1] - crossings[0])


def windows(path, periods, skip, mass_properties=None):
    """Rows (first period, last period, w, fuel zeta, aero zeta) over windows of `periods`
    reference periods, after the first `skip`; the fuel's mass properties from the record itself
    or from the record `mass_properties`."""
    with h5py.File(os.path.join(path, "history.h5"), "r") as f:
        t = f["history/t"][:]
        motion = f["history/motion"][:]
        fuel = f["history/loads/fuel"][:]
        aero = f["history/loads/aerodynamics"][:] if "history/loads/aerodynamics" in f else None
        with (h5py.File(os.path.join(mass_properties, "history.h5"), "r") if mass_properties
              else contextlib.nullcontext()) as other:
            rigid = np.column_stack(rigid_loads_of(f, motion, other))
        period = float(f.attrs["reference_period"])
        weight = float(f["parameters"].attrs["fuel.fuel_mass"]) * float(f["parameters"].attrs["reference.gravity"])
    beyond = power(fuel - rigid, motion)
    air = power(aero, motion) if aero is not None else None
    rows = []
    start = skip * period
    while start + periods * period <= t[-1] + 1e-9:
        sel = (t > start) & (t <= start + periods * period)
        w = pitch_frequency(t[sel], motion[sel, 2])
        energy = SECTION_INERTIA * np.mean(motion[sel, 5] ** 2)
        zeta = lambda p: -np.mean(p[sel]) / (2 * w * energy) if energy > 0 else math.nan  # noqa: E731
        rows.append((start / period, start / period + periods, w, zeta(beyond),
                     zeta(air) if air is not None else math.nan))
        start += periods * period
    # How far the load departs from the rigid fuel's at any row, per component, over the weight
    # (forces) and the weight times the semichord (moment): 0 for fuel that moves as a rigid body.
    scale = np.array([weight, weight, weight * SEMICHORD])
    departure = np.max(np.abs(fuel - rigid), axis=0) / scale
    return rows, departure


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("records", nargs="+", help="output folders holding history.h5")
    parser.add_argument("--window", type=float, default=20, help="reference periods a window")
    parser.add_argument("--skip", type=float, default=2, help="reference periods left out at the start")
    parser.add_argument("--mass-properties-from", metavar="RECORD",
                        help="a record of the same tank and spacing whose history has fuel.rest_* (for records made "
                             "before they were written)")
    args = parser.parse_args()
    if not args.window > 0:
        parser.error("--window must be positive")
    print("| record | periods | w [rad/s] | fuel beyond rigid, zeta | aerodynamics, zeta |")
    print("|---|---|---|---|---|")
    departures = []
    for path in args.records:
        rows, departure = windows(path, args.window, args.skip, args.mass_properties_from)
        departures.append((path, departure))
        if not rows:
            print(f"| {os.path.basename(path.rstrip('/'))} | shorter than {args.skip + args.window:g} periods | | | |")
        for first, last, w, fuel, air in rows:
            air_text = f"{air:+.4f}" if math.isfinite(air) else "no flow"
            print(f"| {os.path.basename(path.rstrip('/'))} | {first:g}-{last:g} | {w:.2f} | {fuel:+.4f} | {air_text} |")
    print("\nLargest departure from the rigid fuel's load (fx, fy over the fuel's weight; mz over the weight "
          "times the semichord):")
    for path, d in departures:
        print(f"  {os.path.basename(path.rstrip('/'))}: fx {d[0]:.3g}, fy {d[1]:.3g}, mz {d[2]:.3g}")


if __name__ == "__main__":
    main()

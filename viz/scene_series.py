"""Reads a sloshwing run's output for viz/render_scene.py: its .pvd series and their snapshots, the
frames picked from their times, and the torsional period that labels those times.

Needs numpy and VTK's Python modules only (pvbatch has both), not ParaView.
"""
import glob
import math
import os
import re
import xml.etree.ElementTree as ElementTree

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLGenericDataObjectReader

# The series drawn, by role.
FLOW, WALLS, PARTICLES, TANK, OUTLINE, SECTION = ("aerodynamics_flow", "fuel_walls", "fuel_particles", "fuel_tank",
                                                  "aerodynamics_outline", "structure_section")


class InputError(Exception):
    """A run's output that cannot be rendered; the message says why (the script stops with exit code 2)."""


class Series:
    """One <role>_<series>.pvd: its snapshots (time, file, step) sorted by time, and its reader."""

    def __init__(self, path):
        self.path = path
        self.name = os.path.splitext(os.path.basename(path))[0]
        try:
            root = ElementTree.parse(path).getroot()
        except (ElementTree.ParseError, OSError) as e:
            raise InputError(f"{path}: not a readable .pvd file ({e})")
        folder = os.path.dirname(path)
        self.snapshots = []
        for entry in root.iter("DataSet"):
            name = entry.get("file", "")
            try:
                time = float(entry.get("timestep", "0"))
            except ValueError:
                raise InputError(f"{path}: timestep '{entry.get('timestep')}' of {name} is not a number")
            m = re.search(r"_(\d+)\.vt[a-z]+$", name)
            self.snapshots.append((time, os.path.join(folder, name), int(m.group(1)) if m else None))
        self.snapshots.sort(key=lambda s: s[0])
        self.reader = None

    def times(self):
        return [s[0] for s in self.snapshots]

    def at(self, time):
        """The snapshot ParaView's PVD reader shows at `time`: the first at or after it, else the last."""
        for s in self.snapshots:
            if s[0] >= time - 1e-12 * max(1.0, abs(time)):
                return s
        return self.snapshots[-1]


def find_series(output_dir, warn):
    """The series of `output_dir` that list snapshots, by name; `warn` hears of those left out."""
    found = {}
    for path in sorted(glob.glob(os.path.join(output_dir, "*.pvd"))):
        s = Series(path)
        if s.snapshots:
            found[s.name] = s
        else:
            warn(f"{path} lists no snapshots; left out")
    return found


def read_points(path, array=None):
    """The points of one snapshot file (N x 3), and the point array `array` if asked for and there."""
    reader = vtkXMLGenericDataObjectReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data is None or data.GetPoints() is None:
        return np.zeros((0, 3)), None
    values = data.GetPointData().GetArray(array) if array else None
    return vtk_to_numpy(data.GetPoints().GetData()).astype(float), (vtk_to_numpy(values) if values else None)


def merged_times(series):
    """The output times of all series together, sorted, times within 1e-9 of each other merged."""
    times = []
    for t in sorted(t for s in series for t in s.times()):
        if not times or t - times[-1] > 1e-9 * max(1.0, abs(t)):
            times.append(t)
    return times


def step_of(series, time):
    for s in series:
        snapshot = s.at(time)
        if snapshot[2] is not None and abs(snapshot[0] - time) <= 1e-9 * max(1.0, abs(time)):
            return snapshot[2]
    return None


def pick_frames(series, steps=None, times=None, count=0):
    """The output times to render: those nearest each of `steps` or of `times`, in the order asked
    for and each once, or `count` of them spread evenly (0: all)."""
    every = merged_times(series)
    if steps:
        numbered = [(step_of(series, t), t) for t in every]
        numbered = [(k, t) for k, t in numbered if k is not None]
        if not numbered:
            raise InputError("the series' file names carry no step numbers (<name>_<step>.vtp); use --time")
        picks = [min(numbered, key=lambda s: (abs(s[0] - k), s[0]))[1] for k in steps]
        return list(dict.fromkeys(picks))  # in the order asked for, each once
    if times:
        picks = [min(every, key=lambda t: (abs(t - wanted), t)) for wanted in times]
        return list(dict.fromkeys(picks))
    if count <= 0 or count >= len(every):
        return every
    # Evenly spread, always including the first and the last snapshot.
    picks = sorted({round(k * (len(every) - 1) / (count - 1)) for k in range(count)}) if count > 1 else [0]
    return [every[k] for k in picks]


def reference_period(output_dir, period, warn):
    """T_alpha [s]: `period` (--period), or history.h5's root attribute reference_period; None: label in
    seconds, and `warn` hears why."""
    if period:
        return period
    history = os.path.join(output_dir, "history.h5")
    if not os.path.exists(history):
        warn(f"no {history}: the time is labelled in seconds (--period sets T_alpha)")
        return None
    try:
        import h5py
    except ImportError:
        warn("h5py is not importable in pvbatch's Python: the time is labelled in seconds "
             "(--period sets T_alpha)")
        return None
    try:
        with h5py.File(history, "r") as f:
            value = f.attrs.get("reference_period")
    except OSError as e:
        warn(f"cannot read {history} ({e}): the time is labelled in seconds")
        return None
    try:
        period = float(np.asarray(value).reshape(-1)[0]) if value is not None else None
    except (TypeError, ValueError, IndexError):
        period = None
    if period is None or not (math.isfinite(period) and period > 0):
        warn(f"{history} has no root attribute reference_period: the time is labelled in seconds "
             "(--period sets T_alpha)")
        return None
    return period


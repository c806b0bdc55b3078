"""Where the section and the tank are at each frame of a sloshwing scene, and the window of the
picture that follows them (its size and its centre at each frame), for viz/render_scene.py.

Works on the points scene_series reads, with numpy; no ParaView.
"""
import math

import numpy as np

from scene_series import FLOW, OUTLINE, SECTION, TANK, WALLS, InputError, read_points

WINDOW_CHORDS = 1.5  # default window width, in chords, for a section whose pivot lies on the chord


def rotation(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])


class Pose:
    """The section at one frame: the pivot the view follows (and --body-frame turns about), the
    chord line's angle (None: unknown), the chord, and where the section's middle is."""

    def __init__(self, pivot, angle, chord, middle, span):
        self.pivot, self.angle, self.chord, self.middle = np.asarray(pivot), angle, chord, np.asarray(middle)
        self.span = span  # length along the chord line of the section and the pivot together


def along_chord(le, te, points):
    """The middle and the length of the stretch of the chord line that holds `points` and the chord."""
    d = (te - le) / np.hypot(*(te - le))
    s = [0.0, float(np.dot(te - le, d))] + [float(np.dot(p - le, d)) for p in points]
    return le + 0.5 * (min(s) + max(s)) * d, max(s) - min(s)


def section_pose(series, time):
    points, _ = read_points(series.at(time)[1])
    if len(points) < 3:
        raise InputError(f"{series.at(time)[1]}: structure_section needs 3 points (leading edge, trailing edge, "
                         f"elastic axis), has {len(points)}")
    le, te, axis = points[0, :2], points[1, :2], points[2, :2]
    d = te - le
    middle, span = along_chord(le, te, [axis])
    return Pose(axis, math.atan2(d[1], d[0]), float(np.hypot(*d)), middle, span)


def outline_pose(series, time):
    points, x_over_c = read_points(series.at(time)[1], "x_over_c")
    if not len(points):
        raise InputError(f"{series.at(time)[1]}: the aerofoil outline has no points")
    xy = points[:, :2]
    centre = xy.mean(axis=0)
    if x_over_c is not None and len(x_over_c) == len(xy):
        le, te = xy[int(np.argmin(x_over_c))], xy[int(np.argmax(x_over_c))]
        d = te - le
        return Pose(centre, math.atan2(d[1], d[0]), float(np.hypot(*d)), centre, float(np.hypot(*d)))
    extent = float((xy.max(axis=0) - xy.min(axis=0)).max())
    return Pose(centre, None, extent, centre, extent)


def tank_motion(series, time):
    """The tank's rigid velocity field at `time`, (a_x, a_y, w) with v = a + w (-y, x) (w counter-
    clockwise), fitted to the wall particles' velocities (they move with the tank), or None."""
    points, velocity = read_points(series.at(time)[1], "velocity")
    if velocity is None or len(points) < 3:
        return None
    x, y = points[:, 0], points[:, 1]
    a = np.zeros((2 * len(x), 3))
    a[0::2, 0], a[0::2, 2] = 1.0, -y
    a[1::2, 1], a[1::2, 2] = 1.0, x
    b = np.empty(2 * len(x))
    b[0::2], b[1::2] = velocity[:, 0], velocity[:, 1]
    return np.linalg.lstsq(a, b, rcond=None)[0]


def poses(series, times):
    if SECTION in series:
        return [section_pose(series[SECTION], t) for t in times]
    if OUTLINE in series:
        return [outline_pose(series[OUTLINE], t) for t in times]
    return None


def scene_bounds(series, times):
    """x and y bounds of every snapshot drawn except the flow's: the frame of a scene without a section."""
    boxes = []
    for s in series.values():
        if s.name == FLOW:
            continue
        for t in times:
            points, _ = read_points(s.at(t)[1])
            if len(points):
                boxes.append([points[:, 0].min(), points[:, 0].max(), points[:, 1].min(), points[:, 1].max()])
    if not boxes:
        raise InputError("no points in any series to frame")
    return [min(b[0] for b in boxes), max(b[1] for b in boxes), min(b[2] for b in boxes), max(b[3] for b in boxes)]


def layout(series, found, times, frame_poses, aspect, focus="section", zoom=1.0):
    """The window's width and height, its centre at each frame and the scene's length scale.

    With a section, the window follows the pivot: its centre is the pivot plus a fixed offset, that
    of the section's middle (`focus` "tank", --focus tank: the tank's) from the pivot at the first
    frame, in the body frame. The section's window holds the chord and the pivot with a quarter
    chord to spare either side; the tank's holds its wall particles with a little to spare. Without
    a section the window is fixed and holds every snapshot drawn. `zoom` (--zoom) divides the size.
    """
    def sized(w, h):  # the smallest window of the picture's aspect that holds w x h
        w, h = max(w, h * aspect) / zoom, max(h, w / aspect) / zoom
        return w, h

    if frame_poses is None:
        b = scene_bounds({TANK: found[TANK]} if focus == "tank" else series, times)
        margin = 0.08 * max(b[1] - b[0], b[3] - b[2])
        w, h = sized(b[1] - b[0] + 2 * margin, b[3] - b[2] + 2 * margin)
        return w, h, [np.array([0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3])])] * len(times), max(b[1] - b[0], b[3] - b[2])
    first = frame_poses[0]
    to_body = rotation(-first.angle) if first.angle is not None else np.identity(2)
    if focus == "tank":
        points = [read_points(found[n].at(times[0])[1])[0][:, :2] for n in (TANK, WALLS) if n in found]
        body = np.concatenate([(to_body @ (p - first.pivot).T).T for p in points])
        low, high = body.min(axis=0), body.max(axis=0)
        margin = 0.1 * (high - low).max()
        middle = 0.5 * (low + high)
        w, h = sized(high[0] - low[0] + 2 * margin, high[1] - low[1] + 2 * margin)
    else:
        middle = to_body @ (first.middle - first.pivot)
        w, h = sized(first.span + (WINDOW_CHORDS - 1.0) * first.chord, 0.0)
    return w, h, [p.pivot + middle for p in frame_poses], first.chord


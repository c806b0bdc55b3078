r"""Renders a whole sloshwing scene, flow, aerofoil, tank, fuel and section, one picture per frame.

Runs under ParaView's pvbatch (Debian's ParaView 5.11), headless under Xvfb:

    xvfb-run -a -s "-noreset -screen 0 1280x1024x24" pvbatch viz/render_scene.py output/isogai_fuel_internal_40
    xvfb-run -a -s "-noreset -screen 0 1280x1024x24" pvbatch viz/render_scene.py output/isogai_fuel_internal_40 \
        --field cp --fuel-color speed --body-frame --frames 50 --mp4
    xvfb-run -a -s "-noreset -screen 0 1280x1024x24" pvbatch viz/render_scene.py output/isogai_fuel_internal_40 \
        --step 300,340 --focus tank --body-frame --out slam   # a pre- and post-slam pair

OUTPUT_DIR is a run's output directory. The script draws whichever of these series it finds there:
aerodynamics_flow.pvd (the Euler grid, coloured by Mach number or Cp and clipped to a window
around the section), aerodynamics_outline.pvd (the aerofoil, black), fuel_tank.pvd (dark grey),
fuel_walls.pvd (small grey points, unless --no-walls), fuel_particles.pvd (coloured by pressure or
speed, with a colour bar and colour map of their own) and structure_section.pvd (the chord line
and the elastic axis, blue; other structure_*.pvd series are drawn the same way). A fuel and
structure run has no flow, an aerodynamics and structure run no fuel; with none of these series
the script stops with exit code 2.

The camera follows the elastic axis (point 2 of structure_section: leading edge, trailing edge,
elastic axis), keeping the section where it was at the first frame relative to it, so the section
plunges in place and pitches about the axis; without structure_section it follows the mean of the
aerofoil outline's points. The window holds the chord and the elastic axis with a quarter chord
to spare either side: 1.5 chords wide for an axis on the chord, 2 for Isogai's a = -2 (the axis
half a chord ahead of the leading edge); --zoom 2 halves it. The flow is clipped to the window;
the colour bars stand on the right of it. --body-frame turns every frame back by the chord line's
angle (leading to trailing edge), about the same point, with a Transform filter per series: the
aerofoil and the tank stay still and the fuel is seen relative to the tank, its speed too (the
particle's velocity less the tank's there, fitted to the wall particles' velocities). --focus tank
centres and sizes the window on the tank instead.

The time label reads "T = 7.50 T_alpha": the time in torsional periods, T_alpha from --period or
the root attribute `reference_period` [s] of OUTPUT_DIR/history.h5; without either it is in
seconds. Frames go to OUTPUT_DIR/scene_frames/scene_00000.png ... (or --out): all output frames,
--frames N spread evenly over them, or those nearest --step K[,K...] or --time T[,T...]. Colour
ranges are fixed over the frames rendered (--field-range LO,HI and --fuel-range LO,HI fix them by
hand; write --field-range=-1.2,0.8 for a negative LO). --mp4 joins the frames with ffmpeg
(one torsional period in 2 s, or real time, --fps to change); without ffmpeg it says so and stops
before rendering anything.
"""
import argparse
import glob
import math
import os
import re
import shutil
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403  (pvbatch's own module)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from render_slosh import particle_spacing, white_view  # noqa: E402
from scene_layout import layout, poses, rotation, tank_motion  # noqa: E402
from scene_series import (FLOW, OUTLINE, PARTICLES, SECTION, TANK, WALLS, InputError,  # noqa: E402
                          find_series, pick_frames, read_points, reference_period, step_of)
import script_cli  # noqa: E402

PROGRAM = "render_scene.py"
BAR_STRIP = 0.16  # share of the picture's width on the right kept for the colour bars


def fail(message):
    script_cli.fail(PROGRAM, message)


def warn(message):
    print(f"{PROGRAM}: {message}", file=sys.stderr)


def number_pair(text):
    try:
        low, high = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not LO,HI")
    if not (math.isfinite(low) and math.isfinite(high) and low < high):
        raise argparse.ArgumentTypeError(f"'{text}': needs finite LO < HI")
    return low, high


def number_list(kind):
    def parse(text):
        try:
            values = [kind(v) for v in text.split(",")]
        except ValueError:
            raise argparse.ArgumentTypeError(f"'{text}' is not a comma-separated list of {kind.__name__} values")
        if not all(math.isfinite(v) for v in values):
            raise argparse.ArgumentTypeError(f"'{text}': values must be finite")
        return values
    return parse


def image_size(text):
    m = re.fullmatch(r"(\d+)[xX](\d+)", text)
    if not m or not (16 <= int(m.group(1)) <= 8192 and 16 <= int(m.group(2)) <= 8192):
        raise argparse.ArgumentTypeError(f"'{text}' is not WIDTHxHEIGHT (16 to 8192 pixels each)")
    return int(m.group(1)), int(m.group(2))


def positive(text):
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a number")
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"'{text}' must be > 0")
    return v


def parse_arguments():
    ap = script_cli.parser(PROGRAM, __doc__)
    ap.add_argument("output_dir", help="a sloshwing run's output directory (with its *.pvd series)")
    ap.add_argument("--field", choices=["mach", "cp"], default="mach", help="flow colouring (default mach)")
    ap.add_argument("--fuel-color", choices=["pressure", "speed"], default="pressure",
                    help="fuel particle colouring (default pressure)")
    ap.add_argument("--zoom", type=positive, default=1.0,
                    help="magnification: divides the window's size (default 1: the section and a quarter chord around)")
    ap.add_argument("--focus", choices=["section", "tank"], default="section",
                    help="what the window is centred on and sized to (default section)")
    ap.add_argument("--body-frame", action="store_true",
                    help="turn every frame back into the section's frame (aerofoil and tank still)")
    ap.add_argument("--no-walls", action="store_true", help="leave the fuel's wall particles out")
    pick = ap.add_mutually_exclusive_group()
    pick.add_argument("--frames", type=int, default=0,
                      help="frames to render, evenly spread over the series (default: all)")
    pick.add_argument("--step", type=number_list(int), metavar="K[,K...]",
                      help="render only the output frame nearest each simulated step K")
    pick.add_argument("--time", type=number_list(float), metavar="T[,T...]",
                      help="render only the output frame nearest each time T [s]")
    ap.add_argument("--period", type=positive, metavar="SECONDS",
                    help="T_alpha for the time label (default: reference_period of history.h5)")
    ap.add_argument("--field-range", type=number_pair, metavar="LO,HI", help="flow colour range")
    ap.add_argument("--fuel-range", type=number_pair, metavar="LO,HI", help="fuel colour range")
    ap.add_argument("--size", type=image_size, default=(1280, 720), metavar="WxH",
                    help="image size in pixels (default 1280x720)")
    ap.add_argument("--out", help="directory for the PNG frames (default OUTPUT_DIR/scene_frames)")
    ap.add_argument("--mp4", action="store_true", help="also join the frames into OUT/scene.mp4 with ffmpeg")
    ap.add_argument("--fps", type=positive,
                    help="MP4 frame rate (default: one T_alpha in 2 s, or real time; 5 to 60 frames/s)")
    args = ap.parse_args()
    if args.frames < 0:
        fail(f"--frames {args.frames}: must be >= 0 (0: all)")
    return args


# --- The pipeline -------------------------------------------------------------------------------------


def value_range(source, association, array, time):
    """Range of `array` over `source`'s output at `time`, None when it is empty or lacks the array."""
    source.UpdatePipeline(time)
    arrays = source.CellData if association == "CELLS" else source.PointData
    if array not in arrays.keys():
        return None
    low, high = arrays[array].GetRange(0)
    return (low, high) if math.isfinite(low) and math.isfinite(high) and low <= high else None


def widen(low, high):
    if not (math.isfinite(low) and math.isfinite(high)):
        return 0.0, 1.0
    if low < high:
        return low, high
    pad = 0.01 * abs(low) or 1.0
    return low - pad, high + pad


def style_lut(array, preset, low, high, title, view, position, length, font_scale):
    lut = GetColorTransferFunction(array)
    lut.ApplyPreset(preset, True)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(low, high)
    bar = GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = title, ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.TitleFontSize, bar.LabelFontSize = max(7, round(18 * font_scale)), max(6, round(15 * font_scale))
    bar.ScalarBarThickness = max(6, round(16 * font_scale))
    bar.HorizontalTitle = 1
    bar.RangeLabelFormat = "%-.4g"
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Vertical"
    bar.Position = position
    bar.ScalarBarLength = length
    return lut, bar


def show_points(source, view, radius, colour=None):
    d = Show(source, view)
    d.SetRepresentationType("Point Gaussian")
    d.ShaderPreset = "Sphere"
    d.GaussianRadius = radius
    if colour is not None:
        d.ColorArrayName = ["POINTS", ""]
        d.AmbientColor = d.DiffuseColor = colour
    return d


def show_lines(source, view, colour, width):
    d = Show(source, view)
    d.SetRepresentationType("Surface")
    d.ColorArrayName = ["POINTS", ""]
    d.AmbientColor = d.DiffuseColor = colour
    d.LineWidth = width
    # Vertex cells as squares: ParaView's sphere impostors vanish behind the flow's surface in a
    # parallel projection (whatever their distance in z), so round points are drawn by show_points.
    d.PointSize = 3.0 * width
    d.RenderPointsAsSpheres = 0
    return d


def main():
    args = parse_arguments()
    width, height = args.size
    # Checked before anything is rendered: leaving pvbatch once a view exists upsets its X teardown.
    ffmpeg = shutil.which("ffmpeg")
    if args.mp4 and ffmpeg is None:
        fail("--mp4 needs ffmpeg, which is not installed: `sudo apt-get install ffmpeg` "
             "(or render the PNG frames alone without --mp4)")
    if not os.path.isdir(args.output_dir):
        fail(f"{args.output_dir}: no such directory")
    found = find_series(args.output_dir, warn)
    structures = sorted(n for n in found if n.startswith("structure_"))
    # Back to front (each layer a little nearer the camera): the fuel over everything else.
    drawn = [n for n in [FLOW] + structures + [WALLS, TANK, OUTLINE, PARTICLES]
             if n in found and not (n == WALLS and args.no_walls)]
    if not drawn:
        fail(f"{args.output_dir}: none of the series {FLOW}, {OUTLINE}, {PARTICLES}, {WALLS}, {TANK}, "
             f"structure_*.pvd is there (was the run made with vtk_every > 0?)")
    series = {n: found[n] for n in drawn}
    times = pick_frames(list(series.values()), steps=args.step, times=args.time, count=args.frames)
    period = reference_period(args.output_dir, args.period, warn)
    frame_poses = poses(series, times)
    if args.focus == "tank" and TANK not in found:
        fail(f"--focus tank: no {TANK}.pvd in {args.output_dir}")
    if args.body_frame and (frame_poses is None or frame_poses[0].angle is None):
        fail(f"--body-frame needs the chord line: {SECTION}.pvd, or {OUTLINE}.pvd with its x_over_c array")
    print(f"{PROGRAM}: {', '.join(drawn)}; {len(times)} frame(s)", flush=True)

    # The window: its size, and at each frame its centre, in the frame's own coordinates.
    aspect = (1.0 - BAR_STRIP) * width / height  # of the window, left of the colour bars
    window_width, window_height, centres, scale = layout(series, found, times, frame_poses, aspect,
                                                                  focus=args.focus, zoom=args.zoom)

    # The readers, each behind a Transform: a turn into the body frame (--body-frame) and a small
    # shift towards the camera that puts the layers in drawing order.
    layer_shift = 1e-3 * scale
    sources, transforms = {}, []
    for layer, name in enumerate(drawn):
        s = series[name]
        s.reader = PVDReader(registrationName=name, FileName=s.path)
        upstream = s.reader
        if name == PARTICLES and args.fuel_color == "speed":
            upstream = speed = Calculator(Input=upstream, ResultArrayName="speed", Function="mag(velocity)")
        t = Transform(Input=upstream)
        t.Transform = "Transform"
        t.TransformAllInputVectors = 1
        transforms.append((t, layer * layer_shift))
        sources[name] = t
        if name.startswith("structure_"):  # its points (the elastic axis, the chord's ends) as dots
            dots = Transform(Input=upstream)
            dots.Transform = "Transform"
            transforms.append((dots, (layer + 0.5) * layer_shift))
            sources[name + "/points"] = dots

    # In the body frame the fuel's speed is that relative to the tank: the particle's velocity less
    # the tank's there (inertial coordinates, ahead of the transform).
    tank_motions = None
    if PARTICLES in series and args.fuel_color == "speed" and args.body_frame:
        tank_motions = [tank_motion(found[WALLS], t) for t in times] if WALLS in found else [None]
        if any(m is None for m in tank_motions):
            print(f"{PROGRAM}: no wall particle velocities to take the tank's motion from: the fuel's speed is "
                  "the inertial one", file=sys.stderr)
            tank_motions = None

    def place(k):
        """Sets every transform (and the relative speed) for frame k; returns the window's centre there."""
        if tank_motions is not None:
            ax, ay, w = (float(v) for v in tank_motions[k])
            speed.Function = (f"mag(velocity - (({ax!r}) - ({w!r})*coordsY)*iHat - (({ay!r}) + ({w!r})*coordsX)*jHat)")
        pose = frame_poses[k] if frame_poses is not None else None
        turn = -pose.angle if (args.body_frame and pose is not None) else 0.0
        shift = pose.pivot - rotation(turn) @ pose.pivot if pose is not None else np.zeros(2)
        for t, z in transforms:
            t.Transform.Rotate = [0.0, 0.0, math.degrees(turn)]
            t.Transform.Translate = [float(shift[0]), float(shift[1]), z]
        return centres[k]

    # Flow: clipped to the window (moved with it at each frame).
    flow_association = None
    if FLOW in series:
        reader = series[FLOW].reader
        reader.UpdatePipeline(times[0])
        if args.field in reader.PointData.keys():
            flow_association = "POINTS"
        elif args.field in reader.CellData.keys():
            flow_association = "CELLS"
        else:
            names = sorted(set(reader.CellData.keys()) | set(reader.PointData.keys()))
            fail(f"{series[FLOW].path}: no array '{args.field}' (has {', '.join(names) or 'none'})")
        clip = Clip(Input=sources[FLOW], ClipType="Box")
        clip.Exact = 1
        clip.Invert = 1  # keep the inside
        clip.ClipType.UseReferenceBounds = 0
        clip.ClipType.Length = [window_width, window_height, 1.0]
        sources[FLOW] = clip

    def place_window(k):
        c = place(k)
        if FLOW in series:
            sources[FLOW].ClipType.Position = [c[0] - 0.5 * window_width, c[1] - 0.5 * window_height, -0.5]
        return c

    # One pass over the frames: colour ranges fixed over them, and the particle spacing.
    fuel_array = "speed" if args.fuel_color == "speed" else "pressure"
    field_range, fuel_range = [math.inf, -math.inf], [math.inf, -math.inf]
    for k, t in enumerate(times):
        place_window(k)
        for name, association, array, bounds, given in [
                (FLOW, flow_association, args.field, field_range, args.field_range),
                (PARTICLES, "POINTS", fuel_array, fuel_range, args.fuel_range)]:
            if name in series and given is None:
                r = value_range(sources[name], association, array, t)
                if r is not None:
                    bounds[0], bounds[1] = min(bounds[0], r[0]), max(bounds[1], r[1])
    field_range = args.field_range or widen(*field_range)
    fuel_range = args.fuel_range or widen(*fuel_range)
    spacing = None
    for name in (PARTICLES, WALLS):
        if name in series and spacing is None:
            points, _ = read_points(series[name].at(times[0])[1])
            if len(points) >= 2:
                spacing = particle_spacing(points)
    spacing = spacing or 0.005 * window_width

    view = white_view(width, height)

    # The colour bars, one above the other in the strip right of the window when there are two.
    both = FLOW in series and PARTICLES in series
    bar_x, bar_length = 1.0 - BAR_STRIP + 0.045, 0.38 if both else 0.7
    font_scale = min(width / 1280, height / 720)  # the fonts' pixel sizes suit 1280 x 720
    if FLOW in series:
        d = Show(sources[FLOW], view)
        d.SetRepresentationType("Surface")
        ColorBy(d, (flow_association, args.field))
        title = "Mach" if args.field == "mach" else "Cp"
        style_lut(args.field, "Turbo" if args.field == "mach" else "Cool to Warm", *field_range, title, view,
                  [bar_x, 0.55 if both else 0.15], bar_length, font_scale)
        d.SetScalarBarVisibility(view, True)
    pixel = window_height / height  # particles are drawn at least a pixel or two across
    if WALLS in series:
        show_points(sources[WALLS], view, max(0.3 * spacing, 0.8 * pixel), [0.62, 0.62, 0.62])
    if PARTICLES in series:
        d = show_points(sources[PARTICLES], view, max(0.5 * spacing, 1.6 * pixel))
        ColorBy(d, ("POINTS", fuel_array))
        title = ("fuel speed [m/s]\nin the tank" if tank_motions is not None else "fuel speed [m/s]") \
            if args.fuel_color == "speed" else "fuel pressure [Pa]"
        style_lut(fuel_array, "Plasma (matplotlib)" if args.fuel_color == "speed" else "Viridis (matplotlib)",
                  *fuel_range, title, view, [bar_x, 0.08 if both else 0.15], bar_length, font_scale)
        d.SetScalarBarVisibility(view, True)
    if TANK in series:
        show_lines(sources[TANK], view, [0.3, 0.3, 0.3], 2.5)
    if OUTLINE in series:
        show_lines(sources[OUTLINE], view, [0, 0, 0], 3.0)
    for name in structures:
        show_lines(sources[name], view, [0.1, 0.3, 0.8], 2.5)
        show_points(sources[name + "/points"], view, 0.012 * scale, [0.1, 0.3, 0.8])

    # White over the strip right of the window, in front of every layer (under the colour bars):
    # what reaches out of the window (particles, outlines) stays out of the bars' way.
    mask = Plane()
    mask_display = Show(mask, view)
    mask_display.ColorArrayName = ["POINTS", ""]
    mask_display.AmbientColor = mask_display.DiffuseColor = [1, 1, 1]
    mask_display.Ambient, mask_display.Diffuse = 1.0, 0.0

    label = Text(Text="")
    label_display = Show(label, view)
    label_display.Color = [0, 0, 0]
    label_display.FontSize = max(8, round(26 * font_scale))
    label_display.WindowLocation = "Upper Left Corner"
    label_display.BackgroundColor = [1, 1, 1, 0.8]  # drawn only with a border, white too
    label_display.ShowBorder, label_display.BorderColor = "Always", [1, 1, 1]

    # Parallel projection on the x-y plane: the window fills the picture's height and its left part.
    view.CameraParallelProjection = 1
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 0.5 * window_height
    half_view_width = 0.5 * window_height * width / height

    out_dir = args.out or os.path.join(args.output_dir, "scene_frames")
    os.makedirs(out_dir, exist_ok=True)
    for old in glob.glob(os.path.join(out_dir, "scene_*.png")):
        os.remove(old)
    for k, t in enumerate(times):
        c = place_window(k)
        x = c[0] - 0.5 * window_width + half_view_width  # the window at the left edge
        z = (len(transforms) + 1) * layer_shift
        x0, x1 = c[0] + 0.5 * window_width, c[0] + 2 * half_view_width
        y0, y1 = c[1] - window_height, c[1] + window_height
        mask.Origin, mask.Point1, mask.Point2 = [x0, y0, z], [x1, y0, z], [x0, y1, z]
        view.CameraFocalPoint = [x, c[1], 0.0]
        view.CameraPosition = [x, c[1], 100.0 * scale]
        label.Text = f"T = {t / period:.2f} T_alpha" if period else f"t = {t:.4f} s"
        view.ViewTime = t
        path = os.path.join(out_dir, f"scene_{k:05d}.png")
        SaveScreenshot(path, view, ImageResolution=[width, height])
        step = step_of(list(series.values()), t)
        print(f"{path}  t = {t:.6g} s" + (f", step {step}" if step is not None else "") + f": {label.Text}", flush=True)
    if FLOW in series:
        print(f"{PROGRAM}: {args.field} colours span [{field_range[0]:.4g}, {field_range[1]:.4g}]")
    if PARTICLES in series:
        print(f"{PROGRAM}: fuel {fuel_array} colours span [{fuel_range[0]:.4g}, {fuel_range[1]:.4g}]")

    if args.mp4:
        fps = args.fps
        if not fps:
            interval = (times[-1] - times[0]) / (len(times) - 1) if len(times) > 1 else 0.0
            playback = 2.0 / period if period else 1.0  # seconds of film per simulated second
            fps = min(60.0, max(5.0, 1.0 / (interval * playback) if interval > 0 else 25.0))
        script_cli.join_frames(ffmpeg, os.path.join(out_dir, "scene_%05d.png"), os.path.join(out_dir, "scene.mp4"), fps)


if __name__ == "__main__":
    try:
        main()
    except InputError as e:  # raised before any view exists (see main), so fail() may leave at once
        fail(str(e))

"""Renders the fuel particles of a sloshwing run to PNG frames, and to MP4 when ffmpeg is installed.

Runs under ParaView's pvbatch (Debian's ParaView 5.11), headless under Xvfb:

    xvfb-run -a -s "-noreset -screen 0 1280x1024x24" pvbatch viz/render_slosh.py output/slosh_box
    xvfb-run -a -s "-noreset -screen 0 1280x1024x24" pvbatch viz/render_slosh.py output/slosh_box \
        --color speed --frames 50 --out frames --mp4

OUTPUT_DIR is a run's output directory: the script reads the VTK series the fuel_sph plugin writes
there (`<role>_<series>.pvd`): fuel_particles.pvd (the fluid, coloured by pressure or speed),
fuel_walls.pvd (the wall particles, grey) and fuel_tank.pvd (the outline and baffles, black),
plus any structure_*.pvd (e.g. hinged_box's arm from the hinge to the dry CG). Frames go to
OUTPUT_DIR/frames/frame_00000.png ... (or --out), with a colour bar and the time. The colour
range is fixed over the frames rendered, so colours compare between frames. --mp4 joins the
frames with ffmpeg at real-time speed (--fps to change it); without ffmpeg it says so and stops
before rendering anything.
"""
import argparse
import glob
import math
import os
import shutil
import sys

from paraview.simple import *  # noqa: F401,F403  (pvbatch's own module)
from paraview import servermanager
from vtk.numpy_interface import dataset_adapter as dsa
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import script_cli  # noqa: E402


def parse_arguments():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("output_dir", help="a sloshwing run's output directory (with fuel_particles.pvd)")
    ap.add_argument("--color", choices=["pressure", "speed"], default="pressure", help="particle colouring")
    ap.add_argument("--frames", type=int, default=0, help="frames to render, evenly spread over the series (default: all)")
    ap.add_argument("--out", help="directory for the PNG frames (default OUTPUT_DIR/frames)")
    ap.add_argument("--mp4", action="store_true", help="also join the frames into OUT/slosh.mp4 with ffmpeg")
    ap.add_argument("--fps", type=float, default=0, help="MP4 frame rate (default: real time, 5 to 60 frames/s)")
    ap.add_argument("--size", default="1280x720", help="image size WIDTHxHEIGHT in pixels")
    return ap.parse_args()


def series(output_dir, name):
    path = os.path.join(output_dir, name + ".pvd")
    return PVDReader(FileName=path) if os.path.exists(path) else None


def frame_times(reader, count):
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    if count <= 0 or count >= len(times):
        return times
    # Evenly spread, always including the first and the last snapshot.
    picks = sorted({round(k * (len(times) - 1) / (count - 1)) for k in range(count)}) if count > 1 else [0]
    return [times[k] for k in picks]


def fetch(source, time):
    source.UpdatePipeline(time)
    return dsa.WrapDataObject(servermanager.Fetch(source))


def particle_spacing(points):
    """Median nearest-neighbour distance of (a sample of) the particles: the lattice spacing dx."""
    xy = np.asarray(points)[:, :2]
    if len(xy) < 2:
        return 0.01
    sample = xy[:: max(1, len(xy) // 200)]
    d = np.sqrt(((sample[:, None, :] - xy[None, :, :]) ** 2).sum(axis=2))
    d[d == 0] = np.inf
    return float(np.median(d.min(axis=1)))


def union_bounds(boxes):
    return [min(b[0] for b in boxes), max(b[1] for b in boxes), min(b[2] for b in boxes), max(b[3] for b in boxes)]


def point_bounds(points):
    p = np.asarray(points)
    return [p[:, 0].min(), p[:, 0].max(), p[:, 1].min(), p[:, 1].max()]


def show_particles(source, view, radius):
    display = Show(source, view)
    display.SetRepresentationType("Point Gaussian")
    display.ShaderPreset = "Sphere"
    display.GaussianRadius = radius
    return display


def white_view(width, height):
    """A render view of the given size on a plain white background, without orientation axes."""
    view = CreateView("RenderView")
    view.ViewSize = [width, height]
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0
    # ParaView 5.10+ draws a colour palette background unless told to use the view's own.
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    return view


def main():
    args = parse_arguments()
    width, height = (int(v) for v in args.size.lower().split("x"))
    # Checked before anything is rendered: leaving pvbatch once a view exists upsets its X teardown.
    ffmpeg = shutil.which("ffmpeg")
    if args.mp4 and ffmpeg is None:
        sys.exit("render_slosh.py: --mp4 needs ffmpeg, which is not installed: `sudo apt-get install ffmpeg` "
                 "(or render the PNG frames alone without --mp4)")
    particles = series(args.output_dir, "fuel_particles")
    if particles is None:
        sys.exit(f"{args.output_dir}: no fuel_particles.pvd (was the run made with a fuel_sph plugin and vtk_every > 0?)")
    walls = series(args.output_dir, "fuel_walls")
    tank = series(args.output_dir, "fuel_tank")
    structures = [PVDReader(FileName=p) for p in sorted(glob.glob(os.path.join(args.output_dir, "structure_*.pvd")))]
    times = frame_times(particles, args.frames)

    # The coloured quantity: pressure as written, or the magnitude of the velocity.
    if args.color == "speed":
        coloured = Calculator(Input=particles, ResultArrayName="speed", Function="mag(velocity)")
        array, title = "speed", "speed [m/s]"
    else:
        coloured, array, title = particles, "pressure", "pressure [Pa]"

    # One pass over the frames for a fixed colour range and a camera that holds every frame.
    low, high, boxes, spacing = math.inf, -math.inf, [], None
    for t in times:
        data = fetch(coloured, t)
        values = np.asarray(data.PointData[array])
        if values.size:
            low, high = min(low, float(values.min())), max(high, float(values.max()))
        outline = fetch(walls, t) if walls is not None else data
        boxes.append(point_bounds(outline.Points if outline.GetNumberOfPoints() else data.Points))
        if spacing is None:
            spacing = particle_spacing(data.Points)
    if not low < high:
        low, high = (low - 1, low + 1) if math.isfinite(low) else (0.0, 1.0)

    view = white_view(width, height)

    fluid = show_particles(coloured, view, 0.5 * spacing)
    ColorBy(fluid, ("POINTS", array))
    lut = GetColorTransferFunction(array)
    lut.ApplyPreset("Jet" if args.color == "speed" else "Cool to Warm", True)
    lut.RescaleTransferFunction(low, high)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = title, ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Vertical"
    bar.Position = [0.90, 0.15]
    bar.ScalarBarLength = 0.7
    fluid.SetScalarBarVisibility(view, True)

    if walls is not None:
        wall_display = show_particles(walls, view, 0.35 * spacing)
        wall_display.ColorArrayName = ["POINTS", ""]
        wall_display.AmbientColor = wall_display.DiffuseColor = [0.8, 0.8, 0.8]
    for source, colour, line_width in [(tank, [0, 0, 0], 3.0)] + [(s, [0.1, 0.3, 0.8], 4.0) for s in structures]:
        if source is None:
            continue
        d = Show(source, view)
        d.SetRepresentationType("Surface")
        d.ColorArrayName = ["POINTS", ""]
        d.AmbientColor = d.DiffuseColor = colour
        d.LineWidth = line_width
        d.PointSize = 10.0
        d.RenderPointsAsSpheres = 1

    label = Text(Text="")
    label_display = Show(label, view)
    label_display.Color = [0, 0, 0]
    label_display.FontSize = 28
    label_display.WindowLocation = "Upper Left Corner"

    # Parallel projection on the x-y plane, framing every frame's walls with a margin.
    b = union_bounds(boxes)
    margin = 0.08 * max(b[1] - b[0], b[3] - b[2])
    cx, cy = 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3])
    half_height = 0.5 * (b[3] - b[2]) + margin
    half_width = (0.5 * (b[1] - b[0]) + margin) * 1.2  # room for the colour bar on the right
    view.CameraPosition = [cx + 0.05 * half_width, cy, 10.0]
    view.CameraFocalPoint = [cx + 0.05 * half_width, cy, 0.0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = max(half_height, half_width * height / width)

    out_dir = args.out or os.path.join(args.output_dir, "frames")
    os.makedirs(out_dir, exist_ok=True)
    for old in glob.glob(os.path.join(out_dir, "frame_*.png")):
        os.remove(old)
    for k, t in enumerate(times):
        label.Text = f"t = {t:.3f} s"
        view.ViewTime = t
        path = os.path.join(out_dir, f"frame_{k:05d}.png")
        SaveScreenshot(path, view, ImageResolution=[width, height])
        print(path, flush=True)

    if args.mp4:
        fps = args.fps
        if fps <= 0:
            step = (times[-1] - times[0]) / (len(times) - 1) if len(times) > 1 else 0.04
            fps = min(60.0, max(5.0, 1.0 / step if step > 0 else 25.0))
        script_cli.join_frames(ffmpeg, os.path.join(out_dir, "frame_%05d.png"), os.path.join(out_dir, "slosh.mp4"), fps)


if __name__ == "__main__":
    main()

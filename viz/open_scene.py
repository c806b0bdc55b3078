"""Writes OUTPUT_DIR/open_in_paraview.py, which opens every VTK series of a sloshwing run in ParaView.

Needs only the standard library:

    /usr/bin/python3 viz/open_scene.py output/isogai_fuel_internal_40
    paraview --script=output/isogai_fuel_internal_40/open_in_paraview.py

The written script loads every *.pvd series of the directory it lies in (or, moved elsewhere, of
the directory it was written for) and shows them in one view: the Euler flow coloured by Mach
number, the fuel particles by pressure (each with a colour bar), the wall particles as small grey
points, the aerofoil outline, the tank and the structure's chord line in black; any other series
in ParaView's default way. The view looks at the section (not at the 20-chord grid) in 2-D mode,
and the animation runs over the series' time steps. It also runs in pvbatch, loading and
rendering once (headless under Xvfb):

    xvfb-run -a -s "-noreset -screen 0 1280x1024x24" pvbatch output/isogai_fuel_internal_40/open_in_paraview.py

Prints the path it wrote. Exit code 2 for a directory without *.pvd series.
"""
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import script_cli  # noqa: E402

PROGRAM = "open_scene.py"
SCRIPT_NAME = "open_in_paraview.py"

TEMPLATE = '''\
"""Opens every VTK series (*.pvd) of the sloshwing run in {run_dir!s} in ParaView.

Written by viz/open_scene.py. In the GUI, or headless (loads and renders once):

    paraview --script={script!s}
    xvfb-run -a -s "-noreset -screen 0 1280x1024x24" pvbatch {script!s}

The series are those of the directory this script lies in (or, moved, of the directory it was
written for): the flow coloured by Mach number, the fuel particles by pressure, wall particles
grey, outlines black, any other series in ParaView's default way.
"""
import glob
import os

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

RUN_DIR = {run_dir!r}
_here = os.path.dirname(os.path.abspath(globals()["__file__"])) if "__file__" in globals() else None
if _here and glob.glob(os.path.join(_here, "*.pvd")):
    RUN_DIR = _here


def particle_spacing(source):
    """Median nearest-neighbour distance of a sample of the first snapshot's points."""
    times = source.TimestepValues
    source.UpdatePipeline(times[0] if times else 0.0)
    data = servermanager.Fetch(source)
    n = data.GetNumberOfPoints() if data is not None else 0
    if n < 2:
        return None
    xy = np.array([data.GetPoint(i)[:2] for i in range(n)])
    sample = xy[:: max(1, n // 200)]
    d = np.sqrt(((sample[:, None, :] - xy[None, :, :]) ** 2).sum(axis=2))
    d[d == 0] = np.inf
    return float(np.median(d.min(axis=1)))


def colour_by(display, source, array, preset, title, view):
    association = "POINTS" if array in source.PointData.keys() else "CELLS"
    if array not in (source.PointData.keys() if association == "POINTS" else source.CellData.keys()):
        return
    ColorBy(display, (association, array))
    display.RescaleTransferFunctionToDataRange(True, False)
    lut = GetColorTransferFunction(array)
    lut.ApplyPreset(preset, True)
    bar = GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = title, ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]  # on the white background
    bar.WindowLocation = "Upper Right Corner" if array == "mach" else "Lower Right Corner"
    display.SetScalarBarVisibility(view, True)


def solid(display, colour, representation="Surface"):
    display.SetRepresentationType(representation)
    display.ColorArrayName = ["POINTS", ""]  # (ColorBy(display, None) fails in ParaView 5.11)
    display.AmbientColor = display.DiffuseColor = colour


def show_series(path, view):
    name = os.path.splitext(os.path.basename(path))[0]
    reader = PVDReader(registrationName=name, FileName=path)
    times = reader.TimestepValues
    reader.UpdatePipeline(times[0] if times else 0.0)
    display = Show(reader, view)
    if name.endswith("_flow"):
        colour_by(display, reader, "mach", "Turbo", "Mach", view)
    elif name.endswith("_particles") or name.endswith("_walls"):
        spacing = particle_spacing(reader)
        display.SetRepresentationType("Point Gaussian")
        display.ShaderPreset = "Sphere"
        if name.endswith("_particles"):
            display.GaussianRadius = 0.5 * spacing if spacing else 0.005
            colour_by(display, reader, "pressure", "Viridis (matplotlib)", "fuel pressure [Pa]", view)
        else:
            display.GaussianRadius = 0.3 * spacing if spacing else 0.003
            solid(display, [0.62, 0.62, 0.62], "Point Gaussian")
    elif name.endswith("_outline") or name.endswith("_tank") or name.startswith("structure_"):
        solid(display, [0.0, 0.0, 0.0])
        display.LineWidth = 2.5
        display.PointSize = 8.0
        display.RenderPointsAsSpheres = 1
    return name, reader


view = GetActiveViewOrCreate("RenderView")
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0
loaded = [show_series(path, view) for path in sorted(glob.glob(os.path.join(RUN_DIR, "*.pvd")))]

# Look at the section, not at the whole grid: the bounds of everything but the flow (all of it
# when there is only the flow), with a margin. After a first render, which resets the camera.
Render(view)
boxes = [r.GetDataInformation().GetBounds() for n, r in loaded if not n.endswith("_flow")]
boxes = [b for b in boxes if b[0] <= b[1]] or [r.GetDataInformation().GetBounds() for n, r in loaded]
if boxes:
    x0, x1 = min(b[0] for b in boxes), max(b[1] for b in boxes)
    y0, y1 = min(b[2] for b in boxes), max(b[3] for b in boxes)
    margin = 0.25 * max(x1 - x0, y1 - y0, 1e-6)
    view.InteractionMode = "2D"
    view.CameraParallelProjection = 1
    view.CameraViewUp = [0, 1, 0]
    view.CameraFocalPoint = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0]
    view.CameraPosition = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 10.0 * max(x1 - x0, y1 - y0, 1e-6)]
    view.CameraParallelScale = 0.5 * max(y1 - y0, (x1 - x0) * 9.0 / 16.0) + margin
GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
Render(view)
print("open_in_paraview.py: loaded " + str(len(loaded)) + " series from " + RUN_DIR + ": "
      + ", ".join(n for n, _ in loaded))
'''


def fail(message):
    script_cli.fail(PROGRAM, message)


def main():
    ap = script_cli.parser(PROGRAM, __doc__)
    ap.add_argument("output_dir", help="a sloshwing run's output directory (with its *.pvd series)")
    ap.add_argument("-o", "--output", help=f"the script to write (default OUTPUT_DIR/{SCRIPT_NAME})")
    args = ap.parse_args()
    run_dir = os.path.abspath(args.output_dir)
    if not os.path.isdir(run_dir):
        fail(f"{args.output_dir}: no such directory")
    series = sorted(glob.glob(os.path.join(run_dir, "*.pvd")))
    if not series:
        fail(f"{args.output_dir}: no *.pvd series (was the run made with vtk_every > 0?)")
    script = os.path.abspath(args.output or os.path.join(run_dir, SCRIPT_NAME))
    try:
        with open(script, "w") as f:
            f.write(TEMPLATE.format(run_dir=run_dir, script=script))
    except OSError as e:
        fail(f"cannot write {script}: {e.strerror}")
    print(script)
    print(f"{PROGRAM}: {len(series)} series: {', '.join(os.path.basename(s) for s in series)}", file=sys.stderr)


if __name__ == "__main__":
    main()

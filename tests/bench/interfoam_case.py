"""Martin & Moyce's dam break as an OpenFOAM interFoam case, for dam_break_race.py: finds
interFoam and the damBreak tutorial, builds the case from the tutorial, runs blockMesh, setFields
and interFoam, and reads the surge front from the floor sample.

The tutorial's physical properties, schemes and solver settings are used unchanged, so that the
comparison is with interFoam as its users set it up; only what Martin & Moyce's problem needs is
written here: the closed box, the column, the end time, the pressure reference a closed box
needs, and the sampling of the floor row the front is read from.
"""
import math
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np

from dam_break_geometry import A, TANK_HEIGHT, TANK_LENGTH, T_END, TSCALE

# Where Debian (and OpenFOAM's own installs) keep the tutorial the interFoam case starts from.
TUTORIAL = os.path.join("multiphase", "interFoam", "laminar", "damBreak", "damBreak")
TUTORIAL_ROOTS = ["/usr/share/doc/openfoam-examples/examples"]
DEBIAN_OPENFOAM = "/usr/share/openfoam"


def openfoam_environment():
    """The environment OpenFOAM's tools need: Debian's v1912 dies with "Could not find mandatory
    etc entry 'controlDict'" unless WM_PROJECT_DIR names its installation, which a sourced
    OpenFOAM environment sets itself."""
    env = dict(os.environ)
    if "WM_PROJECT_DIR" not in env and os.path.isdir(DEBIAN_OPENFOAM):
        env["WM_PROJECT_DIR"] = DEBIAN_OPENFOAM
    return env


def find_tutorial(env):
    """The damBreak tutorial's directory, or None."""
    roots = TUTORIAL_ROOTS[:]
    if "WM_PROJECT_DIR" in env:
        roots.append(os.path.join(env["WM_PROJECT_DIR"], "tutorials"))
    for root in roots:
        path = os.path.join(root, TUTORIAL)
        if os.path.isfile(os.path.join(path, "system", "controlDict")):
            return path
    return None


def openfoam_geometry(n):
    """The mesh at n cells across a: uniform square cells whose faces line up with x = a and
    y = 2a, so that setFields fills exactly n x 2n cells and the column is the same as the SPH
    one; the tank is rounded up to whole cells in height."""
    dx = A / n
    nx = int(round(TANK_LENGTH * n))
    ny = int(math.ceil(TANK_HEIGHT * n - 1e-9))
    return {"dx": dx, "nx": nx, "ny": ny, "length": nx * dx, "height": ny * dx,
            "end_time": T_END / TSCALE}


def foam_number(value):
    """A number as the case files write it."""
    return "%.12g" % value


def foam_file(cls, obj, body):
    """An OpenFOAM dictionary file: its FoamFile header and body."""
    return ("FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
            f"    class       {cls};\n    object      {obj};\n}}\n\n{body}")


def block_mesh_dict(geo):
    """One block, the closed box: the tutorial's obstacle is not in Martin & Moyce's tank, and its
    open top would let the air escape where the SPH tank has a lid (which the surge never
    reaches before T = 3.4)."""
    L, H, dz = foam_number(geo["length"]), foam_number(geo["height"]), foam_number(geo["dx"])
    return foam_file("dictionary", "blockMeshDict", f"""scale   1;

vertices
(
    (0 0 0) ({L} 0 0) ({L} {H} 0) (0 {H} 0)
    (0 0 {dz}) ({L} 0 {dz}) ({L} {H} {dz}) (0 {H} {dz})
);

blocks
(
    hex (0 1 2 3 4 5 6 7) ({geo["nx"]} {geo["ny"]} 1) simpleGrading (1 1 1)
);

boundary
(
    walls
    {{
        type wall;
        faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2));
    }}
    frontAndBack
    {{
        type empty;
        faces ((0 3 2 1) (4 5 6 7));
    }}
);
""")


def set_fields_dict():
    """The column a wide and 2a high at the left wall."""
    return foam_file("dictionary", "setFieldsDict", f"""defaultFieldValues
(
    volScalarFieldValue alpha.water 0
);

regions
(
    boxToCell
    {{
        box (-1 -1 -1) ({foam_number(A)} {foam_number(2 * A)} 1);
        fieldValues (volScalarFieldValue alpha.water 1);
    }}
);
""")


def sampling_dict(geo):
    """The water fraction at every cell centre of the bottom row, exact cell values, every time
    step: the front is read from it as the SPH front is read from the particles."""
    half = foam_number(geo["dx"] / 2)
    return foam_file("dictionary", "sampling", f"""functions
{{
    floorLine
    {{
        type    sets;
        libs    (sampling);
        writeControl  timeStep;
        writeInterval 1;
        setFormat           raw;
        interpolationScheme cell;
        fields ( alpha.water );
        sets
        (
            floor
            {{
                type    uniform;
                axis    x;
                start   ({half} {half} {half});
                end     ({foam_number(geo["length"] - geo["dx"] / 2)} {half} {half});
                nPoints {geo["nx"]};
            }}
        );
    }}
}}
""")


def initial_field(cls, obj, dimensions, internal, wall):
    """An initial field on the two patches of the closed box."""
    return foam_file(cls, obj, f"""dimensions      {dimensions};

internalField   uniform {internal};

boundaryField
{{
    walls
    {{
{wall}
    }}
    frontAndBack
    {{
        type            empty;
    }}
}}
""")


def initial_fields():
    """U, p_rgh and alpha.water as the tutorial's walls have them (no slip, fixed flux pressure,
    zero gradient), on every wall now that there is no atmosphere."""
    return {
        "U": initial_field("volVectorField", "U", "[0 1 -1 0 0 0 0]", "(0 0 0)",
                           "        type            noSlip;"),
        "p_rgh": initial_field("volScalarField", "p_rgh", "[1 -1 -2 0 0 0 0]", "0",
                               "        type            fixedFluxPressure;\n"
                               "        value           uniform 0;"),
        "alpha.water": initial_field("volScalarField", "alpha.water", "[0 0 0 0 0 0 0]", "0",
                                     "        type            zeroGradient;"),
    }


def set_entry(text, key, value):
    """The dictionary text with the one top-level entry `key` set to `value`; a tutorial that no
    longer has the entry stops the script rather than run another case than intended."""
    new, count = re.subn(rf"^(\s*{re.escape(key)}\s+)[^;\n]*;", rf"\g<1>{value};", text,
                         count=1, flags=re.M)
    if count != 1:
        raise SystemExit(f"interFoam: the tutorial's controlDict has no `{key}` entry")
    return new


def control_dict(text, geo):
    """The tutorial's controlDict, with its own time control (adjustable step, Courant 1): it ends
    at T = 3.4, starts from a step small enough for the first Courant adjustment, writes fields
    only four times, names times with enough digits that per-step sample directories cannot
    collide, and must find the sampling (#include, where the tutorial tolerates its absence)."""
    text = set_entry(text, "endTime", foam_number(geo["end_time"]))
    text = set_entry(text, "deltaT", "1e-05")
    text = set_entry(text, "writeInterval", foam_number(geo["end_time"] / 4))
    text = set_entry(text, "timePrecision", "8")
    text, count = re.subn(r"#sinclude(\s+)\"sampling\"", r'#include\1"sampling"', text)
    if count == 0 and '#include   "sampling"' not in text:
        text += '\n#include   "sampling"\n'
    return text


def fv_solution(text, geo):
    """The tutorial's fvSolution with a pressure reference, which a closed box needs ("Unable to
    set reference cell for field p"): the top right corner, in the air throughout."""
    half = geo["dx"] / 2
    point = " ".join(foam_number(v) for v in (geo["length"] - half, geo["height"] - half, half))
    new, count = re.subn(r"(PIMPLE\s*\{[^}]*?)(\n\})",
                         rf"\1\n    pRefPoint           ({point});\n    pRefValue           0;\2",
                         text, count=1)
    if count != 1:
        raise SystemExit("interFoam: the tutorial's fvSolution has no PIMPLE dictionary")
    return new


def read(path):
    with open(path) as f:
        return f.read()


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def build_interfoam_case(tutorial, case, n):
    """The interFoam case at n cells across a in `case`: the tutorial's constant/ and fvSchemes
    as they are, its controlDict and fvSolution adapted, the rest written for the closed box."""
    geo = openfoam_geometry(n)
    shutil.rmtree(case, ignore_errors=True)
    for name in ("g", "transportProperties", "turbulenceProperties"):
        write(os.path.join(case, "constant", name), read(os.path.join(tutorial, "constant", name)))
    write(os.path.join(case, "system", "fvSchemes"), read(os.path.join(tutorial, "system", "fvSchemes")))
    write(os.path.join(case, "system", "fvSolution"),
          fv_solution(read(os.path.join(tutorial, "system", "fvSolution")), geo))
    write(os.path.join(case, "system", "controlDict"),
          control_dict(read(os.path.join(tutorial, "system", "controlDict")), geo))
    write(os.path.join(case, "system", "blockMeshDict"), block_mesh_dict(geo))
    write(os.path.join(case, "system", "setFieldsDict"), set_fields_dict())
    write(os.path.join(case, "system", "sampling"), sampling_dict(geo))
    for name, text in initial_fields().items():
        write(os.path.join(case, "0", name), text)
    return geo


def front_from_line(x, alpha):
    """The front on one floor sample: the first crossing of alpha = 0.5 walking right from the
    left wall, placed between the two cell centres that bracket it. Only the wet run attached to
    the column counts, so that drops thrown ahead are not taken for the front."""
    if alpha[0] <= 0.5:
        return 0.0
    dry = np.nonzero(alpha <= 0.5)[0]
    if len(dry) == 0:
        return float(x[-1])
    i = dry[0]
    a0, a1 = alpha[i - 1], alpha[i]
    return float(x[i - 1] + (a0 - 0.5) / (a0 - a1) * (x[i] - x[i - 1]))


def interfoam_front(case):
    """(t, x) of the front from every time step's floor sample, starting from the column's edge
    at t = 0. The sample directories are named by time in OpenFOAM's general format (1e-05, ...),
    so they are sorted by value."""
    root = os.path.join(case, "postProcessing", "floorLine")
    samples = [(0.0, A)]
    for name in os.listdir(root):
        try:
            t = float(name)
        except ValueError:
            continue
        path = os.path.join(root, name, "floor_alpha.water.xy")
        if t == 0.0 or not os.path.exists(path):
            continue
        data = np.loadtxt(path, ndmin=2)
        if data.shape[0] >= 2:
            samples.append((t, front_from_line(data[:, 0], data[:, 1])))
    samples.sort()
    return np.array([s[0] for s in samples]), np.array([s[1] for s in samples])


def run_foam_tool(tool, case, env, timeout=None):
    """Runs one OpenFOAM tool serially in `case`, its log in log.<tool>; returns its exit code
    (124 past the timeout, as timeout(1) reports it). PWD names the case, or OpenFOAM warns that
    it is not the working directory."""
    env = dict(env, PWD=case)
    with open(os.path.join(case, f"log.{tool}"), "w") as log:
        try:
            return subprocess.run([tool], cwd=case, env=env, stdout=log, stderr=subprocess.STDOUT,
                                  timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            return 124


def run_interfoam(tutorial, n, work, env, timeout):
    """Builds and runs the interFoam case at n cells across a; returns (wall s, front (t, x) or
    None, note). The wall time covers meshing, setting the column and solving, as the SPH run's
    covers placing its particles and running; the front is read after it, as the SPH one is."""
    case = os.path.join(work, f"interfoam_{n}")
    build_interfoam_case(tutorial, case, n)
    start = time.monotonic()
    for tool, limit in (("blockMesh", None), ("setFields", None), ("interFoam", timeout)):
        rc = run_foam_tool(tool, case, env, limit)
        if rc != 0:
            wall = time.monotonic() - start
            note = f"timed out after {timeout:.0f} s" if rc == 124 else f"{tool} exit {rc}"
            sys.stderr.write(f"interFoam {n}: {note}; see {os.path.join(case, 'log.' + tool)}\n")
            return wall, None, note
    wall = time.monotonic() - start
    return wall, interfoam_front(case), ""


def interfoam_setup():
    """(tutorial, environment) when interFoam can run here, else (None, the reason and the fix)."""
    env = openfoam_environment()
    if shutil.which("interFoam", path=env.get("PATH")) is None:
        return None, ("interFoam not found: sloshwing's figures only. For the comparison install "
                      "OpenFOAM (Debian 12: `apt-get install openfoam`, which brings the "
                      "openfoam-examples tutorials).")
    tutorial = find_tutorial(env)
    if tutorial is None:
        return None, ("interFoam found but not its damBreak tutorial: sloshwing's figures only. "
                      "Install it with `apt-get install openfoam-examples`.")
    return (tutorial, env), ""

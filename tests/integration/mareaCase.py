"""Helpers for marea's integration tests: copy a case, run an application, read results.

The tests run with a Python that has Debian's python3-vtk9, python3-h5py and numpy
(/usr/bin/python3 here; the pyenv shim on PATH does not see them)."""
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

try:
    import h5py
    import numpy as np
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError as error:  # say what to install instead of a traceback
    sys.exit(f"integration tests need python3-vtk9, python3-h5py and python3-numpy: {error}\n"
             "run etc/install-dependencies")

SOURCE_DIR = os.environ["MAREA_SOURCE_DIR"]
BIN_DIR = os.environ["MAREA_BIN"]
WORK_DIR = os.environ.get("MAREA_TEST_WORK", os.path.join(os.getcwd(), "cases"))


def prepare(source, name):
    """A fresh copy of a case (tutorial or test case) under the test work folder."""
    src = os.path.join(SOURCE_DIR, source)
    dst = os.path.join(WORK_DIR, name)
    shutil.rmtree(dst, ignore_errors=True)
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("log.*", "[1-9]*", "0.*", "*.pvd",
                                                            "particles.h5", "particles.vtp",
                                                            "postProcessing", "initialState"))
    return dst


def run(app, case, *args, expect=0):
    """Runs a marea application in a case; checks the exit status; returns the output."""
    result = subprocess.run([os.path.join(BIN_DIR, app), "-case", case, *args],
                            capture_output=True, text=True, timeout=1200)
    with open(os.path.join(case, f"log.{app}"), "w") as log:
        log.write(result.stdout + result.stderr)
    if result.returncode != expect:
        print(result.stdout[-3000:], result.stderr[-3000:])
        raise AssertionError(f"{app} exited {result.returncode}, expected {expect}")
    return result.stdout + result.stderr


def time_directories(case):
    """The written time directories of a case, sorted by time (0/ excluded)."""
    names = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, name)) and name != "0":
            names.append((t, name))
    return [name for _, name in sorted(names)]


def read_vtp(path):
    """Points and point arrays of a .vtp file, read with VTK's own XML reader."""
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise AssertionError(f"VTK cannot read {path}")
    data = reader.GetOutput()
    arrays = {}
    point_data = data.GetPointData()
    for i in range(point_data.GetNumberOfArrays()):
        arrays[point_data.GetArrayName(i)] = vtk_to_numpy(point_data.GetArray(i))
    points = vtk_to_numpy(data.GetPoints().GetData()) if data.GetNumberOfPoints() else np.zeros((0, 3))
    return points, arrays, data.GetNumberOfVerts()


def read_pvd(path):
    """(timestep, part, file) of every DataSet of a ParaView collection."""
    root = ElementTree.parse(path).getroot()
    return [(d.get("timestep"), d.get("part"), d.get("file")) for d in root.iter("DataSet")]


def read_state(path):
    """The datasets and attributes of a state.h5 (or particles.h5) as numpy arrays."""
    with h5py.File(path, "r") as f:
        data = {key: f[key][()] for key in f.keys()}
        data.update({key: f.attrs[key] for key in f.attrs.keys()})
    return data


def edit(path, old, new):
    """Replaces text in a file of a copied case (genParticles takes no -set)."""
    with open(path) as f:
        text = f.read()
    assert old in text, f"{old!r} not in {path}"
    with open(path, "w") as f:
        f.write(text.replace(old, new))


def resize_cavity(case, n, side=1e-3):
    """Sets a copied shear-driven cavity (tutorials/shearDrivenCavity*) to n x n fluid
    particles: dx = side/n, and the lid 4 dx over the side walls as in the tutorials."""
    path = f"{case}/system/particleDict"
    with open(path) as f:
        text = f.read()
    dx = side / n
    text, a = re.subn(r"^dx:(\s+)\S+", lambda m: f"dx:{m.group(1)}{dx!r}", text, flags=re.M)
    text, b = re.subn(r"\(-\S+ 0\)", f"({-4 * dx!r} 0)", text)                  # the lid over
    text, c = re.subn(r"\(1\.\S+ 1e-3\)", f"({side + 4 * dx!r} 1e-3)", text)   # the corners
    assert (a, b, c) == (1, 1, 1), f"{path} is not a shear-driven cavity's particleDict"
    with open(path, "w") as f:
        f.write(text)


def check_contained_and_conserved(case, lower, upper, where, label="", margin=0.0):
    """At every write time, every fluid particle lies in the box [lower, upper] grown by margin
    on every side (it passed no wall) and the total fluid mass is the same to the last bit.
    With a margin, the largest distance a particle reached beyond the box is printed."""
    mass0 = None
    overshoot = 0.0
    times = time_directories(case)
    for name in times:
        s = read_state(f"{case}/{name}/state.h5")
        fluid = s["kind"] == 0
        x = s["position"][fluid]
        beyond = np.maximum(np.asarray(lower) - x, x - np.asarray(upper)).max(axis=1)
        overshoot = max(overshoot, beyond.max())
        inside = beyond <= margin
        if not inside.all():
            raise AssertionError(f"{label}t = {name}: {np.sum(~inside)} fluid particles outside the {where}, "
                                 f"e.g. {x[~inside][0]}")
        mass = s["mass"][fluid].sum()
        mass0 = mass if mass0 is None else mass0
        if mass != mass0:
            raise AssertionError(f"{label}t = {name}: fluid mass {mass!r} != {mass0!r}")
    within = f" (within {margin:.3g} m of it; at most {max(overshoot, 0.0):.3g} m beyond)" if margin > 0 else ""
    check(len(times) > 0, f"{label}every fluid particle inside the {where}{within} at all {len(times)} write times")
    check(True, f"{label}total fluid mass {mass0} kg/m unchanged to the last bit")


def check(condition, message):
    if not condition:
        raise AssertionError(message)
    print("ok:", message)


def check_channel_flow(tutorial, reference, scale_name, tolerance=0.02, density=0.01):
    """A periodic channel tutorial (poiseuille, couette) at half its resolution (dx = L/20
    instead of L/40) to its end time: at each of the reference's times the L2 error of the
    particle rows' velocity profile against its series solution is under `tolerance` of the
    velocity scale, the density within `density` of rho0; every fluid particle stays in the
    channel and the fluid mass is conserved exactly. `reference` is the tutorial's plot
    module, which carries the series and reads the profiles."""
    case = prepare(f"tutorials/{tutorial}", tutorial)
    edit(f"{case}/system/particleDict", "dx:        2.5e-5", "dx:        5e-5")
    run("genParticles", case)
    run("wcsph", case)
    for t, err, drho, y, u, ue in reference.errors(case):
        check(err < tolerance, f"t = {t:g} s: L2 error {100 * err:.2f}% of the {scale_name} "
                               f"(tolerance {100 * tolerance:.0f}%), {len(y)} rows")
        check(drho < density, f"t = {t:g} s: max |rho/rho0 - 1| = {100 * drho:.3f}% "
                              f"(tolerance {100 * density:.0f}%)")
    check_contained_and_conserved(case, (0, 0), (5e-4, reference.L), "channel")

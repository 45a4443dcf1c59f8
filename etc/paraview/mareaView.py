"""marea's view of a case in ParaView: run by paraMarea as `paraview --script=mareaView.py`.

The particles are shown as they are meant to be seen: each one a Point Gaussian (a sphere
splat) of radius dx/2, half the particle spacing, so that a uniform lattice of particles looks
like the continuous fluid it stands for; the fluid coloured by pressure, the walls grey; the
time steps those of the case's write times.

paraMarea passes the case through the environment (so that this one script serves every case):
    MAREA_VIEW_PVD        the case's <name>.pvd (every write time, fluid.vtp and walls.vtp)
    MAREA_VIEW_DX         dx of system/particleDict, m
    MAREA_VIEW_DIMENSION  dimension of system/particleDict (2: a 2-D view)

The case's .pvd lists fluid and walls as two parts of each write time; ParaView reads them as
one multiblock whose unnamed blocks differ between ParaView versions. To stay within the
documented paraview.simple API of every recent version, the script writes one collection per
part (the same write times, the case's own files) into a temporary folder and opens each with
the PVD reader. Times written after ParaView started need paraMarea again (or the case's .pvd
opened by hand and Reload Files).

Written against the paraview.simple documentation (https://www.paraview.org/paraview-docs/);
ParaView is not installed on the machine where marea is developed, so this script has only
been checked to compile there.
"""
import os
import tempfile
import xml.etree.ElementTree as ElementTree

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, PVDReader, RenameSource, Render,
                             ResetCamera, Show)

PARTS = ("fluid", "walls")          # the files fluid.vtp and walls.vtp of each write time
WALL_GREY = [0.6, 0.6, 0.6]
FLUID_FIELD = "pressure"


def setting(name):
    value = os.environ.get(name)
    if not value:
        raise RuntimeError(f"mareaView.py: {name} is not set: open a case with paraMarea, "
                           "which sets it (paraMarea -case DIR)")
    return value


def split_collection(pvd, folder):
    """{part: path} of one .pvd per part in folder, each listing the case's files of that part
    at every write time, by absolute path."""
    base = os.path.dirname(os.path.abspath(pvd))
    datasets = list(ElementTree.parse(pvd).getroot().iter("DataSet"))
    collections = {}
    for part in PARTS:
        root = ElementTree.Element("VTKFile", type="Collection", version="0.1")
        collection = ElementTree.SubElement(root, "Collection")
        for d in datasets:
            if os.path.basename(d.get("file", "")) == part + ".vtp":
                ElementTree.SubElement(collection, "DataSet", timestep=d.get("timestep", "0"), group="", part="0",
                                       file=os.path.join(base, d.get("file")))
        if len(collection):
            path = os.path.join(folder, f"{part}.pvd")
            ElementTree.ElementTree(root).write(path, xml_declaration=True, encoding="utf-8")
            collections[part] = path
    return collections


def point_gaussians(display, radius):
    """Each particle a sphere splat of the given radius."""
    display.SetRepresentationType("Point Gaussian")
    display.GaussianRadius = radius
    try:
        display.ShaderPreset = "Sphere"
    except AttributeError:  # older ParaView: the default splat
        pass


def main():
    pvd = setting("MAREA_VIEW_PVD")
    dx = float(setting("MAREA_VIEW_DX"))
    dimension = int(os.environ.get("MAREA_VIEW_DIMENSION", "2"))
    collections = split_collection(pvd, tempfile.mkdtemp(prefix="mareaView-"))
    if "fluid" not in collections:
        raise RuntimeError(f"mareaView.py: {pvd} lists no fluid.vtp: has the case been run?")

    view = GetActiveViewOrCreate("RenderView")
    for part, path in collections.items():
        reader = PVDReader(FileName=path)
        RenameSource(part, reader)
        display = Show(reader, view)
        point_gaussians(display, 0.5 * dx)
        if part == "fluid":
            ColorBy(display, ("POINTS", FLUID_FIELD))
            display.RescaleTransferFunctionToDataRange(True, False)
            display.SetScalarBarVisibility(view, True)
        else:
            ColorBy(display, None)
            display.AmbientColor = WALL_GREY
            display.DiffuseColor = WALL_GREY

    if dimension == 2:
        view.InteractionMode = "2D"
    GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
    ResetCamera(view)
    Render(view)


main()

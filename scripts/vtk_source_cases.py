#!/usr/bin/env python3
"""Writes nested wall pairs made from VTK's own sources, the way a user makes a test case in a
few lines, one directory per case with endo.vtp, epi.vtp and info.txt (for the shared
evalmesh.py), for the mesher and for scripts/benchmark.py --cases DIR/*.

UV spheres (vtkSphereSource) with 8-128 points per ring, equal and unequal resolutions, an
off-centre and a rotated endocardium, a 0.6 mm wall, scaled to LV-like ellipsoids, clipped open
at the base (tilted, at two heights); Loop-subdivided icosahedra; vtkSuperquadricSource; boxes
(vtkCubeSource) subdivided into grids; capped cylinders (vtkCylinderSource); LV pairs closed
flat by vtkFillHolesFilter; decimated and smoothed spheres; a 1e-4 scale and a 1e5 offset.
TestMyocardiumMesherFlatCaps builds cyl-40 and lvcap-80-60 the same way in C++.

    /usr/bin/python3 scripts/vtk_source_cases.py OUTDIR [CASE ...]

Without CASE names it writes all 47 (README, Measured, "Pairs built with VTK's sources")."""
import argparse
import math
import os

from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import (vtkCleanPolyData, vtkClipPolyData, vtkQuadricDecimation,
                                       vtkTriangleFilter, vtkWindowedSincPolyDataFilter)
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersModeling import vtkFillHolesFilter, vtkLinearSubdivisionFilter, vtkLoopSubdivisionFilter
from vtkmodules.vtkFiltersSources import (vtkCubeSource, vtkCylinderSource, vtkPlatonicSolidSource,
                                          vtkSphereSource, vtkSuperquadricSource)
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def made(algorithm, source=None, **settings):
    """Runs a VTK algorithm: each keyword NAME=value calls SetNAME(value) (a tuple is unpacked,
    None calls NAMEOn()), `source` is its input; returns its output."""
    for name, value in settings.items():
        if value is None:
            getattr(algorithm, name + "On")()
        elif isinstance(value, tuple):
            getattr(algorithm, "Set" + name)(*value)
        else:
            getattr(algorithm, "Set" + name)(value)
    if source is not None:
        algorithm.SetInputData(source)
    algorithm.Update()
    return algorithm.GetOutput()


def triangulated(pd):
    t = made(vtkTriangleFilter(), pd, PassLines=0, PassVerts=0)
    return made(vtkCleanPolyData(), t)


def moved(pd, scale=(1, 1, 1), rotate=(0, 0, 0), translate=(0, 0, 0)):
    tr = vtkTransform()
    tr.Translate(*translate)
    tr.RotateX(rotate[0])
    tr.RotateY(rotate[1])
    tr.RotateZ(rotate[2])
    tr.Scale(*scale)
    return made(vtkTransformPolyDataFilter(), pd, Transform=tr)


def sphere(r, theta, phi):
    return made(vtkSphereSource(), Radius=r, ThetaResolution=theta, PhiResolution=phi)


def ellipsoid(a, c, theta, phi):
    return moved(sphere(1, theta, phi), scale=(a, a, c))


def icosphere(r, level):
    solid = vtkPlatonicSolidSource()
    solid.SetSolidTypeToIcosahedron()
    pd = made(solid)
    if level:
        pd = made(vtkLoopSubdivisionFilter(), pd, NumberOfSubdivisions=level)
    points = pd.GetPoints()
    for i in range(points.GetNumberOfPoints()):
        p = points.GetPoint(i)
        n = math.sqrt(sum(x * x for x in p))
        points.SetPoint(i, [r * x / n for x in p])
    return pd


def superquadric(size, roundness):
    return made(vtkSuperquadricSource(), Size=size, ThetaResolution=32, PhiResolution=32,
                ThetaRoundness=roundness, PhiRoundness=roundness, Toroidal=0)


def cylinder(r, h, resolution):
    return made(vtkCylinderSource(), Radius=r, Height=h, Resolution=resolution, Capping=None)


def box(a, level):
    pd = triangulated(made(vtkCubeSource(), XLength=a, YLength=a, ZLength=a))
    if level:
        pd = made(vtkLinearSubdivisionFilter(), pd, NumberOfSubdivisions=level)
    return pd


def below(pd, z, normal=(0, 0, 1)):
    plane = vtkPlane()
    plane.SetOrigin(0, 0, z)
    plane.SetNormal(*normal)
    return made(vtkClipPolyData(), pd, ClipFunction=plane, InsideOut=None)


def capped(pd):
    return made(vtkFillHolesFilter(), pd, HoleSize=1e6)


def decimated(pd, fraction):
    return made(vtkQuadricDecimation(), pd, TargetReduction=fraction)


def smoothed(pd, iterations):
    return made(vtkWindowedSincPolyDataFilter(), pd, NumberOfIterations=iterations, PassBand=0.1)


def cases():
    """name -> (endocardium, epicardium, closed)."""
    c = {}
    for th, ph, th2, ph2 in [(16, 16, 16, 16), (32, 32, 32, 32), (64, 64, 64, 64), (32, 32, 24, 20),
                             (48, 40, 20, 16), (100, 100, 50, 50), (12, 8, 12, 8), (128, 64, 64, 32)]:
        c["uv-%d-%d-%d-%d" % (th, ph, th2, ph2)] = (sphere(10, th2, ph2), sphere(14, th, ph), True)
    c["uv-offc"] = (moved(sphere(8, 32, 32), translate=(2, 1, -1)), sphere(14, 32, 32), True)
    c["uv-rot"] = (moved(sphere(10, 32, 32), rotate=(30, 20, 10)), sphere(14, 32, 32), True)
    c["uv-thin"] = (sphere(13.4, 48, 48), sphere(14, 48, 48), True)
    c["uv-thin-rot"] = (moved(sphere(13.4, 48, 48), rotate=(7, 11, 13)), sphere(14, 48, 48), True)
    for u, v in [(20, 20), (40, 30), (60, 60), (100, 80)]:
        c["pe-%d-%d" % (u, v)] = (ellipsoid(22, 45, u, v), ellipsoid(30, 52, u, v), True)
    c["pe-mixed"] = (ellipsoid(22, 45, 50, 40), ellipsoid(30, 52, 30, 20), True)
    for l1, l2 in [(2, 2), (3, 2), (3, 3), (4, 3), (2, 4)]:
        c["loop-%d-%d" % (l1, l2)] = (icosphere(10, l2), icosphere(14, l1), True)
    for roundness in [0.3, 0.6, 1.0]:
        c["sq-%g" % roundness] = (superquadric(10, roundness), superquadric(14, roundness), True)
    for resolution in [8, 16, 40]:
        c["cyl-%d" % resolution] = (cylinder(8, 16, resolution), cylinder(12, 20, resolution), True)
    c["cyl-rot"] = (moved(cylinder(8, 16, 24), rotate=(0, 0, 7.5)), cylinder(12, 20, 24), True)
    for u, v, z in [(40, 30, 20), (60, 60, 25), (80, 60, 30)]:
        c["pe-open-%d-%d" % (u, v)] = (below(ellipsoid(22, 45, u, v), z), below(ellipsoid(30, 52, u, v), z), False)
    for u, v in [(40, 30), (80, 60)]:
        c["lvcap-%d-%d" % (u, v)] = (capped(below(ellipsoid(22, 45, u, v), 20)),
                                     capped(below(ellipsoid(30, 52, u, v), 30)), True)
    for l1, l2 in [(1, 1), (2, 2), (3, 2), (3, 3)]:
        c["box-%d-%d" % (l1, l2)] = (box(10, l2), box(16, l1), True)
    c["box-rot"] = (moved(box(10, 2), rotate=(0, 0, 10)), box(16, 2), True)
    c["uv-open"] = (below(sphere(10, 32, 32), 3), below(sphere(14, 32, 32), 3), False)
    c["uv-open-diffz"] = (below(sphere(10, 32, 32), 5), below(sphere(14, 40, 40), 2), False)
    c["uv-open-tilt"] = (below(sphere(10, 32, 32), 3, (0.2, 0, 1)), below(sphere(14, 32, 32), 3, (0.2, 0, 1)), False)
    c["dec-50"] = (decimated(sphere(10, 64, 64), 0.5), decimated(sphere(14, 64, 64), 0.5), True)
    c["dec-90"] = (decimated(sphere(10, 100, 100), 0.9), decimated(sphere(14, 100, 100), 0.9), True)
    c["dec-sm"] = (smoothed(decimated(ellipsoid(22, 45, 80, 60), 0.7), 15),
                   smoothed(decimated(ellipsoid(30, 52, 80, 60), 0.7), 15), True)
    c["uv-tiny"] = (moved(sphere(10, 32, 32), scale=(1e-4,) * 3), moved(sphere(14, 32, 32), scale=(1e-4,) * 3), True)
    c["uv-far"] = (moved(sphere(10, 32, 32), translate=(1e5, -1e5, 1e5)),
                   moved(sphere(14, 32, 32), translate=(1e5, -1e5, 1e5)), True)
    return c


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("outdir")
    parser.add_argument("cases", nargs="*")
    args = parser.parse_args()
    for name, (endo, epi, closed) in cases().items():
        if args.cases and name not in args.cases:
            continue
        d = os.path.join(args.outdir, name)
        os.makedirs(d, exist_ok=True)
        counts = []
        for wall, pd in (("endo", endo), ("epi", epi)):
            surface = triangulated(pd)
            counts.append(surface.GetNumberOfCells())
            w = vtkXMLPolyDataWriter()
            w.SetFileName(os.path.join(d, wall + ".vtp"))
            w.SetInputData(surface)
            w.Write()
        with open(os.path.join(d, "info.txt"), "w") as f:
            f.write("%s endo_faces %d epi_faces %d closed %d\n" % (name, counts[0], counts[1], 1 if closed else 0))
        print(name, counts[0], counts[1])


if __name__ == "__main__":
    main()

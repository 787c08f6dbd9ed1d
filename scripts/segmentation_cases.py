#!/usr/bin/env python3
"""Writes LV wall pairs made the way a segmentation gives them, one directory per case with
endo.vtp and epi.vtp, for the mesher and for scripts/benchmark.py --cases DIR/*.

Each wall is the isosurface at 1 of an ellipsoidal "radius" sampled on a voxel grid over
[-40, 40] x [-40, 40] x [-60, 20] mm (endocardium r_s 22, r_l 45 mm; epicardium 30 and 52 mm),
found by vtkFlyingEdges3D, its largest piece kept, smoothed by vtkWindowedSincPolyDataFilter,
decimated by vtkQuadricDecimation, then cut at the base: by a plane (tilted or not, the same or
another for each wall), by a sphere, or where the image ends; vtkTriangleFilter and
vtkCleanPolyData last. TestMyocardiumMesherSegmentation builds case s5 the same way in C++.

    /usr/bin/python3 scripts/segmentation_cases.py OUTDIR [CASE ...]

Without CASE names it writes all 32 (README, Measured, "Segmentation surfaces"); r01, r02, r06, r11,
r12 and r15, which the mesher refused until the twelfth stop (README, Status), only when named."""
import argparse
import math
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPlane, vtkSphere
from vtkmodules.vtkFiltersCore import (vtkCleanPolyData, vtkClipPolyData, vtkFlyingEdges3D,
                                       vtkPolyDataConnectivityFilter, vtkQuadricDecimation,
                                       vtkTriangleFilter, vtkWindowedSincPolyDataFilter)
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

# name: voxel size (mm), smoothing iterations, decimation, and how the base is cut.
CASES = {
    "s1": dict(spacing=1.0, smooth=20, decimate=0.0),
    "s2": dict(spacing=1.0, smooth=0, decimate=0.0),
    "s3": dict(spacing=1.0, smooth=0, decimate=0.8),
    "s4": dict(spacing=1.0, smooth=20, decimate=0.9),
    "s5": dict(spacing=0.7, smooth=20, decimate=0.7),
    "s6": dict(spacing=1.5, smooth=10, decimate=0.5),
    "s7": dict(spacing=1.0, smooth=20, decimate=0.7, tilt=0.25),
    "s8": dict(spacing=1.0, smooth=20, decimate=0.7, epibase=8),
    "s9": dict(spacing=1.0, smooth=20, decimate=0.7, bumps=0.06),
    "s10": dict(spacing=1.0, smooth=20, decimate=0.7, base=5.5, tilt=0.1, epibase=9),
    "s11": dict(spacing=1.0, smooth=0, decimate=0.0, tilt=0.3),
    "s12": dict(spacing=2.0, smooth=0, decimate=0.0),
    "s13": dict(spacing=1.0, smooth=20, decimate=0.7, wall=1.2),
    "s14": dict(spacing=1.0, smooth=20, decimate=0.95),
    "t1": dict(spacing=0.8, smooth=20, decimate=0.7),
    "t2": dict(spacing=0.9, smooth=20, decimate=0.8),
    "t3": dict(spacing=1.2, smooth=20, decimate=0.6),
    "t4": dict(spacing=0.7, smooth=30, decimate=0.85),
    "t5": dict(spacing=0.8, smooth=20, decimate=0.7, bumps=0.04),
    "t6": dict(spacing=0.8, smooth=20, decimate=0.7, tilt=0.15),
    "t7": dict(spacing=0.9, smooth=10, decimate=0.5, epibase=7),
    "t8": dict(spacing=0.6, smooth=20, decimate=0.8),
    "t9": dict(spacing=1.1, smooth=20, decimate=0.0),
    "t10": dict(spacing=0.8, smooth=20, decimate=0.9, wall=1.15),
    "t11": dict(spacing=1.3, smooth=20, decimate=0.3, bumps=0.05, tilt=0.2),
    "t12": dict(spacing=0.75, smooth=15, decimate=0.75, base=3),
    "u1": dict(spacing=1.0, smooth=20, decimate=0.7, cut=True),
    "u2": dict(spacing=0.8, smooth=0, decimate=0.0, cut=True),
    "u3": dict(spacing=1.0, smooth=20, decimate=0.7, sphere=60),
    "u4": dict(spacing=0.8, smooth=20, decimate=0.8, bumps=0.05, sphere=40),
    "u5": dict(spacing=0.9, smooth=20, decimate=0.7, bumps=0.1),
    "u6": dict(spacing=1.2, smooth=20, decimate=0.5, bumps=0.07, cut=True),
}

# Pairs with random parameters that every run of the mesher refused at the eleventh stop (24 drawn
# with random.Random(20261221), README Status) and that it meshes since the boundary recovery's
# patch step (twelfth stop). Written only when named.
FORMERLY_REFUSED = {
    "r01": dict(spacing=0.6, smooth=5, decimate=0.5, base=5.860131486857733, tilt=0.3, bumps=0.1,
                sphere=40.0),
    "r02": dict(spacing=0.8, smooth=30, decimate=0.7, base=2.112217142290774, tilt=0.2, bumps=0.1,
                wall=1.1),
    "r06": dict(spacing=0.7, smooth=20, decimate=0.7, base=7.040970478139728, tilt=0.1, bumps=0.03,
                wall=1.1, epibase=8.573368598700368),
    "r11": dict(spacing=0.6, smooth=20, decimate=0.3, base=3.8652726413053866, tilt=0.1, bumps=0.03,
                sphere=80.0),
    "r12": dict(spacing=0.8, smooth=0, decimate=0.95, base=6.706912621162196, tilt=0.3, bumps=0.1),
    "r15": dict(spacing=0.6, smooth=5, decimate=0.8, base=7.470880700944765, bumps=0.03),
}


def radius_image(spacing, rs, rl, bumps, top):
    lo, hi = (-40.0, -40.0, -60.0), (40.0, 40.0, top)
    n = [int(math.ceil((hi[k] - lo[k]) / spacing)) + 1 for k in range(3)]
    x, y, z = (lo[k] + spacing * np.arange(n[k]) for k in range(3))
    Z, Y, X = np.meshgrid(z, y, x, indexing="ij")
    r = np.sqrt((X / rs) ** 2 + (Y / rs) ** 2 + (Z / rl) ** 2)
    if bumps:
        theta, phi = np.arctan2(Y, X), np.arctan2(Z, np.hypot(X, Y))
        r = r * (1 + bumps * np.sin(5 * theta + 1.3) * np.cos(3 * phi)
                 + 0.5 * bumps * np.sin(9 * theta) * np.sin(4 * phi + 0.7))
    image = vtkImageData()
    image.SetDimensions(*n)
    image.SetOrigin(*lo)
    image.SetSpacing(spacing, spacing, spacing)
    values = numpy_to_vtk(r.astype(np.float32).ravel(), deep=1)
    values.SetName("radius")
    image.GetPointData().SetScalars(values)
    return image


def wall(image, smooth, decimate, cut):
    contour = vtkFlyingEdges3D()
    contour.SetInputData(image)
    contour.SetValue(0, 1.0)
    contour.ComputeNormalsOff()
    contour.ComputeGradientsOff()
    last = vtkPolyDataConnectivityFilter()
    last.SetInputConnection(contour.GetOutputPort())
    last.SetExtractionModeToLargestRegion()
    if smooth:
        s = vtkWindowedSincPolyDataFilter()
        s.SetInputConnection(last.GetOutputPort())
        s.SetNumberOfIterations(smooth)
        s.SetPassBand(0.05)
        s.NonManifoldSmoothingOn()
        s.NormalizeCoordinatesOn()
        s.FeatureEdgeSmoothingOff()
        s.BoundarySmoothingOff()
        last = s
    if decimate:
        d = vtkQuadricDecimation()
        d.SetInputConnection(last.GetOutputPort())
        d.SetTargetReduction(decimate)
        d.VolumePreservationOn()
        last = d
    if cut is not None:
        clip = vtkClipPolyData()
        clip.SetInputConnection(last.GetOutputPort())
        clip.SetClipFunction(cut)
        clip.SetInsideOut(isinstance(cut, vtkPlane))  # below the plane, outside the sphere
        last = clip
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(last.GetOutputPort())
    clean = vtkCleanPolyData()
    clean.SetInputConnection(triangles.GetOutputPort())
    clean.PointMergingOn()
    clean.SetTolerance(0.0)
    clean.Update()
    return clean.GetOutput()


def write_case(directory, spacing=1.0, smooth=20, decimate=0.7, base=5.0, tilt=0.0, epibase=None,
               bumps=0.0, wall_scale=1.0, cut=False, sphere=0.0):
    def cutter(z):
        if cut:
            return None  # the image ends at the base: the isosurface is open there
        if sphere:
            s = vtkSphere()
            s.SetCenter(0, 0, base + sphere)
            s.SetRadius(sphere)
            return s
        p = vtkPlane()
        p.SetOrigin(0, 0, z)
        p.SetNormal(math.sin(tilt), 0.0, math.cos(tilt))
        return p
    top = base if cut else 20.0
    os.makedirs(directory, exist_ok=True)
    walls = {"endo": (22 * wall_scale, 45, base), "epi": (30, 52, base if epibase is None else epibase)}
    counts = []
    for name, (rs, rl, z) in walls.items():
        surface = wall(radius_image(spacing, rs, rl, bumps, top), smooth, decimate, cutter(z))
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(surface)
        writer.SetFileName(os.path.join(directory, name + ".vtp"))
        writer.Write()
        counts.append(surface.GetNumberOfCells())
    return counts


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("outdir")
    ap.add_argument("cases", nargs="*", help="case names (default: all but the formerly refused ones)")
    args = ap.parse_args()
    known = dict(CASES, **FORMERLY_REFUSED)
    for name in args.cases or CASES:
        if name not in known:
            sys.exit("unknown case %s (known: %s)" % (name, " ".join(known)))
        params = dict(known[name])
        if "wall" in params:
            params["wall_scale"] = params.pop("wall")
        endo, epi = write_case(os.path.join(args.outdir, name), **params)
        print("%s: %d endocardial, %d epicardial triangles" % (name, endo, epi))


if __name__ == "__main__":
    main()

"""scripts/optimal_mean.py on the paper's coarsest quadric's face counts (48 / 30): its best mesh
is a mesh with the mean the README quotes, the mesher's two starts stay at or below it (and close
to it), and the LP bound rules out a mean just above the optimum but not one just below it. Also
that the script's mesh check rejects broken meshes, so that its "is a mesh" can fail.

    optimal_mean_test.py SCRIPT MYOMESH WORKDIR
"""
import importlib.util
import json
import os
import subprocess
import sys

import numpy as np
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


EXPECTED = 0.612873  # the best mean the README quotes for paper-quadric1


def check(condition, message):
    if not condition:
        print("FAILED: " + message, file=sys.stderr)
        sys.exit(1)


def ellipsoid(path, around, rings, radii):
    # UV sphere: 2 * around cap triangles, 2 * around * (rings - 3) others, around * (rings - 2) + 2 points.
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(around)
    sphere.SetPhiResolution(rings)
    sphere.SetRadius(1.0)
    transform = vtkTransform()
    transform.Scale(*radii)
    scaled = vtkTransformPolyDataFilter()
    scaled.SetTransform(transform)
    scaled.SetInputConnection(sphere.GetOutputPort())
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(scaled.GetOutputPort())
    writer.Write()


def main():
    script, myomesh, workdir = sys.argv[1:4]
    os.makedirs(workdir, exist_ok=True)
    endo, epi = os.path.join(workdir, "endo.vtp"), os.path.join(workdir, "epi.vtp")
    ellipsoid(epi, 8, 5, (25.0, 25.0, 40.0))  # 48 faces, 26 points
    ellipsoid(endo, 5, 5, (15.0, 15.0, 30.0))  # 30 faces, 17 points
    meshes = []
    for method in ("front", "delaunay"):
        out = os.path.join(workdir, method + ".vtu")
        run = subprocess.run([myomesh, "--endo", endo, "--epi", epi, "--method", method, "-o", out],
                             capture_output=True, text=True)
        check(run.returncode == 0, "myomesh --method %s failed: %s" % (method, run.stderr))
        meshes += ["--mesh", out]
    best = os.path.join(workdir, "best.vtu")
    # The LP bound must rule out a mean 0.002 above the best (the README's 0.612873) and must not
    # rule out one 0.002 below it.
    above, below = EXPECTED + 0.002, EXPECTED - 0.002
    run = subprocess.run([sys.executable, script, "--endo", endo, "--epi", epi, *meshes, "--write", best,
                          "--target", str(above), "--target", str(below), "--json"],
                         capture_output=True, text=True)
    check(run.returncode == 0, "optimal_mean.py failed (%d): %s" % (run.returncode, run.stderr))
    result = json.loads(run.stdout)
    print(json.dumps({k: v for k, v in result.items() if k != "meshes"}), result["meshes"])
    check(result["points"] == 43, "%d points, expected 26 + 17" % result["points"])
    check(result["optimum_is_mesh"], "the integer program's tets are not a mesh")
    # The value the README quotes for the shared paper-quadric1, which this shell reproduces.
    check(abs(result["optimum_mean"] - EXPECTED) < 1e-5, "best mean %.6f, the README says %.6f"
          % (result["optimum_mean"], EXPECTED))
    check(os.path.getsize(best) > 0, "no best mesh written")
    for entry in result["meshes"]:
        check(entry["not_candidates"] == 0, "%s has tets outside the candidates" % entry["mesh"])
        check(entry["mean"] <= result["optimum_mean"] + 1e-12, "%s is above the optimum" % entry["mesh"])
        check(entry["fraction_of_optimum"] > 0.95, "%s: mean %.4f, under 95 %% of the best %.4f" % (
            entry["mesh"], entry["mean"], result["optimum_mean"]))

    ruled = {t["target"]: t["ruled_out_by_lp"] for t in result["targets"]}
    check(ruled.get(above) is True, "the LP does not rule out %.6f, above the best" % above)
    check(ruled.get(below) is False, "the LP rules out %.6f, below the best" % below)

    # The mesh check itself: the best mesh passes, and fails without a tet or with one turned.
    spec = importlib.util.spec_from_file_location("optimal_mean", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    (pn, fn), (pe, fe) = module.read_surface(endo), module.read_surface(epi)
    points, faces = np.vstack([pn, pe]), np.vstack([fn, fe + len(pn)])
    mesh_points, tets = module.read_vtu(best)
    check(np.array_equal(mesh_points, points), "the best mesh's points are not the surfaces' points")
    volume = result["shell_volume"]
    check(module.check_mesh(points, faces, tets, volume) is None, "the check rejects the best mesh")
    check(module.check_mesh(points, faces, tets[1:], volume) is not None, "the check accepts a missing tet")
    turned = tets.copy()
    turned[0, [0, 1]] = turned[0, [1, 0]]
    check(module.check_mesh(points, faces, turned, volume) is not None, "the check accepts a turned tet")
    check(module.check_mesh(points, faces, np.vstack([tets, tets[:1]]), volume) is not None,
          "the check accepts a tet twice")
    check(module.check_mesh(points, faces, tets, 1.01 * volume) is not None, "the check accepts a wrong volume")
    print("ok")


if __name__ == "__main__":
    main()

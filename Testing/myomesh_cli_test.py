#!/usr/bin/python3
"""Integration tests of the myomesh command-line tool (run by ctest, see CMakeLists.txt).

    myomesh_cli_test.py MODE --myomesh PATH --workdir DIR [--case NAME]

Modes: help, usage, phantom, phantom-default, phantom-ellipsoid, scale, perfusion, partial, formats (with
--case stl|ply|obj|vtk|quads) and bad-input (with --case, see make_bad_input).
Each mode runs the tool, checks exit status, stdout/stderr and the files written, and exits
non-zero with a description of what went wrong. Needs ParaView's VTK (/usr/bin/python3) for every
mode but help and usage.
"""

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

TIMEOUT = 50  # seconds per myomesh run; ctest's TIMEOUT (60) covers the whole test

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED: " + message, file=sys.stderr)
    return condition


def run(myomesh, args, cwd):
    command = [myomesh] + [str(a) for a in args]
    print("$ " + " ".join(command), file=sys.stderr)
    result = subprocess.run(command, cwd=cwd, capture_output=True, text=True, timeout=TIMEOUT)
    if result.stdout:
        print("--- stdout\n" + result.stdout.rstrip(), file=sys.stderr)
    if result.stderr:
        print("--- stderr\n" + result.stderr.rstrip(), file=sys.stderr)
    print("--- exit status %d" % result.returncode, file=sys.stderr)
    return result


def expect_failure(myomesh, args, cwd, pattern, status=None, output=None):
    """A failed run: non-zero (or the given) status, `pattern` on stderr, nothing on stdout,
    no crash, and the output file not written."""
    result = run(myomesh, args, cwd)
    label = " ".join(str(a) for a in args)
    if status is None:
        check(result.returncode > 0, "expected a non-zero exit status (no signal) for: " + label)
    else:
        check(result.returncode == status,
              "expected exit status %d, got %d for: %s" % (status, result.returncode, label))
    # Match the message, not the file names in it: the work directory is named after the case.
    message = result.stderr.replace(cwd, "<workdir>")
    check(re.search(pattern, message, re.IGNORECASE) is not None,
          "stderr does not match /%s/ for: %s" % (pattern, label))
    check(not re.search(r"ERROR: In |\(0x[0-9a-f]+\)", message),
          "stderr carries a raw VTK error block instead of a clean message for: " + label)
    check(result.stdout.strip() == "", "stdout should be empty on failure for: " + label)
    if output is not None:
        check(not os.path.exists(output), "the output %s was written by a failed run" % output)
    return result


def parse_json(result):
    try:
        summary = json.loads(result.stdout)
    except ValueError as e:
        check(False, "stdout is not JSON: %s" % e)
        return {}
    check(isinstance(summary, dict), "the JSON summary is not an object")
    return summary if isinstance(summary, dict) else {}


# ---- VTK helpers (imported lazily: help/usage must work without vtkmodules) -------------------

def read_tetra_mesh(path):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
    reader = vtkUnstructuredGridReader() if path.lower().endswith(".vtk") else vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def count_tetra(grid):
    from vtkmodules.vtkCommonDataModel import VTK_TETRA
    return sum(1 for i in range(grid.GetNumberOfCells()) if grid.GetCellType(i) == VTK_TETRA)


def read_polydata(path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def write_polydata(surface, path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(surface)
    writer.SetDataModeToAscii()  # readable, and a NaN survives as "nan"
    check(writer.Write() == 1, "could not write " + path)


def staggered_lv(rs, rl, z_base, around, rings):
    """The core tests' StaggeredTruncatedEllipsoid: a truncated ellipsoid whose rings are turned
    by half a step every other ring, each quad split along the diagonal that leans the same way."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    u_base = math.acos(z_base / rl)
    points = vtkPoints()
    points.SetDataTypeToDouble()
    points.InsertNextPoint(0.0, 0.0, -rl)
    for i in range(1, rings + 1):
        u = math.pi + (u_base - math.pi) * i / rings
        for j in range(around):
            v = 2.0 * math.pi * j / around + (math.pi / around if i % 2 else 0.0)
            points.InsertNextPoint(rs * math.sin(u) * math.cos(v), rs * math.sin(u) * math.sin(v),
                                   rl * math.cos(u))
    at = lambda ring, j: 1 + (ring - 1) * around + (j % around)
    triangles = [(0, at(1, j + 1), at(1, j)) for j in range(around)]
    for i in range(1, rings):
        for j in range(around):
            if i % 2:
                triangles += [(at(i, j), at(i, j + 1), at(i + 1, j)),
                              (at(i, j + 1), at(i + 1, j + 1), at(i + 1, j))]
            else:
                triangles += [(at(i, j), at(i + 1, j + 1), at(i + 1, j)),
                              (at(i, j), at(i, j + 1), at(i + 1, j + 1))]
    cells = vtkCellArray()
    for t in triangles:
        cells.InsertNextCell(3, t)
    surface = vtkPolyData()
    surface.SetPoints(points)
    surface.SetPolys(cells)
    return surface


def moved(surface, fraction, seed):
    """The surface with every point moved at random, in each coordinate by up to `fraction` of
    the mean length of the edges it starts (in its triangles' order), in doubles."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    p = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    t = vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    total, count = np.zeros(len(p)), np.zeros(len(p))
    for triangle in t:
        for k in range(3):
            total[triangle[k]] += np.linalg.norm(p[triangle[k]] - p[triangle[(k + 1) % 3]])
            count[triangle[k]] += 1
    step = fraction * (total / np.maximum(count, 1))
    p = p + np.random.default_rng(seed).uniform(-1, 1, p.shape) * step[:, None]
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(p), deep=True))
    result = vtkPolyData()
    result.SetPoints(points)
    result.SetPolys(surface.GetPolys())
    return result


def sphere(radius, center=(0.0, 0.0, 0.0), theta=16, phi=10):
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    source = vtkSphereSource()
    source.SetRadius(radius)
    source.SetCenter(*center)
    source.SetThetaResolution(theta)
    source.SetPhiResolution(phi)
    source.GenerateNormalsOff()  # plain geometry: the cases below add points
    source.Update()
    surface = vtkPolyData()
    surface.DeepCopy(source.GetOutput())
    return surface


def check_mesh_summary(summary, result, output):
    """What every successful --json run must give: the fields the tool adds, and a mesh file whose
    tetrahedra the summary counts."""
    check(result.returncode == 0, "myomesh failed (status %d)" % result.returncode)
    check(summary.get("output") == output, "JSON 'output' is %r, expected %r" % (summary.get("output"), output))
    seconds = summary.get("seconds")
    check(isinstance(seconds, (int, float)) and seconds >= 0, "JSON 'seconds' is %r" % (seconds,))
    for key, value in summary.items():
        check(value is None or isinstance(value, (int, float, str, list)),
              "JSON field %s has an unexpected type" % key)
    if "valid" in summary:
        check(summary["valid"] in (1, True), "the mesh is reported invalid: valid = %r" % summary["valid"])
    if not check(os.path.isfile(output), "the output %s does not exist" % output):
        return None
    grid = read_tetra_mesh(output)
    tets = count_tetra(grid)
    check(tets > 0, "the output %s has no tetrahedra" % output)
    check(tets == grid.GetNumberOfCells(), "the output %s has cells other than tetrahedra" % output)
    check(summary.get("outputCells") == grid.GetNumberOfCells(),
          "JSON outputCells %r != %d cells read back" % (summary.get("outputCells"), grid.GetNumberOfCells()))
    check(summary.get("outputPoints") == grid.GetNumberOfPoints(),
          "JSON outputPoints %r != %d points read back" % (summary.get("outputPoints"), grid.GetNumberOfPoints()))
    return grid


# ---- modes -----------------------------------------------------------------------------------

def mode_help(myomesh, workdir):
    result = run(myomesh, ["--help"], workdir)
    check(result.returncode == 0, "--help should exit 0")
    for word in ["--endo", "--epi", "--perfusion", "--phantom", "--json", "--method", "--objective", "--seed",
                 "--max-steps", "--max-cavity-growth", "--max-tests-per-face", "--max-front-wall-thickness", "--front", "--phantom-shape",
                 "--phantom-scale", "--phantom-resolution", "--write-surfaces", "--version",
                 "--perfusion-array", "--perfusion-reference", "--defect-threshold",
                 "--variance-threshold", "--max-subdivision-level", "--min-edge-length",
                 "--subdivision-criterion", "--interpolation-error-threshold", "--subdivision-edge", "--max-edge-length",
                 "--relocate-points", "--relocation-quality-floor",
                 "--write-perfusion", "--no-perfusion", "--phantom-fwhm", "--phantom-noise", "--compression", "--huge-pages",
                 "--phantom-defect-angle", "--phantom-defect-severity", ".nii.gz", ".nrrd", ".mha"]:
        check(word in result.stdout, "--help does not document " + word)
    result = run(myomesh, ["-h"], workdir)
    check(result.returncode == 0 and "Usage" in result.stdout, "-h should print the usage")
    result = run(myomesh, ["--version"], workdir)
    check(result.returncode == 0 and re.match(r"myomesh \S+", result.stdout) is not None,
          "--version should print 'myomesh <version>'")


def mode_usage(myomesh, workdir):
    out = os.path.join(workdir, "never.vtu")
    endo = os.path.join(workdir, "endo.vtp")  # need not exist: checked after the command line
    epi = os.path.join(workdir, "epi.vtp")
    cases = [
        ([], r"required"),
        (["--no-such-option"], r"unknown option"),
        (["stray-argument"], r"unexpected argument"),
        (["--phantom"], r"output.*required|-o"),
        (["--endo", endo, "-o", out], r"--epi.*required|both"),
        (["--phantom", "-o"], r"needs a value"),
        (["--phantom", "-o", os.path.join(workdir, "mesh.xyz")], r"unsupported output"),
        (["--phantom", "--seed", "abc", "-o", out], r"invalid value 'abc' for --seed"),
        (["--phantom", "--seed", "-1", "-o", out], r"invalid value '-1' for --seed"),
        (["--phantom", "--max-steps", "1.5", "-o", out], r"invalid value.*--max-steps"),
        (["--phantom", "--max-cavity-growth", "1001", "-o", out], r"invalid value.*--max-cavity-growth"),
        (["--phantom", "--max-tests-per-face", "0", "-o", out], r"invalid value '0' for --max-tests-per-face"),
        (["--phantom", "--objective", "fastest", "-o", out], r"invalid value 'fastest' for --objective"),
        (["--phantom", "--method", "tetgen", "-o", out], r"invalid value 'tetgen' for --method"),
        (["--phantom", "--compression", "lzma", "-o", out], r"invalid value 'lzma' for --compression"),
        (["--phantom", "--huge-pages", "sometimes", "-o", out], r"invalid value 'sometimes' for --huge-pages"),
        (["--phantom", "--phantom-shape", "cube", "-o", out], r"--phantom-shape"),
        (["--phantom", "--phantom-scale", "0", "-o", out], r"invalid value '0' for --phantom-scale"),
        (["--phantom", "--phantom-resolution", "2", "-o", out], r"--phantom-resolution"),
        (["--phantom", "--json=yes", "-o", out], r"takes no value"),
        (["--phantom", "--endo", endo, "-o", out], r"--phantom replaces"),
        (["--endo", endo, "--epi", epi, "--phantom-scale", "2", "-o", out], r"need --phantom"),
        (["--endo", os.path.join(workdir, "endo.xyz"), "--epi", epi, "-o", out], r"unsupported surface format"),
        (["--endo", endo, "--epi", epi, "--perfusion", os.path.join(workdir, "p.xyz"), "-o", out],
         r"unsupported perfusion format"),
        (["--phantom", "--defect-threshold", "-5", "-o", out], r"invalid value '-5' for --defect-threshold"),
        (["--phantom", "--max-subdivision-level", "31", "-o", out], r"--max-subdivision-level"),
        (["--phantom", "--max-edge-length", "-2", "-o", out], r"invalid value '-2' for --max-edge-length"),
        (["--phantom", "--subdivision-criterion", "gradient", "-o", out],
         r"invalid value 'gradient' for --subdivision-criterion"),
        (["--phantom", "--subdivision-edge", "shortest", "-o", out],
         r"invalid value 'shortest' for --subdivision-edge"),
        (["--phantom", "--relocation-quality-floor", "1.5", "-o", out],
         r"invalid value '1.5' for --relocation-quality-floor"),
        (["--phantom", "--interpolation-error-threshold", "-1", "-o", out],
         r"invalid value '-1' for --interpolation-error-threshold"),
        (["--phantom", "--phantom-defect-direction", "1,2", "-o", out], r"--phantom-defect-direction"),
        (["--phantom", "--write-perfusion", os.path.join(workdir, "p.mha"), "-o", out], r"--write-perfusion"),
        (["--endo", endo, "--epi", epi, "--phantom-fwhm", "0", "-o", out], r"need --phantom"),
        (["--phantom", "--no-perfusion", "--perfusion", os.path.join(workdir, "p.vti"), "-o", out],
         r"contradict"),
        (["--phantom", "--front", os.path.join(workdir, "front.vtu"), "-o", out], r"--front"),
    ]
    for args, pattern in cases:
        result = expect_failure(myomesh, args, workdir, pattern, status=2, output=out)
        check("--help" in result.stderr, "a usage error should point to --help: %s" % args)


def mode_phantom(myomesh, workdir, shape):
    output = os.path.join(workdir, "phantom.vtu")
    surfaces = os.path.join(workdir, "surfaces")
    result = run(myomesh, ["--phantom", "--phantom-shape", shape, "--phantom-resolution", "16",
                           "--write-surfaces", surfaces, "--json", "-o", output], workdir)
    summary = parse_json(result)
    grid = check_mesh_summary(summary, result, output)
    # The surfaces written are the phantom that was meshed: both present, triangles only, and
    # every one of their points is a point of the mesh (the walls are preserved, not remeshed).
    for name in ("endo.vtp", "epi.vtp"):
        path = os.path.join(surfaces, name)
        if not check(os.path.isfile(path), "--write-surfaces did not write " + path):
            continue
        surface = read_polydata(path)
        check(surface.GetNumberOfPolys() > 0, path + " has no triangles")
        if grid is not None and grid.GetNumberOfPoints() > 0:
            from vtkmodules.vtkCommonDataModel import vtkStaticPointLocator
            locator = vtkStaticPointLocator()
            locator.SetDataSet(grid)
            locator.BuildLocator()
            missing = 0
            for i in range(surface.GetNumberOfPoints()):
                p = surface.GetPoint(i)
                q = grid.GetPoint(locator.FindClosestPoint(p))
                missing += math.dist(p, q) > 1e-9
            check(missing == 0, "%d points of %s are not mesh points" % (missing, name))
    # Without --json: a short human-readable summary naming the output.
    output2 = os.path.join(workdir, "phantom2.vtk")
    result = run(myomesh, ["--phantom", "--phantom-shape", shape, "--phantom-resolution", "16",
                           "-o", output2], workdir)
    check(result.returncode == 0, "the run without --json failed")
    check(result.stdout.startswith("myomesh: wrote " + output2), "no human-readable summary")
    check(os.path.isfile(output2) and count_tetra(read_tetra_mesh(output2)) > 0,
          "the legacy .vtk output has no tetrahedra")


def mode_phantom_default(myomesh, workdir):
    """Plain `myomesh --phantom --json -o OUT.vtu`: the source's default resolutions."""
    output = os.path.join(workdir, "default.vtu")
    result = run(myomesh, ["--phantom", "--json", "-o", output], workdir)
    summary = parse_json(result)
    check_mesh_summary(summary, result, output)
    if summary:
        check(summary.get("MeshingMethod") == 0, "the default method is not the advancing front")
        check(summary.get("SmoothingMoves", 0) > 0, "the default run smoothed no interior point")
    # The paper's output: no flips, no smoothing.
    output = os.path.join(workdir, "paper.vtu")
    result = run(myomesh, ["--phantom", "--no-perfusion", "--no-improve", "--json", "-o", output], workdir)
    summary = parse_json(result)
    check_mesh_summary(summary, result, output)
    if summary:
        check(summary.get("SmoothingMoves") == 0 and summary.get("ImprovementFlips23") == 0
              and summary.get("ImprovementFlips32") == 0, "--no-improve still flipped or smoothed")
    # Quality mode: interior points inserted, the mesh still valid against the same surfaces.
    output = os.path.join(workdir, "quality.vtu")
    result = run(myomesh, ["--phantom", "--no-perfusion", "--max-edge-length", "2", "--json", "-o", output],
                 workdir)
    summary = parse_json(result)
    check_mesh_summary(summary, result, output)
    if summary:
        check(summary.get("InteriorEdgeSplits", 0) > 0, "--max-edge-length 2 inserted no point")
        check(summary.get("NumberOfSteinerPoints", 0) >= summary.get("InteriorEdgeSplits", 0),
              "the inserted points are not counted as Steiner points")
    # Quality mode by angle: points where dihedral angles are small, the worst angle raised.
    output = os.path.join(workdir, "angle.vtu")
    result = run(myomesh, ["--phantom", "--no-perfusion", "--target-dihedral-angle", "18", "--json", "-o",
                           output], workdir)
    angle = parse_json(result)
    check_mesh_summary(angle, result, output)
    plain = parse_json(run(myomesh, ["--phantom", "--no-perfusion", "--json", "-o",
                                     os.path.join(workdir, "plain.vtu")], workdir))
    if angle and plain:
        check(angle.get("QualityRefinementPoints", 0) > 0, "--target-dihedral-angle 18 inserted no point")
        check(angle["MinDihedralAngleMinimum"] > plain["MinDihedralAngleMinimum"],
              "--target-dihedral-angle 18: smallest dihedral %s, without %s" % (
                  angle["MinDihedralAngleMinimum"], plain["MinDihedralAngleMinimum"]))
    result = run(myomesh, ["--phantom", "--target-dihedral-angle", "61", "-o", output], workdir)
    check(result.returncode != 0 and "--target-dihedral-angle" in result.stderr,
          "--target-dihedral-angle 61 accepted")
    # The other method: its own mesh, and the summary says which method made it.
    output = os.path.join(workdir, "delaunay.vtu")
    result = run(myomesh, ["--phantom", "--no-perfusion", "--method", "delaunay", "--json", "-o",
                           output], workdir)
    summary = parse_json(result)
    check_mesh_summary(summary, result, output)
    if summary:
        check(summary.get("MeshingMethod") == 1, "--method delaunay: MeshingMethod is not 1")
        check(summary.get("DelaunayCavityTetrahedra", 0) > 0, "--method delaunay took no Delaunay cell")
    # A wall thicker than the limit skips the front: the phantom's is about two edges thick, so
    # with a limit of one edge its first and only run is the Delaunay start, the same mesh as
    # --method delaunay's.
    output = os.path.join(workdir, "thick-limit.vtu")
    result = run(myomesh, ["--phantom", "--no-perfusion", "--max-front-wall-thickness", "1", "--json",
                           "-o", output], workdir)
    thick = parse_json(result)
    check_mesh_summary(thick, result, output)
    if thick and summary:
        wall = thick.get("WallThicknessInEdges", 0)
        check(wall > 1, "WallThicknessInEdges %r: the phantom's wall is thicker than one edge" % wall)
        check(thick.get("MeshingMethod") == 1 and thick.get("MesherAttempts") == 1,
              "--max-front-wall-thickness 1: the front was not skipped")
        check(thick.get("NumberOfTetrahedra") == summary.get("NumberOfTetrahedra"),
              "--max-front-wall-thickness 1: not the Delaunay start's mesh")
    # The phantom's surfaces miss no edge in the Delaunay cells of their points, so after the
    # front has spent even the smallest budget the recovered Delaunay start meshes the shell
    # without a single candidate test.
    output = os.path.join(workdir, "budget-phantom.vtu")
    result = run(myomesh, ["--phantom", "--no-perfusion", "--max-tests-per-face", "1", "--json", "-o",
                           output], workdir)
    summary = parse_json(result)
    check_mesh_summary(summary, result, output)
    if summary:
        check(summary.get("MeshingMethod") == 1, "--max-tests-per-face 1: the phantom was not meshed by "
              "the Delaunay start")
        check(summary.get("UnrecoveredShellEdges") == 0, "the phantom left shell edges unrecovered")
    # A work budget too small for any run that needs the front: a staggered LV with 8 points
    # per ring and 25 rings, moved at random by up to 4 % of its edges, whose Delaunay cells miss
    # shell edges the recovery does not put back, also on the turned coordinates of the last
    # variants (UV spheres served here until the recovery learnt to flip in the plane of their
    # rings, the unmoved staggered 8 x 31 until it learnt to cone a pinched patch, the same LV
    # moved by 3 % until the kernel's point came before the largest search): every variant
    # fails, the tool says why, and no mesh.
    endo, epi = os.path.join(workdir, "budget-endo.vtp"), os.path.join(workdir, "budget-epi.vtp")
    write_polydata(moved(staggered_lv(7.0, 17.0, 5.0, 8, 25), 0.04, 1), endo)
    write_polydata(moved(staggered_lv(10.0, 20.0, 5.0, 8, 27), 0.04, 2), epi)
    output = os.path.join(workdir, "budget.vtu")
    result = run(myomesh, ["--endo", endo, "--epi", epi, "--max-tests-per-face", "1", "-o", output],
                 workdir)
    check(result.returncode != 0, "--max-tests-per-face 1 should fail")
    check(re.search(r"work limit .*MaximumTestsPerFace 1 per input face.*more runs", result.stderr)
          is not None, "--max-tests-per-face 1: unexpected error %r" % result.stderr[-300:])
    check(not os.path.exists(output), "--max-tests-per-face 1 wrote a mesh")
    # A MaximumEdgeLength far below the triangles' size is refused at once, not after gigabytes.
    output = os.path.join(workdir, "tiny.vtu")
    started = time.monotonic()
    result = run(myomesh, ["--phantom", "--no-perfusion", "--max-edge-length", "0.05", "-o", output], workdir)
    check(result.returncode == 1, "--max-edge-length 0.05 should fail (status %d)" % result.returncode)
    check(re.search(r"MaximumEdgeLength 0\.05.*more than the 20000000 tetrahedra allowed \(estimated from the volume: \d+\)", result.stderr) is not None,
          "--max-edge-length 0.05: unexpected error %r" % result.stderr[-300:])
    check(time.monotonic() - started < 30, "--max-edge-length 0.05 took %.0f s to be refused"
          % (time.monotonic() - started))
    check(not os.path.exists(output), "--max-edge-length 0.05 wrote a mesh")


def mode_scale(myomesh, workdir):
    """--phantom-scale multiplies every length; the truncated base stays exactly on its plane."""
    surfaces = os.path.join(workdir, "surfaces")
    result = run(myomesh, ["--phantom", "--phantom-scale", "2.5", "--phantom-resolution", "12",
                           "--write-surfaces", surfaces, "--max-steps", "1",
                           "-o", os.path.join(workdir, "scaled.vtu")], workdir)
    if not check(result.returncode == 0, "the scaled phantom failed"):
        return
    # Land et al.: endocardium rs 7, rl 17; epicardium rs 10, rl 20; base plane z = 5 (mm).
    for name, rs, rl in (("endo", 7.0, 17.0), ("epi", 10.0, 20.0)):
        bounds = read_polydata(os.path.join(surfaces, name + ".vtp")).GetBounds()
        check(abs(bounds[4] + 2.5 * rl) < 1e-9, "%s apex at z = %r, expected %r" % (name, bounds[4], -2.5 * rl))
        check(bounds[5] == 2.5 * 5.0, "%s base at z = %r, expected exactly 12.5" % (name, bounds[5]))
        check(abs(bounds[1] - 2.5 * rs) < 0.05 * 2.5 * rs, "%s short radius %r, expected about %r"
              % (name, bounds[1], 2.5 * rs))


def mode_perfusion(myomesh, workdir):
    """--perfusion reads a .vti and passes it on; an unreadable one fails the run."""
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    image = vtkImageData()
    image.SetDimensions(12, 12, 14)
    image.SetOrigin(-11.0, -11.0, -21.0)
    image.SetSpacing(2.0, 2.0, 2.0)
    counts = vtkDoubleArray()
    counts.SetName("Perfusion")
    for i in range(image.GetNumberOfPoints()):
        counts.InsertNextValue(float(i % 97))
    image.GetPointData().SetScalars(counts)
    perfusion = os.path.join(workdir, "perfusion.vti")
    writer = vtkXMLImageDataWriter()
    writer.SetFileName(perfusion)
    writer.SetInputData(image)
    check(writer.Write() == 1, "could not write " + perfusion)
    output = os.path.join(workdir, "mesh.vtu")
    result = run(myomesh, ["--phantom", "--phantom-resolution", "12", "--perfusion", perfusion,
                           "--json", "-o", output], workdir)
    check_mesh_summary(parse_json(result), result, output)

    empty = os.path.join(workdir, "blank.vti")
    open(empty, "w").close()
    expect_failure(myomesh, ["--phantom", "--phantom-resolution", "12", "--perfusion", empty,
                             "-o", os.path.join(workdir, "never.vtu")], workdir,
                   r"perfusion.*empty", status=1, output=os.path.join(workdir, "never.vtu"))


def write_nrrd(image, path):
    """A minimal detached-free NRRD (raw doubles, little endian) of a vtkImageData's scalars."""
    import struct
    dims = image.GetDimensions()
    spacing = image.GetSpacing()
    origin = image.GetOrigin()
    scalars = image.GetPointData().GetScalars()
    header = ("NRRD0004\ntype: double\ndimension: 3\nspace: left-posterior-superior\n"
              "sizes: %d %d %d\nspace directions: (%r,0,0) (0,%r,0) (0,0,%r)\n"
              "endian: little\nencoding: raw\nspace origin: (%r,%r,%r)\n\n"
              % (dims[0], dims[1], dims[2], spacing[0], spacing[1], spacing[2],
                 origin[0], origin[1], origin[2]))
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(struct.pack("<%dd" % scalars.GetNumberOfTuples(),
                            *[scalars.GetTuple1(i) for i in range(scalars.GetNumberOfTuples())]))


def mode_perfusion_formats(myomesh, workdir):
    """--write-perfusion writes the phantom's SPECT; the same image as .mha, .nii.gz and .nrrd read
    back through --perfusion gives the same quantification as the phantom itself."""
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader
    from vtkmodules.vtkIOImage import vtkMetaImageWriter, vtkNIFTIImageWriter
    common = ["--phantom", "--phantom-resolution", "12", "--phantom-fwhm", "0",
              "--phantom-matrix", "40", "--phantom-voxel-size", "1.2", "--json"]
    vti = os.path.join(workdir, "spect.vti")
    result = run(myomesh, common + ["--write-perfusion", vti, "-o", os.path.join(workdir, "a.vtu")], workdir)
    reference = parse_json(result)
    check_mesh_summary(reference, result, os.path.join(workdir, "a.vtu"))
    for key in ("DefectExtent", "DefectVolumeML", "DefectSeverity", "MyocardialVolumeML",
                "PerfusionReference", "TrueDefectExtent", "TrueDefectVolumeML"):
        check(isinstance(reference.get(key), (int, float)), "JSON lacks " + key)
    if not check(os.path.isfile(vti), "--write-perfusion wrote nothing"):
        return
    reader = vtkXMLImageDataReader()
    reader.SetFileName(vti)
    reader.Update()
    image = reader.GetOutput()
    files = {}
    mha = os.path.join(workdir, "spect.mha")
    w = vtkMetaImageWriter()
    w.SetFileName(mha)
    w.SetInputData(image)
    w.Write()
    files["mha"] = mha
    nii = os.path.join(workdir, "spect.nii.gz")
    w = vtkNIFTIImageWriter()
    w.SetFileName(nii)
    w.SetInputData(image)
    w.Write()
    files["nii.gz"] = nii
    nrrd = os.path.join(workdir, "spect.nrrd")
    write_nrrd(image, nrrd)
    files["nrrd"] = nrrd
    for name, path in files.items():
        out = os.path.join(workdir, "mesh-%s.vtu" % name.replace(".", "-"))
        result = run(myomesh, ["--phantom", "--phantom-resolution", "12", "--perfusion", path,
                               "--json", "-o", out], workdir)
        summary = parse_json(result)
        check_mesh_summary(summary, result, out)
        for key in ("DefectExtent", "PerfusionReference", "NumberOfTetrahedra"):
            a, b = summary.get(key), reference.get(key)
            check(isinstance(a, (int, float)) and abs(a - b) <= 1e-6 * max(1.0, abs(b)),
                  "%s read from .%s: %r, from the phantom %r" % (key, name, a, b))
        check(summary.get("PointsOutsidePerfusion") == 0, ".%s image misplaced: %r points outside"
              % (name, summary.get("PointsOutsidePerfusion")))


def mode_phantom_quantification(myomesh, workdir):
    """--phantom meshes with its own SPECT: without blur the refined mesh's defect extent is within
    2 percentage points of the phantom's truth; --no-perfusion meshes the geometry only."""
    output = os.path.join(workdir, "q.vtu")
    result = run(myomesh, ["--phantom", "--phantom-fwhm", "0", "--variance-threshold", "25",
                           "--max-subdivision-level", "6", "--json", "-o", output], workdir)
    summary = parse_json(result)
    grid = check_mesh_summary(summary, result, output)
    measured, truth = summary.get("DefectExtent"), summary.get("TrueDefectExtent")
    if check(isinstance(measured, float) and isinstance(truth, float), "extent fields missing"):
        check(abs(measured - truth) < 2.0, "defect extent %r, true %r" % (measured, truth))
    check(summary.get("Refined") == 1 and summary.get("NumberOfRefinedTetrahedra", 0) > 0,
          "no refinement happened")
    if grid is not None:
        for name in ("Perfusion", "PerfusionPercent", "PerfusionValid"):
            check(grid.GetPointData().GetArray(name) is not None, "point array %s missing" % name)
        for name in ("PerfusionMean", "PerfusionVariance", "Origin"):
            check(grid.GetCellData().GetArray(name) is not None, "cell array %s missing" % name)
    # The interpolation-error criterion meets the same goal, and refinement by it more than
    # halves the L2 error of the unrefined mesh (measured 2.77 -> 0.66 points, README).
    result = run(myomesh, ["--phantom", "--phantom-fwhm", "0", "--max-subdivision-level", "0",
                           "--perfusion-error", "--json", "-o", output], workdir)
    unrefined = parse_json(result).get("PerfusionL2Error")
    result = run(myomesh, ["--phantom", "--phantom-fwhm", "0", "--subdivision-criterion", "interpolation-error",
                           "--interpolation-error-threshold", "2.5", "--max-subdivision-level", "8",
                           "--perfusion-error", "--json", "-o", output], workdir)
    summary = parse_json(result)
    check_mesh_summary(summary, result, output)
    measured, error = summary.get("DefectExtent"), summary.get("PerfusionL2Error")
    if check(isinstance(measured, float), "DefectExtent missing"):
        check(abs(measured - truth) < 2.0, "interpolation error: defect extent %r, true %r" % (measured, truth))
    check(summary.get("NumberOfRefinedTetrahedra", 0) > 0, "interpolation error: no refinement happened")
    if check(isinstance(unrefined, float) and isinstance(error, float), "PerfusionL2Error missing"):
        check(error < 0.5 * unrefined, "interpolation error: L2 error %r, unrefined %r" % (error, unrefined))
    # Cutting the edge it misses most reaches that error with fewer tets (measured 3 430 against
    # 4 356, L2 0.634 against 0.656).
    result = run(myomesh, ["--phantom", "--phantom-fwhm", "0", "--subdivision-criterion", "interpolation-error",
                           "--interpolation-error-threshold", "2.5", "--max-subdivision-level", "8",
                           "--subdivision-edge", "largest-error", "--perfusion-error", "--json", "-o", output],
                 workdir)
    largest = parse_json(result)
    check_mesh_summary(largest, result, output)
    if check(isinstance(largest.get("PerfusionL2Error"), float), "largest-error: PerfusionL2Error missing"):
        check(largest["NumberOfTetrahedra"] < summary["NumberOfTetrahedra"]
              and largest["PerfusionL2Error"] <= error,
              "largest-error: %d tets, L2 %r; longest edge: %d tets, L2 %r"
              % (largest["NumberOfTetrahedra"], largest["PerfusionL2Error"], summary["NumberOfTetrahedra"], error))
    # Relocating the interior points of that mesh: the same tets, a lower error.
    result = run(myomesh, ["--phantom", "--phantom-fwhm", "0", "--subdivision-criterion", "interpolation-error",
                           "--interpolation-error-threshold", "2.5", "--max-subdivision-level", "8",
                           "--subdivision-edge", "largest-error", "--relocate-points", "--perfusion-error",
                           "--json", "-o", output], workdir)
    moved = parse_json(result)
    check_mesh_summary(moved, result, output)
    if check(isinstance(moved.get("PerfusionL2Error"), float) and isinstance(largest.get("PerfusionL2Error"), float),
             "relocated: PerfusionL2Error missing"):
        check(moved["NumberOfTetrahedra"] == largest["NumberOfTetrahedra"] and moved.get("RelocatedPoints", 0) > 0
              and moved["PerfusionL2Error"] < largest["PerfusionL2Error"],
              "relocated: %d tets, %r moved, L2 %r; not relocated: %d tets, L2 %r"
              % (moved["NumberOfTetrahedra"], moved.get("RelocatedPoints"), moved["PerfusionL2Error"],
                 largest["NumberOfTetrahedra"], largest["PerfusionL2Error"]))
    result = run(myomesh, ["--phantom", "--no-perfusion", "--json", "-o", output], workdir)
    summary = parse_json(result)
    check_mesh_summary(summary, result, output)
    check("DefectExtent" not in summary, "--no-perfusion still quantified a defect")


def mode_partial(myomesh, workdir):
    output = os.path.join(workdir, "partial.vtu")
    front = os.path.join(workdir, "front.vtp")
    steps = 20
    result = run(myomesh, ["--phantom", "--phantom-resolution", "16", "--max-steps", steps,
                           "--front", front, "--json", "-o", output], workdir)
    summary = parse_json(result)
    grid = check_mesh_summary(summary, result, output)
    if grid is not None:
        check(grid.GetNumberOfCells() == steps, "a run stopped at %d steps has %d tetrahedra"
              % (steps, grid.GetNumberOfCells()))
    check(summary.get("front") == front, "JSON 'front' is %r" % (summary.get("front"),))
    if check(os.path.isfile(front), "the front %s was not written" % front):
        check(read_polydata(front).GetNumberOfCells() > 0, "the front is empty")

    # A complete run has no front: --front then writes nothing and says so.
    unused_front = os.path.join(workdir, "complete-front.vtp")
    result = run(myomesh, ["--phantom", "--phantom-resolution", "12", "--front", unused_front,
                           "-o", os.path.join(workdir, "complete.vtu")], workdir)
    check(result.returncode == 0, "the complete run failed")
    check(not os.path.exists(unused_front), "a complete run wrote a front")
    check("no front" in result.stderr, "a complete run with --front should say that there is no front")


def mode_compression(myomesh, workdir):
    """The same phantom written with each --compression: the mesh, the surfaces
    (--write-surfaces, .vtp) and the perfusion image (--write-perfusion, .vti) name their
    compressor (LZ4 when none is asked for), and the meshes read back the same, every array
    included."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import numpy

    def compressor_of(path):
        with open(path, "rb") as f:
            header = f.read(400).decode("latin-1")
        found = re.search(r'compressor="(\w+)"', header)
        return found.group(1) if found else None

    grids = {}
    for name, compressor in [(None, "vtkLZ4DataCompressor"), ("lz4", "vtkLZ4DataCompressor"),
                             ("zlib", "vtkZLibDataCompressor"), ("none", None)]:
        output = os.path.join(workdir, "mesh-%s.vtu" % name)
        surfaces = os.path.join(workdir, "surfaces-%s" % name)
        image = os.path.join(workdir, "perfusion-%s.vti" % name)
        args = ["--phantom", "--phantom-resolution", "12", "--write-surfaces", surfaces,
                "--write-perfusion", image, "-o", output]
        if name is not None:
            args += ["--compression", name]
        result = run(myomesh, args, workdir)
        if not check(result.returncode == 0, "--compression %s failed: %s" % (name, result.stderr)):
            continue
        for path in (output, os.path.join(surfaces, "endo.vtp"), image):
            check(compressor_of(path) == compressor, "--compression %s wrote %s with compressor %r, expected %r"
                  % (name, os.path.basename(path), compressor_of(path), compressor))
        grids[name] = read_tetra_mesh(output)

    def arrays(grid):
        out = {"points": vtk_to_numpy(grid.GetPoints().GetData()),
               "cells": vtk_to_numpy(grid.GetCells().GetConnectivityArray()),
               "offsets": vtk_to_numpy(grid.GetCells().GetOffsetsArray()),
               "types": vtk_to_numpy(grid.GetCellTypesArray())}
        for kind, data in (("point", grid.GetPointData()), ("cell", grid.GetCellData()),
                           ("field", grid.GetFieldData())):
            for i in range(data.GetNumberOfArrays()):
                a = data.GetArray(i)
                if a is not None:
                    out[kind + ":" + a.GetName()] = vtk_to_numpy(a)
        return out

    if not check(len(grids) == 4, "not every compression wrote a mesh"):
        return
    reference = arrays(grids["zlib"])
    check(grids["zlib"].GetNumberOfCells() > 0 and len(reference) > 4, "the zlib mesh has no arrays")
    for name in (None, "lz4", "none"):
        other = arrays(grids[name])
        check(sorted(other) == sorted(reference), "--compression %s: arrays %s, zlib's %s"
              % (name, sorted(other), sorted(reference)))
        for key in reference:
            check(key in other and numpy.array_equal(other[key], reference[key]),
                  "--compression %s: %s differs from zlib's" % (name, key))


def write_phantom_surfaces(myomesh, workdir):
    """The phantom's surfaces at resolution 12 (a few hundred triangles) as workdir/surfaces/
    endo.vtp and epi.vtp; the directory, or None (a failed check) when they were not written."""
    surfaces = os.path.join(workdir, "surfaces")
    result = run(myomesh, ["--phantom", "--phantom-resolution", "12", "--write-surfaces", surfaces,
                           "--max-steps", "1", "-o", os.path.join(workdir, "unused.vtu")], workdir)
    if not check(result.returncode == 0, "could not write the phantom's surfaces"):
        return None
    return surfaces


def mode_huge_pages(myomesh, workdir):
    """--huge-pages: the phantom's surfaces (a few hundred triangles, under auto's threshold)
    meshed with on, off and auto, and with on where the user's GLIBC_TUNABLES already says
    hugetlb=0. The endocardium's file claims a newer format version, so reading it warns: the
    warning must appear once in every run, the restarted one too (what the first image wrote
    while reading is dropped). The JSON says whether the run asked for huge pages (with on, where
    the kernel gives them only on request, the tool has started itself again to ask; the user's 0
    stands), and the meshes are the same bytes."""
    os.environ.pop("GLIBC_TUNABLES", None)
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            on_request = "[madvise]" in f.read() and os.path.exists("/proc/self/exe")
    except OSError:
        on_request = False
    surfaces = write_phantom_surfaces(myomesh, workdir)
    if surfaces is None:
        return
    with open(os.path.join(surfaces, "endo.vtp"), "rb") as f:
        text = f.read()
    warning_endo = os.path.join(surfaces, "endo-newer.vtp")
    with open(warning_endo, "wb") as f:
        f.write(re.sub(rb'version="[^"]*"', b'version="9.9"', text, count=1))
    meshes, errors = {}, {}
    for label, when, tunables, expected in (("on", "on", None, on_request), ("off", "off", None, False),
                                            ("auto", "auto", None, False),
                                            ("user-0", "on", "glibc.malloc.hugetlb=0", False)):
        output = os.path.join(workdir, "mesh-%s.vtu" % label)
        if tunables:
            os.environ["GLIBC_TUNABLES"] = tunables
        try:
            result = run(myomesh, ["--endo", warning_endo, "--epi", os.path.join(surfaces, "epi.vtp"),
                                   "--huge-pages", when, "--json", "-o", output], workdir)
        finally:
            os.environ.pop("GLIBC_TUNABLES", None)
        summary = parse_json(result)
        if not check(result.returncode == 0, "--huge-pages %s failed" % label):
            continue
        check(summary.get("hugePages") is expected, "--huge-pages %s: hugePages %r, expected %r"
              % (label, summary.get("hugePages"), expected))
        check(result.stdout.count('"hugePages"') == 1, "--huge-pages %s printed the summary %d times"
              % (label, result.stdout.count('"hugePages"')))
        check(result.stderr.count("higher than this reader supports") == 1,
              "--huge-pages %s: the reader's warning %d times on stderr"
              % (label, result.stderr.count("higher than this reader supports")))
        errors[label] = result.stderr
        with open(output, "rb") as f:
            meshes[label] = f.read()
    if check(len(meshes) == 4, "not every --huge-pages run wrote a mesh"):
        check(len(set(meshes.values())) == 1, "--huge-pages changed the mesh's bytes")
        check(len(set(errors.values())) == 1, "--huge-pages changed what is printed on stderr: %r" % errors)


def mode_formats(myomesh, workdir, case):
    """One reader per case: the phantom's surfaces converted to .STL (upper case: extensions are
    recognised case-insensitively), .ply, .obj or legacy .vtk; or ("quads") nested boxes made of
    quadrilaterals, which the filter must triangulate; or ("strips") the phantom's surfaces as
    triangle strips (vtkStripper), whose triangles must all be the mesh's boundary."""
    from vtkmodules.vtkIOGeometry import vtkSTLWriter, vtkOBJWriter
    from vtkmodules.vtkIOPLY import vtkPLYWriter
    from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
    output = os.path.join(workdir, "mesh.vtu")
    if case == "quads":
        endo = os.path.join(workdir, "box_endo.vtp")
        epi = os.path.join(workdir, "box_epi.vtp")
        write_polydata(box(4.0), endo)
        write_polydata(box(10.0), epi)
    elif case == "strips":
        from vtkmodules.vtkFiltersCore import vtkStripper
        surfaces = write_phantom_surfaces(myomesh, workdir)
        if surfaces is None:
            return
        triangles = 0
        paths = {}
        for name in ("endo", "epi"):
            surface = read_polydata(os.path.join(surfaces, name + ".vtp"))
            triangles += surface.GetNumberOfPolys()
            stripper = vtkStripper()
            stripper.SetInputData(surface)
            stripper.Update()
            strips = stripper.GetOutput()
            check(strips.GetNumberOfStrips() > 0 and strips.GetNumberOfPolys() == 0,
                  "vtkStripper left %d polygons and made %d strips of %s"
                  % (strips.GetNumberOfPolys(), strips.GetNumberOfStrips(), name))
            paths[name] = os.path.join(workdir, name + "_strips.vtp")
            write_polydata(strips, paths[name])
        result = run(myomesh, ["--endo", paths["endo"], "--epi", paths["epi"], "--json", "-o", output], workdir)
        summary = parse_json(result)
        check_mesh_summary(summary, result, output)
        check(summary.get("NumberOfBoundaryFaces", 0) - summary.get("NumberOfBaseRingFaces", 0) == triangles,
              "the strips' %d triangles are not the mesh's boundary: %r boundary faces, %r of the base ring"
              % (triangles, summary.get("NumberOfBoundaryFaces"), summary.get("NumberOfBaseRingFaces")))
        return
    else:
        writer_class, extension = {"stl": (vtkSTLWriter, ".STL"), "ply": (vtkPLYWriter, ".ply"),
                                   "obj": (vtkOBJWriter, ".obj"), "vtk": (vtkPolyDataWriter, ".vtk")}[case]
        surfaces = write_phantom_surfaces(myomesh, workdir)
        if surfaces is None:
            return
        paths = {}
        for name in ("endo", "epi"):
            paths[name] = os.path.join(workdir, name + extension)
            writer = writer_class()
            writer.SetFileName(paths[name])
            writer.SetInputData(read_polydata(os.path.join(surfaces, name + ".vtp")))
            check(writer.Write() == 1, "could not write " + paths[name])
        endo, epi = paths["endo"], paths["epi"]
    result = run(myomesh, ["--endo", endo, "--epi", epi, "--json", "-o", output], workdir)
    check_mesh_summary(parse_json(result), result, output)


def box(half, subdivisions=2):
    """A closed axis-aligned box surface of quadrilaterals (subdivisions^2 per face), outward."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    points = vtkPoints()
    points.SetDataTypeToDouble()
    ids = {}

    def point(p):
        key = tuple(round(c, 12) for c in p)
        if key not in ids:
            ids[key] = points.InsertNextPoint(p)
        return ids[key]

    polys = vtkCellArray()
    n = subdivisions
    for axis in range(3):
        for side in (-1.0, 1.0):
            u_axis, v_axis = (axis + 1) % 3, (axis + 2) % 3
            for i in range(n):
                for j in range(n):
                    corners = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = side * half
                        p[u_axis] = -half + 2 * half * (i + di) / n
                        p[v_axis] = -half + 2 * half * (j + dj) / n
                        corners.append(point(p))
                    if side < 0:
                        corners.reverse()  # (u, v, axis) is right-handed: +side is outward
                    polys.InsertNextCell(4, corners)
    surface = vtkPolyData()
    surface.SetPoints(points)
    surface.SetPolys(polys)
    return surface


# Bad inputs: each makes a pair of files, the run must fail with the key words on stderr.
def make_bad_input(case, workdir):
    endo = os.path.join(workdir, "endo.vtp")
    epi = os.path.join(workdir, "epi.vtp")
    inner, outer = sphere(5.0), sphere(10.0)
    if case == "missing-file":
        write_polydata(outer, epi)
        return os.path.join(workdir, "no-such-file.vtp"), epi, r"no such file"
    if case == "empty-file":
        open(endo, "w").close()
        write_polydata(outer, epi)
        return endo, epi, r"empty"
    if case == "garbage-file":
        with open(endo, "w") as f:
            f.write("this is not a VTK XML file\n")
        write_polydata(outer, epi)
        return endo, epi, r"cannot read the endocardium"
    if case == "no-points":
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        write_polydata(vtkPolyData(), endo)
        write_polydata(outer, epi)
        return endo, epi, r"empty|no points"
    if case == "empty-surface":
        # Points, but not one polygon.
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        points_only = vtkPolyData()
        points_only.SetPoints(inner.GetPoints())
        write_polydata(points_only, endo)
        write_polydata(outer, epi)
        return endo, epi, r"empty"
    if case == "non-manifold":
        # A fin: a third triangle on an edge of the endocardium, reaching into the myocardium.
        from vtkmodules.vtkCommonCore import vtkIdList
        cell = vtkIdList()
        inner.GetPolys().GetCellAtId(0, cell)
        a, b = cell.GetId(0), cell.GetId(1)
        pa, pb = inner.GetPoint(a), inner.GetPoint(b)
        tip = inner.GetPoints().InsertNextPoint([1.4 * (x + y) / 2 for x, y in zip(pa, pb)])
        inner.GetPolys().InsertNextCell(3, [a, b, tip])
        write_polydata(inner, endo)
        write_polydata(outer, epi)
        return endo, epi, r"manifold"
    if case == "swapped":
        write_polydata(outer, endo)
        write_polydata(inner, epi)
        return endo, epi, r"swap|inside|outside|enclos|contain"
    if case == "nan-point":
        inner.GetPoints().SetPoint(3, float("nan"), 0.0, 0.0)
        write_polydata(inner, endo)
        write_polydata(outer, epi)
        return endo, epi, r"nan|finite"
    if case == "self-intersecting":
        # Pull the north pole through the sphere to below the south pole: its fan now crosses
        # the southern triangles (the point stays inside the epicardium).
        inner.GetPoints().SetPoint(0, 0.0, 0.0, -7.0)
        write_polydata(inner, endo)
        write_polydata(outer, epi)
        return endo, epi, r"intersect"
    if case == "polygon-id-out-of-range":
        # A quadrilateral (the filter triangulates it) naming a point the surface does not have,
        # far enough out that reading its coordinates, as vtkPolygon::Triangulate would, faults
        # (an id just past the end was read without a crash, and the check still named it).
        quads = box(4.0)
        far = 1 << 40
        quads.GetPolys().InsertNextCell(4, [0, 1, 2, far])
        write_polydata(quads, endo)
        write_polydata(outer, epi)
        return endo, epi, r"point id %d, which is out of range" % far
    if case == "intersecting-walls":
        write_polydata(sphere(5.0, center=(7.0, 0.0, 0.0)), endo)
        write_polydata(outer, epi)
        return endo, epi, r"intersect"
    raise SystemExit("unknown bad-input case " + case)


def mode_bad_input(myomesh, workdir, case):
    endo, epi, pattern = make_bad_input(case, workdir)
    output = os.path.join(workdir, "bad.vtu")
    expect_failure(myomesh, ["--endo", endo, "--epi", epi, "--json", "-o", output], workdir,
                   pattern, status=1, output=output)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mode", choices=["help", "usage", "phantom", "phantom-default",
                                         "phantom-ellipsoid", "scale",
                                         "perfusion", "partial", "formats", "bad-input",
                                         "perfusion-formats", "phantom-quantification",
                                         "compression", "huge-pages"])
    parser.add_argument("--myomesh", required=True)
    parser.add_argument("--workdir", required=True)
    parser.add_argument("--case")
    args = parser.parse_args()

    # A fresh directory per test: a file left by an earlier run must not make a check pass.
    shutil.rmtree(args.workdir, ignore_errors=True)
    os.makedirs(args.workdir)
    try:
        if args.mode == "help":
            mode_help(args.myomesh, args.workdir)
        elif args.mode == "usage":
            mode_usage(args.myomesh, args.workdir)
        elif args.mode == "phantom":
            mode_phantom(args.myomesh, args.workdir, "truncated")
        elif args.mode == "phantom-ellipsoid":
            mode_phantom(args.myomesh, args.workdir, "ellipsoid")
        elif args.mode == "phantom-default":
            mode_phantom_default(args.myomesh, args.workdir)
        elif args.mode == "scale":
            mode_scale(args.myomesh, args.workdir)
        elif args.mode == "perfusion-formats":
            mode_perfusion_formats(args.myomesh, args.workdir)
        elif args.mode == "phantom-quantification":
            mode_phantom_quantification(args.myomesh, args.workdir)
        elif args.mode == "perfusion":
            mode_perfusion(args.myomesh, args.workdir)
        elif args.mode == "partial":
            mode_partial(args.myomesh, args.workdir)
        elif args.mode == "huge-pages":
            mode_huge_pages(args.myomesh, args.workdir)
        elif args.mode == "compression":
            mode_compression(args.myomesh, args.workdir)
        elif args.mode == "formats":
            mode_formats(args.myomesh, args.workdir, args.case)
        elif args.mode == "bad-input":
            mode_bad_input(args.myomesh, args.workdir, args.case)
    except subprocess.TimeoutExpired as e:
        check(False, "myomesh did not finish within %d s: %s" % (TIMEOUT, e.cmd))
    if failures:
        print("%d check(s) failed" % len(failures), file=sys.stderr)
        return 1
    print("all checks passed", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

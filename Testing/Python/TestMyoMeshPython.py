"""The Python package from a fresh interpreter: import, the phantom -> mesher pipeline, the arrays
through vtkmodules.numpy_interface, progress and abort, the front output, and a .vtu round trip.

usage: TestMyoMeshPython.py --output OUT.vtu [--expect-package-dir DIR] [--expect-library-dir DIR]
Exits non-zero, listing every failed check, when anything is wrong.
"""
import argparse
import os
import sys

import numpy as np

import myomesh
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import VTK_TETRA
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def aborted_run_output(mesher, above, what):
    """Updates `mesher` with an observer that aborts once its progress passes `above` (what
    ParaView's Cancel does), capturing VTK's messages; checks there is no mesh and no message."""
    mesher.AddObserver(vtkCommand.ProgressEvent,
                       lambda algorithm, event: algorithm.GetProgress() > above and algorithm.SetAbortExecute(1))
    messages = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(messages)
    try:
        mesher.Update()
    finally:
        vtkOutputWindow.SetInstance(previous)
    check(mesher.GetOutput().GetNumberOfCells() == 0,
          "%s still gave %d tetrahedra" % (what, mesher.GetOutput().GetNumberOfCells()))
    check(messages.GetOutput() == "", "%s printed: %s" % (what, messages.GetOutput()))


def update_recording_progress(mesher, what):
    """Updates `mesher`, recording its progress events; checks they never go backwards and end
    at 1; returns them."""
    progress = []
    mesher.AddObserver(vtkCommand.ProgressEvent,
                       lambda algorithm, event: progress.append(algorithm.GetProgress()))
    mesher.Update()
    check(len(progress) >= 3 and progress[-1] == 1.0, "%s progress events: %s" % (what, progress[:10]))
    check(all(a <= b for a, b in zip(progress, progress[1:])), "%s progress goes backwards" % what)
    return progress


def phantom_mesher():
    """Phantom -> mesher; both returned, since VTK 9.2 Python crashes when a connected source is
    only referenced by the pipeline."""
    source = myomesh.vtkLeftVentricleSource()
    mesher = myomesh.vtkMyocardiumMesher()
    mesher.SetEndocardiumConnection(source.GetOutputPort(0))
    mesher.SetEpicardiumConnection(source.GetOutputPort(1))
    return source, mesher


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--output", required=True)
    parser.add_argument("--expect-package-dir",
                        help="the directory myomesh must be imported from (build or install tree)")
    parser.add_argument("--expect-library-dir",
                        help="the directory libMyoMeshFilters.so must be loaded from (its RPATH)")
    args = parser.parse_args()

    # The package imported is the one meant (not another copy on sys.path).
    package_dir = os.path.dirname(os.path.realpath(myomesh.__file__))
    if args.expect_package_dir:
        expected = os.path.realpath(os.path.join(args.expect_package_dir, "myomesh"))
        check(package_dir == expected, "myomesh imported from %s, not %s" % (package_dir, expected))
    check(isinstance(myomesh.__version__, str) and myomesh.__version__, "no myomesh.__version__")
    if args.expect_library_dir:
        # The shared library the extension module loaded (an installed copy must not fall back on
        # the build tree's).
        with open("/proc/self/maps") as maps:
            loaded = {os.path.realpath(line.split()[-1]) for line in maps
                      if "libMyoMeshFilters" in line}
        expected_dir = os.path.realpath(args.expect_library_dir)
        check(loaded and all(os.path.dirname(path) == expected_dir for path in loaded),
              "libMyoMeshFilters loaded from %s, not %s" % (sorted(loaded), expected_dir))

    source, mesher = phantom_mesher()
    check(isinstance(mesher, vtkAlgorithm), "vtkMyocardiumMesher is no vtkAlgorithm in Python")
    check(mesher.GetNumberOfInputPorts() == 3 and mesher.GetNumberOfOutputPorts() == 2,
          "ports: %d in, %d out" % (mesher.GetNumberOfInputPorts(), mesher.GetNumberOfOutputPorts()))
    check(mesher.GetMaximumNumberOfSteps() == -1 and mesher.GetMaximumCavityGrowth() == 8
          and mesher.GetMaximumTestsPerFace() == 2000 and mesher.GetMaximumFrontWallThickness() == 4.0
          and mesher.GetSubdivisionCriterion() == mesher.VERTEX_VARIANCE
          and mesher.GetInterpolationErrorThreshold() == 5.0
          and mesher.GetSubdivisionEdge() == mesher.LONGEST_EDGE
          and not mesher.GetRelocateInteriorPoints() and mesher.GetRelocationQualityFloor() == 0.3
          and mesher.GetMaximumEdgeLength() == 0.0, "unexpected defaults")

    progress = []
    mesher.AddObserver(vtkCommand.ProgressEvent,
                       lambda algorithm, event: progress.append(algorithm.GetProgress()))
    mesher.Update()

    # The arrays, as numpy arrays.
    mesh = dsa.WrapDataObject(mesher.GetOutput())
    n_cells = mesh.GetNumberOfCells()
    check(n_cells > 1000, "only %d tetrahedra" % n_cells)
    check(np.all(mesh.CellTypes == VTK_TETRA), "cells that are not tetrahedra")
    radius_ratio = mesh.CellData["RadiusRatio"]
    check(isinstance(radius_ratio, np.ndarray) and radius_ratio.shape == (n_cells,),
          "RadiusRatio is not one value per cell")
    check(np.all(radius_ratio > 0.0) and np.all(radius_ratio <= 1.0 + 1e-12),
          "RadiusRatio outside (0, 1]: %g..%g" % (radius_ratio.min(), radius_ratio.max()))
    check(np.all(mesh.CellData["MinDihedralAngle"] > 0.0), "a MinDihedralAngle <= 0")
    labels = mesh.PointData["SurfaceLabel"]
    check(set(np.unique(labels)) <= {0, 1, 2, 3} and {1, 2, 3} <= set(np.unique(labels)),
          "SurfaceLabel values %s" % np.unique(labels))
    fields = mesh.FieldData
    check(fields["NumberOfTetrahedra"][0] == n_cells, "NumberOfTetrahedra != number of cells")
    check(fields["Complete"][0] == 1, "the phantom run is not complete")
    check(abs(fields["RadiusRatioMean"][0] - radius_ratio.mean()) < 1e-9,
          "RadiusRatioMean %g != mean of RadiusRatio %g"
          % (fields["RadiusRatioMean"][0], radius_ratio.mean()))

    # Progress: reported, in order, ending at 1.
    check(len(progress) >= 3 and progress[-1] == 1.0, "progress events: %s" % progress[:10])
    check(all(a <= b for a, b in zip(progress, progress[1:])), "progress goes backwards")

    # Abort from a progress observer (what ParaView's Cancel does): no mesh, and no error
    # (a cancelled run is no failure of the pipeline).
    source2, aborting = phantom_mesher()
    aborted_run_output(aborting, 0.2, "an aborted run")

    # The quality mode meshes with lattice points through the wall, then refines and smooths: its
    # progress only goes forwards, and an abort late in it still gives no mesh.
    source4, quality = phantom_mesher()
    quality.SetTargetDihedralAngle(18.0)
    update_recording_progress(quality, "quality mode")
    wall = quality.GetOutput().GetFieldData().GetArray("WallPoints")
    check(wall is not None and wall.GetValue(0) > 0, "the quality mode used no wall points")
    source5, late = phantom_mesher()
    late.SetTargetDihedralAngle(18.0)
    aborted_run_output(late, 0.6, "a quality run aborted in its second half")

    # Relocation reports progress between 0.95 and 0.99 and stops on an abort there: no mesh.
    def relocating():
        source, mesher = phantom_mesher()
        mesher.SetPerfusionConnection(source.GetOutputPort(2))
        mesher.SetSubdivisionCriterionToInterpolationError()
        mesher.SetMaximumSubdivisionLevel(8)
        mesher.RelocateInteriorPointsOn()
        return source, mesher
    source6, moving = relocating()
    moving_progress = update_recording_progress(moving, "relocating run")
    relocated = moving.GetOutput().GetFieldData().GetArray("RelocatedPoints")
    check(relocated is not None and relocated.GetValue(0) > 0, "the relocating run moved no point")
    check(len([f for f in moving_progress if 0.95 < f < 1.0]) >= 2,
          "no progress during relocation: %s" % moving_progress[-10:])
    source7, stopping = relocating()
    aborted_run_output(stopping, 0.955, "a run aborted during relocation")

    # A stopped run: partial mesh and the front with exactly one active face.
    source3, stopped = phantom_mesher()
    stopped.SetMaximumNumberOfSteps(25)
    stopped.Update()
    front = dsa.WrapDataObject(stopped.GetOutputDataObject(1))
    check(stopped.GetOutput().GetNumberOfCells() == 25, "MaximumNumberOfSteps ignored")
    check(front.GetNumberOfCells() > 0 and int(np.sum(front.CellData["Active"])) == 1,
          "the front does not have exactly one active face")

    # .vtu round trip.
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetInputConnection(mesher.GetOutputPort(0))
    writer.SetFileName(args.output)
    check(writer.Write() == 1, "writing %s failed" % args.output)
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(args.output)
    reader.Update()
    back = dsa.WrapDataObject(reader.GetOutput())
    check(back.GetNumberOfCells() == n_cells, "%s has %d cells" % (args.output, back.GetNumberOfCells()))
    check(np.array_equal(back.CellData["RadiusRatio"], radius_ratio),
          "RadiusRatio changed through %s" % args.output)

    if failures:
        for failure in failures:
            print("FAILED:", failure, file=sys.stderr)
        return 1
    print("myomesh %s from %s: %d tetrahedra, mean radius ratio %.3f"
          % (myomesh.__version__, package_dir, n_cells, radius_ratio.mean()))
    return 0


if __name__ == "__main__":
    sys.exit(main())

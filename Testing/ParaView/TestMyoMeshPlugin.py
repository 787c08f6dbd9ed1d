"""The ParaView plugin in pvbatch/pvpython: loads it (LoadPlugin on the .so, or nothing when
PV_PLUGIN_PATH already did), creates the phantom and the mesher by their proxy names, checks the
proxies' properties and the output arrays, renders the mesh coloured by RadiusRatio and compares
the screenshot with a baseline PNG (vtkTesting, VTK's regression image comparison). The perfusion
part connects the phantom's third output (the synthetic SPECT) to the mesher's Perfusion input and
checks the new properties' defaults, the perfusion arrays and the quantification against the
phantom's true defect extent.

usage: pvbatch TestMyoMeshPlugin.py --baseline B.png --output-dir DIR [--plugin MyoMesh.so]
Without --plugin the proxies must already be known (PV_PLUGIN_PATH / PV_PLUGIN_CONFIG_FILE).
"""
import argparse
import os
import sys

from paraview import servermanager
from paraview import simple
from vtkmodules.vtkTestingRendering import vtkTesting

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    return array.GetTuple1(0) if array is not None and array.GetNumberOfTuples() else None


def close(value, expected, tolerance=1e-9):
    if isinstance(expected, str):  # an enumeration: its entry's text
        return getattr(value, "GetData", lambda: value)() == expected
    return value is not None and abs(value - expected) <= tolerance * max(1.0, abs(expected))


def check_defaults(proxy, label, defaults):
    """Each property exists, has the class's default value and is documented."""
    for name, expected in defaults.items():
        prop = proxy.GetProperty(name)
        check(prop is not None, "%s has no property %s" % (label, name))
        if prop is None:
            continue
        check(close(proxy.GetPropertyValue(name), expected),
              "%s %s = %r, expected %r" % (label, name, proxy.GetPropertyValue(name), expected))
        check(prop.SMProperty.GetDocumentation() is not None, "%s %s undocumented" % (label, name))


def check_perfusion(proxies, phantom, unperfused_cells):
    """The perfusion side: the phantom's third output (the SPECT) and the mesher's perfusion
    properties (defaults, documentation, group), then phantom -> mesher with the Perfusion input
    connected: arrays, field data and the quantification against the phantom's truth."""
    # The phantom's new properties and their defaults (those of vtkLeftVentricleSource).
    phantom_defaults = {
        "PerfusionDimension": 64, "PerfusionVoxelSize": 2.56, "PerfusionFWHM": 4.8,
        "MyocardialUptake": 100.0, "BloodUptake": 15.0, "BackgroundUptake": 5.0,
        "DefectAngle": 30.0, "DefectTransmurality": 1.0, "DefectSeverity": 60.0,
        "PoissonNoise": 0, "NoiseSeed": 0}
    check_defaults(phantom, "phantom", phantom_defaults)
    check([round(v, 12) for v in phantom.DefectDirection] == [1.0, 0.0, -0.8],
          "DefectDirection %s" % list(phantom.DefectDirection))
    check(phantom.GetProperty("DefectDirection").SMProperty.GetDocumentation() is not None,
          "DefectDirection undocumented")
    phantom_groups = [phantom.SMProxy.GetPropertyGroup(i).GetXMLLabel()
                      for i in range(phantom.SMProxy.GetNumberOfPropertyGroups())]
    check("Perfusion SPECT" in phantom_groups and "Perfusion Defect" in phantom_groups,
          "phantom property groups %s" % phantom_groups)

    # Output port 2, named Perfusion: the 64^3 SPECT with Counts and the truth in field data.
    ports = [phantom.SMProxy.GetOutputPortName(i)
             for i in range(phantom.SMProxy.GetNumberOfOutputPorts())]
    check(ports == ["Endocardium", "Epicardium", "Perfusion"], "phantom output ports %s" % ports)
    spect_info = phantom.GetDataInformation(2)
    check(spect_info.GetDataClassName() == "vtkImageData"
          and spect_info.GetNumberOfPoints() == 64 ** 3,
          "Perfusion output: %s with %d points"
          % (spect_info.GetDataClassName(), spect_info.GetNumberOfPoints()))
    check("Counts" in simple.OutputPort(phantom, 2).PointData.keys(), "no Counts on the SPECT")
    spect = servermanager.Fetch(phantom, None, None, 2)
    true_extent = field(spect, "TrueDefectExtent")
    true_volume = field(spect, "TrueMyocardialVolumeML")
    check(true_extent is not None and 5.0 < true_extent < 20.0,
          "TrueDefectExtent %r" % true_extent)
    check(true_volume is not None and 2.5 < true_volume < 4.0,
          "TrueMyocardialVolumeML %r" % true_volume)
    check(close(field(spect, "TrueDefectSeverity"), 60.0), "TrueDefectSeverity")

    # The mesher's perfusion properties: defaults (the class's), documentation, one group.
    plain = proxies["MyocardiumMesher"](Endocardium=simple.OutputPort(phantom, 0),
                                        Epicardium=simple.OutputPort(phantom, 1))
    mesher_defaults = {
        "PerfusionReference": 0.0, "DefectThreshold": 60.0, "PerfusionVarianceThreshold": 100.0,
        "MaximumSubdivisionLevel": 3, "MinimumEdgeLength": 0.0, "SubdivisionCriterion": "Vertex variance (paper)",
        "InterpolationErrorThreshold": 5.0, "SubdivisionEdge": "Longest edge", "RelocateInteriorPoints": 0,
        "RelocationQualityFloor": 0.3, "ComputePerfusionError": 0}
    check_defaults(plain, "mesher", mesher_defaults)
    # Without a Perfusion input the array list is empty and the name stays '' (active scalars).
    check(plain.PerfusionArrayName == "", "PerfusionArrayName %r" % plain.PerfusionArrayName)
    check(plain.GetProperty("PerfusionArrayName").SMProperty.GetDocumentation() is not None,
          "PerfusionArrayName undocumented")
    groups = {}
    for i in range(plain.SMProxy.GetNumberOfPropertyGroups()):
        group = plain.SMProxy.GetPropertyGroup(i)
        groups[group.GetXMLLabel()] = sorted(
            plain.SMProxy.GetPropertyName(group.GetProperty(j))
            for j in range(group.GetNumberOfProperties()))
    check(groups.get("Perfusion") == sorted(["PerfusionArrayName"] + list(mesher_defaults)),
          "property group Perfusion: %s" % groups)
    # No perfusion: no perfusion arrays, no refinement.
    plain.UpdatePipeline()
    check("PerfusionPercent" not in plain.PointData.keys(), "perfusion arrays without an image")
    simple.Delete(plain)

    # phantom -> mesher with the SPECT on the Perfusion input (the phantom has been updated, so
    # the array list knows Counts and makes it the default).
    perfused = proxies["MyocardiumMesher"](Endocardium=simple.OutputPort(phantom, 0),
                                           Epicardium=simple.OutputPort(phantom, 1),
                                           Perfusion=simple.OutputPort(phantom, 2))
    names = perfused.GetProperty("PerfusionArrayName").Available
    check(names == ["Counts"], "array list of the Perfusion input: %s" % names)
    check(perfused.PerfusionArrayName in ("", "Counts"),
          "PerfusionArrayName %r" % perfused.PerfusionArrayName)
    perfused.UpdatePipeline()
    n_cells = perfused.GetDataInformation(0).GetNumberOfCells()
    point_arrays = perfused.PointData.keys()
    cell_arrays = perfused.CellData.keys()
    for name in ("Perfusion", "PerfusionPercent", "PerfusionValid"):
        check(name in point_arrays, "no point array %s (have %s)" % (name, point_arrays))
    for name in ("PerfusionMean", "PerfusionVariance"):
        check(name in cell_arrays, "no cell array %s (have %s)" % (name, cell_arrays))
    if "PerfusionValid" in point_arrays:
        check(perfused.PointData["PerfusionValid"].GetRange() == (1.0, 1.0),
              "points outside the phantom's image")
    if "PerfusionPercent" in point_arrays:
        low, high = perfused.PointData["PerfusionPercent"].GetRange()
        # The blurred defect (60 % reduction) is well below the 60 % threshold at its centre;
        # the 95th-percentile reference leaves a few points above 100 %.
        check(0.0 < low < 50.0 and 100.0 < high < 130.0,
              "PerfusionPercent range %g..%g" % (low, high))
    mesh = servermanager.Fetch(perfused)
    refined = field(mesh, "NumberOfRefinedTetrahedra")
    check(refined is not None and refined > 0 and n_cells > unperfused_cells,
          "adaptive subdivision: %r refined, %d tetrahedra (%d without perfusion)"
          % (refined, n_cells, unperfused_cells))
    check(field(mesh, "NumberOfTetrahedra") == n_cells, "NumberOfTetrahedra after refinement")
    volume = field(mesh, "MyocardialVolumeML")
    check(volume is not None and abs(volume - true_volume) < 0.03 * true_volume,
          "MyocardialVolumeML %r (true %r)" % (volume, true_volume))
    extent = field(mesh, "DefectExtent")
    # Clinical blur (FWHM 12 mm at human size) widens the apparent defect (this test prints the
    # value: 16.5 % against the true 10.0 % with the default refinement): 3 to 10 points wider.
    check(extent is not None and true_extent + 3.0 < extent < true_extent + 10.0,
          "DefectExtent %r with blur (true %r)" % (extent, true_extent))
    defect_volume = field(mesh, "DefectVolumeML")
    check(defect_volume is not None and close(defect_volume, volume * extent / 100.0, 1e-6),
          "DefectVolumeML %r is not DefectExtent %% of %r" % (defect_volume, volume))
    severity = field(mesh, "DefectSeverity")
    check(severity is not None and 40.0 < severity < 100.0, "DefectSeverity %r" % severity)
    check(close(field(mesh, "DefectThreshold"), 60.0), "DefectThreshold field")
    for name in ("MeanPerfusionPercent", "TotalPerfusionDeficit", "PerfusionReference"):
        check(field(mesh, name) is not None, "no field data %s" % name)
    check(field(mesh, "PerfusionL2Error") is None, "PerfusionL2Error computed by default")

    # The properties reach the class: a lower threshold gives a smaller defect, level 0 no
    # refinement, the error on request, and the explicit array name the same mesh.
    perfused.DefectThreshold = 40.0
    perfused.UpdatePipeline()
    lower = field(servermanager.Fetch(perfused), "DefectExtent")
    check(lower is not None and lower < extent, "DefectThreshold 40: extent %r" % lower)
    perfused.DefectThreshold = 60.0
    perfused.PerfusionArrayName = "Counts"
    perfused.MaximumSubdivisionLevel = 0
    perfused.ComputePerfusionError = 1
    perfused.UpdatePipeline()
    mesh = servermanager.Fetch(perfused)
    check(mesh.GetNumberOfCells() == unperfused_cells and field(mesh, "NumberOfRefinedTetrahedra") == 0,
          "MaximumSubdivisionLevel 0 still refines (%d tetrahedra)" % mesh.GetNumberOfCells())
    l2 = field(mesh, "PerfusionL2Error")
    check(l2 is not None and 0.0 < l2 < 50.0, "PerfusionL2Error %r" % l2)
    simple.Delete(perfused)

    # The ideal phantom (no blur): the measured extent is close to the true one.
    ideal = proxies["LeftVentriclePhantom"](PerfusionFWHM=0.0)
    ideal_mesher = proxies["MyocardiumMesher"](Endocardium=simple.OutputPort(ideal, 0),
                                               Epicardium=simple.OutputPort(ideal, 1),
                                               Perfusion=simple.OutputPort(ideal, 2))
    ideal_mesher.UpdatePipeline()
    ideal_extent = field(servermanager.Fetch(ideal_mesher), "DefectExtent")
    ideal_truth = field(servermanager.Fetch(ideal, None, None, 2), "TrueDefectExtent")
    check(ideal_extent is not None and abs(ideal_extent - ideal_truth) < 3.0,
          "ideal phantom: DefectExtent %r, true %r" % (ideal_extent, ideal_truth))
    # No defect (DefectAngle 0): neither true nor measured.
    ideal.DefectAngle = 0.0
    ideal_mesher.UpdatePipeline()
    check(field(servermanager.Fetch(ideal, None, None, 2), "TrueDefectExtent") == 0.0
          and field(servermanager.Fetch(ideal_mesher), "DefectExtent") == 0.0,
          "DefectAngle 0 still gives a defect")
    print("perfusion: blurred extent %.3f %%, ideal %.3f %% (true %.3f %%)"
          % (extent, ideal_extent, ideal_truth))
    simple.Delete(ideal_mesher)
    simple.Delete(ideal)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--plugin")
    parser.add_argument("--baseline", required=True)
    parser.add_argument("--output-dir", required=True)
    parser.add_argument("--threshold", type=float, default=0.05)
    args = parser.parse_args()
    # vtkTesting puts a relative baseline path under its data root: make both absolute.
    args.baseline = os.path.abspath(args.baseline)
    args.output_dir = os.path.abspath(args.output_dir)
    os.makedirs(args.output_dir, exist_ok=True)

    # The proxies' constructor functions end up in paraview.simple, whether LoadPlugin (without
    # ns) or PV_PLUGIN_PATH at start-up loaded the plugin.
    if args.plugin:
        simple.LoadPlugin(args.plugin, remote=False)
    proxies = vars(simple)
    # By their XML names: a KeyError when the plugin is absent.
    phantom = proxies["LeftVentriclePhantom"]()
    mesher = proxies["MyocardiumMesher"](Endocardium=simple.OutputPort(phantom, 0),
                                         Epicardium=simple.OutputPort(phantom, 1))

    # Properties and defaults as documented in the XML.
    check(mesher.Objective == "Distance / RadiusRatio^2 (paper)", "Objective %r" % mesher.Objective)
    check(mesher.MaximumNumberOfSteps == -1 and mesher.MaximumCavityGrowth == 8 and mesher.Seed == 0,
          "defaults %s %s %s" % (mesher.MaximumNumberOfSteps, mesher.MaximumCavityGrowth, mesher.Seed))
    check(mesher.Perfusion is None, "Perfusion is not optional/empty")
    for name in ("Endocardium", "Epicardium", "Perfusion"):
        check(mesher.GetProperty(name) is not None
              and mesher.GetProperty(name).SMProperty.IsA("vtkSMInputProperty"),
              "no input property %s" % name)
    check(phantom.Shape == "Truncated ellipsoid" and phantom.Scale == 1.0, "phantom defaults")
    check(abs(mesher.FrontPointRadiusRatio - 0.1) < 1e-12, "FrontPointRadiusRatio %s" % mesher.FrontPointRadiusRatio)
    check(mesher.MaximumTestsPerFace == 2000, "MaximumTestsPerFace %s" % mesher.MaximumTestsPerFace)
    check(mesher.MaximumFrontWallThickness == 4.0, "MaximumFrontWallThickness %s" % mesher.MaximumFrontWallThickness)
    check(mesher.MaximumEdgeLength == 0.0, "MaximumEdgeLength %s" % mesher.MaximumEdgeLength)
    check(mesher.TargetDihedralAngle == 0.0, "TargetDihedralAngle %s" % mesher.TargetDihedralAngle)
    check(abs(mesher.SliverRadiusRatio - 0.01) < 1e-12, "SliverRadiusRatio %s" % mesher.SliverRadiusRatio)
    for name in ("MaximumCavityGrowth", "MaximumTestsPerFace", "MaximumFrontWallThickness", "Seed", "MaximumNumberOfSteps",
                 "FrontPointRadiusRatio", "MaximumEdgeLength", "TargetDihedralAngle",
                 "SliverRadiusRatio"):
        check(mesher.GetProperty(name).SMProperty.GetDocumentation() is not None,
              "%s has no documentation" % name)

    mesher.Seed = 0
    mesher.UpdatePipeline()
    info = mesher.GetDataInformation(0)
    n_cells = info.GetNumberOfCells()
    check(n_cells > 1000, "%d tetrahedra" % n_cells)
    cell_arrays = mesher.CellData
    for name in ("RadiusRatio", "MinDihedralAngle", "Origin"):
        check(name in cell_arrays.keys(), "no cell array %s (have %s)" % (name, cell_arrays.keys()))
    if "RadiusRatio" in cell_arrays.keys():
        low, high = cell_arrays["RadiusRatio"].GetRange()
        check(0.0 < low <= high <= 1.0, "RadiusRatio range %g..%g" % (low, high))
    check("SurfaceLabel" in mesher.PointData.keys(), "no point array SurfaceLabel")
    # The mesh itself on the client: the field data's count agrees with the cells.
    mesh = servermanager.Fetch(mesher)
    check(mesh.GetFieldData().GetArray("NumberOfTetrahedra").GetValue(0) == n_cells,
          "NumberOfTetrahedra disagrees with the cells")

    # A stopped run: the Front output has exactly one active face.
    stopped = proxies["MyocardiumMesher"](Endocardium=simple.OutputPort(phantom, 0),
                                          Epicardium=simple.OutputPort(phantom, 1),
                                          MaximumNumberOfSteps=30)
    stopped.UpdatePipeline()
    check(stopped.GetDataInformation(0).GetNumberOfCells() == 30, "MaximumNumberOfSteps ignored")
    front_arrays = simple.OutputPort(stopped, 1).CellData
    check("Active" in front_arrays.keys() and front_arrays["Active"].GetRange() == (0.0, 1.0),
          "the Front output has no Active marks")

    check_perfusion(proxies, phantom, n_cells)

    # The picture: the mesh clipped in half (ParaView's own crinkle clip), coloured by RadiusRatio.
    view = simple.CreateView("RenderView")
    view.ViewSize = [400, 400]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    clip = simple.Clip(Input=mesher, ClipType="Plane", Crinkleclip=1)
    clip.ClipType.Origin = [0.0, 0.0, 0.0]
    clip.ClipType.Normal = [0.0, 1.0, 0.0]
    display = simple.Show(clip, view)
    display.Representation = "Surface With Edges"
    display.EdgeColor = [0.15, 0.15, 0.15]
    simple.ColorBy(display, ("CELLS", "RadiusRatio"))
    lut = simple.GetColorTransferFunction("RadiusRatio")
    lut.ApplyPreset("Jet", True)
    lut.RescaleTransferFunction(0.0, 1.0)
    lut.AutomaticRescaleRangeMode = "Never"
    # Looking at the cut face (the clip keeps y < 0), long axis up.
    view.CameraPosition = [0.0, 90.0, 15.0]
    view.CameraFocalPoint = [0.0, 0.0, -7.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera(False)
    simple.Render(view)
    image = os.path.join(args.output_dir, os.path.basename(args.baseline))
    simple.SaveScreenshot(image, view, ImageResolution=[400, 400])

    testing = vtkTesting()
    for argument in ("-V", args.baseline, "-T", args.output_dir):
        testing.AddArgument(argument)
    if testing.RegressionTest(image, args.threshold) != vtkTesting.PASSED:
        failures.append("screenshot %s differs from %s (see %s)"
                        % (image, args.baseline, args.output_dir))
    # The view goes before the interpreter exits (left to Python's shutdown, its render window is
    # torn down after the GL context and X aborts the process with GLXBadContext).
    simple.Delete(view)
    del view

    for failure in failures:
        print("FAILED:", failure, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

"""Two meshes side by side, cut at x = 0 (whole cells, seen from +x), coloured by MinDihedralAngle
(0-40 degrees).

    /usr/bin/python3 scripts/quality_picture.py LEFT.vtu RIGHT.vtu OUT.png ["left title" "right title"]

Run under xvfb-run where there is no display. It made docs/quality-mode-dihedral.png from the
benchmark's land-m, meshed with --method delaunay and with --target-dihedral-angle 18 as well.
"""
import sys

import vtk


def cut_actor(path, lut):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    plane = vtk.vtkPlane()
    plane.SetOrigin(0, 0, 0)
    plane.SetNormal(1, 0, 0)
    # Whole cells on one side of the plane, so the tets themselves show in the cut.
    keep = vtk.vtkExtractGeometry()
    keep.SetInputConnection(reader.GetOutputPort())
    keep.SetImplicitFunction(plane)
    keep.ExtractInsideOn()
    keep.ExtractBoundaryCellsOn()
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputConnection(keep.GetOutputPort())
    mapper = vtk.vtkDataSetMapper()
    mapper.SetInputConnection(surface.GetOutputPort())
    mapper.SetScalarModeToUseCellFieldData()
    mapper.SelectColorArray("MinDihedralAngle")
    mapper.SetLookupTable(lut)
    mapper.SetScalarRange(0, 40)
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().EdgeVisibilityOn()
    actor.GetProperty().SetLineWidth(0.5)
    return actor


def main():
    left, right, out = sys.argv[1:4]
    titles = sys.argv[4:6] if len(sys.argv) >= 6 else [left, right]
    lut = vtk.vtkLookupTable()
    lut.SetHueRange(0.0, 0.67)  # red (flat) to blue (good)
    lut.SetTableRange(0, 40)
    lut.Build()
    window = vtk.vtkRenderWindow()
    window.SetSize(1400, 760)
    window.SetOffScreenRendering(1)
    camera = None
    for k, (path, title) in enumerate(zip((left, right), titles)):
        renderer = vtk.vtkRenderer()
        renderer.SetViewport(0.5 * k, 0.0, 0.5 * k + 0.5, 1.0)
        renderer.SetBackground(1, 1, 1)
        renderer.AddActor(cut_actor(path, lut))
        text = vtk.vtkTextActor()
        text.SetInput(title)
        text.GetTextProperty().SetColor(0, 0, 0)
        text.GetTextProperty().SetFontSize(18)
        text.SetPosition(20, 720)
        renderer.AddActor2D(text)
        if camera is None:
            renderer.ResetCamera()
            camera = renderer.GetActiveCamera()
            camera.SetPosition(80, 0, 0)
            camera.SetFocalPoint(0, 0, -5)
            camera.SetViewUp(0, 0, 1)
            renderer.ResetCamera()
            camera.Zoom(1.2)
        else:
            renderer.SetActiveCamera(camera)
        if k == 1:
            bar = vtk.vtkScalarBarActor()
            bar.SetLookupTable(lut)
            bar.SetTitle("min dihedral (deg)")
            bar.GetTitleTextProperty().SetColor(0, 0, 0)
            bar.GetLabelTextProperty().SetColor(0, 0, 0)
            bar.SetNumberOfLabels(5)
            bar.SetPosition(0.86, 0.1)
            bar.SetWidth(0.12)
            bar.SetHeight(0.8)
            renderer.AddActor2D(bar)
        window.AddRenderer(renderer)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    main()

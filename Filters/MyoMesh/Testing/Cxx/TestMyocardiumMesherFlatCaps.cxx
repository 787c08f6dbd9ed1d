// Walls closed by flat caps, as a user builds them in a few lines of VTK: two capped cylinders
// (vtkCylinderSource) and an LV pair cut at the base and closed by vtkFillHolesFilter, each
// cap's plane below the other's. A cap's points are coplanar and nearly or exactly cocircular,
// so the Delaunay cells of the shell's points hold some triangulation of each cap, and seldom
// the one the input has.
//
// Both were refused by every run before 2026-12-21 (the cylinders, 40 points per ring: 130 of
// their 180 missing edges stayed missing and the front stalled in the gaps; the LV pair,
// 6 398 / 6 878 faces: 132 of 490). The recovery now flips in the plane of a cap (and of a
// cylinder's side rectangles), and where one side of a flip cannot be re-filled from its own
// vertices it takes one point: the first Delaunay start recovers every edge and meshes both.
#include "MyoMeshTestCases.h"
#include "MyoMeshTestValidation.h"
#include "vtkMyocardiumMesher.h"

#include "vtkCleanPolyData.h"
#include "vtkCylinderSource.h"
#include "vtkFillHolesFilter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"

#include <iostream>
#include <string>

namespace
{
using myomesh_test::FieldNumber;

vtkSmartPointer<vtkPolyData> Triangulated(vtkAlgorithmOutput* port)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(port);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->DeepCopy(clean->GetOutput());
  return surface;
}

vtkSmartPointer<vtkPolyData> Cylinder(double radius, double height, int resolution)
{
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetRadius(radius);
  cylinder->SetHeight(height);
  cylinder->SetResolution(resolution);
  cylinder->CappingOn();
  return Triangulated(cylinder->GetOutputPort());
}

// A UV sphere scaled to the ellipsoid (rs, rs, rl), cut at z = baseZ and closed there flat.
vtkSmartPointer<vtkPolyData> CappedLV(double rs, double rl, double baseZ)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(80);
  sphere->SetPhiResolution(60);
  vtkNew<vtkTransform> scale;
  scale->Scale(rs, rs, rl);
  vtkNew<vtkTransformPolyDataFilter> ellipsoid;
  ellipsoid->SetInputConnection(sphere->GetOutputPort());
  ellipsoid->SetTransform(scale);
  ellipsoid->Update();
  vtkSmartPointer<vtkPolyData> cut = myomesh_test::ClippedBelow(ellipsoid->GetOutput(), baseZ);
  vtkNew<vtkFillHolesFilter> fill;
  fill->SetInputData(cut);
  fill->SetHoleSize(1e6);
  return Triangulated(fill->GetOutputPort());
}

int Check(const std::string& name, vtkPolyData* endo, vtkPolyData* epi)
{
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
  const myomesh_test::MeshCheck check = myomesh_test::MeshByDelaunayStart(endo, epi, mesh);
  std::cout << name << " (" << endo->GetNumberOfPolys() << " / " << epi->GetNumberOfPolys()
            << " faces): " << myomesh_test::Summary(check) << "\n";
  if (!check.valid)
  {
    std::cerr << name << ": invalid or empty mesh\n" << check.problems;
    return 1;
  }
  int failures = 0;
  const double attempts = FieldNumber(mesh, "MesherAttempts");
  const double recovered = FieldNumber(mesh, "RecoveredShellEdges");
  const double unrecovered = FieldNumber(mesh, "UnrecoveredShellEdges");
  std::cout << "  runs " << attempts << ", shell edges recovered " << recovered << ", left "
            << unrecovered << "\n";
  if (attempts != 1)
  {
    std::cerr << name << ": meshed in run " << attempts << ", not the first\n";
    ++failures;
  }
  if (!(recovered > 0) || unrecovered != 0)
  {
    std::cerr << name << ": the recovery did not put back every missing edge\n";
    ++failures;
  }
  return failures;
}
}

int TestMyocardiumMesherFlatCaps(int, char*[])
{
  int failures = 0;
  failures += Check("capped cylinders, 40 points per ring", Cylinder(8, 16, 40), Cylinder(12, 20, 40));
  failures += Check("LV pair capped flat (vtkFillHolesFilter)", CappedLV(22, 45, 20), CappedLV(30, 52, 30));
  return failures == 0 ? 0 : 1;
}

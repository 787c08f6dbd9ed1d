// Surfaces as a segmentation gives them: the isosurface of a voxel mask (vtkFlyingEdges3D),
// smoothed, decimated and clipped at the base plane with VTK's own filters, the usual way from a
// labelled image to the two walls. Such surfaces have what the analytic cases lack: triangles
// of every shape, pairs of faces meeting at nearly 180 degrees, points on grid planes.
//
// Two of scripts/segmentation_cases.py's cases, built the same way here: s5 (0.7 mm voxels), whose
// nearly coplanar epicardial strips the boundary recovery's patch step puts back, so that the
// first Delaunay start leaves nothing to the front (until 2026-12-21 it left two shell edges
// missing, which this test would report), and s4 (90 % decimated), where the front's cavity
// stage needs its last resort. The surfaces come from VTK's filters, whose exact output another
// VTK version may change: for s4 the test then says that it no longer reaches the last resort,
// rather than passing without covering it; the patch step itself is checked on fixed shells in
// MyoMeshCore-TestBoundaryRecovery.
#include "MyoMeshTestCases.h"
#include "MyoMeshTestValidation.h"
#include "vtkMyocardiumMesher.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkQuadricDecimation.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <cmath>
#include <iostream>

namespace
{
using myomesh_test::FieldNumber;
// A prolate ellipsoid's "radius" (1 on its surface) sampled on a voxel grid over
// [-40, 40] x [-40, 40] x [-60, 20] mm; the wall is the isosurface at 1.
vtkSmartPointer<vtkImageData> Mask(double spacing, double rs, double rl)
{
  const double lo[3] = { -40, -40, -60 }, hi[3] = { 40, 40, 20 };
  int n[3];
  for (int k = 0; k < 3; ++k)
  {
    n[k] = static_cast<int>(std::ceil((hi[k] - lo[k]) / spacing)) + 1;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n);
  image->SetOrigin(lo[0], lo[1], lo[2]);
  image->SetSpacing(spacing, spacing, spacing);
  vtkNew<vtkFloatArray> values;
  values->SetName("radius");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n[0]) * n[1] * n[2]);
  vtkIdType id = 0;
  for (int k = 0; k < n[2]; ++k)
  {
    const double z = lo[2] + spacing * k;
    for (int j = 0; j < n[1]; ++j)
    {
      const double y = lo[1] + spacing * j;
      for (int i = 0; i < n[0]; ++i, ++id)
      {
        const double x = lo[0] + spacing * i;
        const double r = std::sqrt((x / rs) * (x / rs) + (y / rs) * (y / rs) + (z / rl) * (z / rl));
        values->SetValue(id, static_cast<float>(r));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkPolyData> Wall(vtkImageData* mask, double decimation, double baseZ)
{
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(mask);
  contour->SetValue(0, 1.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  vtkNew<vtkPolyDataConnectivityFilter> largest;
  largest->SetInputConnection(contour->GetOutputPort());
  largest->SetExtractionModeToLargestRegion();
  vtkNew<vtkWindowedSincPolyDataFilter> smooth;
  smooth->SetInputConnection(largest->GetOutputPort());
  smooth->SetNumberOfIterations(20);
  smooth->SetPassBand(0.05);
  smooth->NonManifoldSmoothingOn();
  smooth->NormalizeCoordinatesOn();
  smooth->FeatureEdgeSmoothingOff();
  smooth->BoundarySmoothingOff();
  vtkNew<vtkQuadricDecimation> decimate;
  decimate->SetInputConnection(smooth->GetOutputPort());
  decimate->SetTargetReduction(decimation);
  decimate->VolumePreservationOn();
  decimate->Update();
  return myomesh_test::ClippedBelow(decimate->GetOutput(), baseZ);
}

// scripts/segmentation_cases.py's case with this voxel size and decimation (base cut at 5 mm,
// smoothed 20 times), meshed by the Delaunay start or by default; false when the generator made
// fewer triangles than the case needs or the mesh is not valid.
bool MeshCase(const char* name, double spacing, double decimation, bool delaunayStart,
  vtkSmartPointer<vtkUnstructuredGrid>& mesh, myomesh_test::MeshCheck& check)
{
  vtkSmartPointer<vtkPolyData> endo = Wall(Mask(spacing, 22, 45), decimation, 5.0);
  vtkSmartPointer<vtkPolyData> epi = Wall(Mask(spacing, 30, 52), decimation, 5.0);
  std::cout << name << ": " << endo->GetNumberOfPolys() << " endocardial and "
            << epi->GetNumberOfPolys() << " epicardial triangles\n";
  if (endo->GetNumberOfPolys() < 1000 || epi->GetNumberOfPolys() < 1000)
  {
    std::cerr << name << ": the generator made fewer triangles than the case needs\n";
    return false;
  }
  if (delaunayStart)
  {
    check = myomesh_test::MeshByDelaunayStart(endo, epi, mesh);
  }
  else
  {
    vtkNew<vtkMyocardiumMesher> mesher;
    mesher->SetEndocardiumData(endo);
    mesher->SetEpicardiumData(epi);
    mesher->Update();
    mesh = mesher->GetOutput();
    check = myomesh_test::CheckMyocardiumMesh(endo, epi, mesh);
  }
  std::cout << name << ": " << myomesh_test::Summary(check) << "\n";
  if (!check.valid)
  {
    std::cerr << name << ": invalid or empty mesh\n" << check.problems;
    return false;
  }
  return true;
}
}

int TestMyocardiumMesherSegmentation(int, char*[])
{
  int failures = 0;
  // s5: two strips of nearly coplanar epicardial triangles (normals within 3 degrees) whose
  // edges every Delaunay start missed. Before 2026-12-21 the recovery left two of them missing
  // and the front closed the gap with the cavity stage's last resort; the patch step
  // (BoundaryRecovery.cxx, RecoverPatch) now puts the strips back, so the first start's cells
  // are the whole mesh.
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
  myomesh_test::MeshCheck check;
  if (!MeshCase("s5", 0.7, 0.7, true, mesh, check))
  {
    return 1;
  }
  const double attempts = FieldNumber(mesh, "MesherAttempts");
  const double unrecovered = FieldNumber(mesh, "UnrecoveredShellEdges");
  const double cavities = FieldNumber(mesh, "NumberOfCavities");
  std::cout << "s5: runs " << attempts << ", unrecovered shell edges " << unrecovered
            << ", cavities " << cavities << "\n";
  if (attempts != 1 || unrecovered != 0 || cavities != 0)
  {
    std::cerr << "s5: the first Delaunay start's recovery is not complete\n";
    ++failures;
  }
  // s4 (90 % decimated): meshed by default, the front's cavity stage needs its last resort on
  // small cavities nothing else closes.
  if (!MeshCase("s4", 1.0, 0.9, false, mesh, check))
  {
    return 1;
  }
  const double lastResort = FieldNumber(mesh, "CavityLastResortTetrahedra");
  std::cout << "s4: last-resort tets " << lastResort << "\n";
  if (!(lastResort > 0))
  {
    std::cerr << "s4: the cavity stage's last resort was not used: the surfaces no longer make "
                 "the case this test is for\n";
    ++failures;
  }
  // The last resort's sliver must not survive: the sliver pass repairs it.
  if (!(check.radiusRatioMinimum > 1e-6))
  {
    std::cerr << "s4: a tet flatter than flatRadiusRatio is left: " << check.radiusRatioMinimum
              << "\n";
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}

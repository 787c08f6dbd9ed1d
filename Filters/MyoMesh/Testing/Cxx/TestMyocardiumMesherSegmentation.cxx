// Surfaces as a segmentation gives them: the isosurface of a voxel mask (vtkFlyingEdges3D),
// smoothed, decimated and clipped at the base plane with VTK's own filters, the usual way from a
// labelled image to the two walls. Such surfaces have what the analytic cases lack: triangles
// of every shape, pairs of faces meeting at nearly 180 degrees, points on grid planes.
//
// The case here (0.7 mm voxels, scripts/segmentation_cases.py's s5) was refused after 18 runs
// before 2026-12-20: every recovered Delaunay start left a cavity of four faces over two nearly
// coplanar epicardial triangles that only a tet of radius ratio 5e-7 closes. The cavity stage's
// last resort now takes it, and the first Delaunay start meshes the pair. The surfaces come from
// VTK's filters, whose exact output another VTK version may change: the test then says that the
// last resort was not reached, rather than passing without covering it.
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

vtkSmartPointer<vtkPolyData> Wall(vtkImageData* mask, double baseZ)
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
  decimate->SetTargetReduction(0.7);
  decimate->VolumePreservationOn();
  decimate->Update();
  return myomesh_test::ClippedBelow(decimate->GetOutput(), baseZ);
}
}

int TestMyocardiumMesherSegmentation(int, char*[])
{
  const double spacing = 0.7;
  vtkSmartPointer<vtkPolyData> endo = Wall(Mask(spacing, 22, 45), 5.0);
  vtkSmartPointer<vtkPolyData> epi = Wall(Mask(spacing, 30, 52), 5.0);
  std::cout << "segmentation surfaces: " << endo->GetNumberOfPolys() << " endocardial and "
            << epi->GetNumberOfPolys() << " epicardial triangles\n";
  int failures = 0;
  if (endo->GetNumberOfPolys() < 5000 || epi->GetNumberOfPolys() < 5000)
  {
    std::cerr << "the generator made fewer triangles than the case needs\n";
    return 1;
  }
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
  const myomesh_test::MeshCheck check = myomesh_test::MeshByDelaunayStart(endo, epi, mesh);
  std::cout << "Delaunay start: " << myomesh_test::Summary(check) << "\n";
  if (!check.valid)
  {
    std::cerr << "invalid or empty mesh\n" << check.problems;
    return 1;
  }
  const double attempts = FieldNumber(mesh, "MesherAttempts");
  const double lastResort = FieldNumber(mesh, "CavityLastResortTetrahedra");
  std::cout << "runs " << attempts << ", last-resort tets " << lastResort << "\n";
  if (attempts != 1)
  {
    std::cerr << "meshed in run " << attempts << ", not the first\n";
    ++failures;
  }
  if (!(lastResort > 0))
  {
    std::cerr << "the cavity stage's last resort was not used: the surfaces no longer make the "
                 "case this test is for\n";
    ++failures;
  }
  // The last resort's sliver must not survive: the sliver pass repairs it.
  if (!(check.radiusRatioMinimum > 1e-6))
  {
    std::cerr << "a tet flatter than flatRadiusRatio is left: " << check.radiusRatioMinimum << "\n";
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}

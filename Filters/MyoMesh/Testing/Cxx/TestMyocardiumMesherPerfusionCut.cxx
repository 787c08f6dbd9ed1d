// Regression image: the phantom ventricle meshed with the phantom's synthetic SPECT (output 2 of
// vtkLeftVentricleSource; the ideal image, without blur or noise, so that the defect has a sharp
// border: 100 % normal wall, 40 % defect) on the mesher's Perfusion input (default refinement),
// coloured by the point array PerfusionPercent and cut by the plane y = 0 through the long axis,
// which passes through the centre of the default defect (direction (1, 0, -0.8): the lateral wall
// towards the apex). The cut is a crinkle cut (whole tetrahedra) drawn with their edges, so the
// picture shows the wall, the defect (low PerfusionPercent, with the DefectThreshold isoline in
// black) and the adaptive subdivision concentrated where the perfusion changes.
#include "vtkLeftVentricleSource.h"
#include "vtkMyocardiumMesher.h"

#include "MyoMeshTestRendering.h"

#include "vtkActor.h"
#include "vtkContourFilter.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <iostream>

int TestMyocardiumMesherPerfusionCut(int argc, char* argv[])
{
  vtkNew<vtkLeftVentricleSource> phantom;
  phantom->SetPerfusionFWHM(0.0); // ideal image (the default blur smears the defect over the wall)
  vtkNew<vtkMyocardiumMesher> mesher;
  mesher->SetEndocardiumConnection(phantom->GetOutputPort(0));
  mesher->SetEpicardiumConnection(phantom->GetOutputPort(1));
  mesher->SetPerfusionConnection(phantom->GetOutputPort(2));
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  vtkDataArray* complete = mesh->GetFieldData()->GetArray("Complete");
  vtkDataArray* percent = mesh->GetPointData()->GetArray("PerfusionPercent");
  vtkDataArray* extent = mesh->GetFieldData()->GetArray("DefectExtent");
  vtkDataArray* refined = mesh->GetFieldData()->GetArray("NumberOfRefinedTetrahedra");
  if (mesh->GetNumberOfCells() == 0 || !complete || complete->GetTuple1(0) != 1.0 || !percent ||
    !extent || !refined || refined->GetTuple1(0) <= 0)
  {
    std::cerr << "The phantom was not meshed and refined with its perfusion ("
              << mesh->GetNumberOfCells() << " tetrahedra)" << std::endl;
    return EXIT_FAILURE;
  }
  const double truth =
    phantom->GetPerfusion()->GetFieldData()->GetArray("TrueDefectExtent")->GetTuple1(0);
  std::cout << mesh->GetNumberOfCells() << " tetrahedra (" << refined->GetTuple1(0)
            << " refined), DefectExtent " << extent->GetTuple1(0) << " % (true " << truth
            << " %)" << std::endl;

  const vtkSmartPointer<vtkPolyData> surface = myomesh_test::CutAtLongAxis(mesh);

  // Percent of the reference (the normal wall), 0 to 100 (values above are clamped), fixed so
  // that the colours mean the same in every run: blue the defect, red the normal wall.
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);
  lut->SetTableRange(0.0, 100.0);
  lut->SetNumberOfTableValues(256);
  lut->Build();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("PerfusionPercent");
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  mapper->InterpolateScalarsBeforeMappingOn();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.3, 0.3, 0.3);

  // The defect's border on the cut surface: the isoline at DefectThreshold (60 %).
  vtkNew<vtkContourFilter> border;
  border->SetInputData(surface);
  border->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "PerfusionPercent");
  border->SetValue(0, mesher->GetDefectThreshold());
  vtkNew<vtkPolyDataMapper> borderMapper;
  borderMapper->SetInputConnection(border->GetOutputPort());
  borderMapper->ScalarVisibilityOff();
  borderMapper->SetResolveCoincidentTopologyToPolygonOffset();
  vtkNew<vtkActor> borderActor;
  borderActor->SetMapper(borderMapper);
  borderActor->GetProperty()->SetColor(0.0, 0.0, 0.0);
  borderActor->GetProperty()->SetLineWidth(3.0);

  return myomesh_test::RenderCutViewAndCompare(argc, argv, lut, "Perfusion %", { actor, borderActor });
}

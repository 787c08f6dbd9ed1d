// Regression image: the meshed phantom ventricle coloured by RadiusRatio and cut by a plane
// through the long axis (the paper's Figure 10 view). The cut is a crinkle cut (whole tetrahedra,
// vtkExtractGeometry with boundary cells), so the picture shows the elements themselves through
// the wall, not a slice interpolated across them; a bad element is a red cell in the wall.
#include "vtkMyocardiumMesher.h"
#include "vtkLeftVentricleSource.h"

#include "MyoMeshTestRendering.h"

#include "vtkActor.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkUnstructuredGrid.h"

#include <iostream>

int TestMyocardiumMesherQualityCut(int argc, char* argv[])
{
  vtkNew<vtkLeftVentricleSource> phantom;
  vtkNew<vtkMyocardiumMesher> mesher;
  mesher->SetEndocardiumConnection(phantom->GetOutputPort(0));
  mesher->SetEpicardiumConnection(phantom->GetOutputPort(1));
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  vtkDataArray* complete = mesh->GetFieldData()->GetArray("Complete");
  if (mesh->GetNumberOfCells() == 0 || !complete || complete->GetTuple1(0) != 1.0)
  {
    std::cerr << "The phantom was not meshed completely (" << mesh->GetNumberOfCells()
              << " tetrahedra)" << std::endl;
    return EXIT_FAILURE;
  }

  const vtkSmartPointer<vtkPolyData> surface = myomesh_test::CutAtLongAxis(mesh);

  // 0 (degenerate) red to 1 (regular tetrahedron) blue, the range fixed so that the colours mean
  // the same in every run.
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.0, 0.667);
  lut->SetTableRange(0.0, 1.0);
  lut->SetNumberOfTableValues(10);
  lut->Build();

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("RadiusRatio");
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.15, 0.15, 0.15);

  return myomesh_test::RenderCutViewAndCompare(argc, argv, lut, "Radius ratio", { actor });
}

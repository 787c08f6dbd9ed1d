// The view both cut-plane image tests use: the mesh seen from +y on its cut face, a colour bar in a
// renderer of its own, compared with the test's baseline by vtkRegressionTestImage.
#pragma once

#include "vtkSmartPointer.h"

#include <initializer_list>

class vtkActor;
class vtkPolyData;
class vtkScalarsToColors;
class vtkUnstructuredGrid;

namespace myomesh_test
{
// The outer faces of the tetrahedra with a point on the y <= 0 side of the plane through the long
// axis: the cut both tests look at.
vtkSmartPointer<vtkPolyData> CutAtLongAxis(vtkUnstructuredGrid* mesh);

// Returns EXIT_SUCCESS or EXIT_FAILURE (argc/argv are the test's, for -V/-T/-I).
int RenderCutViewAndCompare(int argc, char* argv[], vtkScalarsToColors* colors, const char* title,
  std::initializer_list<vtkActor*> actors);
}

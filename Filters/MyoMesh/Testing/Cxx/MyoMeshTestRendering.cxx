#include "MyoMeshTestRendering.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkExtractGeometry.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPolyData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkScalarsToColors.h"
#include "vtkTextProperty.h"
#include "vtkUnstructuredGrid.h"

#include <cstdlib>

namespace myomesh_test
{
vtkSmartPointer<vtkPolyData> CutAtLongAxis(vtkUnstructuredGrid* mesh)
{
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0.0, 0.0, 0.0);
  plane->SetNormal(0.0, 1.0, 0.0);
  vtkNew<vtkExtractGeometry> cut;
  cut->SetInputData(mesh);
  cut->SetImplicitFunction(plane);
  cut->ExtractInsideOn();
  cut->ExtractBoundaryCellsOn();
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(cut->GetOutputPort());
  surface->Update();
  vtkSmartPointer<vtkPolyData> out = surface->GetOutput();
  return out;
}

int RenderCutViewAndCompare(int argc, char* argv[], vtkScalarsToColors* colors, const char* title,
  std::initializer_list<vtkActor*> actors)
{
  // The colour bar gets a renderer of its own to the right, so that it never covers the mesh.
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(colors);
  bar->SetTitle(title);
  bar->SetNumberOfLabels(6);
  bar->SetPosition(0.1, 0.1);
  bar->SetWidth(0.8);
  bar->SetHeight(0.8);
  bar->UnconstrainedFontSizeOn();
  bar->GetTitleTextProperty()->SetColor(0.0, 0.0, 0.0);
  bar->GetTitleTextProperty()->SetFontSize(14);
  bar->GetLabelTextProperty()->SetColor(0.0, 0.0, 0.0);
  bar->GetLabelTextProperty()->SetFontSize(12);
  vtkNew<vtkRenderer> barRenderer;
  barRenderer->SetViewport(0.8, 0.0, 1.0, 1.0);
  barRenderer->SetBackground(1.0, 1.0, 1.0);
  barRenderer->AddActor2D(bar);

  vtkNew<vtkRenderer> renderer;
  renderer->SetViewport(0.0, 0.0, 0.8, 1.0);
  for (vtkActor* actor : actors)
  {
    renderer->AddActor(actor);
  }
  renderer->SetBackground(1.0, 1.0, 1.0);
  // Looking at the cut face (from +y), long axis up, a little from above into the cavity.
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, -7.0);
  camera->SetPosition(0.0, 90.0, 15.0);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  camera->Zoom(1.15);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(500, 400);
  window->SetMultiSamples(0); // the same pixels with and without MSAA support
  window->AddRenderer(renderer);
  window->AddRenderer(barRenderer);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();

  const int result = vtkRegressionTestImage(window);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  return result == vtkRegressionTester::FAILED ? EXIT_FAILURE : EXIT_SUCCESS;
}
}

// Same input, same mesh: two fresh filters on separate copies of the surfaces, and one filter run
// twice, give bit-identical points, cells and arrays.
#include "MyoMeshTestCases.h"
#include "MyoMeshTestValidation.h"
#include "vtkMyocardiumMesher.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <cstring>
#include <iostream>

namespace
{
using namespace myomesh_test;

vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* surface)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(surface);
  return copy;
}

vtkSmartPointer<vtkUnstructuredGrid> Mesh(
  vtkMyocardiumMesher* mesher, vtkPolyData* endo, vtkPolyData* epi)
{
  mesher->SetEndocardiumData(endo);
  mesher->SetEpicardiumData(epi);
  mesher->Modified(); // a second run of the same filter must really run again
  mesher->Update();
  auto copy = vtkSmartPointer<vtkUnstructuredGrid>::New();
  copy->DeepCopy(mesher->GetOutput());
  return copy;
}

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// Every component of every tuple, bit for bit.
bool SameArray(vtkDataArray* a, vtkDataArray* b)
{
  if (!a && !b)
  {
    return true; // both missing (CheckMyocardiumMesh reports that)
  }
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents() ||
    a->GetDataType() != b->GetDataType())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < a->GetNumberOfComponents(); ++k)
    {
      if (!SameBits(a->GetComponent(i, k), b->GetComponent(i, k)))
      {
        return false;
      }
    }
  }
  return true;
}

// Returns what differs, empty when nothing does.
std::string Compare(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints() ||
    a->GetNumberOfCells() != b->GetNumberOfCells())
  {
    return "different sizes";
  }
  if (!SameArray(a->GetPoints()->GetData(), b->GetPoints()->GetData()))
  {
    return "different points";
  }
  vtkNew<vtkIdList> ia, ib;
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    a->GetCellPoints(c, ia);
    b->GetCellPoints(c, ib);
    if (a->GetCellType(c) != b->GetCellType(c) || ia->GetNumberOfIds() != ib->GetNumberOfIds() ||
      !std::equal(ia->begin(), ia->end(), ib->begin()))
    {
      return "different cell " + std::to_string(c);
    }
  }
  for (const char* name : { "RadiusRatio", "MinDihedralAngle", "Origin" })
  {
    if (!SameArray(a->GetCellData()->GetArray(name), b->GetCellData()->GetArray(name)))
    {
      return std::string("different cell array ") + name;
    }
  }
  if (!SameArray(
        a->GetPointData()->GetArray("SurfaceLabel"), b->GetPointData()->GetArray("SurfaceLabel")))
  {
    return "different SurfaceLabel";
  }
  vtkFieldData* fa = a->GetFieldData();
  vtkFieldData* fb = b->GetFieldData();
  if (fa->GetNumberOfArrays() != fb->GetNumberOfArrays())
  {
    return "different field data";
  }
  for (int i = 0; i < fa->GetNumberOfArrays(); ++i)
  {
    const char* name = fa->GetArrayName(i);
    if (!name || !SameArray(fa->GetArray(name), fb->GetArray(name)))
    {
      return std::string("different field data ") + (name ? name : "(unnamed)");
    }
  }
  return "";
}
}

int TestMyocardiumMesherDeterminism(int, char*[])
{
  int failures = 0;
  // Both methods: the Delaunay start depends on CGAL's spatial sort being the same every run.
  for (int method :
    { vtkMyocardiumMesher::ADVANCING_FRONT, vtkMyocardiumMesher::DELAUNAY_THEN_FRONT })
  for (const char* name : { "paper-phantom", "land-s", "box-grid", "box-rotated", "bumpy",
         "stl-soup", "schoenhardt-core" })
  {
    const SurfacePair c = MakeCase(name);
    vtkNew<vtkMyocardiumMesher> first, second;
    first->SetMethod(method);
    second->SetMethod(method);
    const auto a = Mesh(first, c.endocardium, c.epicardium);
    const auto b = Mesh(second, Copy(c.endocardium), Copy(c.epicardium));
    const auto again = Mesh(first, c.endocardium, c.epicardium);
    const MeshCheck check = CheckMyocardiumMesh(c.endocardium, c.epicardium, a);
    const std::string fresh = Compare(a, b);
    const std::string rerun = Compare(a, again);
    std::cout << name << " (method " << method << "): " << Summary(check)
              << "; fresh filter: " << (fresh.empty() ? "same" : fresh)
              << "; second run: " << (rerun.empty() ? "same" : rerun) << std::endl;
    // An empty mesh is trivially reproducible: it must be a real one.
    if (!check.valid || !fresh.empty() || !rerun.empty())
    {
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}

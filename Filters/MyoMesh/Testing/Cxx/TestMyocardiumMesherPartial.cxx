// MaximumNumberOfSteps: a stopped run returns a partial mesh that is correct as far as it goes
// (positive, non-overlapping tetrahedra, marked incomplete) and its front on output port 1; a limit
// above the mesh size changes nothing.
#include "MyoMeshTestCases.h"
#include "MyoMeshTestValidation.h"
#include "vtkMyocardiumMesher.h"

#include "MeshValidation.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <set>

namespace
{
using namespace myomesh_test;
using myomesh::Vec3;
using Face = std::array<Vec3, 3>; // a triangle by its sorted corner coordinates

Face FaceOf(vtkDataSet* data, vtkIdList* ids, int a, int b, int c)
{
  Face f;
  data->GetPoint(ids->GetId(a), f[0].data());
  data->GetPoint(ids->GetId(b), f[1].data());
  data->GetPoint(ids->GetId(c), f[2].data());
  std::sort(f.begin(), f.end());
  return f;
}

int CheckPartial(const SurfacePair& c, vtkIdType steps)
{
  int failures = 0;
  auto fail = [&](const std::string& what)
  {
    std::cerr << c.name << ", " << steps << " steps: " << what << std::endl;
    ++failures;
  };
  vtkNew<vtkMyocardiumMesher> mesher;
  mesher->SetEndocardiumData(c.endocardium);
  mesher->SetEpicardiumData(c.epicardium);
  mesher->SetMaximumNumberOfSteps(steps);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  auto* front = vtkPolyData::SafeDownCast(mesher->GetOutputDataObject(1));

  if (mesh->GetNumberOfCells() != steps)
  {
    fail("has " + std::to_string(mesh->GetNumberOfCells()) + " tets");
  }
  if (FieldNumber(mesh, "Complete") != 0.0)
  {
    fail("not marked incomplete");
  }

  // Positive, at most two per face, never folded: ValidateMesh with no expected boundary reports
  // every boundary face as extra and nothing else.
  std::vector<Vec3> points(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, points[i].data());
  }
  std::vector<myomesh::Tet> tets;
  std::map<Face, int> faceUses;
  vtkNew<vtkIdList> ids;
  for (vtkIdType t = 0; t < mesh->GetNumberOfCells(); ++t)
  {
    mesh->GetCellPoints(t, ids);
    if (mesh->GetCellType(t) != VTK_TETRA)
    {
      fail("cell " + std::to_string(t) + " is not a tetrahedron");
      continue;
    }
    tets.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2), ids->GetId(3) });
    for (const auto& f : { std::array<int, 3>{ 1, 2, 3 }, std::array<int, 3>{ 0, 2, 3 },
           std::array<int, 3>{ 0, 1, 3 }, std::array<int, 3>{ 0, 1, 2 } })
    {
      ++faceUses[FaceOf(mesh, ids, f[0], f[1], f[2])];
    }
  }
  const myomesh::ValidationReport report = myomesh::ValidateMesh(points, tets, {});
  if (report.nonPositiveTets || report.overusedFaces ||
    report.message.find("folded") != std::string::npos)
  {
    fail("partial mesh broken:\n" + report.message);
  }

  // The first tetrahedron stands on an epicardial triangle with an endocardial apex.
  auto* labels = mesh->GetPointData()->GetArray("SurfaceLabel");
  if (steps == 1 && labels && !c.open && mesh->GetNumberOfCells() == 1)
  {
    mesh->GetCellPoints(0, ids);
    int epi = 0, endo = 0;
    for (vtkIdType k = 0; k < 4; ++k)
    {
      const double l = labels->GetTuple1(ids->GetId(k));
      epi += l == 2;
      endo += l == 1;
    }
    if (epi != 3 || endo != 1)
    {
      fail("first tetrahedron is not an epicardial triangle with an endocardial node");
    }
  }

  // The front: one active face, and it contains every face the partial mesh exposes inside the
  // myocardium (a boundary face of the partial mesh that is no input triangle).
  if (!front || front->GetNumberOfPolys() == 0)
  {
    fail("no front on output port 1");
    return failures;
  }
  std::set<Face> frontFaces;
  vtkDataArray* active = front->GetCellData()->GetArray("Active");
  int activeFaces = 0;
  for (vtkIdType cell = 0; cell < front->GetNumberOfCells(); ++cell)
  {
    front->GetCellPoints(cell, ids);
    if (ids->GetNumberOfIds() == 3)
    {
      frontFaces.insert(FaceOf(front, ids, 0, 1, 2));
      activeFaces += active && active->GetTuple1(cell) != 0;
    }
  }
  if (activeFaces != 1)
  {
    fail("front has " + std::to_string(activeFaces) + " active faces (array Active)");
  }
  std::set<Face> inputFaces;
  for (vtkPolyData* s : { c.endocardium.Get(), c.epicardium.Get() })
  {
    for (vtkIdType cell = 0; cell < s->GetNumberOfCells(); ++cell)
    {
      s->GetCellPoints(cell, ids);
      inputFaces.insert(FaceOf(s, ids, 0, 1, 2));
    }
  }
  int missing = 0;
  for (const auto& f : faceUses)
  {
    missing += f.second == 1 && !inputFaces.count(f.first) && !frontFaces.count(f.first);
  }
  if (missing)
  {
    fail(std::to_string(missing) + " exposed faces of the partial mesh are not on the front");
  }
  std::cout << c.name << ", " << steps << " steps: " << mesh->GetNumberOfCells() << " tets, front "
            << front->GetNumberOfPolys() << " faces, " << front->GetNumberOfVerts()
            << " candidate vertices" << std::endl;
  return failures;
}
}

int TestMyocardiumMesherPartial(int, char*[])
{
  int failures = 0;
  for (const char* name : { "paper-phantom", "land-s" })
  {
    const SurfacePair c = MakeCase(name);
    for (vtkIdType steps : { 1, 10, 60 })
    {
      failures += CheckPartial(c, steps);
    }
    // A limit the mesh never reaches: complete, and the same mesh as without a limit.
    vtkNew<vtkMyocardiumMesher> limited, unlimited;
    for (vtkMyocardiumMesher* m : { limited.Get(), unlimited.Get() })
    {
      m->SetEndocardiumData(c.endocardium);
      m->SetEpicardiumData(c.epicardium);
    }
    limited->SetMaximumNumberOfSteps(100000000);
    limited->Update();
    unlimited->Update();
    const MeshCheck check = CheckMyocardiumMesh(c.endocardium, c.epicardium, limited->GetOutput());
    const MeshCheck reference =
      CheckMyocardiumMesh(c.endocardium, c.epicardium, unlimited->GetOutput());
    std::cout << name << ", high limit: " << Summary(check) << std::endl;
    if (!check.valid || !reference.valid ||
      limited->GetOutput()->GetNumberOfCells() != unlimited->GetOutput()->GetNumberOfCells() ||
      limited->GetOutput()->GetNumberOfPoints() != unlimited->GetOutput()->GetNumberOfPoints())
    {
      std::cerr << name << ": a limit above the mesh size changed the result" << std::endl;
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}

// The mesh check the other tests rely on must accept a valid mesh and reject each kind of broken
// one. The meshes here are made without the mesher: a block of cubes with a cavity, each cube cut
// into the six Kuhn tetrahedra (conforming across cubes), and the two walls read off its boundary.
// One block is closed (a 3x3x3 block without its centre cube), one open at the top (a 3x3x2 block
// without its top centre cube: the cavity opens through the base ring).
#include "MyoMeshTestCases.h"
#include "MyoMeshTestValidation.h"

#include "Predicates.h"
#include "Quality.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <set>

namespace
{
using namespace myomesh_test;
using myomesh::Tet;
using myomesh::Vec3;

struct Block
{
  std::vector<Vec3> points;
  std::vector<Tet> tets;
  std::vector<Triangle> endo, epi; // boundary faces of each wall (any orientation)
  std::vector<int> labels;         // SurfaceLabel each point must get
};

// n[0] x n[1] x n[2] unit cubes without `removed`, scale and offset applied to the coordinates.
Block MakeBlock(const std::array<int, 3>& n, const std::array<int, 3>& removed, bool open,
  double scale, const Vec3& offset)
{
  Block b;
  auto id = [&](int i, int j, int k) { return (k * (n[1] + 1) + j) * (n[0] + 1) + i; };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        b.points.push_back({ offset[0] + scale * i, offset[1] + scale * j, offset[2] + scale * k });
  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        if (std::array<int, 3>{ i, j, k } == removed)
        {
          continue;
        }
        for (const auto& p : perms)
        {
          // The Kuhn path from the cube's low corner to its high corner, one axis at a time.
          std::array<int, 3> g{ i, j, k };
          Tet t;
          t[0] = id(g[0], g[1], g[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++g[p[s]];
            t[s + 1] = id(g[0], g[1], g[2]);
          }
          if (myomesh::exact::Orient3D(
                b.points[t[0]], b.points[t[1]], b.points[t[2]], b.points[t[3]]) < 0)
          {
            std::swap(t[1], t[2]);
          }
          b.tets.push_back(t);
        }
      }
  // Boundary faces: used by one tetrahedron.
  std::map<std::array<myomesh::Id, 3>, std::pair<int, Triangle>> faces;
  for (const Tet& t : b.tets)
  {
    for (int o = 0; o < 4; ++o)
    {
      Triangle f{ t[(o + 1) % 4], t[(o + 2) % 4], t[(o + 3) % 4] };
      std::array<myomesh::Id, 3> key{ f[0], f[1], f[2] };
      std::sort(key.begin(), key.end());
      auto& e = faces[key];
      ++e.first;
      e.second = f;
    }
  }
  const double top = offset[2] + scale * n[2];
  auto onOuterBox = [&](const Triangle& f)
  {
    for (int d = 0; d < 3; ++d)
    {
      for (double plane : { offset[d], offset[d] + scale * n[d] })
      {
        if (std::all_of(f.begin(), f.end(), [&](vtkIdType v) { return b.points[v][d] == plane; }))
        {
          return true;
        }
      }
    }
    return false;
  };
  b.labels.assign(b.points.size(), 0);
  for (const auto& e : faces)
  {
    if (e.second.first != 1)
    {
      continue;
    }
    const Triangle& f = e.second.second;
    const bool onTop =
      std::all_of(f.begin(), f.end(), [&](vtkIdType v) { return b.points[v][2] == top; });
    if (open && onTop)
    {
      continue; // the base ring: made by the filter, not an input
    }
    (onOuterBox(f) ? b.epi : b.endo).push_back(f);
    for (vtkIdType v : f)
    {
      b.labels[v] = onOuterBox(f) ? 2 : 1;
    }
  }
  if (open)
  {
    for (std::size_t v = 0; v < b.points.size(); ++v)
    {
      if (b.labels[v] != 0 && b.points[v][2] == top)
      {
        b.labels[v] = 3; // on a base loop
      }
    }
  }
  return b;
}

std::vector<myomesh_test::Point> AsPoints(const std::vector<Vec3>& p)
{
  return { p.begin(), p.end() };
}

// The grid with every array of the filter's contract filled in as the filter must fill it.
vtkSmartPointer<vtkUnstructuredGrid> MakeGrid(const Block& b)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& p : b.points)
  {
    points->InsertNextPoint(p.data());
  }
  grid->SetPoints(points);
  vtkNew<vtkDoubleArray> rr, angle;
  rr->SetName("RadiusRatio");
  angle->SetName("MinDihedralAngle");
  vtkNew<vtkUnsignedCharArray> origin;
  origin->SetName("Origin");
  double sum = 0, minimum = 1, minimumAngle = 180, volume = 0;
  for (const Tet& t : b.tets)
  {
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    const Vec3 &p = b.points[t[0]], &q = b.points[t[1]], &r = b.points[t[2]], &s = b.points[t[3]];
    rr->InsertNextValue(myomesh::RadiusRatio(p, q, r, s));
    angle->InsertNextValue(myomesh::MinDihedralAngle(p, q, r, s));
    origin->InsertNextValue(0);
    sum += rr->GetValue(rr->GetNumberOfTuples() - 1);
    minimum = std::min(minimum, rr->GetValue(rr->GetNumberOfTuples() - 1));
    minimumAngle = std::min(minimumAngle, angle->GetValue(angle->GetNumberOfTuples() - 1));
    volume += myomesh::SignedVolume(p, q, r, s);
  }
  grid->GetCellData()->AddArray(rr);
  grid->GetCellData()->AddArray(angle);
  grid->GetCellData()->AddArray(origin);
  vtkNew<vtkUnsignedCharArray> labels;
  labels->SetName("SurfaceLabel");
  vtkIdType steiner = 0;
  for (int l : b.labels)
  {
    labels->InsertNextValue(static_cast<unsigned char>(l));
    steiner += l == 0;
  }
  grid->GetPointData()->AddArray(labels);
  const std::pair<const char*, double> fields[] = { { "NumberOfTetrahedra", double(b.tets.size()) },
    { "NumberOfPoints", double(b.points.size()) }, { "NumberOfSteinerPoints", double(steiner) },
    { "NumberOfAuxiliaryFrontFaces", 0 }, { "NumberOfCavities", 0 }, { "MeshingMethod", 0 },
    { "CavitiesClosedDirectly", 0 }, { "CavitiesClosedByFlip", 0 },
    { "CavitiesClosedBySteiner", 0 }, { "RadiusRatioMean", sum / b.tets.size() },
    { "RadiusRatioMinimum", minimum }, { "MinDihedralAngleMinimum", minimumAngle },
    { "MeshVolume", volume }, { "Complete", 1 } };
  for (const auto& f : fields)
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(f.first);
    a->InsertNextValue(f.second);
    grid->GetFieldData()->AddArray(a);
  }
  return grid;
}

int Expect(const char* what, const Block& b, vtkUnstructuredGrid* grid, bool valid,
  vtkPolyData* endo = nullptr, vtkPolyData* epi = nullptr)
{
  const auto endoSurface =
    endo ? vtkSmartPointer<vtkPolyData>(endo) : MakeSurface(AsPoints(b.points), b.endo);
  const auto epiSurface =
    epi ? vtkSmartPointer<vtkPolyData>(epi) : MakeSurface(AsPoints(b.points), b.epi);
  const MeshCheck check = CheckMyocardiumMesh(endoSurface, epiSurface, grid);
  const bool ok = check.valid == valid;
  if (ok)
  {
    // One line: the first problem found is the reason it was rejected.
    std::cout << "ok   " << what << ": "
              << (valid ? "valid" : check.problems.substr(0, check.problems.find('\n')))
              << std::endl;
  }
  else
  {
    std::cout << "FAIL " << what << " (expected " << (valid ? "valid" : "invalid")
              << "): " << Summary(check) << std::endl;
  }
  return ok ? 0 : 1;
}

// Applies `change` to a fresh grid of `b` and expects the check to reject it.
int ExpectInvalid(
  const char* what, const Block& b, const std::function<void(Block&, vtkUnstructuredGrid*)>& change)
{
  Block copy = b;
  auto grid = MakeGrid(copy);
  change(copy, grid);
  return Expect(what, b, grid, false);
}

void SetField(vtkUnstructuredGrid* grid, const char* name, double value)
{
  grid->GetFieldData()->GetArray(name)->SetTuple1(0, value);
}

// Replaces tetrahedron `t` by four cones from its centroid, a Steiner point (label 0).
void SplitAtCentroid(Block& b, std::size_t t)
{
  const Tet old = b.tets[t];
  Vec3 c{ 0, 0, 0 };
  for (myomesh::Id v : old)
  {
    for (int d = 0; d < 3; ++d)
    {
      c[d] += b.points[v][d] / 4;
    }
  }
  b.points.push_back(c);
  b.labels.push_back(0);
  const myomesh::Id s = static_cast<myomesh::Id>(b.points.size()) - 1;
  b.tets[t] = { s, old[1], old[2], old[3] };
  b.tets.push_back({ old[0], s, old[2], old[3] });
  b.tets.push_back({ old[0], old[1], s, old[3] });
  b.tets.push_back({ old[0], old[1], old[2], s });
}

int CheckBlock(const char* name, const Block& b)
{
  int failures = 0;
  std::cout << name << ": " << b.tets.size() << " tets, " << b.endo.size() << " endocardial and "
            << b.epi.size() << " epicardial faces" << std::endl;
  failures += Expect("as built", b, MakeGrid(b), true);
  {
    // A Steiner point inside (four cones replacing one tetrahedron) is fine.
    Block split = b;
    SplitAtCentroid(split, split.tets.size() / 2);
    failures += Expect("with an interior Steiner point", b, MakeGrid(split), true);
  }
  {
    // The same walls as soup with every second triangle reversed: the check orients them itself.
    std::vector<Triangle> endo = b.endo, epi = b.epi;
    for (auto* wall : { &endo, &epi })
    {
      for (std::size_t i = 1; i < wall->size(); i += 2)
      {
        std::swap((*wall)[i][1], (*wall)[i][2]);
      }
    }
    failures += Expect("inputs as mixed-orientation soup", b, MakeGrid(b), true,
      Soup(MakeSurface(AsPoints(b.points), endo)), Soup(MakeSurface(AsPoints(b.points), epi)));
  }

  failures += ExpectInvalid("a tetrahedron inverted", b,
    [](Block& c, vtkUnstructuredGrid* g)
    {
      std::swap(c.tets[3][0], c.tets[3][1]);
      const vtkIdType ids[4] = { c.tets[3][0], c.tets[3][1], c.tets[3][2], c.tets[3][3] };
      g->ReplaceCell(3, 4, ids);
    });
  failures += ExpectInvalid("a tetrahedron missing", b,
    [](Block& c, vtkUnstructuredGrid* g)
    {
      c.tets.erase(c.tets.begin());
      g->ShallowCopy(MakeGrid(c));
    });
  failures += ExpectInvalid("a tetrahedron twice", b,
    [](Block& c, vtkUnstructuredGrid* g)
    {
      c.tets.push_back(c.tets[0]);
      g->ShallowCopy(MakeGrid(c));
    });
  failures += ExpectInvalid("a point added on a boundary face", b,
    [](Block& c, vtkUnstructuredGrid* g)
    {
      // Split a tetrahedron on an input triangle at that triangle's centroid: the triangle becomes
      // three faces, and the new point is on the boundary.
      const Triangle f = c.epi[0];
      for (std::size_t t = 0; t < c.tets.size(); ++t)
      {
        Tet& tet = c.tets[t];
        const auto has = [&](vtkIdType v)
        { return std::find(tet.begin(), tet.end(), v) != tet.end(); };
        if (has(f[0]) && has(f[1]) && has(f[2]))
        {
          Vec3 m{ 0, 0, 0 };
          for (vtkIdType v : f)
            for (int d = 0; d < 3; ++d)
              m[d] += c.points[v][d] / 3;
          c.points.push_back(m);
          c.labels.push_back(0);
          const myomesh::Id s = static_cast<myomesh::Id>(c.points.size()) - 1;
          const Tet old = tet;
          std::vector<Tet> cones;
          for (int k = 0; k < 4; ++k)
          {
            // Replace each face vertex of `f` in turn by s (the fourth vertex keeps its place).
            if (old[k] == f[0] || old[k] == f[1] || old[k] == f[2])
            {
              Tet cone = old;
              cone[k] = s;
              cones.push_back(cone);
            }
          }
          tet = cones[0];
          c.tets.push_back(cones[1]);
          c.tets.push_back(cones[2]);
          break;
        }
      }
      g->ShallowCopy(MakeGrid(c));
    });
  failures += ExpectInvalid("an input point moved by one ulp", b,
    [](Block& c, vtkUnstructuredGrid* g)
    {
      const vtkIdType v = c.epi[0][0];
      double p[3];
      g->GetPoint(v, p);
      p[0] = std::nextafter(p[0], 1e300);
      g->GetPoints()->SetPoint(v, p);
    });
  failures += ExpectInvalid("float points", b,
    [](Block& c, vtkUnstructuredGrid* g)
    {
      vtkNew<vtkPoints> single;
      single->SetDataTypeToFloat();
      for (const Vec3& p : c.points)
      {
        single->InsertNextPoint(p.data());
      }
      g->SetPoints(single);
    });
  failures += ExpectInvalid("two points at the same place", b,
    [](Block& c, vtkUnstructuredGrid* g)
    {
      c.points.push_back(c.points[c.tets[0][0]]);
      c.labels.push_back(c.labels[c.tets[0][0]]);
      c.tets[0][0] = static_cast<myomesh::Id>(c.points.size()) - 1;
      g->ShallowCopy(MakeGrid(c));
    });
  failures += ExpectInvalid("an unused point", b,
    [](Block& c, vtkUnstructuredGrid* g)
    {
      c.points.push_back({ 1e3, 1e3, 1e3 });
      c.labels.push_back(0);
      g->ShallowCopy(MakeGrid(c));
    });
  failures += ExpectInvalid("a triangle cell", b,
    [](Block& c, vtkUnstructuredGrid* g)
    {
      const vtkIdType ids[3] = { c.tets[0][0], c.tets[0][1], c.tets[0][2] };
      g->InsertNextCell(VTK_TRIANGLE, 3, ids);
    });
  failures += ExpectInvalid("a wrong SurfaceLabel", b,
    [](Block& c, vtkUnstructuredGrid* g)
    {
      auto* labels =
        vtkUnsignedCharArray::SafeDownCast(g->GetPointData()->GetArray("SurfaceLabel"));
      labels->SetValue(c.endo[0][0], labels->GetValue(c.endo[0][0]) == 1 ? 2 : 1);
    });
  failures += ExpectInvalid("no SurfaceLabel", b,
    [](Block&, vtkUnstructuredGrid* g) { g->GetPointData()->RemoveArray("SurfaceLabel"); });
  failures += ExpectInvalid("a wrong RadiusRatio", b,
    [](Block&, vtkUnstructuredGrid* g)
    {
      auto* rr = vtkDoubleArray::SafeDownCast(g->GetCellData()->GetArray("RadiusRatio"));
      rr->SetValue(5, rr->GetValue(5) * (1 + 1e-6));
    });
  failures += ExpectInvalid("an Origin out of range", b,
    [](Block&, vtkUnstructuredGrid* g)
    { vtkUnsignedCharArray::SafeDownCast(g->GetCellData()->GetArray("Origin"))->SetValue(0, 8); });
  failures += ExpectInvalid("a wrong NumberOfTetrahedra", b,
    [](Block& c, vtkUnstructuredGrid* g)
    { SetField(g, "NumberOfTetrahedra", double(c.tets.size() + 1)); });
  failures += ExpectInvalid("a wrong MeshVolume", b,
    [](Block&, vtkUnstructuredGrid* g) {
      SetField(g, "MeshVolume", g->GetFieldData()->GetArray("MeshVolume")->GetTuple1(0) * 1.001);
    });
  failures += ExpectInvalid(
    "incomplete", b, [](Block&, vtkUnstructuredGrid* g) { SetField(g, "Complete", 0); });
  failures += ExpectInvalid("cavities not all closed", b,
    [](Block&, vtkUnstructuredGrid* g) { SetField(g, "NumberOfCavities", 1); });
  failures += ExpectInvalid(
    "no field data", b, [](Block&, vtkUnstructuredGrid* g) { g->GetFieldData()->Initialize(); });
  return failures;
}
}

int TestMyocardiumMeshCheck(int, char*[])
{
  int failures = 0;
  failures +=
    CheckBlock("closed block", MakeBlock({ 3, 3, 3 }, { 1, 1, 1 }, false, 10.0, { 0, 0, 0 }));
  failures +=
    CheckBlock("open block", MakeBlock({ 3, 3, 2 }, { 1, 1, 1 }, true, 10.0, { 0, 0, 0 }));
  failures += CheckBlock(
    "far closed block", MakeBlock({ 3, 3, 3 }, { 1, 1, 1 }, false, 1.0, { 1e5, -1e5, 1e5 }));
  return failures == 0 ? 0 : 1;
}

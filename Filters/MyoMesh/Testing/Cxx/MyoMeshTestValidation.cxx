#include "MyoMeshTestValidation.h"

#include "MeshValidation.h"
#include "Predicates.h"
#include "Quality.h"
#include "vtkMyocardiumMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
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
#include <deque>
#include <map>
#include <set>
#include <sstream>

namespace myomesh_test
{
namespace
{
using myomesh::Id;
using myomesh::Tet;
using myomesh::Tri;
using myomesh::Vec3;
using FaceKey = std::array<Id, 3>;
using Edge = std::pair<Id, Id>;

FaceKey Key(const Tri& t)
{
  FaceKey k{ t[0], t[1], t[2] };
  std::sort(k.begin(), k.end());
  return k;
}

Edge Undirected(Id a, Id b)
{
  return { std::min(a, b), std::max(a, b) };
}

bool NearlyEqual(double a, double b, double relative)
{
  return std::abs(a - b) <= relative * std::max({ std::abs(a), std::abs(b), 1e-300 });
}

class Problems
{
public:
  std::ostringstream& Add()
  {
    ++this->Count;
    return this->Stream;
  }
  bool Empty() const { return this->Count == 0; }
  std::string Text() const { return this->Stream.str(); }

private:
  int Count = 0;
  std::ostringstream Stream;
};

// An input surface in terms of output point ids (found by exact coordinates).
struct MappedSurface
{
  const char* name;
  std::vector<Tri> triangles; // oriented with the myocardium behind them (outward of the shell)
  std::set<Id> vertices;
  std::set<Id> loopVertices; // on the surface's boundary edges
  bool open = false;
};

// Reads `surface`, maps it to output ids and orients it: consistently across shared edges, then
// as a whole by the sign of the volume it encloses (closed by a fan from its loop's centroid when
// open). `outwardPositive`: the epicardium encloses positive volume when oriented out of the
// myocardium, the endocardium (whose myocardial side is outside it) negative.
MappedSurface MapSurface(const char* name, vtkPolyData* surface, bool outwardPositive,
  const std::map<Vec3, Id>& outputIds, const std::vector<Vec3>& points, Problems& problems)
{
  MappedSurface mapped;
  mapped.name = name;
  if (!surface || !surface->GetPolys())
  {
    problems.Add() << name << ": no input surface\n";
    return mapped;
  }
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = surface->GetPolys();
  polys->InitTraversal();
  vtkIdType cell = 0;
  while (polys->GetNextCell(ids))
  {
    Tri t{ -1, -1, -1 };
    for (vtkIdType k = 0; k < std::min<vtkIdType>(3, ids->GetNumberOfIds()); ++k)
    {
      Vec3 p;
      surface->GetPoint(ids->GetId(k), p.data());
      const auto found = outputIds.find(p);
      if (found == outputIds.end())
      {
        problems.Add() << name << " point " << ids->GetId(k) << " (" << p[0] << ", " << p[1] << ", "
                       << p[2] << ") of triangle " << cell << " is not an output point\n";
      }
      else
      {
        t[k] = found->second;
      }
    }
    if (ids->GetNumberOfIds() != 3)
    {
      problems.Add() << name << " cell " << cell << " is not a triangle\n";
    }
    else if (t[0] >= 0 && t[1] >= 0 && t[2] >= 0)
    {
      mapped.triangles.push_back(t);
      mapped.vertices.insert(t.begin(), t.end());
    }
    ++cell;
  }

  // Edge -> triangles using it.
  std::map<Edge, std::vector<std::size_t>> edges;
  for (std::size_t i = 0; i < mapped.triangles.size(); ++i)
  {
    const Tri& t = mapped.triangles[i];
    for (int k = 0; k < 3; ++k)
    {
      edges[Undirected(t[k], t[(k + 1) % 3])].push_back(i);
    }
  }
  for (const auto& e : edges)
  {
    if (e.second.size() == 1)
    {
      mapped.loopVertices.insert(e.first.first);
      mapped.loopVertices.insert(e.first.second);
    }
    else if (e.second.size() > 2)
    {
      problems.Add() << name << ": input edge (" << e.first.first << "," << e.first.second
                     << ") is non-manifold (test input broken)\n";
      return mapped;
    }
  }
  mapped.open = !mapped.loopVertices.empty();

  // Consistent orientation by a breadth-first walk: neighbours traverse their shared edge in
  // opposite directions.
  auto directed = [](const Tri& t, Id a, Id b)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (t[k] == a && t[(k + 1) % 3] == b)
      {
        return true;
      }
    }
    return false;
  };
  std::vector<int> state(mapped.triangles.size(), 0); // 0 unvisited, 1 visited
  std::deque<std::size_t> queue;
  int components = 0;
  for (std::size_t start = 0; start < mapped.triangles.size(); ++start)
  {
    if (state[start])
    {
      continue;
    }
    ++components;
    state[start] = 1;
    queue.push_back(start);
    while (!queue.empty())
    {
      const std::size_t i = queue.front();
      queue.pop_front();
      const Tri t = mapped.triangles[i];
      for (int k = 0; k < 3; ++k)
      {
        const Id a = t[k], b = t[(k + 1) % 3];
        for (std::size_t j : edges[Undirected(a, b)])
        {
          if (j == i)
          {
            continue;
          }
          Tri& u = mapped.triangles[j];
          if (!state[j])
          {
            if (directed(u, a, b))
            {
              std::swap(u[1], u[2]);
            }
            state[j] = 1;
            queue.push_back(j);
          }
          else if (directed(u, a, b))
          {
            problems.Add() << name << " is not orientable around edge (" << a << "," << b << ")\n";
          }
        }
      }
    }
  }
  if (components != 1)
  {
    problems.Add() << name << " has " << components
                   << " connected components (test input broken)\n";
  }

  // Global orientation from the enclosed volume, as cones from a reference point: the loop's
  // centroid for an open surface (the fan closing it then adds nothing), any point otherwise.
  Vec3 reference{ 0, 0, 0 };
  const std::set<Id>& around = mapped.open ? mapped.loopVertices : mapped.vertices;
  for (Id v : around)
  {
    for (int d = 0; d < 3; ++d)
    {
      reference[d] += points[v][d] / around.size();
    }
  }
  double volume = 0.0;
  for (const Tri& t : mapped.triangles)
  {
    volume += myomesh::SignedVolume(reference, points[t[0]], points[t[1]], points[t[2]]);
  }
  if ((volume < 0) == outwardPositive)
  {
    for (Tri& t : mapped.triangles)
    {
      std::swap(t[1], t[2]);
    }
  }
  return mapped;
}

// A single-tuple field data array, or NaN (and a problem) when missing.
double FieldValue(vtkUnstructuredGrid* mesh, const char* name, Problems& problems)
{
  const double value = FieldNumber(mesh, name);
  if (std::isnan(value))
  {
    problems.Add() << "field data " << name << " missing or not a single value\n";
  }
  return value;
}
}

double FieldNumber(vtkDataObject* data, const char* name)
{
  vtkFieldData* fields = data ? data->GetFieldData() : nullptr;
  vtkDataArray* array = fields ? fields->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfTuples() != 1 || array->GetNumberOfComponents() != 1)
  {
    return std::nan("");
  }
  return array->GetTuple1(0);
}

MeshCheck CheckMyocardiumMesh(
  vtkPolyData* endocardium, vtkPolyData* epicardium, vtkUnstructuredGrid* mesh)
{
  MeshCheck check;
  Problems problems;
  if (!mesh || mesh->GetNumberOfCells() == 0 || !mesh->GetPoints())
  {
    check.problems = "empty mesh\n";
    return check;
  }
  check.points = mesh->GetNumberOfPoints();
  check.tets = mesh->GetNumberOfCells();
  if (mesh->GetPoints()->GetDataType() != VTK_DOUBLE)
  {
    problems.Add() << "output points are not double: input coordinates cannot be kept exactly\n";
  }

  // Points, and the map from coordinates to output ids.
  std::vector<Vec3> points(check.points);
  std::map<Vec3, Id> outputIds;
  for (vtkIdType i = 0; i < check.points; ++i)
  {
    mesh->GetPoint(i, points[i].data());
    if (!std::isfinite(points[i][0]) || !std::isfinite(points[i][1]) ||
      !std::isfinite(points[i][2]))
    {
      problems.Add() << "output point " << i << " is not finite\n";
    }
    const auto inserted = outputIds.emplace(points[i], i);
    if (!inserted.second)
    {
      problems.Add() << "output points " << inserted.first->second << " and " << i << " coincide\n";
    }
  }

  // Cells.
  std::vector<Tet> tets;
  std::vector<bool> used(check.points, false);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < check.tets; ++c)
  {
    if (mesh->GetCellType(c) != VTK_TETRA)
    {
      problems.Add() << "cell " << c << " has type " << mesh->GetCellType(c) << ", not VTK_TETRA\n";
      continue;
    }
    mesh->GetCellPoints(c, ids);
    const Tet t{ ids->GetId(0), ids->GetId(1), ids->GetId(2), ids->GetId(3) };
    for (Id v : t)
    {
      if (v >= 0 && v < check.points)
      {
        used[v] = true;
      }
    }
    tets.push_back(t);
  }
  for (vtkIdType i = 0; i < check.points; ++i)
  {
    if (!used[i])
    {
      problems.Add() << "output point " << i << " is used by no tetrahedron\n";
    }
  }

  // The input surfaces in output ids, oriented out of the myocardium.
  const MappedSurface endo =
    MapSurface("endocardium", endocardium, false, outputIds, points, problems);
  const MappedSurface epi = MapSurface("epicardium", epicardium, true, outputIds, points, problems);
  if (endo.open != epi.open)
  {
    problems.Add() << "test input broken: one wall open, the other closed\n";
  }

  // Boundary faces of the mesh, with the orientation its tetrahedra give them.
  std::map<FaceKey, std::pair<Tri, int>> faces;
  for (const Tet& t : tets)
  {
    if (std::any_of(t.begin(), t.end(), [&](Id v) { return v < 0 || v >= check.points; }))
    {
      continue; // reported by ValidateMesh
    }
    // Outward faces of a positive VTK_TETRA (0,1,2,3).
    for (const Tri& f : { Tri{ t[0], t[2], t[1] }, Tri{ t[0], t[1], t[3] }, Tri{ t[1], t[2], t[3] },
           Tri{ t[0], t[3], t[2] } })
    {
      auto& entry = faces[Key(f)];
      entry.first = f;
      ++entry.second;
    }
  }
  std::set<FaceKey> inputFaces;
  std::vector<Tri> expected;
  for (const MappedSurface* s : { &endo, &epi })
  {
    for (const Tri& t : s->triangles)
    {
      if (!inputFaces.insert(Key(t)).second)
      {
        problems.Add() << "test input broken: triangle (" << t[0] << "," << t[1] << "," << t[2]
                       << ") appears twice in the inputs\n";
      }
      expected.push_back(t);
    }
  }
  // Any other boundary face must be a base-ring face: all vertices on the base loops.
  for (const auto& entry : faces)
  {
    if (entry.second.second != 1 || inputFaces.count(entry.first))
    {
      continue;
    }
    const Tri& f = entry.second.first;
    const bool onLoops = std::all_of(f.begin(), f.end(),
      [&](Id v) { return endo.loopVertices.count(v) || epi.loopVertices.count(v); });
    if (onLoops)
    {
      ++check.baseFaces;
      expected.push_back(f);
    }
    else
    {
      problems.Add() << "boundary face (" << f[0] << "," << f[1] << "," << f[2]
                     << ") is neither an input triangle nor on the base loops\n";
    }
  }
  if (!endo.open && check.baseFaces > 0)
  {
    problems.Add() << check.baseFaces << " base faces in a closed shell\n";
  }
  // The base ring must be embedded: a base face crossing another boundary face would allow a
  // mesh that covers part of the domain twice and still passes every count and the volume.
  const std::size_t inputCount = endo.triangles.size() + epi.triangles.size();
  auto box = [&](const Tri& f)
  {
    std::array<double, 6> b{ points[f[0]][0], points[f[0]][1], points[f[0]][2], points[f[0]][0],
      points[f[0]][1], points[f[0]][2] };
    for (Id v : f)
    {
      for (int d = 0; d < 3; ++d)
      {
        b[d] = std::min(b[d], points[v][d]);
        b[3 + d] = std::max(b[3 + d], points[v][d]);
      }
    }
    return b;
  };
  for (std::size_t i = inputCount; i < expected.size(); ++i)
  {
    const auto bi = box(expected[i]);
    for (std::size_t j = 0; j < expected.size(); ++j)
    {
      const auto bj = box(expected[j]);
      const bool apart = bi[0] > bj[3] || bj[0] > bi[3] || bi[1] > bj[4] || bj[1] > bi[4] ||
        bi[2] > bj[5] || bj[2] > bi[5];
      if (j != i && !apart && myomesh::exact::TrianglesConflict(points, expected[i], expected[j]))
      {
        const Tri& f = expected[i];
        const Tri& g = expected[j];
        problems.Add() << "base face (" << f[0] << "," << f[1] << "," << f[2]
                       << ") intersects boundary face (" << g[0] << "," << g[1] << "," << g[2]
                       << ")\n";
      }
    }
  }

  // The independent validator: orientation, manifoldness, exact boundary, volume.
  const myomesh::ValidationReport report = myomesh::ValidateMesh(points, tets, expected);
  check.relativeVolumeError = report.relativeVolumeError;
  if (!report.valid)
  {
    problems.Add() << "ValidateMesh: " << report.nonPositiveTets << " non-positive tets, "
                   << report.overusedFaces << " overused faces, " << report.missingBoundaryFaces
                   << " missing and " << report.extraBoundaryFaces << " extra boundary faces, "
                   << report.misorientedBoundaryFaces << " misoriented, volume error "
                   << report.relativeVolumeError << "\n"
                   << report.message;
  }

  // Point labels: input points keep their surface (3 on a base loop); all others are Steiner
  // points, which must not be on the boundary.
  std::set<Id> boundaryVertices; // of the mesh's actual boundary, expected or not
  for (const auto& entry : faces)
  {
    if (entry.second.second == 1)
    {
      boundaryVertices.insert(entry.first.begin(), entry.first.end());
    }
  }
  auto* labels = vtkUnsignedCharArray::SafeDownCast(mesh->GetPointData()->GetArray("SurfaceLabel"));
  if (!labels || labels->GetNumberOfTuples() != check.points)
  {
    problems.Add() << "point array SurfaceLabel (unsigned char, one per point) missing\n";
  }
  for (vtkIdType i = 0; i < check.points; ++i)
  {
    int label = 0;
    if (endo.vertices.count(i))
    {
      label = endo.loopVertices.count(i) ? 3 : 1;
    }
    else if (epi.vertices.count(i))
    {
      label = epi.loopVertices.count(i) ? 3 : 2;
    }
    if (label == 0)
    {
      ++check.steinerPoints;
      if (boundaryVertices.count(i))
      {
        problems.Add() << "Steiner point " << i << " is on the boundary\n";
      }
    }
    if (labels && labels->GetNumberOfTuples() == check.points && labels->GetValue(i) != label)
    {
      problems.Add() << "point " << i << " has SurfaceLabel " << int(labels->GetValue(i))
                     << ", expected " << label << "\n";
    }
  }

  // Our own quality of every tetrahedron, against the filter's cell arrays.
  auto* rr = vtkDoubleArray::SafeDownCast(mesh->GetCellData()->GetArray("RadiusRatio"));
  auto* dihedral = vtkDoubleArray::SafeDownCast(mesh->GetCellData()->GetArray("MinDihedralAngle"));
  auto* origin = vtkUnsignedCharArray::SafeDownCast(mesh->GetCellData()->GetArray("Origin"));
  const bool arraysOk = rr && dihedral && origin && rr->GetNumberOfTuples() == check.tets &&
    dihedral->GetNumberOfTuples() == check.tets && origin->GetNumberOfTuples() == check.tets &&
    static_cast<vtkIdType>(tets.size()) == check.tets;
  if (!arraysOk)
  {
    problems.Add() << "cell arrays RadiusRatio, MinDihedralAngle (double), Origin (unsigned char) "
                      "missing or of the wrong size\n";
  }
  check.radiusRatioMinimum = 1.0;
  check.minDihedralAngle = 180.0;
  int reportedQuality = 0;
  // One count per TetOrigin value (0..9).
  vtkIdType originCount[10] = {};
  for (std::size_t c = 0; c < tets.size(); ++c)
  {
    const Tet& t = tets[c];
    if (std::any_of(t.begin(), t.end(), [&](Id v) { return v < 0 || v >= check.points; }))
    {
      continue;
    }
    const double q = myomesh::RadiusRatio(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
    const double a =
      myomesh::MinDihedralAngle(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
    check.radiusRatioMean += q / tets.size();
    check.numericallyFlatTets += q < NumericallyFlatRadiusRatio;
    check.radiusRatioMinimum = std::min(check.radiusRatioMinimum, q);
    check.minDihedralAngle = std::min(check.minDihedralAngle, a);
    if (arraysOk)
    {
      const vtkIdType cell = static_cast<vtkIdType>(c);
      if ((!NearlyEqual(rr->GetValue(cell), q, 1e-9) ||
            !NearlyEqual(dihedral->GetValue(cell), a, 1e-9)) &&
        reportedQuality++ < 5)
      {
        problems.Add() << "cell " << c << ": RadiusRatio " << rr->GetValue(cell) << " (computed "
                       << q << "), MinDihedralAngle " << dihedral->GetValue(cell) << " (computed "
                       << a << ")\n";
      }
      const int o = origin->GetValue(cell);
      if (o > 9)
      {
        problems.Add() << "cell " << c << " has Origin " << o << "\n";
      }
      else
      {
        ++originCount[o];
      }
    }
  }

  // Field data: the counts and summaries must describe this mesh.
  auto expectEqual = [&](const char* name, double expectedValue, double relative)
  {
    const double value = FieldValue(mesh, name, problems);
    if (!std::isnan(value) && !NearlyEqual(value, expectedValue, relative))
    {
      problems.Add() << "field data " << name << " = " << value << ", expected " << expectedValue
                     << "\n";
    }
  };
  expectEqual("NumberOfTetrahedra", static_cast<double>(check.tets), 0.0);
  expectEqual("NumberOfPoints", static_cast<double>(check.points), 0.0);
  expectEqual("NumberOfSteinerPoints", static_cast<double>(check.steinerPoints), 0.0);
  expectEqual("Complete", 1.0, 0.0);
  expectEqual("MeshVolume", report.meshVolume, 1e-9);
  expectEqual("RadiusRatioMean", check.radiusRatioMean, 1e-9);
  expectEqual("RadiusRatioMinimum", check.radiusRatioMinimum, 1e-9);
  expectEqual("MinDihedralAngleMinimum", check.minDihedralAngle, 1e-9);
  const double auxiliary = FieldValue(mesh, "NumberOfAuxiliaryFrontFaces", problems);
  if (auxiliary < 0)
  {
    problems.Add() << "negative NumberOfAuxiliaryFrontFaces\n";
  }
  const double cavities = FieldValue(mesh, "NumberOfCavities", problems);
  const double closed = FieldValue(mesh, "CavitiesClosedDirectly", problems) +
    FieldValue(mesh, "CavitiesClosedByFlip", problems) +
    FieldValue(mesh, "CavitiesClosedBySteiner", problems);
  if (!std::isnan(cavities) && !std::isnan(closed) && closed != cavities)
  {
    problems.Add() << "a complete mesh must have closed every cavity: " << cavities << " cavities, "
                   << closed << " closed\n";
  }
  // Tetrahedra made by closing cavities need cavities to have been closed; Delaunay cells come
  // from cavities too, unless the run started from them (MeshingMethod 1).
  const double method = FieldValue(mesh, "MeshingMethod", problems);
  const vtkIdType delaunayCells = method == 1 ? 0 : originCount[6];
  if (cavities == 0 && originCount[2] + originCount[3] + originCount[4] + delaunayCells > 0)
  {
    problems.Add() << "no cavities reported but "
                   << originCount[2] + originCount[3] + originCount[4] + delaunayCells
                   << " tets have a cavity origin\n";
  }

  // Sliver-point tets need sliver points (a later flip may remake every tet of such a point,
  // so only one way round); meshes made by hand may leave the count out.
  vtkDataArray* sliverPoints = mesh->GetFieldData()->GetArray("SliverSteinerPoints");
  if (originCount[8] > 0 && (!sliverPoints || sliverPoints->GetTuple1(0) == 0))
  {
    problems.Add() << "no SliverSteinerPoints but " << originCount[8]
                   << " tets with the sliver-point origin\n";
  }
  vtkDataArray* qualityPoints = mesh->GetFieldData()->GetArray("QualityRefinementPoints");
  if (originCount[9] > 0 && (!qualityPoints || qualityPoints->GetTuple1(0) == 0))
  {
    problems.Add() << "no QualityRefinementPoints but " << originCount[9]
                   << " tets with the quality-point origin\n";
  }

  check.valid = problems.Empty();
  check.problems = problems.Text();
  return check;
}

std::string Summary(const MeshCheck& check)
{
  std::ostringstream os;
  os << (check.valid ? "valid" : "INVALID") << ": " << check.tets << " tets, " << check.points
     << " points (" << check.steinerPoints << " Steiner), " << check.baseFaces
     << " base faces, mean radius ratio " << check.radiusRatioMean << ", minimum radius ratio "
     << check.radiusRatioMinimum << ", minimum dihedral " << check.minDihedralAngle
     << " deg, volume error " << check.relativeVolumeError;
  if (check.numericallyFlatTets > 0)
  {
    os << ", " << check.numericallyFlatTets << " numerically flat tets (radius ratio < "
       << NumericallyFlatRadiusRatio << ")";
  }
  if (!check.valid)
  {
    std::istringstream lines(check.problems);
    std::string line;
    for (int i = 0; i < 15 && std::getline(lines, line); ++i)
    {
      os << "\n    " << line;
    }
  }
  return os.str();
}

MeshCheck MeshByDelaunayStart(
  vtkPolyData* endocardium, vtkPolyData* epicardium, vtkSmartPointer<vtkUnstructuredGrid>& mesh)
{
  vtkNew<vtkMyocardiumMesher> mesher;
  mesher->SetEndocardiumData(endocardium);
  mesher->SetEpicardiumData(epicardium);
  mesher->SetMethod(vtkMyocardiumMesher::DELAUNAY_THEN_FRONT);
  mesher->Update();
  mesh = mesher->GetOutput();
  return CheckMyocardiumMesh(endocardium, epicardium, mesh);
}
}

// Bad input must be refused: empty output, an error event whose text names the problem, and a
// quick return. Afterwards the same filter must still mesh good input.
#include "MyoMeshTestCases.h"
#include "MyoMeshTestValidation.h"
#include "Predicates.h"
#include "ShellPreparation.h"
#include "VectorMath.h"
#include "vtkMyocardiumMesher.h"

#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>

namespace
{
using namespace myomesh_test;

struct BadCase
{
  std::string name;
  vtkSmartPointer<vtkPolyData> endocardium;
  vtkSmartPointer<vtkPolyData> epicardium;
  std::vector<std::string> keywords; // the error text must contain one of these
};

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Each line indented: the captured text starts lines with "ERROR: ", which ctest's fail pattern
// for VTK tests would take for an unexpected error.
std::string Indented(const std::string& text)
{
  std::string out = "    ";
  for (char ch : text)
  {
    out += ch;
    if (ch == '\n')
    {
      out += "    ";
    }
  }
  return out;
}

vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* surface)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(surface);
  return copy;
}

std::vector<Triangle> Triangles(vtkPolyData* surface)
{
  std::vector<Triangle> triangles;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, ids);
    triangles.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2) });
  }
  return triangles;
}

std::vector<Point> Points(vtkPolyData* surface)
{
  std::vector<Point> points(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    surface->GetPoint(i, points[i].data());
  }
  return points;
}

// The closed epicardium plus a tetrahedron standing on one of its edges, outside it: that edge is
// shared by four triangles, and nothing else is wrong (no hole, no crossing).
vtkSmartPointer<vtkPolyData> WithFin(vtkPolyData* closed)
{
  std::vector<Point> points = Points(closed);
  std::vector<Triangle> triangles = Triangles(closed);
  const Point p = points[triangles[0][0]], q = points[triangles[0][1]];
  const Point m{ (p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2 };
  // The surface is star-shaped about the origin: outwards is away from it.
  const double r = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  const Point n{ m[0] / r, m[1] / r, m[2] / r };
  const Point e{ q[0] - p[0], q[1] - p[1], q[2] - p[2] };
  Point u{ e[1] * n[2] - e[2] * n[1], e[2] * n[0] - e[0] * n[2], e[0] * n[1] - e[1] * n[0] };
  const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const vtkIdType a = triangles[0][0], b = triangles[0][1];
  const vtkIdType c = static_cast<vtkIdType>(points.size());
  points.push_back({ m[0] + 5 * n[0], m[1] + 5 * n[1], m[2] + 5 * n[2] });
  points.push_back({ m[0] + 5 * n[0] + 3 * u[0] / ul, m[1] + 5 * n[1] + 3 * u[1] / ul,
    m[2] + 5 * n[2] + 3 * u[2] / ul });
  const vtkIdType d = c + 1;
  for (const Triangle& t :
    { Triangle{ a, b, c }, Triangle{ b, a, d }, Triangle{ a, c, d }, Triangle{ b, d, c } })
  {
    triangles.push_back(t);
  }
  return MakeSurface(points, triangles);
}

// A closed box with one edge split at its exact midpoint on one side, closed by a zero-area
// triangle (a, b, m) along the edge: still closed and manifold, but degenerate.
vtkSmartPointer<vtkPolyData> WithZeroAreaTriangle(vtkPolyData* box)
{
  std::vector<Point> points = Points(box);
  std::vector<Triangle> triangles = Triangles(box);
  for (Triangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      const Point& pa = points[a];
      const Point& pb = points[b];
      const int same = (pa[0] == pb[0]) + (pa[1] == pb[1]) + (pa[2] == pb[2]);
      if (same == 2) // an axis-parallel edge: its midpoint is exact and exactly on it
      {
        points.push_back({ (pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2 });
        const vtkIdType m = static_cast<vtkIdType>(points.size()) - 1;
        t = { a, m, c };
        triangles.push_back({ m, b, c });
        triangles.push_back({ a, b, m });
        return MakeSurface(points, triangles);
      }
    }
  }
  return nullptr;
}

// As WithZeroAreaTriangle, but the split point is one ulp off the edge: not collinear, so the
// exact test passes it, yet every tet on (a, b, m) would be flat to rounding.
vtkSmartPointer<vtkPolyData> WithRoundingFlatTriangle(vtkPolyData* box)
{
  vtkSmartPointer<vtkPolyData> split = WithZeroAreaTriangle(box);
  if (!split)
  {
    return nullptr;
  }
  const vtkIdType m = split->GetNumberOfPoints() - 1;
  double p[3];
  split->GetPoints()->GetPoint(m, p);
  // The edge is axis-parallel, its two constant coordinates those of a box corner (not 0):
  // moving every non-zero coordinate by an ulp moves m off the edge's line.
  for (double& x : p)
  {
    x = x == 0.0 ? x : std::nextafter(x, 1e300);
  }
  split->GetPoints()->SetPoint(m, p);
  return split;
}

vtkSmartPointer<vtkPolyData> Moved(vtkPolyData* surface, double offset)
{
  auto moved = Copy(surface);
  for (vtkIdType i = 0; i < moved->GetNumberOfPoints(); ++i)
  {
    double p[3];
    moved->GetPoint(i, p);
    moved->GetPoints()->SetPoint(i, p[0] + offset, p[1] + offset, p[2] + offset);
  }
  return moved;
}

// Both walls moved by `offset`, then the endocardium's point 0 moved out along its ray from the
// centre onto the epicardium, in floating point, back by `gap` times that triangle's longest
// edge, and by ulps until it is strictly inside (exactly). With gap 0 the walls do not meet, but
// the gap there is a few roundings of the coordinates.
BadCase TouchingToRounding(const std::string& name, vtkPolyData* endocardium,
  vtkPolyData* epicardium, double offset, double gap = 0.0)
{
  BadCase bad{ name, Moved(endocardium, offset), Moved(epicardium, offset),
    { "touch to within rounding" } };
  double p[3];
  bad.endocardium->GetPoint(0, p);
  const Point centre = { offset, offset, offset };
  const Point ray = { p[0] - offset, p[1] - offset, p[2] - offset };
  const std::vector<Point> outer = Points(bad.epicardium);
  for (const Triangle& t : Triangles(bad.epicardium))
  {
    using myomesh::Cross;
    using myomesh::Dot;
    using myomesh::Norm;
    using myomesh::Sub;
    const Point &a = outer[t[0]], &b = outer[t[1]], &c = outer[t[2]];
    const Point n = Cross(Sub(b, a), Sub(c, a));
    const double along = Dot(n, ray);
    if (along == 0.0)
    {
      continue;
    }
    const double s = Dot(n, Sub(a, centre)) / along;
    Point q = { offset + s * ray[0], offset + s * ray[1], offset + s * ray[2] };
    // Where the ray meets the triangle's plane inside the triangle.
    const auto inside = [&](const Point& x, const Point& y) { return Dot(Cross(Sub(y, x), Sub(q, x)), n) > 0.0; };
    if (s <= 0.0 || !inside(a, b) || !inside(b, c) || !inside(c, a))
    {
      continue;
    }
    const double back =
      gap * std::max({ Norm(Sub(b, a)), Norm(Sub(c, b)), Norm(Sub(a, c)) }) / Norm(ray);
    for (int d = 0; d < 3; ++d)
    {
      q[d] -= back * ray[d];
    }
    const int side = myomesh::exact::Orient3D(a, b, c, centre);
    for (int k = 0; k < 64 && myomesh::exact::Orient3D(a, b, c, q) != side; ++k)
    {
      for (int d = 0; d < 3; ++d)
      {
        q[d] = std::nextafter(q[d], centre[d]);
      }
    }
    if (myomesh::exact::Orient3D(a, b, c, q) == side)
    {
      bad.endocardium->GetPoints()->SetPoint(0, q.data());
      return bad;
    }
    break;
  }
  bad.endocardium = nullptr; // the set-up failed; main() says so
  return bad;
}

std::vector<BadCase> BadCases()
{
  std::vector<BadCase> cases;
  const SurfacePair good = MakeCase("ico-s");
  auto empty = vtkSmartPointer<vtkPolyData>::New();

  cases.push_back({ "both empty", empty, Copy(empty), { "empty" } });
  cases.push_back({ "empty endocardium", Copy(empty), good.epicardium, { "empty" } });
  cases.push_back({ "empty epicardium", good.endocardium, Copy(empty), { "empty" } });
  {
    auto points = vtkSmartPointer<vtkPolyData>::New();
    points->SetPoints(good.endocardium->GetPoints());
    cases.push_back({ "points but no triangles", points, good.epicardium, { "empty" } });
  }
  {
    auto nan = Copy(good.endocardium);
    nan->GetPoints()->SetPoint(3, 1.0, std::numeric_limits<double>::quiet_NaN(), 2.0);
    cases.push_back({ "NaN coordinate", nan, good.epicardium, { "nan", "non-finite" } });
    auto inf = Copy(good.epicardium);
    inf->GetPoints()->SetPoint(5, std::numeric_limits<double>::infinity(), 0.0, 0.0);
    cases.push_back({ "infinite coordinate", good.endocardium, inf, { "nan", "non-finite" } });
  }
  cases.push_back(
    { "non-manifold edge", good.endocardium, WithFin(good.epicardium), { "non-manifold" } });
  {
    std::vector<Triangle> triangles = Triangles(good.endocardium);
    triangles.erase(triangles.begin() + 7);
    cases.push_back({ "hole in the endocardium", MakeSurface(Points(good.endocardium), triangles),
      good.epicardium, { "hole" } });
  }
  {
    // One endocardial vertex moved through the centre to the far side: its triangles cross the
    // opposite part of the same surface (it stays well inside the epicardium).
    auto folded = Copy(good.endocardium);
    double p[3];
    folded->GetPoints()->GetPoint(0, p);
    folded->GetPoints()->SetPoint(0, -1.3 * p[0], -1.3 * p[1], -1.3 * p[2]);
    cases.push_back(
      { "self-intersecting endocardium", folded, good.epicardium, { "self-intersect" } });
  }
  cases.push_back(
    { "surfaces intersect", IcoEllipsoid(2, 16, 16, 45), good.epicardium, { "intersect" } });
  cases.push_back({ "swapped", good.epicardium, good.endocardium, { "swapped" } });
  cases.push_back({ "identical", Copy(good.epicardium), Copy(good.epicardium), { "identical" } });
  cases.push_back({ "triangle too thin to mesh",
    Box({ -10, -10, -20 }, { 10, 10, 20 }, 1, false),
    WithRoundingFlatTriangle(Box({ -20, -20, -30 }, { 20, 20, 30 }, 1, false)),
    { "too thin to mesh" } });
  // At 1e6 the gap is about a rounding of the coordinates, 1e-11 of the triangle's size.
  cases.push_back(
    TouchingToRounding("walls touching to rounding", good.endocardium, good.epicardium, 0.0));
  cases.push_back(TouchingToRounding(
    "walls touching to rounding, moved by 1e6", good.endocardium, good.epicardium, 1e6));
  cases.push_back({ "zero-area triangle", Box({ -10, -10, -20 }, { 10, 10, 20 }, 1, false),
    WithZeroAreaTriangle(Box({ -20, -20, -30 }, { 20, 20, 30 }, 1, false)), { "degenerate" } });
  return cases;
}

// Runs the filter on bad input; returns the number of failed expectations.
int RunBadCase(vtkMyocardiumMesher* mesher, const BadCase& c)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  // The filter reports the problem; its executive adds "returned failure" when RequestData fails.
  const unsigned long tag = mesher->AddObserver(vtkCommand::ErrorEvent, observer);
  const unsigned long executiveTag =
    mesher->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  mesher->SetEndocardiumData(c.endocardium);
  mesher->SetEpicardiumData(c.epicardium);
  const auto start = std::chrono::steady_clock::now();
  mesher->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  mesher->RemoveObserver(tag);
  mesher->GetExecutive()->RemoveObserver(executiveTag);

  int failures = 0;
  const std::string message = observer->GetErrorMessage();
  const std::string lower = Lower(message);
  vtkUnstructuredGrid* output = mesher->GetOutput();
  std::cout << c.name << " (" << seconds << " s):\n" << Indented(message) << std::endl;
  if (!observer->GetError())
  {
    std::cerr << c.name << ": no error reported" << std::endl;
    ++failures;
  }
  if (std::none_of(c.keywords.begin(), c.keywords.end(),
        [&](const std::string& k) { return lower.find(k) != std::string::npos; }))
  {
    std::cerr << c.name << ": the error does not say \"" << c.keywords[0] << "\"" << std::endl;
    ++failures;
  }
  if (output->GetNumberOfCells() != 0 || output->GetNumberOfPoints() != 0)
  {
    std::cerr << c.name << ": output not empty (" << output->GetNumberOfCells() << " cells, "
              << output->GetNumberOfPoints() << " points)" << std::endl;
    ++failures;
  }
  if (seconds > 10.0)
  {
    std::cerr << c.name << ": took " << seconds << " s to refuse" << std::endl;
    ++failures;
  }
  return failures;
}
}

int TestMyocardiumMesherBadInput(int, char*[])
{
  int failures = 0;
  std::vector<BadCase> cases = BadCases();
  for (const BadCase& c : cases)
  {
    if (!c.endocardium || !c.epicardium)
    {
      std::cerr << "test set-up: could not build the case \"" << c.name << "\"" << std::endl;
      return 1;
    }
  }
  // A fresh filter per case, and one filter reused for all: a failure must leave no state behind.
  vtkNew<vtkMyocardiumMesher> reused;
  for (const BadCase& c : cases)
  {
    vtkNew<vtkMyocardiumMesher> mesher;
    failures += RunBadCase(mesher, c);
    failures += RunBadCase(reused, c);
  }

  // Valid walls 1e-9 of a triangle apart pass the checks, and DescribeCloseWalls names the spot
  // (the error of a failed mesh quotes it); walls far apart get no such sentence.
  const SurfacePair good = MakeCase("ico-s");
  {
    const auto surface = [](vtkPolyData* polyData) {
      myomesh::TriangleSurface out;
      for (const Point& p : Points(polyData))
      {
        out.points.push_back(p);
      }
      for (const Triangle& t : Triangles(polyData))
      {
        out.triangles.push_back({ t[0], t[1], t[2] });
      }
      return out;
    };
    const BadCase near = TouchingToRounding("near", good.endocardium, good.epicardium, 0.0, 1e-9);
    myomesh::Shell shell;
    std::string error;
    if (!near.endocardium ||
      !myomesh::PrepareShell(surface(near.endocardium), surface(near.epicardium), shell, error))
    {
      std::cerr << "walls 1e-9 apart: refused or not built: " << error << std::endl;
      ++failures;
    }
    else
    {
      const std::string text = myomesh::DescribeCloseWalls(shell, 1e-6);
      std::cout << "walls 1e-9 apart: " << text << std::endl;
      if (text.find("endocardium point 0 ") == std::string::npos)
      {
        std::cerr << "walls 1e-9 apart: the close spot is not named" << std::endl;
        ++failures;
      }
    }
    if (!myomesh::PrepareShell(surface(good.endocardium), surface(good.epicardium), shell, error) ||
      !myomesh::DescribeCloseWalls(shell, 1e-6).empty())
    {
      std::cerr << "ico-s: refused, or its walls are reported close" << std::endl;
      ++failures;
    }
  }

  // After all that, good input on the reused filter gives a valid mesh.
  reused->SetEndocardiumData(good.endocardium);
  reused->SetEpicardiumData(good.epicardium);
  reused->Update();
  const MeshCheck check =
    CheckMyocardiumMesh(good.endocardium, good.epicardium, reused->GetOutput());
  std::cout << "good input after bad: " << Summary(check) << std::endl;
  if (!check.valid)
  {
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}

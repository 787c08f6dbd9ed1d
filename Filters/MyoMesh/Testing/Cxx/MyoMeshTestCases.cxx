#include "MyoMeshTestCases.h"

#include "Predicates.h"
#include "vtkLeftVentricleSource.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkClipPolyData.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace myomesh_test
{
namespace
{
const double Pi = std::acos(-1.0);

struct Surface
{
  std::vector<Point> points;
  std::vector<Triangle> triangles;
};

Surface Read(vtkPolyData* surface)
{
  Surface s;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    Point p;
    surface->GetPoint(i, p.data());
    s.points.push_back(p);
  }
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = surface->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(ids))
  {
    if (ids->GetNumberOfIds() != 3)
    {
      throw std::runtime_error("test surfaces must be triangles");
    }
    s.triangles.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2) });
  }
  return s;
}

vtkSmartPointer<vtkPolyData> Write(const Surface& s)
{
  return MakeSurface(s.points, s.triangles);
}

Point Sub(const Point& p, const Point& q)
{
  return { p[0] - q[0], p[1] - q[1], p[2] - q[2] };
}

// Orients every triangle so that its normal points away from `centre`. Right for surfaces that are
// star-shaped about the centre (every generator below is), and independent of how the triangles
// were listed.
void OrientAwayFrom(Surface& s, const Point& centre)
{
  for (Triangle& t : s.triangles)
  {
    const Point u = Sub(s.points[t[1]], s.points[t[0]]);
    const Point v = Sub(s.points[t[2]], s.points[t[0]]);
    const Point n{ u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    const Point c = Sub(s.points[t[0]], centre);
    if (n[0] * c[0] + n[1] * c[1] + n[2] * c[2] < 0)
    {
      std::swap(t[1], t[2]);
    }
  }
}

// A smooth field on the unit sphere: a few plane waves of low frequency, fixed so every run and
// platform sees the same shape.
double BumpField(const Point& d)
{
  struct Wave
  {
    Point k;
    double frequency, phase;
  };
  static const Wave waves[] = { { { 1, 2, 3 }, 2.0, 0.3 }, { { -2, 1, 1 }, 2.7, 1.7 },
    { { 0, -1, 2 }, 3.3, 4.1 }, { { 3, -1, -1 }, 1.6, 2.2 } };
  double f = 0.0;
  for (const Wave& w : waves)
  {
    const double length = std::sqrt(w.k[0] * w.k[0] + w.k[1] * w.k[1] + w.k[2] * w.k[2]);
    const double dk = (d[0] * w.k[0] + d[1] * w.k[1] + d[2] * w.k[2]) / length;
    f += std::sin(Pi * w.frequency * dk + w.phase);
  }
  return f / 2.0; // four waves of unit amplitude: about unit standard deviation
}
}

vtkSmartPointer<vtkPolyData> MakeSurface(
  const std::vector<Point>& points, const std::vector<Triangle>& triangles)
{
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const Point& p : points)
  {
    pts->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const Triangle& t : triangles)
  {
    polys->InsertNextCell(3, t.data());
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(pts);
  surface->SetPolys(polys);
  return surface;
}

vtkSmartPointer<vtkPolyData> UVEllipsoid(int theta, int phi, double a, double b, double c)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->SetRadius(1.0);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  Surface s = Read(sphere->GetOutput());
  for (Point& p : s.points)
  {
    p = { p[0] * a, p[1] * b, p[2] * c };
  }
  OrientAwayFrom(s, { 0, 0, 0 });
  return Write(s);
}

vtkSmartPointer<vtkPolyData> IcoEllipsoid(
  int level, double a, double b, double c, const Point& centre)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Surface s;
  s.points = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t },
    { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  s.triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 },
    { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 },
    { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  auto normalise = [](Point p)
  {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return Point{ p[0] / r, p[1] / r, p[2] / r };
  };
  for (Point& p : s.points)
  {
    p = normalise(p);
  }
  for (int l = 0; l < level; ++l)
  {
    std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> midpoints;
    auto midpoint = [&](vtkIdType i, vtkIdType j)
    {
      const auto key = std::make_pair(std::min(i, j), std::max(i, j));
      const auto found = midpoints.find(key);
      if (found != midpoints.end())
      {
        return found->second;
      }
      const Point& p = s.points[i];
      const Point& q = s.points[j];
      s.points.push_back(normalise({ p[0] + q[0], p[1] + q[1], p[2] + q[2] }));
      const vtkIdType id = static_cast<vtkIdType>(s.points.size()) - 1;
      midpoints[key] = id;
      return id;
    };
    std::vector<Triangle> finer;
    for (const Triangle& tri : s.triangles)
    {
      const vtkIdType ab = midpoint(tri[0], tri[1]), bc = midpoint(tri[1], tri[2]),
                      ca = midpoint(tri[2], tri[0]);
      finer.push_back({ tri[0], ab, ca });
      finer.push_back({ tri[1], bc, ab });
      finer.push_back({ tri[2], ca, bc });
      finer.push_back({ ab, bc, ca });
    }
    s.triangles = finer;
  }
  for (Point& p : s.points)
  {
    p = { centre[0] + a * p[0], centre[1] + b * p[1], centre[2] + c * p[2] };
  }
  OrientAwayFrom(s, centre);
  return Write(s);
}

vtkSmartPointer<vtkPolyData> TruncatedEllipsoid(
  double rs, double rl, double zBase, int around, int rings, bool exactBase)
{
  Surface s;
  s.points.push_back({ 0, 0, -rl }); // apex
  const double uBase = std::acos(zBase / rl);
  std::vector<std::vector<vtkIdType>> ring(rings);
  for (int i = 1; i <= rings; ++i)
  {
    const double u = Pi - (Pi - uBase) * i / rings;
    // The base ring exactly on its plane, so both base loops are planar and coplanar.
    // Without it the top ring is rl cos(acos(zBase / rl)), as a generator would compute it: off
    // the plane by an ulp or so, differently on the two walls.
    const bool onPlane = exactBase && i == rings;
    const double z = onPlane ? zBase : rl * std::cos(u);
    const double r = onPlane ? rs * std::sqrt(1.0 - (zBase / rl) * (zBase / rl)) : rs * std::sin(u);
    // Odd rings turned by half a step: triangles closer to equilateral than a plain UV grid.
    const double turn = (i % 2) ? Pi / around : 0.0;
    for (int j = 0; j < around; ++j)
    {
      const double v = 2.0 * Pi * j / around + turn;
      s.points.push_back({ r * std::cos(v), r * std::sin(v), z });
      ring[i - 1].push_back(static_cast<vtkIdType>(s.points.size()) - 1);
    }
  }
  for (int j = 0; j < around; ++j)
  {
    s.triangles.push_back({ 0, ring[0][j], ring[0][(j + 1) % around] });
  }
  for (int i = 0; i + 1 < rings; ++i)
  {
    const auto& a = ring[i];
    const auto& b = ring[i + 1];
    // ring[i] is ring number i+1, turned when i+1 is odd: then a_j sits between b_j and b_j+1,
    // otherwise b_j sits between a_j and a_j+1.
    const bool aTurned = ((i + 1) % 2) != 0;
    for (int j = 0; j < around; ++j)
    {
      const int k = (j + 1) % around;
      if (aTurned)
      {
        s.triangles.push_back({ b[j], b[k], a[j] });
        s.triangles.push_back({ a[j], b[k], a[k] });
      }
      else
      {
        s.triangles.push_back({ a[j], a[k], b[j] });
        s.triangles.push_back({ b[j], a[k], b[k] });
      }
    }
  }
  OrientAwayFrom(s, { 0, 0, 0 });
  return Write(s);
}

vtkSmartPointer<vtkPolyData> Box(
  const Point& low, const Point& high, int n, bool alternating, double c, double s)
{
  Surface box;
  std::map<std::array<int, 3>, vtkIdType> ids;
  auto id = [&](const std::array<int, 3>& g)
  {
    const auto found = ids.find(g);
    if (found != ids.end())
    {
      return found->second;
    }
    Point p;
    for (int d = 0; d < 3; ++d)
    {
      // From the integer grid position, so a point shared by two faces is computed once.
      p[d] = low[d] + (high[d] - low[d]) * g[d] / n;
    }
    box.points.push_back({ c * p[0] - s * p[1], s * p[0] + c * p[1], p[2] });
    ids[g] = static_cast<vtkIdType>(box.points.size()) - 1;
    return ids[g];
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side)
    {
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          std::array<int, 3> g00{}, g10{}, g01{}, g11{};
          g00[axis] = g10[axis] = g01[axis] = g11[axis] = side * n;
          g00[u] = i, g00[v] = j;
          g10[u] = i + 1, g10[v] = j;
          g01[u] = i, g01[v] = j + 1;
          g11[u] = i + 1, g11[v] = j + 1;
          const bool flip = alternating && ((i + j + axis + side) % 2 == 1);
          if (!flip)
          {
            box.triangles.push_back({ id(g00), id(g10), id(g11) });
            box.triangles.push_back({ id(g00), id(g11), id(g01) });
          }
          else
          {
            box.triangles.push_back({ id(g00), id(g10), id(g01) });
            box.triangles.push_back({ id(g10), id(g11), id(g01) });
          }
        }
      }
    }
  }
  const Point centre{ (low[0] + high[0]) / 2, (low[1] + high[1]) / 2, (low[2] + high[2]) / 2 };
  OrientAwayFrom(box, { c * centre[0] - s * centre[1], s * centre[0] + c * centre[1], centre[2] });
  return Write(box);
}

vtkSmartPointer<vtkPolyData> SchoenhardtPrism(double radius, double height, double twist)
{
  Surface s;
  for (int level = 0; level < 2; ++level)
  {
    for (int i = 0; i < 3; ++i)
    {
      const double angle = 2.0 * Pi * i / 3.0 + (level ? twist * Pi / 180.0 : 0.0);
      s.points.push_back(
        { radius * std::cos(angle), radius * std::sin(angle), (level - 0.5) * height });
    }
  }
  // Bottom a_i = i, top b_i = 3 + i. Turning the top by a positive angle makes the diagonal
  // a_i - b_i+1 of each side quadrilateral the reflex one: these are Schoenhardt's three notches.
  s.triangles = { { 0, 2, 1 }, { 3, 4, 5 } };
  for (vtkIdType i = 0; i < 3; ++i)
  {
    const vtkIdType j = (i + 1) % 3;
    s.triangles.push_back({ i, j, 3 + j });
    s.triangles.push_back({ i, 3 + j, 3 + i });
  }
  OrientAwayFrom(s, { 0, 0, 0 });
  return Write(s);
}

vtkSmartPointer<vtkPolyData> Octahedron(double radius, const Point& centre)
{
  Surface s;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int sign = -1; sign <= 1; sign += 2)
    {
      Point p = centre;
      p[axis] += sign * radius;
      s.points.push_back(p);
    }
  }
  // Points 2 axis + (0: minus, 1: plus); one triangle per octant.
  for (int x = 0; x < 2; ++x)
  {
    for (int y = 0; y < 2; ++y)
    {
      for (int z = 0; z < 2; ++z)
      {
        s.triangles.push_back({ 0 + x, 2 + y, 4 + z });
      }
    }
  }
  OrientAwayFrom(s, centre);
  return Write(s);
}

vtkSmartPointer<vtkPolyData> Transformed(vtkPolyData* surface, double scale, const Point& offset)
{
  Surface s = Read(surface);
  for (Point& p : s.points)
  {
    p = { p[0] * scale + offset[0], p[1] * scale + offset[1], p[2] * scale + offset[2] };
  }
  return Write(s);
}

vtkSmartPointer<vtkPolyData> ClippedBelow(vtkPolyData* surface, double baseZ)
{
  vtkNew<vtkPlane> base;
  base->SetOrigin(0, 0, baseZ);
  base->SetNormal(0, 0, 1);
  vtkNew<vtkClipPolyData> clip;
  clip->SetInputData(surface);
  clip->SetClipFunction(base);
  clip->InsideOutOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clip->GetOutputPort());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  auto part = vtkSmartPointer<vtkPolyData>::New();
  part->DeepCopy(clean->GetOutput());
  return part;
}

vtkSmartPointer<vtkPolyData> Bumped(vtkPolyData* surface, double amplitude)
{
  Surface s = Read(surface);
  for (Point& p : s.points)
  {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const Point d{ p[0] / r, p[1] / r, p[2] / r };
    const double shift = amplitude * BumpField(d);
    p = { p[0] + shift * d[0], p[1] + shift * d[1], p[2] + shift * d[2] };
  }
  return Write(s);
}

vtkSmartPointer<vtkPolyData> FlipEveryOther(vtkPolyData* surface)
{
  Surface s = Read(surface);
  for (std::size_t i = 1; i < s.triangles.size(); i += 2)
  {
    std::swap(s.triangles[i][1], s.triangles[i][2]);
  }
  return Write(s);
}

vtkSmartPointer<vtkPolyData> Soup(vtkPolyData* surface)
{
  const Surface s = Read(surface);
  Surface soup;
  for (const Triangle& t : s.triangles)
  {
    Triangle own;
    for (int k = 0; k < 3; ++k)
    {
      soup.points.push_back(s.points[t[k]]);
      own[k] = static_cast<vtkIdType>(soup.points.size()) - 1;
    }
    soup.triangles.push_back(own);
  }
  return Write(soup);
}

int CountReflexEdges(vtkPolyData* surface)
{
  const Surface s = Read(surface);
  // Directed edge -> the vertex opposite it in its triangle.
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> opposite;
  for (const Triangle& t : s.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      opposite[{ t[k], t[(k + 1) % 3] }] = t[(k + 2) % 3];
    }
  }
  auto vec = [&](vtkIdType i)
  {
    const Point& p = s.points[i];
    return myomesh::Vec3{ p[0], p[1], p[2] };
  };
  int reflex = 0;
  for (const auto& e : opposite)
  {
    const vtkIdType p = e.first.first, q = e.first.second;
    const auto twin = opposite.find({ q, p });
    if (p < q && twin != opposite.end() &&
      myomesh::exact::Orient3D(vec(p), vec(q), vec(e.second), vec(twin->second)) > 0)
    {
      ++reflex;
    }
  }
  return reflex;
}

std::vector<std::string> CaseNames(bool quick)
{
  std::vector<std::string> names{ "paper-quadric1", "paper-phantom", "paper-quadric2", "uv-same-angles", "ico-s",
    "ico-m", "land-s", "land-same-angles", "land-source", "thin", "bumpy", "box-2", "box-grid", "box-rotated",
    "off-centre", "schoenhardt-core", "schoenhardt-shell", "schoenhardt-thin", "mixed-orientation",
    "stl-soup", "land-soup", "far-offset", "land-far-offset", "tiny" };
  if (!quick)
  {
    names.insert(names.end(), { "uv-fine", "ico-l", "land-m" });
  }
  return names;
}

SurfacePair MakeCase(const std::string& name)
{
  SurfacePair c;
  c.name = name;
  const Point origin{ 0, 0, 0 };
  // The seed paper's Table 1 quadrics: epi/endo faces 48/30, 560/140, 986/270.
  if (name == "paper-quadric1" || name == "paper-phantom" || name == "paper-quadric2" ||
    name == "uv-fine" || name == "uv-same-angles")
  {
    const std::map<std::string, std::array<int, 4>> resolution{
      { "paper-quadric1", { 8, 5, 5, 5 } }, { "paper-phantom", { 20, 16, 10, 9 } },
      { "paper-quadric2", { 17, 31, 15, 11 } }, { "uv-fine", { 48, 32, 32, 24 } },
      // Both walls at the same angles: every two rings make planar trapezoids.
      { "uv-same-angles", { 12, 8, 12, 8 } }
    };
    const auto& r = resolution.at(name);
    c.epicardium = UVEllipsoid(r[0], r[1], 25, 25, 40);
    c.endocardium = UVEllipsoid(r[2], r[3], 15, 15, 30);
    c.description = "UV ellipsoids (vtkSphereSource)";
  }
  else if (name == "ico-s" || name == "ico-m" || name == "ico-l")
  {
    const int epi = name == "ico-s" ? 2 : name == "ico-m" ? 3 : 4;
    const int endo = name == "ico-l" ? 3 : 2;
    c.epicardium = IcoEllipsoid(epi, 25, 25, 40);
    c.endocardium = IcoEllipsoid(endo, 16, 16, 31);
    c.description = "icosphere ellipsoids";
  }
  else if (name == "land-s" || name == "land-m" || name == "land-soup" || name == "land-far-offset")
  {
    const bool medium = name == "land-m";
    c.epicardium = TruncatedEllipsoid(10, 20, 5, medium ? 40 : 20, medium ? 20 : 10);
    c.endocardium = TruncatedEllipsoid(7, 17, 5, medium ? 32 : 16, medium ? 16 : 8);
    c.open = true;
    c.description = "Land et al. truncated ellipsoids, open base";
    if (name == "land-soup")
    {
      c.epicardium = Soup(c.epicardium);
      c.endocardium = Soup(c.endocardium);
      c.description += ", STL soup";
    }
    else if (name == "land-far-offset")
    {
      // 1e5 and 5 + 1e5 are exact: the base loops stay exactly planar.
      c.epicardium = Transformed(c.epicardium, 1.0, { 1e5, 1e5, 1e5 });
      c.endocardium = Transformed(c.endocardium, 1.0, { 1e5, 1e5, 1e5 });
      c.description += ", moved by +1e5 mm";
    }
  }
  else if (name == "land-same-angles")
  {
    // 16 points around both walls, so the rings of the two surfaces share their angles and every
    // two rings of the same parity make planar trapezoids (flat gaps where the front meets
    // itself), and top rings computed as a generator would, an ulp or so off the base plane.
    c.epicardium = TruncatedEllipsoid(10, 20, 5, 16, 8, false);
    c.endocardium = TruncatedEllipsoid(7, 17, 5, 16, 7, false);
    c.open = true;
    c.description = "Land et al. truncated ellipsoids, both walls at the same angles";
  }
  else if (name == "land-source")
  {
    vtkNew<vtkLeftVentricleSource> source;
    source->Update();
    c.endocardium = vtkSmartPointer<vtkPolyData>::New();
    c.endocardium->DeepCopy(source->GetEndocardium());
    c.epicardium = vtkSmartPointer<vtkPolyData>::New();
    c.epicardium->DeepCopy(source->GetEpicardium());
    c.open = true;
    c.description = "vtkLeftVentricleSource defaults";
  }
  else if (name == "thin")
  {
    c.epicardium = IcoEllipsoid(3, 25, 25, 40);
    c.endocardium = IcoEllipsoid(3, 24, 24, 39);
    c.description = "1 mm wall, same icosphere for both";
  }
  else if (name == "bumpy")
  {
    c.epicardium = Bumped(IcoEllipsoid(3, 25, 25, 40), 2.5);
    c.endocardium = Bumped(IcoEllipsoid(3, 17, 17, 31), 2.5);
    c.description = "non-convex: the same smooth radial bumps on both walls";
  }
  else if (name == "box-2" || name == "box-grid" || name == "box-rotated")
  {
    const Point outerLow{ -20, -20, -30 }, outerHigh{ 20, 20, 30 };
    const Point innerLow{ -10, -10, -20 }, innerHigh{ 10, 10, 20 };
    if (name == "box-2")
    {
      c.epicardium = Box(outerLow, outerHigh, 1, false);
      c.endocardium = Box(innerLow, innerHigh, 1, true);
      c.description = "box in box, two coplanar triangles per face";
    }
    else if (name == "box-grid")
    {
      c.epicardium = Box(outerLow, outerHigh, 3, true);
      c.endocardium = Box(innerLow, innerHigh, 2, false);
      c.description = "box in box, faces cut into grids of coplanar triangles";
    }
    else
    {
      c.epicardium = Box(outerLow, outerHigh, 1, true);
      c.endocardium = Box(innerLow, innerHigh, 1, false, 0.8, 0.6);
      c.description = "box in box, the inner one turned by 36.87 degrees about z";
    }
  }
  else if (name == "off-centre")
  {
    c.epicardium = IcoEllipsoid(3, 25, 25, 40);
    c.endocardium = IcoEllipsoid(2, 12, 12, 25, { 7, -3, -6 });
    c.description = "endocardium off the epicardium's centre";
  }
  else if (name == "schoenhardt-core" || name == "schoenhardt-shell" || name == "schoenhardt-thin")
  {
    // The outer wall is a Schoenhardt prism (R 20, h 30, twist 30 degrees): no tetrahedron on four
    // of its vertices lies inside it, so every tetrahedron needs an endocardial vertex. Its face
    // planes pass 4.74 mm from the centre, which is in its kernel; anything scaled about the centre
    // stays inside.
    c.epicardium = SchoenhardtPrism(20, 30, 30);
    if (name == "schoenhardt-core")
    {
      c.endocardium = Octahedron(3, origin);
      c.description = "Schoenhardt prism around a small octahedron";
    }
    else
    {
      const double f = name == "schoenhardt-shell" ? 0.5 : 0.8;
      c.endocardium = SchoenhardtPrism(20 * f, 30 * f, 30);
      c.description = "Schoenhardt prism in a Schoenhardt prism (scale " + std::to_string(f) + ")";
    }
  }
  else if (name == "mixed-orientation")
  {
    c.epicardium = FlipEveryOther(UVEllipsoid(20, 16, 25, 25, 40));
    c.endocardium = FlipEveryOther(UVEllipsoid(10, 9, 15, 15, 30));
    c.description = "paper phantom with every second triangle reversed";
  }
  else if (name == "stl-soup")
  {
    c.epicardium = Soup(IcoEllipsoid(2, 25, 25, 40));
    c.endocardium = Soup(IcoEllipsoid(2, 16, 16, 31));
    c.description = "icospheres as STL soup (no shared points)";
  }
  else if (name == "far-offset")
  {
    c.epicardium = Transformed(IcoEllipsoid(2, 25, 25, 40), 1.0, { 1e5, 1e5, 1e5 });
    c.endocardium = Transformed(IcoEllipsoid(2, 16, 16, 31), 1.0, { 1e5, 1e5, 1e5 });
    c.description = "icospheres moved by +1e5 mm";
  }
  else if (name == "tiny")
  {
    c.epicardium = Transformed(IcoEllipsoid(2, 25, 25, 40), 1e-5, origin);
    c.endocardium = Transformed(IcoEllipsoid(2, 16, 16, 31), 1e-5, origin);
    c.description = "icospheres scaled by 1e-5";
  }
  else
  {
    throw std::invalid_argument("unknown test case " + name);
  }
  return c;
}
}

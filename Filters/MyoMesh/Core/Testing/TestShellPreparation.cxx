// PrepareShell on good pairs (closed, open, soup, mixed orientation, extreme scales) and on each kind
// of bad input, checking that the error names the problem.
#include "CoreTestUtilities.h"
#include "ShellPreparation.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <string>

using namespace myomesh;

namespace
{
// ---------------------------------------------------------------------------------------------
// Surfaces (all outward oriented, shared points)

TriangleSurface Icosphere(int level, double radius, const Vec3& centre = { 0, 0, 0 })
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> p = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 }, { 1, -g, 0 }, { 0, -1, g },
    { 0, 1, g }, { 0, -1, -g }, { 0, 1, -g }, { g, 0, -1 }, { g, 0, 1 }, { -g, 0, -1 },
    { -g, 0, 1 } };
  std::vector<Tri> t = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 },
    { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 },
    { 9, 8, 1 } };
  const auto normalize = [](Vec3 v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return Vec3{ v[0] / n, v[1] / n, v[2] / n };
  };
  for (Vec3& v : p)
  {
    v = normalize(v);
  }
  for (int l = 0; l < level; ++l)
  {
    std::map<std::pair<Id, Id>, Id> midpoints;
    const auto midpoint = [&](Id a, Id b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto found = midpoints.find(key);
      if (found != midpoints.end())
      {
        return found->second;
      }
      p.push_back(normalize(
        Vec3{ p[a][0] + p[b][0], p[a][1] + p[b][1], p[a][2] + p[b][2] }));
      return midpoints[key] = static_cast<Id>(p.size()) - 1;
    };
    std::vector<Tri> finer;
    for (const Tri& f : t)
    {
      const Id ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      finer.push_back({ f[0], ab, ca });
      finer.push_back({ f[1], bc, ab });
      finer.push_back({ f[2], ca, bc });
      finer.push_back({ ab, bc, ca });
    }
    t = finer;
  }
  TriangleSurface s;
  for (const Vec3& v : p)
  {
    s.points.push_back(
      { centre[0] + radius * v[0], centre[1] + radius * v[1], centre[2] + radius * v[2] });
  }
  s.triangles = t;
  return s;
}

// UV ellipsoid with the apex at (0, 0, -c). Cut at z = zBase (open, the base loop is the last
// ring), or closed with a pole at +c when `closed`.
TriangleSurface UVEllipsoid(
  const Vec3& radii, int around, int rings, bool closed, double zBase = 0.0)
{
  const double pi = std::acos(-1.0);
  const double uMax = closed ? pi : std::acos(-zBase / radii[2]);
  const int lastRing = closed ? rings - 1 : rings; // rings of `around` points
  TriangleSurface s;
  s.points.push_back({ 0, 0, -radii[2] });
  for (int k = 1; k <= lastRing; ++k)
  {
    const double u = uMax * k / rings;
    for (int j = 0; j < around; ++j)
    {
      const double v = 2 * pi * j / around;
      s.points.push_back({ radii[0] * std::sin(u) * std::cos(v),
        radii[1] * std::sin(u) * std::sin(v), -radii[2] * std::cos(u) });
    }
  }
  const auto ring = [&](int k, int j) { return Id(1 + (k - 1) * around + (j % around)); };
  for (int j = 0; j < around; ++j)
  {
    s.triangles.push_back({ 0, ring(1, j + 1), ring(1, j) });
  }
  for (int k = 1; k < lastRing; ++k)
  {
    for (int j = 0; j < around; ++j)
    {
      s.triangles.push_back({ ring(k, j), ring(k, j + 1), ring(k + 1, j + 1) });
      s.triangles.push_back({ ring(k, j), ring(k + 1, j + 1), ring(k + 1, j) });
    }
  }
  if (closed)
  {
    s.points.push_back({ 0, 0, radii[2] });
    const Id top = static_cast<Id>(s.points.size()) - 1;
    for (int j = 0; j < around; ++j)
    {
      s.triangles.push_back({ top, ring(lastRing, j), ring(lastRing, j + 1) });
    }
  }
  return s;
}

TriangleSurface OpenLV(double rs, double rl, double zBase, int around, int rings)
{
  return UVEllipsoid({ rs, rs, rl }, around, rings, false, zBase);
}

TriangleSurface Cube(double size, const Vec3& centre)
{
  TriangleSurface s;
  for (int k = 0; k < 8; ++k)
  {
    s.points.push_back({ centre[0] + size * ((k & 1) ? 0.5 : -0.5),
      centre[1] + size * ((k & 2) ? 0.5 : -0.5), centre[2] + size * ((k & 4) ? 0.5 : -0.5) });
  }
  s.triangles = { { 0, 2, 1 }, { 1, 2, 3 }, { 4, 5, 6 }, { 5, 7, 6 }, { 0, 1, 4 }, { 1, 5, 4 },
    { 2, 6, 3 }, { 3, 6, 7 }, { 0, 4, 2 }, { 2, 4, 6 }, { 1, 3, 5 }, { 3, 7, 5 } };
  return s;
}

TriangleSurface Transformed(TriangleSurface s, double scale, const Vec3& offset)
{
  for (Vec3& p : s.points)
  {
    for (int k = 0; k < 3; ++k)
    {
      p[k] = p[k] * scale + offset[k];
    }
  }
  return s;
}

// Every triangle gets its own three points (as read from STL); zeros of the copies become -0.0.
TriangleSurface Soup(const TriangleSurface& s)
{
  TriangleSurface soup;
  for (const Tri& t : s.triangles)
  {
    Tri u;
    for (int k = 0; k < 3; ++k)
    {
      Vec3 p = s.points[t[k]];
      for (double& c : p)
      {
        if (c == 0.0 && soup.points.size() % 2 == 1)
        {
          c = -0.0;
        }
      }
      u[k] = static_cast<Id>(soup.points.size());
      soup.points.push_back(p);
    }
    soup.triangles.push_back(u);
  }
  return soup;
}

TriangleSurface Reversed(TriangleSurface s)
{
  for (Tri& t : s.triangles)
  {
    std::swap(t[1], t[2]);
  }
  return s;
}

TriangleSurface WithoutTriangles(TriangleSurface s, std::vector<Id> remove)
{
  std::sort(remove.rbegin(), remove.rend());
  for (const Id t : remove)
  {
    s.triangles.erase(s.triangles.begin() + t);
  }
  return s;
}

double Volume(const std::vector<Vec3>& points, const std::vector<Tri>& triangles)
{
  const Vec3 o = points[triangles.front()[0]];
  double volume = 0.0;
  for (const Tri& t : triangles)
  {
    Vec3 a, b, c;
    for (int k = 0; k < 3; ++k)
    {
      a[k] = points[t[0]][k] - o[k];
      b[k] = points[t[1]][k] - o[k];
      c[k] = points[t[2]][k] - o[k];
    }
    volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                a[2] * (b[0] * c[1] - b[1] * c[0])) /
      6.0;
  }
  return volume;
}

// The volume of an open surface closed by a fan to its base centroid (points ring k at z = zBase).
double CappedVolume(const TriangleSurface& s, int around)
{
  TriangleSurface closed = s;
  const Id first = static_cast<Id>(s.points.size()) - around;
  Vec3 c = { 0, 0, 0 };
  for (int j = 0; j < around; ++j)
  {
    for (int k = 0; k < 3; ++k)
    {
      c[k] += s.points[first + j][k] / around;
    }
  }
  closed.points.push_back(c);
  const Id centre = static_cast<Id>(closed.points.size()) - 1;
  for (int j = 0; j < around; ++j)
  {
    closed.triangles.push_back({ first + j, first + (j + 1) % around, centre });
  }
  return Volume(closed.points, closed.triangles);
}

// ---------------------------------------------------------------------------------------------
// Checks of a prepared shell

// Closed and consistently oriented: each directed edge once, its reverse once.
bool IsClosedAndOriented(const Shell& shell)
{
  std::map<std::pair<Id, Id>, int> directed;
  for (const Tri& f : shell.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (++directed[{ f[k], f[(k + 1) % 3] }] > 1)
      {
        return false;
      }
    }
  }
  for (const auto& edge : directed)
  {
    if (directed.count({ edge.first.second, edge.first.first }) != 1)
    {
      return false;
    }
  }
  return true;
}

bool ConsistentSizes(const Shell& shell)
{
  return shell.pointLabels.size() == shell.points.size() &&
    shell.pointInputIds.size() == shell.points.size() &&
    shell.faceLabels.size() == shell.faces.size() &&
    shell.faceInputIds.size() == shell.faces.size();
}

bool RelativelyEqual(double a, double b, double tolerance)
{
  return std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b));
}

template <typename T>
long CountOf(const std::vector<T>& values, T value)
{
  return static_cast<long>(std::count(values.begin(), values.end(), value));
}

bool Contains(const std::string& text, const std::string& word)
{
  return text.find(word) != std::string::npos;
}

// Runs a pair that must be refused and checks the error mentions every word.
void ExpectFailure(const char* what, const TriangleSurface& endo, const TriangleSurface& epi,
  const std::vector<std::string>& words)
{
  Shell shell;
  std::string error;
  const bool ok = PrepareShell(endo, epi, shell, error);
  MYOMESH_CHECK(!ok);
  bool allFound = !ok;
  for (const std::string& word : words)
  {
    if (!Contains(error, word))
    {
      allFound = false;
    }
  }
  if (!allFound)
  {
    std::cerr << what << ": expected an error with";
    for (const std::string& word : words)
    {
      std::cerr << " '" << word << "'";
    }
    std::cerr << ", got " << (ok ? "success" : "'" + error + "'") << std::endl;
  }
  MYOMESH_CHECK(allFound);
}

bool Prepare(const char* what, const TriangleSurface& endo, const TriangleSurface& epi,
  Shell& shell, PreparationStats& stats)
{
  std::string error;
  const bool ok = PrepareShell(endo, epi, shell, error, &stats);
  if (!ok)
  {
    std::cerr << what << ": unexpected failure: " << error << std::endl;
  }
  return ok;
}

// ---------------------------------------------------------------------------------------------
// Good input

void TestClosedPair(const char* what, const TriangleSurface& endo, const TriangleSurface& epi)
{
  Shell shell;
  PreparationStats stats;
  MYOMESH_CHECK(Prepare(what, endo, epi, shell, stats));
  MYOMESH_CHECK(ConsistentSizes(shell));
  MYOMESH_CHECK(!shell.open);
  MYOMESH_CHECK(IsClosedAndOriented(shell));
  MYOMESH_CHECK(shell.faces.size() == endo.triangles.size() + epi.triangles.size());
  MYOMESH_CHECK(stats.baseRingTriangles == 0);
  const double expected = Volume(epi.points, epi.triangles) - Volume(endo.points, endo.triangles);
  const double volume = Volume(shell.points, shell.faces);
  MYOMESH_CHECK(volume > 0);
  MYOMESH_CHECK(RelativelyEqual(volume, expected, 1e-9));
  if (!RelativelyEqual(volume, expected, 1e-9))
  {
    std::cerr << what << ": volume " << volume << " expected " << expected << std::endl;
  }
}

void TestGoodClosedPair()
{
  const TriangleSurface endo = Icosphere(2, 1.0);
  const TriangleSurface epi = Icosphere(3, 2.0);
  TestClosedPair("nested spheres", endo, epi);

  Shell shell;
  PreparationStats stats;
  MYOMESH_CHECK(Prepare("nested spheres", endo, epi, shell, stats));
  MYOMESH_CHECK(shell.numberOfEndocardialPoints == static_cast<Id>(endo.points.size()));
  MYOMESH_CHECK(shell.points.size() == endo.points.size() + epi.points.size());
  MYOMESH_CHECK(stats.mergedPoints == 0 && stats.flippedTriangles == 0);
  MYOMESH_CHECK(CountOf(shell.pointLabels, PointLabel::Endocardium) == long(endo.points.size()));
  MYOMESH_CHECK(CountOf(shell.pointLabels, PointLabel::Epicardium) == long(epi.points.size()));
  MYOMESH_CHECK(CountOf(shell.faceLabels, FaceLabel::Endocardium) == long(endo.triangles.size()));
  MYOMESH_CHECK(CountOf(shell.faceLabels, FaceLabel::Epicardium) == long(epi.triangles.size()));
  // Input ids are kept; the endocardium is reversed, the epicardium kept (both came outward).
  MYOMESH_CHECK(shell.pointInputIds[5] == 5);
  MYOMESH_CHECK(shell.pointInputIds[shell.numberOfEndocardialPoints + 7] == 7);
  const Tri& e0 = endo.triangles[0];
  MYOMESH_CHECK((shell.faces[0] == Tri{ e0[0], e0[2], e0[1] }));
  const Id epiFace = static_cast<Id>(endo.triangles.size()) + 3;
  MYOMESH_CHECK(shell.faceInputIds[epiFace] == 3);
  MYOMESH_CHECK(shell.faces[epiFace][0] == epi.triangles[3][0] + shell.numberOfEndocardialPoints);
  MYOMESH_CHECK(shell.points[shell.faces[epiFace][1]] == epi.points[epi.triangles[3][1]]);

  // Deterministic: the same input gives the same shell.
  Shell again;
  MYOMESH_CHECK(Prepare("nested spheres again", endo, epi, again, stats));
  MYOMESH_CHECK(again.faces == shell.faces && again.points == shell.points);

  // Other shapes: an ellipsoid in a cube (unequal resolutions, a coarse outer wall).
  TestClosedPair("ellipsoid in cube", UVEllipsoid({ 3, 2, 4 }, 12, 8, true), Cube(10.0, { 0, 0, 0 }));
}

void TestGoodOpenPair()
{
  const int endoAround = 24, epiAround = 32;
  const TriangleSurface endo = OpenLV(7.0, 17.0, 5.0, endoAround, 12);
  const TriangleSurface epi = OpenLV(10.0, 20.0, 5.0, epiAround, 14);
  Shell shell;
  PreparationStats stats;
  MYOMESH_CHECK(Prepare("open pair", endo, epi, shell, stats));
  MYOMESH_CHECK(ConsistentSizes(shell));
  MYOMESH_CHECK(shell.open);
  MYOMESH_CHECK(stats.baseRingTriangles == endoAround + epiAround);
  MYOMESH_CHECK(stats.flippedTriangles == 0 && stats.mergedPoints == 0);
  MYOMESH_CHECK(CountOf(shell.faceLabels, FaceLabel::BaseRing) == endoAround + epiAround);
  MYOMESH_CHECK(CountOf(shell.pointLabels, PointLabel::BaseRing) == endoAround + epiAround);
  MYOMESH_CHECK(shell.faces.size() ==
    endo.triangles.size() + epi.triangles.size() + std::size_t(endoAround + epiAround));
  MYOMESH_CHECK(shell.faceInputIds.back() == -1);
  MYOMESH_CHECK(IsClosedAndOriented(shell));
  // The ring lies in the base plane, like the conceptual caps: the myocardium is the difference.
  const double expected = CappedVolume(epi, epiAround) - CappedVolume(endo, endoAround);
  const double volume = Volume(shell.points, shell.faces);
  MYOMESH_CHECK(volume > 0);
  MYOMESH_CHECK(RelativelyEqual(volume, expected, 1e-9));
  // Base-loop points are labelled as such, apexes as their wall.
  MYOMESH_CHECK(shell.pointLabels[0] == PointLabel::Endocardium);
  MYOMESH_CHECK(shell.pointLabels.back() == PointLabel::BaseRing);

  // Loops at different heights, the endocardium reaching above the epicardial base, reversed input.
  const TriangleSurface highEndo = OpenLV(7.0, 17.0, 9.0, 20, 10);
  const TriangleSurface lowEpi = OpenLV(10.0, 20.0, 4.0, 28, 12);
  Shell tilted;
  MYOMESH_CHECK(Prepare("open pair, unequal bases", Reversed(highEndo), lowEpi, tilted, stats));
  MYOMESH_CHECK(tilted.open && IsClosedAndOriented(tilted));
  MYOMESH_CHECK(stats.flippedTriangles == static_cast<Id>(highEndo.triangles.size()));
  MYOMESH_CHECK(Volume(tilted.points, tilted.faces) > 0);
}

void TestSoup()
{
  const TriangleSurface endo = Icosphere(2, 1.0);
  const TriangleSurface epi = Icosphere(2, 2.5);
  Shell shell;
  PreparationStats stats;
  MYOMESH_CHECK(Prepare("soup", Soup(endo), Soup(epi), shell, stats));
  const Id expectedMerged = Id(3 * endo.triangles.size() - endo.points.size()) +
    Id(3 * epi.triangles.size() - epi.points.size());
  MYOMESH_CHECK(stats.mergedPoints == expectedMerged);
  MYOMESH_CHECK(shell.points.size() == endo.points.size() + epi.points.size());
  MYOMESH_CHECK(IsClosedAndOriented(shell));
  // The first occurrence wins: point ids are the soup's, from the first triangle using the point.
  MYOMESH_CHECK(shell.pointInputIds[0] == 0 && shell.pointInputIds[1] == 1);
  TestClosedPair("soup", Soup(endo), Soup(epi));

  // An open soup too.
  Shell open;
  MYOMESH_CHECK(Prepare("open soup", Soup(OpenLV(7, 17, 5, 16, 8)), Soup(OpenLV(10, 20, 5, 20, 9)),
    open, stats));
  MYOMESH_CHECK(open.open && IsClosedAndOriented(open));
}

void TestMixedOrientation()
{
  const TriangleSurface endo = Icosphere(2, 1.0);
  const TriangleSurface epi = Icosphere(3, 2.0);
  Shell reference;
  PreparationStats stats;
  MYOMESH_CHECK(Prepare("reference", endo, epi, reference, stats));

  TriangleSurface mixedEndo = endo, mixedEpi = Reversed(epi);
  Id flips = static_cast<Id>(epi.triangles.size());
  for (std::size_t t = 0; t < mixedEndo.triangles.size(); t += 3)
  {
    std::swap(mixedEndo.triangles[t][1], mixedEndo.triangles[t][2]);
    ++flips;
  }
  for (std::size_t t = 1; t < mixedEpi.triangles.size(); t += 5)
  {
    std::swap(mixedEpi.triangles[t][1], mixedEpi.triangles[t][2]); // back to outward
    --flips;
  }
  Shell shell;
  MYOMESH_CHECK(Prepare("mixed orientation", mixedEndo, mixedEpi, shell, stats));
  MYOMESH_CHECK(stats.flippedTriangles == flips);
  MYOMESH_CHECK(IsClosedAndOriented(shell));
  // Reorienting recovers exactly the outward triangles (up to rotation of each triple).
  bool same = shell.faces.size() == reference.faces.size();
  for (std::size_t f = 0; same && f < shell.faces.size(); ++f)
  {
    Tri a = shell.faces[f], b = reference.faces[f];
    std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
    std::rotate(b.begin(), std::min_element(b.begin(), b.end()), b.end());
    same = a == b;
  }
  MYOMESH_CHECK(same);
}

void TestScales()
{
  const Vec3 far = { 1e5, 1e5, 1e5 };
  TestClosedPair("far offset", Transformed(Icosphere(2, 1.0), 1.0, far),
    Transformed(Icosphere(3, 2.0), 1.0, far));
  TestClosedPair("tiny", Transformed(Icosphere(2, 1.0), 1e-5, { 0, 0, 0 }),
    Transformed(Icosphere(3, 2.0), 1e-5, { 0, 0, 0 }));
  TestClosedPair("tiny and far", Transformed(Icosphere(1, 1.0), 1e-3, far),
    Transformed(Icosphere(2, 2.0), 1e-3, far));

  Shell shell;
  PreparationStats stats;
  const Vec3 offset = { -1e5, 3e4, 1e5 };
  MYOMESH_CHECK(Prepare("open far", Transformed(OpenLV(7, 17, 5, 24, 12), 1.0, offset),
    Transformed(OpenLV(10, 20, 5, 32, 14), 1.0, offset), shell, stats));
  MYOMESH_CHECK(shell.open && IsClosedAndOriented(shell) && Volume(shell.points, shell.faces) > 0);
  MYOMESH_CHECK(Prepare("open tiny", Transformed(OpenLV(7, 17, 5, 24, 12), 1e-5, { 0, 0, 0 }),
    Transformed(OpenLV(10, 20, 5, 32, 14), 1e-5, { 0, 0, 0 }), shell, stats));
  MYOMESH_CHECK(shell.open && IsClosedAndOriented(shell) && Volume(shell.points, shell.faces) > 0);
}

// ---------------------------------------------------------------------------------------------
// Bad input

void TestInvalidInput()
{
  const TriangleSurface endo = Icosphere(2, 1.0);
  const TriangleSurface epi = Icosphere(2, 2.0);

  ExpectFailure("no points", TriangleSurface(), epi, { "endocardium", "empty" });
  TriangleSurface noTriangles = epi;
  noTriangles.triangles.clear();
  ExpectFailure("no triangles", endo, noTriangles, { "epicardium", "empty" });

  TriangleSurface nan = endo;
  nan.points[5][1] = std::numeric_limits<double>::quiet_NaN();
  ExpectFailure("NaN", nan, epi, { "endocardium", "point 5", "NaN" });
  TriangleSurface inf = epi;
  inf.points[7][2] = std::numeric_limits<double>::infinity();
  ExpectFailure("inf", endo, inf, { "epicardium", "point 7", "infinite" });
  // NaN in a point no triangle uses is harmless.
  TriangleSurface unusedNan = endo;
  unusedNan.points.push_back({ std::nan(""), 0, 0 });
  Shell shell;
  std::string error;
  MYOMESH_CHECK(PrepareShell(unusedNan, epi, shell, error));

  TriangleSurface outOfRange = endo;
  outOfRange.triangles[3][1] = 9999;
  ExpectFailure("id too large", outOfRange, epi, { "triangle 3", "9999", "out of range" });
  TriangleSurface negative = epi;
  negative.triangles[4][2] = -1;
  ExpectFailure("negative id", endo, negative, { "epicardium", "triangle 4", "out of range" });
}

void TestDegenerateTriangles()
{
  const TriangleSurface endo = Icosphere(2, 1.0);
  const TriangleSurface epi = Icosphere(2, 2.0);

  TriangleSurface repeated = endo;
  repeated.triangles[7][2] = repeated.triangles[7][0];
  ExpectFailure("repeated vertex", repeated, epi, { "degenerate", "triangle 7", "endocardium" });

  // Distinct ids at the same position: degenerate after merging.
  TriangleSurface merged = endo;
  merged.points.push_back(merged.points[merged.triangles[2][1]]);
  merged.triangles[2][0] = static_cast<Id>(merged.points.size()) - 1;
  ExpectFailure("coincident after merging", merged, epi, { "degenerate", "triangle 2" });

  TriangleSurface collinear = epi;
  collinear.points.push_back({ 0, 0, 0 });
  // Dyadic coordinates, so the three points are exactly collinear in doubles.
  collinear.points.push_back({ 0.125, 0.25, 0.375 });
  collinear.points.push_back({ 0.5, 1.0, 1.5 });
  const Id n = static_cast<Id>(collinear.points.size());
  collinear.triangles.push_back({ n - 3, n - 2, n - 1 });
  ExpectFailure("collinear", endo, collinear, { "degenerate", "epicardium", "collinear",
    "triangle " + std::to_string(collinear.triangles.size() - 1) });

  TriangleSurface duplicate = endo;
  const Tri t0 = duplicate.triangles[0];
  duplicate.triangles.push_back({ t0[0], t0[2], t0[1] });
  ExpectFailure("duplicate", duplicate, epi, { "duplicate", "triangles 0 and" });
}

void TestTopology()
{
  const TriangleSurface endo = Icosphere(2, 1.0);
  const TriangleSurface epi = Icosphere(2, 2.0);

  // A fin on an edge of triangle 0.
  TriangleSurface fin = endo;
  fin.points.push_back({ 0.0, 0.0, 0.0 });
  fin.triangles.push_back(
    { fin.triangles[0][0], fin.triangles[0][1], static_cast<Id>(fin.points.size()) - 1 });
  ExpectFailure("fin", fin, epi, { "non-manifold edge", "endocardium", "3 triangles" });

  // Two tetrahedra touching at a vertex.
  TriangleSurface bowtie;
  bowtie.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { -1, 0, 0 }, { 0, -1, 0 },
    { 0, 0, -1 } };
  bowtie.triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 }, { 0, 4, 5 }, { 0, 6, 4 },
    { 0, 5, 6 }, { 4, 6, 5 } };
  ExpectFailure("bowtie", Icosphere(1, 0.1, { 0.3, 0.3, 0.3 }), Transformed(bowtie, 1.0, { 0, 0, 0 }),
    { "non-manifold vertex", "epicardium", "point 0" });

  // Two separate spheres as one surface.
  TriangleSurface two = Icosphere(1, 0.3, { -0.5, 0, 0 });
  const TriangleSurface second = Icosphere(1, 0.3, { 0.5, 0, 0 });
  const Id offset = static_cast<Id>(two.points.size());
  two.points.insert(two.points.end(), second.points.begin(), second.points.end());
  for (Tri t : second.triangles)
  {
    two.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  }
  ExpectFailure("two pieces", two, epi, { "endocardium", "2 separate connected pieces" });

  // A Moebius strip.
  TriangleSurface moebius;
  const int segments = 12;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < segments; ++i)
  {
    const double u = 2 * pi * i / segments;
    for (const double w : { -0.3, 0.3 })
    {
      moebius.points.push_back({ (1 + w * std::cos(u / 2)) * std::cos(u),
        (1 + w * std::cos(u / 2)) * std::sin(u), w * std::sin(u / 2) });
    }
  }
  for (int i = 0; i < segments; ++i)
  {
    const Id a = 2 * i, b = 2 * i + 1;
    // The last segment joins the strip to its start with a half twist.
    const Id c = i + 1 < segments ? 2 * (i + 1) : 1, d = i + 1 < segments ? 2 * (i + 1) + 1 : 0;
    moebius.triangles.push_back({ a, c, b });
    moebius.triangles.push_back({ b, c, d });
  }
  ExpectFailure("Moebius", Icosphere(1, 0.1), Transformed(moebius, 3.0, { 0, 0, 0 }),
    { "epicardium", "not orientable" });
}

void TestHoles()
{
  const TriangleSurface endo = Icosphere(2, 1.0);
  const TriangleSurface epi = Icosphere(2, 2.0);
  ExpectFailure("one hole", WithoutTriangles(endo, { 10 }), epi,
    { "endocardium", "hole", "epicardium is closed", "3 edges" });
  ExpectFailure("closed endo, open epi", endo, WithoutTriangles(epi, { 4 }), { "epicardium", "hole" });
  // Two holes far apart in one surface, one in the other.
  const TriangleSurface twoHoles = WithoutTriangles(endo, { 0, 300 });
  ExpectFailure("two holes", twoHoles, WithoutTriangles(epi, { 7 }),
    { "endocardium", "holes", "2 boundary loops" });
  ExpectFailure("open LV with a hole", OpenLV(7, 17, 5, 16, 8),
    WithoutTriangles(OpenLV(10, 20, 5, 16, 8), { 40 }), { "epicardium", "holes", "2 boundary loops" });
}

void TestGeometry()
{
  const TriangleSurface endo = Icosphere(2, 1.0);
  const TriangleSurface epi = Icosphere(2, 3.0);

  // A vertex pulled through the far side of the sphere.
  TriangleSurface pierced = endo;
  for (double& c : pierced.points[0])
  {
    c *= -1.5;
  }
  ExpectFailure("self-intersection", pierced, epi, { "endocardium", "self-intersecting surface" });

  // A surface folding back on itself across one edge: two coplanar triangles overlapping.
  TriangleSurface folded = Icosphere(1, 3.0);
  const Tri t = folded.triangles[0];
  const Vec3 &a = folded.points[t[0]], &b = folded.points[t[1]], &c = folded.points[t[2]];
  // Move c's opposite neighbour onto the triangle's plane, inside it: fold over.
  Id other = -1, otherK = -1;
  for (std::size_t u = 1; u < folded.triangles.size() && other < 0; ++u)
  {
    int shared = 0, free = -1;
    for (int k = 0; k < 3; ++k)
    {
      const Id v = folded.triangles[u][k];
      if (v == t[0] || v == t[1])
        ++shared;
      else
        free = k;
    }
    if (shared == 2)
    {
      other = static_cast<Id>(u);
      otherK = free;
    }
  }
  MYOMESH_CHECK(other >= 0);
  if (other >= 0)
  {
    const Vec3 inside = { (a[0] + b[0] + 2 * c[0]) / 4, (a[1] + b[1] + 2 * c[1]) / 4,
      (a[2] + b[2] + 2 * c[2]) / 4 };
    folded.points[folded.triangles[other][otherK]] = inside;
    ExpectFailure("fold", Icosphere(1, 0.5), folded, { "epicardium", "self-intersecting surface" });
  }

  ExpectFailure("crossing", endo, Icosphere(2, 1.2, { 0.5, 0, 0 }),
    { "surfaces intersecting", "endocardium triangle", "epicardium triangle" });
  // Touching counts as intersecting: a cube lying against a face of a bigger one.
  ExpectFailure("touching", Cube(2.0, { 0, 0, 0 }), Cube(4.0, { 1, 0, 0 }), { "intersecting" });

  ExpectFailure("swapped", epi, endo, { "swapped", "not inside" });
  ExpectFailure("swapped open", OpenLV(10, 20, 5, 24, 10), OpenLV(7, 17, 5, 24, 10), { "swapped" });
  ExpectFailure("identical", endo, endo, { "identical" });
  ExpectFailure("identical soup", Soup(endo), endo, { "identical" });
  ExpectFailure("identical open", OpenLV(7, 17, 5, 24, 10), OpenLV(7, 17, 5, 24, 10), { "identical" });
  ExpectFailure("disjoint", endo, Icosphere(2, 2.0, { 10, 0, 0 }), { "disjoint", "not inside" });
  ExpectFailure("disjoint open", OpenLV(7, 17, 5, 16, 8),
    Transformed(OpenLV(7, 17, 5, 16, 8), 1.0, { 40, 0, 0 }), { "disjoint" });

  // Flat open surfaces enclose nothing, even capped.
  TriangleSurface disc;
  disc.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 0, -1, 0 } };
  disc.triangles = { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 3, 4 }, { 0, 4, 1 } };
  ExpectFailure("flat", disc, OpenLV(10, 20, 5, 16, 8), { "endocardium", "encloses no volume" });

  // The endocardium reaches far above a short epicardium: the ring would cut through the
  // endocardial wall.
  ExpectFailure("ring crossing", OpenLV(7, 17, 15, 24, 12), OpenLV(10, 20, -10, 24, 8),
    { "base ring", "crosses" });
}
}

int main()
{
  TestGoodClosedPair();
  TestGoodOpenPair();
  TestSoup();
  TestMixedOrientation();
  TestScales();
  TestInvalidInput();
  TestDegenerateTriangles();
  TestTopology();
  TestHoles();
  TestGeometry();
  return MYOMESH_TEST_RESULT();
}

// The phantom surfaces: counts, topology (closed / one boundary loop), points on the analytic
// quadric, outward orientation, the base ring on z = zBase, no degenerate triangles, determinism.
#include "CoreTestUtilities.h"
#include "LeftVentricleGeometry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

using namespace myomesh;

namespace
{
Vec3 Sub(const Vec3& a, const Vec3& b)
{
  return Vec3{ a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return Vec3{ a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}

struct EdgeCensus
{
  int nonManifoldEdges = 0; // directed edge used twice, or undirected edge used > 2 times
  std::vector<std::pair<Id, Id>> boundary; // directed edges without their reverse
};

// Consistent orientation means every interior edge appears once in each direction.
EdgeCensus CountEdges(const TriangleSurface& s)
{
  std::map<std::pair<Id, Id>, int> directed;
  for (const Tri& t : s.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++directed[{ t[k], t[(k + 1) % 3] }];
    }
  }
  EdgeCensus census;
  for (const auto& [edge, count] : directed)
  {
    if (count != 1)
    {
      ++census.nonManifoldEdges;
    }
    if (directed.find({ edge.second, edge.first }) == directed.end())
    {
      census.boundary.push_back(edge);
    }
  }
  return census;
}

// Number of closed loops formed by the boundary edges (-1 if they do not form simple loops).
int CountLoops(const std::vector<std::pair<Id, Id>>& edges)
{
  std::map<Id, Id> next;
  for (const auto& [a, b] : edges)
  {
    if (!next.emplace(a, b).second)
    {
      return -1;
    }
  }
  std::set<Id> seen;
  int loops = 0;
  for (const auto& [start, unused] : next)
  {
    if (seen.count(start))
    {
      continue;
    }
    ++loops;
    Id v = start;
    do
    {
      seen.insert(v);
      const auto it = next.find(v);
      if (it == next.end())
      {
        return -1;
      }
      v = it->second;
    } while (v != start);
  }
  return loops;
}

// Signed volume by the divergence theorem: positive for a closed outward-oriented surface.
double SignedVolume(const TriangleSurface& s)
{
  double v = 0.0;
  for (const Tri& t : s.triangles)
  {
    v += Dot(s.points[t[0]], Cross(s.points[t[1]], s.points[t[2]])) / 6.0;
  }
  return v;
}

bool NoDuplicatePoints(const TriangleSurface& s, double tolerance)
{
  for (std::size_t i = 0; i < s.points.size(); ++i)
  {
    for (std::size_t j = i + 1; j < s.points.size(); ++j)
    {
      if (Norm(Sub(s.points[i], s.points[j])) <= tolerance)
      {
        return false;
      }
    }
  }
  return true;
}

bool AllPointsUsed(const TriangleSurface& s)
{
  std::vector<bool> used(s.points.size(), false);
  for (const Tri& t : s.triangles)
  {
    for (Id id : t)
    {
      if (id < 0 || id >= static_cast<Id>(s.points.size()))
      {
        return false;
      }
      used[id] = true;
    }
  }
  return std::all_of(used.begin(), used.end(), [](bool b) { return b; });
}

// Checks shared by both shapes against the quadric (x/a)^2 + (y/b)^2 + (z/c)^2 = 1: every point on
// it, every triangle non-degenerate and facing along the quadric's outward gradient.
void CheckAgainstQuadric(const TriangleSurface& s, const Vec3& radii, double size)
{
  int offSurface = 0, degenerate = 0, inward = 0;
  for (const Vec3& p : s.points)
  {
    const double f = std::pow(p[0] / radii[0], 2) + std::pow(p[1] / radii[1], 2) +
      std::pow(p[2] / radii[2], 2);
    offSurface += std::abs(f - 1.0) > 1e-12 ? 1 : 0;
  }
  for (const Tri& t : s.triangles)
  {
    const Vec3& a = s.points[t[0]];
    const Vec3& b = s.points[t[1]];
    const Vec3& c = s.points[t[2]];
    const Vec3 n = Cross(Sub(b, a), Sub(c, a));
    // Degenerate: area tiny relative to the longest edge squared (a needle or a cap).
    const double longest = std::max({ Norm(Sub(b, a)), Norm(Sub(c, b)), Norm(Sub(a, c)) });
    degenerate += Norm(n) <= 1e-3 * longest * longest || longest <= 1e-9 * size ? 1 : 0;
    const Vec3 m{ (a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3 };
    const Vec3 gradient{ m[0] / (radii[0] * radii[0]), m[1] / (radii[1] * radii[1]),
      m[2] / (radii[2] * radii[2]) };
    inward += Dot(n, gradient) <= 0.0 ? 1 : 0;
  }
  MYOMESH_CHECK(offSurface == 0);
  MYOMESH_CHECK(degenerate == 0);
  MYOMESH_CHECK(inward == 0);
}

bool SameSurface(const TriangleSurface& a, const TriangleSurface& b)
{
  return a.points == b.points && a.triangles == b.triangles;
}

void TestTruncated(const TruncatedEllipsoidParameters& p)
{
  const TriangleSurface s = MakeTruncatedEllipsoid(p);
  const int nv = p.circumferentialResolution, nu = p.longitudinalResolution;
  MYOMESH_CHECK(s.points.size() == static_cast<std::size_t>(1 + nu * nv));
  MYOMESH_CHECK(s.triangles.size() == static_cast<std::size_t>(nv * (2 * nu - 1)));
  MYOMESH_CHECK(AllPointsUsed(s));
  MYOMESH_CHECK(NoDuplicatePoints(s, 1e-9 * p.longRadius));

  // Open with exactly one boundary loop, the base ring of nv edges; consistently oriented.
  const EdgeCensus census = CountEdges(s);
  MYOMESH_CHECK(census.nonManifoldEdges == 0);
  MYOMESH_CHECK(census.boundary.size() == static_cast<std::size_t>(nv));
  MYOMESH_CHECK(CountLoops(census.boundary) == 1);

  // The base ring lies exactly (bitwise) on z = zBase, and it is the only thing there or above.
  int baseOff = 0;
  for (const auto& [a, b] : census.boundary)
  {
    baseOff += s.points[a][2] != p.baseHeight || s.points[b][2] != p.baseHeight ? 1 : 0;
  }
  MYOMESH_CHECK(baseOff == 0);
  int onOrAbove = 0;
  for (const Vec3& q : s.points)
  {
    onOrAbove += q[2] >= p.baseHeight ? 1 : 0;
  }
  MYOMESH_CHECK(onOrAbove == nv);
  MYOMESH_CHECK(s.points[0] == (Vec3{ 0.0, 0.0, -p.longRadius })); // the apex

  CheckAgainstQuadric(s, Vec3{ p.shortRadius, p.shortRadius, p.longRadius }, p.longRadius);

  // Outward on an open surface: every normal points away from the long (z) axis.
  int towardsAxis = 0;
  for (const Tri& t : s.triangles)
  {
    const Vec3& a = s.points[t[0]];
    const Vec3& b = s.points[t[1]];
    const Vec3& c = s.points[t[2]];
    const Vec3 n = Cross(Sub(b, a), Sub(c, a));
    const Vec3 radial{ a[0] + b[0] + c[0], a[1] + b[1] + c[1], 0.0 };
    towardsAxis += Dot(n, radial) <= 0.0 ? 1 : 0;
  }
  MYOMESH_CHECK(towardsAxis == 0);

  MYOMESH_CHECK(SameSurface(s, MakeTruncatedEllipsoid(p)));
}

void TestEllipsoid(const EllipsoidParameters& p)
{
  const TriangleSurface s = MakeEllipsoid(p);
  const int theta = p.thetaResolution, phi = p.phiResolution;
  MYOMESH_CHECK(s.points.size() == static_cast<std::size_t>(2 + theta * (phi - 2)));
  MYOMESH_CHECK(s.triangles.size() == static_cast<std::size_t>(2 * theta * (phi - 2)));
  MYOMESH_CHECK(AllPointsUsed(s));
  MYOMESH_CHECK(NoDuplicatePoints(s, 1e-9 * p.radii[2]));

  const EdgeCensus census = CountEdges(s);
  MYOMESH_CHECK(census.nonManifoldEdges == 0);
  MYOMESH_CHECK(census.boundary.empty()); // closed
  // Closed, connected genus 0: V - E + F = 2.
  const std::size_t edges = 3 * s.triangles.size() / 2;
  MYOMESH_CHECK(s.points.size() + s.triangles.size() == edges + 2);

  CheckAgainstQuadric(s, p.radii, p.radii[2]);

  // Outward: positive volume, a little below the ellipsoid's (the polyhedron is inscribed).
  const double exact = 4.0 / 3.0 * 3.14159265358979323846 * p.radii[0] * p.radii[1] * p.radii[2];
  const double volume = SignedVolume(s);
  MYOMESH_CHECK(volume > 0.0);
  MYOMESH_CHECK(volume < exact);
  // Coarse ones are far below (3 x 3 is a triangular bipyramid, about 0.2 of the volume).
  MYOMESH_CHECK(volume > (theta >= 16 && phi >= 9 ? 0.9 : 0.15) * exact);

  MYOMESH_CHECK(SameSurface(s, MakeEllipsoid(p)));
}

template <typename Parameters, typename Make>
bool Throws(const Parameters& p, Make make)
{
  try
  {
    make(p);
  }
  catch (const std::invalid_argument&)
  {
    return true;
  }
  return false;
}
}

int main()
{
  // Defaults, the Land et al. walls, odd and minimal resolutions, negative and positive bases.
  TestTruncated(TruncatedEllipsoidParameters{});
  TestTruncated(TruncatedEllipsoidParameters{ 7.0, 17.0, 5.0, 24, 10 });
  TestTruncated(TruncatedEllipsoidParameters{ 10.0, 20.0, 5.0, 32, 12 });
  TestTruncated(TruncatedEllipsoidParameters{ 10.0, 20.0, 5.0, 31, 11 });
  TestTruncated(TruncatedEllipsoidParameters{ 2.5, 3.0, -1.0, 3, 1 });
  TestTruncated(TruncatedEllipsoidParameters{ 2.5, 3.0, 2.9, 5, 2 });
  TestTruncated(TruncatedEllipsoidParameters{ 17.5, 42.5, 12.5, 60, 25 }); // Scale 2.5

  TestEllipsoid(EllipsoidParameters{});
  TestEllipsoid(EllipsoidParameters{ Vec3{ 7.0, 7.0, 17.0 }, 24, 11 });
  TestEllipsoid(EllipsoidParameters{ Vec3{ 1.0, 1.0, 1.0 }, 3, 3 });
  TestEllipsoid(EllipsoidParameters{ Vec3{ 3.0, 2.0, 1.0 }, 7, 6 }); // oblate, triaxial

  // Invalid parameters are refused, not turned into degenerate surfaces.
  MYOMESH_CHECK(Throws(TruncatedEllipsoidParameters{ 7.0, 17.0, 17.0, 24, 10 }, MakeTruncatedEllipsoid));
  MYOMESH_CHECK(Throws(TruncatedEllipsoidParameters{ 7.0, 17.0, -17.5, 24, 10 }, MakeTruncatedEllipsoid));
  MYOMESH_CHECK(Throws(TruncatedEllipsoidParameters{ 0.0, 17.0, 5.0, 24, 10 }, MakeTruncatedEllipsoid));
  MYOMESH_CHECK(Throws(TruncatedEllipsoidParameters{ 7.0, 17.0, 5.0, 2, 10 }, MakeTruncatedEllipsoid));
  MYOMESH_CHECK(Throws(TruncatedEllipsoidParameters{ 7.0, 17.0, 5.0, 24, 0 }, MakeTruncatedEllipsoid));
  MYOMESH_CHECK(Throws(EllipsoidParameters{ Vec3{ 1.0, -1.0, 1.0 }, 8, 5 }, MakeEllipsoid));
  MYOMESH_CHECK(Throws(EllipsoidParameters{ Vec3{ 1.0, 1.0, 1.0 }, 8, 2 }, MakeEllipsoid));
  MYOMESH_CHECK(Throws(EllipsoidParameters{ Vec3{ 1.0, 1.0, 1.0 }, 2, 5 }, MakeEllipsoid));
  return MYOMESH_TEST_RESULT();
}

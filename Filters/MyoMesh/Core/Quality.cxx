// Element quality measures. Everything is computed from the edge vectors at one vertex, scaled by
// the longest of them, so the results do not depend on where the tetrahedron is (no cancellation
// against large coordinates) nor on its size (no under- or overflow for tiny or huge elements).
#include "Quality.h"

#include "VectorMath.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

namespace myomesh
{
namespace
{
constexpr double DegreesPerRadian = 57.295779513082320876798; // 180 / pi

Vec3 Scale(const Vec3& p, double s)
{
  return { p[0] * s, p[1] * s, p[2] * s };
}

// Edge vectors u = b-a, v = c-a, w = d-a divided by the longest of the six edges; false when all
// four points coincide (nothing to normalise by).
bool NormalisedEdges(
  const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, Vec3& u, Vec3& v, Vec3& w)
{
  u = Sub(b, a);
  v = Sub(c, a);
  w = Sub(d, a);
  // One square root for the six: sqrt is correctly rounded, so monotone, and the root of the
  // largest square is the largest root, to the bit. The radius ratio is asked for every
  // candidate of every flip.
  const Vec3 vu = Sub(v, u), wu = Sub(w, u), wv = Sub(w, v);
  const double longest = std::sqrt(
    std::max({ Dot(u, u), Dot(v, v), Dot(w, w), Dot(vu, vu), Dot(wu, wu), Dot(wv, wv) }));
  if (!(longest > 0.0))
  {
    return false;
  }
  const double s = 1.0 / longest;
  u = Scale(u, s);
  v = Scale(v, s);
  w = Scale(w, s);
  return true;
}
}

double RadiusRatio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  Vec3 u, v, w;
  if (!NormalisedEdges(a, b, c, d, u, v, w))
  {
    return 0.0;
  }
  const Vec3 vw = Cross(v, w), wu = Cross(w, u), uv = Cross(u, v);
  const double det = Dot(u, vw); // 6 * signed volume
  if (det == 0.0)
  {
    return 0.0;
  }
  // Twice the total face area: the three faces at a, and the one opposite it.
  const double faces = Norm(uv) + Norm(vw) + Norm(wu) + Norm(Cross(Sub(v, u), Sub(w, u)));
  // The circumcentre relative to a is (|u|^2 vw + |v|^2 wu + |w|^2 uv) / (2 det).
  const Vec3 centre{ Dot(u, u) * vw[0] + Dot(v, v) * wu[0] + Dot(w, w) * uv[0],
    Dot(u, u) * vw[1] + Dot(v, v) * wu[1] + Dot(w, w) * uv[1],
    Dot(u, u) * vw[2] + Dot(v, v) * wu[2] + Dot(w, w) * uv[2] };
  // inradius r = 3V / area = |det| / faces, circumradius R = |centre| / (2 |det|), so
  // 3 r / R = 6 det^2 / (faces * |centre|).
  // R is at least half the longest edge (1 here), i.e. |centre| >= |det|. For four (nearly)
  // coplanar, cocircular points both are rounding noise and |centre| can even come out 0; the bound
  // keeps the ratio finite and tiny there, and changes nothing for any real tetrahedron.
  return 6.0 * det * det / (faces * std::max(Norm(centre), std::abs(det)));
}

double MinDihedralAngle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  Vec3 u, v, w;
  if (!NormalisedEdges(a, b, c, d, u, v, w))
  {
    return 0.0;
  }
  // Normals of the faces opposite a, b, c, d, all outward for det(u,v,w) > 0 and all inward
  // otherwise; the angle between two of them does not care which.
  const Vec3 n[4] = { Cross(Sub(v, u), Sub(w, u)), Cross(w, v), Cross(u, w), Cross(v, u) };
  double smallest = 180.0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      // Faces i and j meet at the edge joining the other two vertices; the dihedral angle there is
      // pi minus the angle between the outward normals. atan2 keeps small angles accurate (acos
      // would not) and gives 0 for a degenerate face.
      const double angle = std::atan2(Norm(Cross(n[i], n[j])), -Dot(n[i], n[j]));
      smallest = std::min(smallest, angle * DegreesPerRadian);
    }
  }
  return smallest;
}

double DistanceToPlane(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 normal = Cross(Sub(b, a), Sub(c, a));
  const double length = Norm(normal);
  if (!(length > 0.0))
  {
    return 0.0; // no plane: a degenerate triangle makes every tetrahedron on it flat anyway
  }
  return std::abs(Dot(normal, Sub(d, a))) / length;
}

double SignedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return Dot(Sub(b, a), Cross(Sub(c, a), Sub(d, a))) / 6.0;
}

double FaceRadiusRatioBound(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double longest = std::max({ Norm(Sub(b, a)), Norm(Sub(c, a)), Norm(Sub(c, b)) });
  if (!(longest > 0.0) || !std::isfinite(longest))
  {
    return 0.0;
  }
  // In units of the longest edge, so that no scale over- or underflows.
  const auto scaled = [longest](const Vec3& v) { return Vec3{ v[0] / longest, v[1] / longest, v[2] / longest }; };
  const Vec3 u = scaled(Sub(b, a)), v = scaled(Sub(c, a)), w = scaled(Sub(c, b));
  const double lu = Norm(u), lv = Norm(v), lw = Norm(w);
  const double twiceArea = Norm(Cross(u, v));
  const double perimeter = lu + lv + lw;
  const double product = lu * lv * lw;
  if (!(product > 0.0))
  {
    return 0.0;
  }
  // rho_in = 2B / P and rho_c = abc / (4B): 3 rho_in / rho_c = 24 B^2 / (P abc), B = twiceArea / 2.
  return 6.0 * twiceArea * twiceArea / (perimeter * product);
}

double SquaredDistanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto point = [](const Vec3& v) { return K::Point_3(v[0], v[1], v[2]); };
  return CGAL::to_double(
    CGAL::squared_distance(point(p), K::Triangle_3(point(a), point(b), point(c))));
}
}

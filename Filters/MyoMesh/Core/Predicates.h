// Exact geometric predicates (CGAL's filtered kernel behind a plain interface).
// Every topological decision of the mesher goes through these; nothing here rounds.
#pragma once

#include "Stamps.h"
#include "Types.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace myomesh
{
namespace exact
{
// Sign of det(b-a, c-a, d-a): +1 when d is on the side of triangle (a,b,c) its right-hand normal points to.
// A VTK_TETRA (a,b,c,d) is positively oriented when Orient3D(a,b,c,d) > 0.
inline int Orient3D(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c);

// Sign of the orientation of (a, b, c) in the plane: +1 counter-clockwise.
int Orient2D(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c);

// For four coplanar points: +1 when c and d lie on the same side of the line (a,b), -1 opposite, 0 on it.
int CoplanarOrientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Closed sets: touching counts as intersecting.
bool SegmentTriangleIntersect(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);
bool TrianglesIntersect(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, const Vec3& q,
  const Vec3& r);

// Two triangles given by vertex ids into `points`: true when they meet in more than the vertices and
// edge they share by id (the test a simplicial complex needs). Identical id triples return false.
bool TrianglesConflict(const std::vector<Vec3>& points, const Tri& t, const Tri& u);

// Strictly inside the tetrahedron (a,b,c,d), which must be positively oriented.
bool StrictlyInsideTet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& p);

// A cheap exact test that a triangle cannot touch a tetrahedron beyond what they share: the
// triangle's vertices strictly beyond one of the tet's face planes, except vertices of the tet
// in that plane. The triangle then meets the closed tet at most in the hull of those shared
// vertices (a vertex or an edge of both), so it conflicts with no face of the tet
// (TrianglesConflict) and has no vertex inside it. False says nothing. `opposite[p]` is the
// corner of the tet not in plane p; `beyond(p, w)` tells, exactly, that vertex w (not a corner)
// is strictly on the far side of plane p from the tet.
template <class Beyond>
bool TriangleApartFromTet(
  const Tet& tet, const Tri& triangle, const int (&opposite)[4], Beyond&& beyond)
{
  for (int p = 0; p < 4; ++p)
  {
    bool apart = true;
    for (int j = 0; j < 3 && apart; ++j)
    {
      const Id w = triangle[j];
      int corner = -1;
      for (int k = 0; k < 4; ++k)
      {
        corner = tet[k] == w ? k : corner;
      }
      apart = corner >= 0 ? corner != opposite[p] : beyond(p, w);
    }
    if (apart)
    {
      return true;
    }
  }
  return false;
}

// The other way round: g is not a face of the tet, and the tet's vertices that are not g's are
// all strictly on one side of g's plane (`side(w)`, the exact sign of vertex w against it). The
// tet then meets that plane only in the vertices it shares with g, so none of its faces conflicts
// with g (TrianglesConflict). False says nothing.
template <class Side>
bool TetBesideTriangle(const Tet& tet, const Tri& g, Side&& side)
{
  int sign = 0, shared = 0;
  for (Id w : tet)
  {
    if (w == g[0] || w == g[1] || w == g[2])
    {
      ++shared;
      continue;
    }
    const int s = side(w);
    if (s == 0 || (sign != 0 && s != sign))
    {
      return false;
    }
    sign = s;
  }
  return sign != 0 && shared < 3;
}

// TriangleApartFromTet over one tet's planes, each vertex's sign computed when first asked.
class TetSeparation
{
public:
  // Where many triangles around one tet are asked about, their shared vertices' signs can be
  // kept: one Cache outlives many TetSeparations, each of which starts it afresh.
  struct Cache
  {
    Stamps Stamp; // the points whose signs are this TetSeparation's
    std::vector<std::array<signed char, 4>> Signs;
  };

  TetSeparation(const std::vector<Vec3>& points, const Tet& tet, Cache* cache = nullptr);
  bool Apart(const Tri& triangle) const;

private:
  int Side(int plane, Id w) const;

  const std::vector<Vec3>& P;
  Tet T;
  int Inner[4]; // the side of face plane i (opposite corner i) the tet is on; 0: a flat tet
  bool Flat = false;
  Cache* Kept;
};
namespace detail
{
// Orient3D for the points the filter cannot decide; x holds the rounded differences from d.
int Orient3DBeyondFilter(
  const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const double (&x)[3][3]);
}

inline int Orient3D(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  // Shewchuk's static filter first: the determinant in doubles is exact in sign whenever it
  // exceeds (7 + 56 eps) eps times its permanent, which is nearly always. The recovery's search
  // alone asks this 88 million times on the shared land-xl (counted at the eighteenth stop), so
  // the filter is inline and the rest is not.
  // The bound assumes each product and sum rounded on its own: whatever includes this is built
  // with -ffp-contract=off (MyoMeshCore's compile options carry it).
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  // Shewchuk's orient3d(a, b, c, d) is det(a-d, b-d, c-d), the negative of ours.
  const double det =
    adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
    (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
    (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  constexpr double epsilon = 0.5 * std::numeric_limits<double>::epsilon();
  constexpr double bound = (7.0 + 56.0 * epsilon) * epsilon;
  // Shewchuk's bound assumes no underflow. A product that underflows is off by up to 2^-1075
  // absolutely, not relatively (a review found exactly coplanar points near 2^-374 called
  // negative), and after the multiplication by a z difference by up to 2^-1075 |z|: the nine
  // such errors are below 2^-1071 (1 + max |z|), which the second term covers (with the sum of
  // the |z|, which the permanent has computed, for their maximum: std::fmax cost 8 % of the
  // shared land-xl). It is kept a normal number (a subnormal product costs a microcode assist: a
  // third more time there) and changes nothing at ordinary scales (2^-1000 against products
  // near 1); overflow needs no term, since inf and NaN fail both tests below.
  const double zSum = std::fabs(adz) + std::fabs(bdz) + std::fabs(cdz);
  const double error = bound * permanent + 0x1p-1000 * (1.0 + zSum);
  if (det > error)
  {
    return -1;
  }
  if (-det > error)
  {
    return 1;
  }
  const double x[3][3] = { { adx, ady, adz }, { bdx, bdy, bdz }, { cdx, cdy, cdz } };
  return detail::Orient3DBeyondFilter(a, b, c, d, x);
}
}
}

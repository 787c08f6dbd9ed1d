#include "Predicates.h"

#include <algorithm>
#include <array>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <cmath>
#include <limits>

namespace myomesh
{
namespace exact
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_3;

inline P ToCGAL(const Vec3& v)
{
  return P(v[0], v[1], v[2]);
}

inline int Sign(CGAL::Orientation o)
{
  return o == CGAL::POSITIVE ? 1 : (o == CGAL::NEGATIVE ? -1 : 0);
}

// Error-free transformations of doubles (Knuth's sum, Dekker's product): the result plus the
// error is the exact value. They hold under IEEE round-to-nearest-even without overflow or
// underflow, and only without fused multiply-adds, which is why the core is compiled with
// -ffp-contract=off.
inline void TwoSum(double a, double b, double& sum, double& error)
{
  sum = a + b;
  const double bPart = sum - a;
  const double aPart = sum - bPart;
  error = (a - aPart) + (b - bPart);
}

inline void Split(double a, double& high, double& low)
{
  const double c = 134217729.0 * a; // 2^27 + 1: high keeps the upper 26 bits of the significand
  high = c - (c - a);
  low = a - high;
}

inline void TwoProduct(double a, double b, double& product, double& error)
{
  product = a * b;
  double aHigh, aLow, bHigh, bLow;
  Split(a, aHigh, aLow);
  Split(b, bHigh, bLow);
  error = aLow * bLow - (((product - aHigh * bHigh) - aLow * bHigh) - aHigh * bLow);
}

inline bool DifferenceIsExact(double a, double b, double difference)
{
  const double bPart = a - difference;
  const double aPart = difference + bPart;
  return (a - aPart) + (bPart - b) == 0.0;
}

// Differences whose triple products, and the errors of those, neither overflow nor underflow.
inline bool InSafeRange(double x)
{
  constexpr double lo = 0x1p-250, hi = 0x1p250;
  const double m = std::fabs(x);
  return m == 0.0 || (m >= lo && m <= hi);
}

// Expansions (Shewchuk 1997): a value as a sum of doubles by increasing magnitude, no two
// overlapping in their bits (zeros dropped by Scale and Add, kept by Grow). The largest nonzero
// component has the value's sign.

// e plus b in n + 1 components; e may hold zeros, and so may the result.
void Grow(const double* e, int n, double b, double* h)
{
  double q = b;
  for (int i = 0; i < n; ++i)
  {
    TwoSum(q, e[i], q, h[i]);
  }
  h[n] = q;
}

// e times b; e may hold zeros, the result does not (but is {0} for zero).
int Scale(const double* e, int n, double b, double* h)
{
  int k = 0;
  double q, error;
  TwoProduct(e[0], b, q, error);
  if (error != 0.0)
  {
    h[k++] = error;
  }
  for (int i = 1; i < n; ++i)
  {
    double high, low, sum;
    TwoProduct(e[i], b, high, low);
    TwoSum(q, low, sum, error);
    if (error != 0.0)
    {
      h[k++] = error;
    }
    TwoSum(high, sum, q, error);
    if (error != 0.0)
    {
      h[k++] = error;
    }
  }
  if (q != 0.0 || k == 0)
  {
    h[k++] = q;
  }
  return k;
}

// e plus f: their components merged by magnitude, then carried from the smallest up. Both must
// be strongly nonoverlapping (Shewchuk's fast expansion sum), as Scale's and Add's results are.
int Add(const double* e, int ne, const double* f, int nf, double* h)
{
  int i = 0, j = 0, k = 0;
  auto next = [&]() {
    return (j == nf || (i < ne && std::fabs(e[i]) < std::fabs(f[j]))) ? e[i++] : f[j++];
  };
  double q = next();
  while (i < ne || j < nf)
  {
    double error;
    TwoSum(q, next(), q, error);
    if (error != 0.0)
    {
      h[k++] = error;
    }
  }
  if (q != 0.0 || k == 0)
  {
    h[k++] = q;
  }
  return k;
}

// The exact sign of det(x) for doubles in the safe range.
int ExactDeterminantSign(const double (&x)[3][3])
{
  // Expanding by the last column, each 2x2 minor is a difference of two exact products.
  double terms[3][8];
  int lengths[3];
  for (int i = 0; i < 3; ++i)
  {
    const double* u = x[(i + 1) % 3];
    const double* v = x[(i + 2) % 3];
    double p, pError, q, qError;
    TwoProduct(u[0], v[1], p, pError);
    TwoProduct(v[0], u[1], q, qError);
    const double product[2] = { pError, p };
    double three[3], minor[4];
    Grow(product, 2, -qError, three);
    Grow(three, 3, -q, minor);
    lengths[i] = Scale(minor, 4, x[i][2], terms[i]);
  }
  double partial[16], total[24];
  const int np = Add(terms[0], lengths[0], terms[1], lengths[1], partial);
  const int nt = Add(partial, np, terms[2], lengths[2], total);
  const double largest = total[nt - 1];
  return largest > 0.0 ? 1 : (largest < 0.0 ? -1 : 0);
}
}

namespace detail
{
int Orient3DBeyondFilter(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
  const double (&x)[3][3])
{
  // Nearly coplanar points (neighbours on a smooth, finely tessellated wall) fail the filter by
  // the million (1.36 million on the shared land-xl, 93 % of them with exact differences). With
  // exact differences the determinant of the differences, summed without rounding, is the
  // answer; only the rest go to CGAL's exact number type, which allocates.
  const Vec3* rows[3] = { &a, &b, &c };
  bool exactDifferences = true;
  for (int i = 0; i < 3 && exactDifferences; ++i)
  {
    for (int k = 0; k < 3 && exactDifferences; ++k)
    {
      exactDifferences = DifferenceIsExact((*rows[i])[k], d[k], x[i][k]) && InSafeRange(x[i][k]);
    }
  }
  if (exactDifferences)
  {
    return -ExactDeterminantSign(x);
  }
  // CGAL's orientation(p,q,r,s) is the sign of det(q-p, r-p, s-p).
  return Sign(CGAL::orientation(ToCGAL(a), ToCGAL(b), ToCGAL(c), ToCGAL(d)));
}
}

bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return CGAL::collinear(ToCGAL(a), ToCGAL(b), ToCGAL(c));
}

int Orient2D(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c)
{
  return Sign(CGAL::orientation(K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), K::Point_2(c[0], c[1])));
}

int CoplanarOrientation(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  return Sign(CGAL::coplanar_orientation(ToCGAL(a), ToCGAL(b), ToCGAL(c), ToCGAL(d)));
}

namespace
{
// Boxes apart on an axis: the sets cannot meet. Comparing doubles is exact, so this only saves
// the predicate where its answer is no anyway (closed sets: boxes that touch go on).
template <std::size_t N, std::size_t M>
bool BoxesApart(const std::array<const Vec3*, N>& x, const std::array<const Vec3*, M>& y)
{
  for (int k = 0; k < 3; ++k)
  {
    double xLo = (*x[0])[k], xHi = xLo, yLo = (*y[0])[k], yHi = yLo;
    for (const Vec3* p : x)
    {
      xLo = std::min(xLo, (*p)[k]);
      xHi = std::max(xHi, (*p)[k]);
    }
    for (const Vec3* p : y)
    {
      yLo = std::min(yLo, (*p)[k]);
      yHi = std::max(yHi, (*p)[k]);
    }
    if (xHi < yLo || yHi < xLo)
    {
      return true;
    }
  }
  return false;
}
}

bool SegmentTriangleIntersect(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  if (BoxesApart(std::array<const Vec3*, 2>{ &p, &q }, std::array<const Vec3*, 3>{ &a, &b, &c }))
  {
    return false;
  }
  return CGAL::do_intersect(
    K::Segment_3(ToCGAL(p), ToCGAL(q)), K::Triangle_3(ToCGAL(a), ToCGAL(b), ToCGAL(c)));
}

namespace
{
bool TrianglesIntersectCGAL(
  const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, const Vec3& q, const Vec3& r)
{
  return CGAL::do_intersect(K::Triangle_3(ToCGAL(a), ToCGAL(b), ToCGAL(c)),
    K::Triangle_3(ToCGAL(p), ToCGAL(q), ToCGAL(r)));
}
}

bool TrianglesIntersect(
  const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, const Vec3& q, const Vec3& r)
{
  if (BoxesApart(std::array<const Vec3*, 3>{ &a, &b, &c }, std::array<const Vec3*, 3>{ &p, &q, &r }))
  {
    return false;
  }
  return TrianglesIntersectCGAL(a, b, c, p, q, r);
}

bool TrianglesConflict(const std::vector<Vec3>& points, const Tri& t, const Tri& u)
{
  // Find the vertices the two triangles share by id.
  int shared = 0;
  int tShared[3] = { 0, 0, 0 };
  int uShared[3] = { 0, 0, 0 };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (t[i] == u[j])
      {
        tShared[i] = 1;
        uShared[j] = 1;
        ++shared;
      }
    }
  }
  const auto& X = points;
  if (shared == 3)
  {
    return false;
  }
  // One triangle's vertices that are not shared strictly on one side of the other's plane: the
  // triangles meet at most in the shared vertex (or not at all), which is no conflict. Exact
  // (the plane of a degenerate triangle gives 0 for every point, so the test does not apply),
  // and most pairs of faces near each other end here, before CGAL's intersection tests.
  auto apart = [&X](const Tri& plane, const Tri& other, const int* otherShared) {
    int side = 0;
    for (int i = 0; i < 3; ++i)
    {
      if (otherShared[i])
      {
        continue;
      }
      const int o = Orient3D(X[plane[0]], X[plane[1]], X[plane[2]], X[other[i]]);
      if (o == 0 || (side != 0 && o != side))
      {
        return false;
      }
      side = o;
    }
    return true;
  };
  if (shared == 0 &&
    BoxesApart(std::array<const Vec3*, 3>{ &X[t[0]], &X[t[1]], &X[t[2]] },
      std::array<const Vec3*, 3>{ &X[u[0]], &X[u[1]], &X[u[2]] }))
  {
    return false; // cheaper still, for triangles far apart
  }
  if (shared != 2 && (apart(u, t, tShared) || apart(t, u, uShared)))
  {
    return false;
  }
  if (shared == 0)
  {
    return TrianglesIntersectCGAL(X[t[0]], X[t[1]], X[t[2]], X[u[0]], X[u[1]], X[u[2]]); // boxes tested
  }
  if (shared == 2)
  {
    // Sharing an edge, the triangles overlap only when coplanar with the third vertices on the
    // same side of the edge (otherwise their intersection is the edge itself).
    int e[2], k = 0, tThird = 0, uThird = 0;
    for (int i = 0; i < 3; ++i)
    {
      if (tShared[i])
      {
        e[k++] = i;
      }
      else
      {
        tThird = i;
      }
      if (!uShared[i])
      {
        uThird = i;
      }
    }
    const Vec3& a = X[t[e[0]]];
    const Vec3& b = X[t[e[1]]];
    const Vec3& p = X[t[tThird]];
    const Vec3& q = X[u[uThird]];
    if (Orient3D(a, b, p, q) != 0)
    {
      return false;
    }
    return CoplanarOrientation(a, b, p, q) >= 0;
  }
  // One shared vertex s: the triangles meet beyond s exactly when the edge opposite s in one
  // meets the other triangle (see the argument in the mesher's design notes).
  int ts = 0, us = 0;
  for (int i = 0; i < 3; ++i)
  {
    if (tShared[i])
    {
      ts = i;
    }
    if (uShared[i])
    {
      us = i;
    }
  }
  const Vec3& t1 = X[t[(ts + 1) % 3]];
  const Vec3& t2 = X[t[(ts + 2) % 3]];
  const Vec3& u1 = X[u[(us + 1) % 3]];
  const Vec3& u2 = X[u[(us + 2) % 3]];
  const Vec3& s = X[t[ts]];
  return SegmentTriangleIntersect(t1, t2, s, u1, u2) || SegmentTriangleIntersect(u1, u2, s, t1, t2);
}

bool StrictlyInsideTet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& p)
{
  return Orient3D(a, b, c, p) > 0 && Orient3D(a, d, b, p) > 0 && Orient3D(b, d, c, p) > 0 &&
    Orient3D(a, c, d, p) > 0;
}

namespace
{
// The corners of face plane i of a tet: the three others, in any fixed order.
constexpr int PlaneCorners[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
}

TetSeparation::TetSeparation(const std::vector<Vec3>& points, const Tet& tet, Cache* cache)
  : P(points)
  , T(tet)
  , Kept(cache)
{
  for (int i = 0; i < 4; ++i)
  {
    const int* c = PlaneCorners[i];
    this->Inner[i] = Orient3D(P[T[c[0]]], P[T[c[1]]], P[T[c[2]]], P[T[i]]);
    this->Flat = this->Flat || this->Inner[i] == 0;
  }
  if (cache)
  {
    cache->Stamp.Start(points.size());
    cache->Signs.resize(points.size());
  }
}

int TetSeparation::Side(int plane, Id w) const
{
  const int* c = PlaneCorners[plane];
  if (!this->Kept)
  {
    return Orient3D(P[T[c[0]]], P[T[c[1]]], P[T[c[2]]], P[w]);
  }
  const std::size_t k = static_cast<std::size_t>(w);
  std::array<signed char, 4>& signs = this->Kept->Signs[k];
  if (!this->Kept->Stamp.Has(k))
  {
    this->Kept->Stamp.Add(k);
    signs = { 2, 2, 2, 2 };
  }
  if (signs[plane] == 2)
  {
    signs[plane] = static_cast<signed char>(Orient3D(P[T[c[0]]], P[T[c[1]]], P[T[c[2]]], P[w]));
  }
  return signs[plane];
}

bool TetSeparation::Apart(const Tri& triangle) const
{
  if (this->Flat)
  {
    return false; // its planes separate nothing for sure
  }
  static constexpr int opposite[4] = { 0, 1, 2, 3 }; // plane i is the face opposite corner i
  return TriangleApartFromTet(this->T, triangle, opposite,
    [this](int plane, Id w) { return this->Side(plane, w) == -this->Inner[plane]; });
}
}
}

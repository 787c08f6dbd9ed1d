// Exact geometric predicates (CGAL's filtered kernel behind a plain interface).
// Every topological decision of the mesher goes through these; nothing here rounds.
#pragma once

#include "Types.h"

namespace myomesh
{
namespace exact
{
// Sign of det(b-a, c-a, d-a): +1 when d is on the side of triangle (a,b,c) its right-hand normal points to.
// A VTK_TETRA (a,b,c,d) is positively oriented when Orient3D(a,b,c,d) > 0.
int Orient3D(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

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
}
}

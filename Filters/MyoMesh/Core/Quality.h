// Element quality measures, in floating point (they are reported, not decided on).
#pragma once

#include "Types.h"

namespace myomesh
{
// 3 * inradius / circumradius: 1 for the regular tetrahedron, 0 for a flat one. Sign-free.
double RadiusRatio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Smallest of the six dihedral angles, in degrees.
double MinDihedralAngle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// A tet's quality by one of the measures above (larger is better), for the steps that can
// optimise either.
using TetMeasure = double (*)(const Vec3&, const Vec3&, const Vec3&, const Vec3&);

// Distance of d from the plane of (a,b,c).
double DistanceToPlane(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Squared distance from p to the triangle (a,b,c) (CGAL's, in floating point).
double SquaredDistanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

double SignedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
}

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

// Below this radius ratio a tet is flat to rounding: its shape is noise in the last bits of its
// coordinates. The mesher refuses a mesh with one it could not mend (AdvancingFront.cxx), and the
// input checks refuse what would force one (SurfaceCleaning.cxx, SurfaceIntersection.h). The flat
// tets the sliver pass could not mend (1e-18 to 1e-32, four points in one plane up to an ulp) had
// volumes in doubles of either sign or 0 depending on how the volume is written; at 1e-12 a
// sliver's is still some 1e4 roundings from 0. No mesh of the 101 default runs measured when it
// was set has one (their worst: 1.1e-7).
constexpr double RoundingFlatRadiusRatio = 1e-12;

// An upper bound on the radius ratio of every tet with (a,b,c) as a face, wherever its fourth
// point: 3 rho_in / rho_c of the triangle. The tet's inradius 3V/S is below the triangle's
// (V = B h / 3 and S > B + h P / 2, B the triangle's area, P its perimeter, h the height), and
// its circumsphere cuts the triangle's plane in the triangle's circumcircle. 1.5 for the
// equilateral triangle, 0 for a collinear one.
double FaceRadiusRatioBound(const Vec3& a, const Vec3& b, const Vec3& c);

// Distance of d from the plane of (a,b,c).
double DistanceToPlane(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Squared distance from p to the triangle (a,b,c) (CGAL's, in floating point).
double SquaredDistanceToTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

double SignedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
}

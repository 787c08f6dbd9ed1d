// Idealised left-ventricle surfaces (the built-in phantom), no VTK.
#pragma once

#include "Types.h"

namespace myomesh
{
// Land et al. 2015 truncated prolate ellipsoid:
//   x = rs sin(u) cos(v), y = rs sin(u) sin(v), z = rl cos(u), u in [-pi, -acos(zBase / rl)], v in [-pi, pi)
// Open at the flat base z = zBase; the apex at (0, 0, -rl). Normals point out of the ellipsoid.
// One apex point and longitudinalResolution rings of circumferentialResolution points, spaced
// equally in arc length along the meridian; the last ring lies exactly on z = zBase (the single
// boundary loop). Alternate rings are turned by half a step. nv * (2 nu - 1) triangles.
// Throws std::invalid_argument for non-positive radii, |zBase| >= rl or too small resolutions.
struct TruncatedEllipsoidParameters
{
  double shortRadius = 7.0;  // rs (mm)
  double longRadius = 17.0;  // rl (mm)
  double baseHeight = 5.0;   // zBase (mm)
  int circumferentialResolution = 32; // points per ring
  int longitudinalResolution = 16;    // rings from apex to base
};
TriangleSurface MakeTruncatedEllipsoid(const TruncatedEllipsoidParameters& parameters);

// Closed ellipsoid (the paper's quadrics), UV-sphere style, centred at the origin: the two poles on
// the z axis and phiResolution - 2 rings of thetaResolution points (phiResolution latitude lines
// pole to pole, as vtkSphereSource), 2 theta (phi - 2) triangles, normals outwards. Alternate rings
// are turned by half a step. Throws std::invalid_argument for bad radii or resolutions.
struct EllipsoidParameters
{
  Vec3 radii = { 15.0, 15.0, 30.0 };
  int thetaResolution = 16; // around the long (z) axis
  int phiResolution = 9;    // latitude lines pole to pole, poles included (>= 3)
};
TriangleSurface MakeEllipsoid(const EllipsoidParameters& parameters);
}

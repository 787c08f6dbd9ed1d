// The kernel of a polyhedron given by its faces: the points that see every face from its inner
// side, where one new point coned to all faces fills the polyhedron without overlap.
#pragma once

#include "Types.h"

#include <vector>

namespace myomesh
{
// The Chebyshev centre of the kernel (the point farthest from the nearest face plane), found by
// a small LP solved exactly, in a frame centred and scaled on the faces' vertices. Each face
// (a, b, c) has the polyhedron on its positive side: Orient3D(a, b, c, inside) > 0. False when
// the kernel is empty, or thinner than `minimumDepth` times the polyhedron's half extent, or the
// rounded centre does not pass the exact test against every face.
bool KernelCentre(const std::vector<Vec3>& points, const std::vector<Tri>& faces, Vec3& centre,
  double minimumDepth = 1e-3);

// An upper bound, found in doubles, on the depth t* = max { t : n_i . x - t >= b_i, t <= 1 } over
// x (unit normals n_i), good to the rounding of a small simplex times |(x*, t*)|; infinity where
// that simplex does not finish. KernelCentre skips its exact LP where the bound is below half the
// depth it asks for.
double DualDepthBound(const std::vector<Vec3>& normals, const std::vector<double>& offsets);
}

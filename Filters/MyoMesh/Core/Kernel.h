// The kernel of a polyhedron given by its faces: the points that see every face from its inner
// side, where one new point coned to all faces fills the polyhedron without overlap.
#pragma once

#include "Types.h"

#include <vector>

namespace myomesh
{
// A point deep in the kernel: the Chebyshev centre (the point farthest from the nearest face
// plane), found by a small LP in a frame centred and scaled on the faces' vertices, then moved
// towards the vertices' centroid while it keeps 90 % of that depth. The LP is solved in doubles
// where that answer passes the exact test, else exactly; a bound in doubles skips both where the
// kernel is surely too thin. Each face
// (a, b, c) has the polyhedron on its positive side: Orient3D(a, b, c, inside) > 0. False when
// the kernel is empty, or thinner than `minimumDepth` times the polyhedron's half extent, or the
// rounded centre does not pass the exact test against every face.
bool KernelCentre(const std::vector<Vec3>& points, const std::vector<Tri>& faces, Vec3& centre,
  double minimumDepth = 1e-3);

// The worst radius ratio of the cone from `apex` over `faces` (facing in), -1 when one of its
// tets would not be strictly positive (exact). Faces with vertex `skip` are left out: the cone
// from one of the polyhedron's own vertices, where those would be flat.
double ConeQuality(
  const std::vector<Vec3>& points, const std::vector<Tri>& faces, const Vec3& apex, Id skip = -1);

// An upper bound, found in doubles, on the depth t* = max { t : n_i . x - t >= b_i, t <= 1 } over
// x (unit normals n_i), good to the rounding of a small simplex times |(x*, t*)| (so a bound
// where |x*| <= 1, as for a kernel point of a closed polyhedron in KernelCentre's frame, and
// t* >= 0); infinity where that simplex does not finish. KernelCentre skips its exact LP where
// the bound is below the depth it asks for. With `primal`, also the simplex's (x, t) there,
// (x[0], x[1], x[2], t): an optimum up to that rounding where the program is well posed; on
// degenerate ones x can be much shallower than t, so a caller measures x's depth itself.
double DualDepthBound(
  const std::vector<Vec3>& normals, const std::vector<double>& offsets, double* primal = nullptr);
}

// Which side of a closed, oriented triangle surface a point lies on, decided exactly by the
// parity of the crossings of an axis-parallel ray: used where the cells near missing shell faces
// do not tell inside from outside (BoundaryRecovery.cxx) and to certify the points outside
// (OutsidePoints.h).
#pragma once

#include "Types.h"

#include <memory>

namespace myomesh
{
class ShellParity
{
public:
  // `points[0, pointCount)` are the surface's points (the box every ray leaves); `faces` may use
  // no other. Both are referenced, not copied.
  ShellParity(const std::vector<Vec3>& points, std::size_t pointCount, const std::vector<Tri>& faces);
  ~ShellParity();

  // The ray from p along `axis` (0-2) in direction `sign` (+1, -1), to beyond the points' box:
  // -1 when it crosses the faces an odd number of times (p inside), +1 even (outside), 0 when it
  // meets an edge or a vertex, or p lies in a face's plane where the ray meets the face's box.
  int RaySide(const Vec3& p, int axis, int sign) const;
  // RaySide along +x, then the other five directions until one decides; 0 when none does.
  int Side(const Vec3& p) const;

private:
  struct Grid;
  const std::vector<Vec3>& Points;
  const std::vector<Tri>& Faces;
  Vec3 Low, High;
  // Faces by the cell of their y-z box, built at the first +x ray: most callers ask many points.
  // (So the first RaySide along +x is not safe to run from two threads at once.)
  mutable std::unique_ptr<Grid> XRays;
};
}

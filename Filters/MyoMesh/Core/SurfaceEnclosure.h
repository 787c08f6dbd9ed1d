// What a (possibly open) surface encloses: its signed volume and an exact inside/outside test.
// An open surface with one boundary loop is closed for this by a fan from the loop to the loop's
// centroid (a conceptual cap: it is never part of the output).
#pragma once

#include "Types.h"

#include <memory>

namespace myomesh
{
struct EnclosedVolume
{
  double volume = 0.0;    // signed: > 0 when the triangles face outwards
  double magnitude = 0.0; // sum of the absolute tetrahedron volumes, the scale of rounding errors
};

// Sum of det(a - o, b - o, c - o) / 6 with o a point of the surface (accurate far from the origin),
// over the triangles and, when `boundaryLoop` is not empty, the cap that closes it.
EnclosedVolume SignedVolume(const std::vector<Vec3>& points, const std::vector<Tri>& triangles,
  const std::vector<Id>& boundaryLoop);

// The centroid of a loop's points (the apex of its cap).
Vec3 LoopCentroid(const std::vector<Vec3>& points, const std::vector<Id>& loop);

// Exact point location against a closed (or capped) surface, by CGAL's ray shooting.
class EnclosureTest
{
public:
  // The triangles must be consistently oriented and, with the cap, closed.
  EnclosureTest(const std::vector<Vec3>& points, const std::vector<Tri>& triangles,
    const std::vector<Id>& boundaryLoop);
  ~EnclosureTest();
  EnclosureTest(const EnclosureTest&) = delete;
  EnclosureTest& operator=(const EnclosureTest&) = delete;

  // +1 inside, -1 outside, 0 on the surface (or its cap).
  int Side(const Vec3& p) const;

private:
  struct Internals;
  std::unique_ptr<Internals> Internal;
};
}

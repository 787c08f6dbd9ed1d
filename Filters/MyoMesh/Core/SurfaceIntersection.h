// Exact searches for intersecting triangles. Candidate pairs come from bounding-box intersection
// (CGAL's box_intersection_d, O(n log n + candidates)); every decision is an exact predicate.
#pragma once

#include "Types.h"

#include <array>

namespace myomesh
{
// Two triangles found to intersect, and a point of (approximately) their intersection for messages.
struct TriangleContact
{
  Id first = -1;
  Id second = -1;
  Vec3 near = { 0.0, 0.0, 0.0 };
};

// Two triangles of one surface that meet in more than the vertices and edge they share by id.
bool FindSelfIntersection(
  const std::vector<Vec3>& points, const std::vector<Tri>& triangles, TriangleContact& contact);

// A triangle of `subset` (ids into `triangles`) that meets another of `triangles` beyond shared ids;
// contact.first is the subset's triangle.
bool FindSubsetIntersection(const std::vector<Vec3>& points, const std::vector<Tri>& triangles,
  const std::vector<Id>& subset, TriangleContact& contact);

// A triangle of surface A and one of surface B (separate point arrays) that touch or cross;
// contact.first is A's triangle, contact.second B's.
bool FindIntersection(const std::vector<Vec3>& pointsA, const std::vector<Tri>& trianglesA,
  const std::vector<Vec3>& pointsB, const std::vector<Tri>& trianglesB, TriangleContact& contact);

// Two disjoint surfaces closer than rounding: where a triangle of A and one of B are nearer to
// each other than their reach: `gap` times the longer of their longest edges, or 64 roundings of
// their largest coordinate, whichever is larger (far from the origin a point placed on a
// triangle lands about a rounding of its coordinates off it). `aPoint` / `bPoint` is the
// point (an id into its surface's points) and `aEdge` / `bEdge` the edge (two ids) that are that
// close; the nearest pair is reported, ties broken by triangle ids, so the answer does not
// depend on the search's order. Distances in floating point: only for pairs far below any real wall.
struct NearContact
{
  Id first = -1;  // A's triangle
  Id second = -1; // B's triangle
  double distance = 0.0;
  double size = 0.0;  // the longer of the two triangles' longest edges
  double reach = 0.0; // the distance under which they are near (see above)
  Id aPoint = -1, bPoint = -1;
  std::array<Id, 2> aEdge = { -1, -1 }, bEdge = { -1, -1 };
};
bool FindNearContact(const std::vector<Vec3>& pointsA, const std::vector<Tri>& trianglesA,
  const std::vector<Vec3>& pointsB, const std::vector<Tri>& trianglesB, double gap,
  NearContact& contact);
}

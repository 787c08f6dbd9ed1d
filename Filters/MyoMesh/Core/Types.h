// Plain data shared by the meshing core and its adapters. No VTK, no CGAL.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace myomesh
{
using Vec3 = std::array<double, 3>;
using Id = std::int64_t;
using Tri = std::array<Id, 3>;
using Tet = std::array<Id, 4>;
// The tets across the faces of a tet (across the face opposite vertex i; -1 on the boundary).
using TetNeighbours = std::array<Id, 4>;

// An undirected edge as one hashable number (point ids below 2^32).
using EdgeKey = std::uint64_t;
inline EdgeKey MakeEdgeKey(Id a, Id b)
{
  const auto lo = static_cast<std::uint64_t>(a < b ? a : b);
  const auto hi = static_cast<std::uint64_t>(a < b ? b : a);
  return (lo << 32) | hi;
}

// Every directed edge of the triangles once, and its reverse once: they close a surface,
// consistently oriented.
bool ClosedSurface(const std::vector<Tri>& triangles);

// The axis-aligned box of the points with the given ids (a Tri, a Tet, ...).
template <typename Ids>
void BoundingBox(const std::vector<Vec3>& points, const Ids& ids, Vec3& lo, Vec3& hi)
{
  lo = hi = points[ids[0]];
  for (Id v : ids)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = points[v][k] < lo[k] ? points[v][k] : lo[k];
      hi[k] = points[v][k] > hi[k] ? points[v][k] : hi[k];
    }
  }
}

// A triangle surface as it arrives from the user: possibly soup, any orientation.
struct TriangleSurface
{
  std::vector<Vec3> points;
  std::vector<Tri> triangles;
};

// What a point of the output mesh lies on (the SurfaceLabel point array).
enum class PointLabel : std::uint8_t
{
  Interior = 0, // a Steiner point
  Endocardium = 1,
  Epicardium = 2,
  BaseRing = 3 // a vertex of a base loop (on a wall and on the base ring)
};

// Which part of the myocardium boundary a boundary face belongs to.
enum class FaceLabel : std::uint8_t
{
  Endocardium = 1,
  Epicardium = 2,
  BaseRing = 3
};

// How a tetrahedron was made (the Origin cell array).
enum class TetOrigin : std::uint8_t
{
  Front = 0,          // main advancing front, skirt candidates
  AuxiliaryFront = 1, // retry of an auxiliary-front face with a wider candidate search
  Cavity = 2,         // closing a cavity from its own vertices
  Flip = 3,           // closing a cavity after flipping/re-meshing neighbouring tets
  Steiner = 4,        // cone from a Steiner point in the cavity's kernel
  Refined = 5,        // made by a later subdivision step
  Delaunay = 6,       // a large cavity filled from the Delaunay tetrahedralization of its vertices
  Improved = 7,       // made by a quality-improving flip after meshing
  Sliver = 8,         // cone from an interior point that replaced a sliver after meshing
  Quality = 9         // cone from an interior point of the quality refinement (targetDihedralAngle)
};

const char* ToString(TetOrigin origin);
}

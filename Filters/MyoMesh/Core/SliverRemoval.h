// Removing the flat tetrahedra the flips cannot: one new interior point per sliver.
//
// Where the surfaces put four points in one plane up to rounding (the shared land-l: endo- and
// epicardial rings at the same angles), the Delaunay start and the cavities can only fill the
// gap with a tet of radius ratio 1e-18, and no flip removes it: every other tetrahedralization of
// its neighbourhood is as flat or inverted. A point off that plane is the way out.
#pragma once

#include "Types.h"

namespace myomesh
{
struct SliverRemovalStats
{
  Id slivers = 0;     // tets below the threshold before
  Id removed = 0;     // of those, replaced (each adds one point)
  double minimumRadiusRatioBefore = 1.0;
  double minimumRadiusRatioAfter = 1.0;
};

constexpr int SliverLayers = 3;

// Worst first, each tet with a radius ratio below `threshold` is taken out with its neighbours
// across interior faces (then one more layer, up to `maximumLayers`), and the cavity is filled by
// a cone from the centre of its kernel (KernelCentre) when that raises the cavity's smallest
// radius ratio; where every such kernel is empty, from a point just off the sliver's plane with
// the smallest cavity it sees whole. Faces on the boundary stay faces of the cone, so the
// surfaces keep every triangle; a cavity that would swallow a vertex is not used. The new points are appended to
// `points`, the new tets get origin TetOrigin::Sliver. Every decision is exact.
// `adjacency` as for ImproveByFlips (Improvement.h).
SliverRemovalStats RemoveSlivers(std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, double threshold, int maximumLayers = SliverLayers,
  std::vector<TetNeighbours>* adjacency = nullptr);
}

// Interior point insertion for MesherOptions::maximumEdgeLength: interior edges longer than the
// target are bisected, longest first, until none is left. Boundary faces and their edges are
// never touched, so both surfaces and the base ring keep their triangles; the new points are
// interior points for the smoothing that follows.
#pragma once

#include "Types.h"

#include <vector>

namespace myomesh
{
struct EdgeSplittingStats
{
  Id splitEdges = 0;       // one new point each
  Id skippedEdges = 0;     // passed over: not near the longest of its tets, or a child too poor
  bool stoppedBySize = false;
};

// An edge is interior when no face of `boundaryFaces` contains it. Bisecting it splits every tet
// around it in two through the midpoint (the children get TetOrigin::Refined), which keeps the
// mesh conforming; a split is done only when every child is positively oriented (exact test)
// and no child is worse than min(its parents, max(the worst tet before, radius ratio 0.2)).
// Stops, and says so, before the mesh would pass maximumNumberOfTets.
EdgeSplittingStats SplitLongInteriorEdges(std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, const std::vector<Tri>& boundaryFaces, double maximumEdgeLength,
  std::size_t maximumNumberOfTets);
}

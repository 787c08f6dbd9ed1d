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
  Id splitEdges = 0;  // one new point each
  Id notLongest = 0;  // times an edge was passed over for a longer edge of a tet around it
  Id refused = 0;     // times a split was refused: a child not positive, or too poor
  std::size_t estimatedTets = 0; // what the target would make, estimated from the volume
  bool stoppedBySize = false;    // refused up front (estimate) or stopped at the bound
};

// An edge is interior when no face of `boundaryFaces` contains it. Bisecting it splits every tet
// around it in two through the midpoint (the children get TetOrigin::Refined), which keeps the
// mesh conforming; a split is done only when every child is positively oriented (exact test)
// and no child is worse than min(its parents, max(the worst tet before, radius ratio 0.2)).
// Does nothing, and says so, when the estimate passes maximumNumberOfTets; stops, and says so,
// before the mesh would pass it.
EdgeSplittingStats SplitLongInteriorEdges(std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, const std::vector<Tri>& boundaryFaces, double maximumEdgeLength,
  std::size_t maximumNumberOfTets);
}

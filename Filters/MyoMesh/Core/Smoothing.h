// Moving the interior points (Steiner points of the front and of the cavities) to raise the worst
// tetrahedron around each. Input points never move: both surfaces keep their geometry.
#pragma once

#include "Types.h"

#include <limits>

namespace myomesh
{
struct SmoothingStats
{
  Id moved = 0;  // accepted moves, over all passes
  Id passes = 0;
};

// Points with id >= firstMovable may move. Each pass visits them in id order and tries, for each,
// a few positions: towards the mean of the other vertices of its tets, each counted once per tet
// (a Laplacian step, line-searched), and away from the face opposite it in its worst tet. A position is taken only when every tet of the point's
// star stays positively oriented (exact test) and the star's smallest radius ratio rises, so the
// mesh stays valid and its worst element never gets worse. Passes stop when one moves nothing.
// `measure` is the quality raised (the radius ratio unless told otherwise; larger is better).
using TetMeasure = double (*)(const Vec3&, const Vec3&, const Vec3&, const Vec3&);
// Points whose star's worst tet is at `onlyBelow` or better are not tried.
SmoothingStats SmoothInteriorPoints(std::vector<Vec3>& points, const std::vector<Tet>& tets,
  Id firstMovable, int maximumPasses = 4, TetMeasure measure = nullptr,
  double onlyBelow = std::numeric_limits<double>::infinity());
}

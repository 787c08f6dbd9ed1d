// Moving the interior points (Steiner points of the front and of the cavities) to raise the worst
// tetrahedron around each. Input points never move: both surfaces keep their geometry.
#pragma once

#include "Quality.h"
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
// (a Laplacian step, line-searched), and away from the face opposite it in its worst tet. A
// position is taken only when every tet of the point's star stays positively oriented (exact
// test) and the star's worst tet by `measure` gets better, so the mesh stays valid and its worst
// element never gets worse. Points whose star's worst tet is at `onlyBelow` or better are not
// tried. Passes stop when one moves nothing.
SmoothingStats SmoothInteriorPoints(std::vector<Vec3>& points, const std::vector<Tet>& tets,
  Id firstMovable, int maximumPasses = 4, TetMeasure measure = RadiusRatio,
  double onlyBelow = std::numeric_limits<double>::infinity());
}

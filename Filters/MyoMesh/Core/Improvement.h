// Mesh improvement by topological flips that never touch the boundary: the input surfaces keep
// every triangle, no point is added or moved.
#pragma once

#include "Types.h"

namespace myomesh
{
struct ImprovementStats
{
  Id flips23 = 0;
  Id flips32 = 0;     // edge removals included (a ring of n tets replaced by 2(n-2))
  Id edgeRemovals = 0; // of those, rings of four or more tets
  Id passes = 0;
  double minimumRadiusRatioBefore = 0.0;
  double minimumRadiusRatioAfter = 0.0;
};

// The flips' defaults: the tets they take in (radius ratio) and the passes over them.
constexpr double FlipThreshold = 0.3;
constexpr int FlipPasses = 8;

// Worst tetrahedra first (radius ratio below `threshold`), each tries the 2-3 flips of its four
// faces and the removal of its six edges (3-2 flip, 4-4 flip, rings up to 7 tets), and takes the
// one that raises the smallest radius ratio of the tets involved the most; repeated until a pass
// changes nothing or `maximumPasses`.
// Tets made by a flip get origin TetOrigin::Improved. Every decision uses exact orientation.
// `adjacency`, when given, is the face adjacency of `tets` on entry (empty: found here) and of
// the result on return, for the next step to take over.
ImprovementStats ImproveByFlips(const std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, double threshold = FlipThreshold, int maximumPasses = FlipPasses,
  std::vector<TetNeighbours>* adjacency = nullptr);

// The same by the smallest dihedral angle (degrees) instead of the radius ratio: the tets under
// `threshold` degrees, worst first, each takes the flip that raises the smallest dihedral angle
// of the tets involved the most, so the mesh's smallest angle never goes down. For the quality
// mode (MesherOptions::targetDihedralAngle), whose goal is stated in dihedral angles. The stats'
// radius-ratio fields hold angles here.
ImprovementStats ImproveDihedralsByFlips(const std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, double threshold, int maximumPasses = FlipPasses,
  std::vector<TetNeighbours>* adjacency = nullptr);
}

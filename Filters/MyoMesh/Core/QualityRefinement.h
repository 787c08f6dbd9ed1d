// Interior points where the worst tetrahedra are: the quality mode's Delaunay refinement, which
// never touches the two surfaces.
//
// After the flips, the worst tets of a mesh between two surfaces often span the wall (two
// endocardial and two epicardial points, no face on a surface: the benchmark's land-m) or lean on
// one surface. No flip fixes them, since every other tetrahedralization of their neighbourhood
// from the same points is as flat; a point in the middle of the tet, joined to a cavity around it,
// can. This is what TetGen -q and gmsh do (Delaunay refinement), restricted to the interior.
#pragma once

#include "Types.h"

namespace myomesh
{
struct QualityRefinementStats
{
  Id inserted = 0; // new interior points
  Id passes = 0;
  double minimumDihedralBefore = 0.0;
  double minimumDihedralAfter = 0.0;
};

// Each pass visits the tets with a dihedral angle below `targetAngle` (degrees), smallest first.
// For each, points are tried: its circumcentre, its centroid, and points off its largest face.
// A point's cavity is the tets around the bad one whose circumsphere holds it (Bowyer-Watson),
// grown by the tet behind every cavity face that does not see the point, never across a boundary
// face (a face of one tet only); the cavity is replaced by the cone from the point when the cone
// is positive (exact test), loses no vertex, and its smallest dihedral angle is larger than the
// cavity's or than the floor: half the target, but never below the mesh's worst tet before, so
// that never gets worse. Where the Bowyer-Watson cavity passes 256 tets, the smallest cavity the
// point sees is tried instead, and its cone must be better than both. Of the points that qualify,
// the one with the best cone is taken; a bad tet none qualifies for is tried again only once a new
// tet is next to it. New points are appended to `points`, new tets get TetOrigin::Quality. Passes stop when one inserts nothing, after `maximumPasses`, or at
// `maximumPoints` new points.
// `adjacency` as for ImproveByFlips (Improvement.h).
QualityRefinementStats RefineBadTets(std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, double targetAngle, std::size_t maximumPoints,
  int maximumPasses = 6, std::vector<TetNeighbours>* adjacency = nullptr);
}

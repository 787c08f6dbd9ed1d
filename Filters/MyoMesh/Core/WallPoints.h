// Interior points through a wall that is thicker than its triangles are wide, for the quality
// mode's Delaunay start.
//
// Between two surfaces whose triangles are 1 mm wide and 9 mm apart (the benchmark's ico-l), the
// tets of the surface points alone reach across the wall: needles and flat tets with two points
// on each surface, whose circumspheres are so large that no local point insertion repairs them
// (every Bowyer-Watson cavity passes hundreds of tets). TetGen -q and gmsh end with tens of
// thousands of interior points there. These points are laid out before the Delaunay start
// instead, so that the cells it makes between them are already of the triangles' size.
#pragma once

#include "ShellPreparation.h"
#include "Types.h"

#include <vector>

namespace myomesh
{
struct WallPointOptions
{
  // The lattice's cube edge, as a multiple of the median edge of the shell's triangles.
  double spacing = 1.8;
  // A point is kept only this far from every shell triangle, as a multiple of the triangle's
  // shortest edge: closer, it would cut the triangle's tets flat and the boundary recovery would
  // have to put the triangle back. The shortest edge, not the mean: the base ring's triangles are
  // needles across the wall (the benchmark's land-xl: 3 mm by 0.18 mm), and points kept a mean
  // edge away left a layer there that the refinement filled with poor tets.
  double clearance = 0.6;
  // A needle triangle (longest edge at least needleRatio times the shortest, no angle above
  // needleAngle degrees: the fans at the apex of a surface made of rings) gets a point
  // needleHeight times its short edge inside, over that edge: a tet on a needle has good dihedral
  // angles only with its apex there (a thin cone whose cross-section is that edge and the apex).
  // The phantom at resolution 64: 365 -> 131 tets under 10 degrees. Obtuse needles are left out:
  // with them the shared land-m went from 1 to 14 tets under 10 degrees, land-l from 548 to 680
  // (their needles' largest angles are 85-106 degrees). 0: none.
  double needleRatio = 3.0;
  double needleAngle = 90.0;
  double needleHeight = 0.87;
  // No points at all where there would be more than this (a wall far finer than its triangles is
  // not what the step is for).
  std::size_t maximumPoints = 4000000;
};

// The points of a body-centred cubic lattice (whose Delaunay cells are all congruent, with
// dihedral angles of 60 and 90 degrees) that lie inside the shell (exactly, ShellRows.h) and
// keep the clearance from every shell face, in lattice order, then the needle points (in face
// order) that do the same. Empty when the lattice would have more than maximumPoints. No mesh is
// needed: the quality mode meshes the shell once, with these points.
std::vector<Vec3> WallPoints(const Shell& shell, const WallPointOptions& options = {});
}

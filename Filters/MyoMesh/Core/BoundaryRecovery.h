// The Delaunay tetrahedralization of the shell's points with the shell edges it misses put back
// by edge removals (of the quad's other diagonal, else of an edge of the link of the edge's ends),
// by the quad's sliver put into a hole left outside the shell, by an interior point where
// none of those does, and by re-filling the cells around a whole patch of missing faces: the
// Delaunay start's cells.
#pragma once

#include "Types.h"

#include <array>
#include <functional>
#include <memory>

namespace myomesh
{
struct RecoveryStats
{
  Id missingEdges = 0;   // shell edges not in the Delaunay tetrahedralization
  Id recoveredEdges = 0; // of those, put back by an edge removal
  Id missingFaces = 0;   // shell faces not in the result
  Id recoveredPatches = 0; // connected patches of missing faces put back at once (the patch step)
  Id steinerPoints = 0;  // interior points made where no edge removal recovers an edge (a later
                         // recovery may replace all tets of one; NewPoints has those still used)
};

class RecoveredTriangulation
{
public:
  // `faces` are the shell's faces over `points`, oriented out of the domain. `abort` is polled
  // between recoveries. `axes` (0-47) is the symmetry of the cube applied to the coordinates
  // CGAL's tetrahedralization sees: axes % 6 picks their order (xyz, yzx, zxy, xzy, zyx, yxz),
  // the bits of axes / 6 flip the signs of the first, second and third coordinate in that order. It is exact, so the
  // geometry and every predicate are the same, but where points are cospherical CGAL breaks the
  // tie by their lexicographic order, which this changes. A different tetrahedralization misses
  // other shell edges, and one a recovery cannot finish from one start it may finish from
  // another.
  // `outsidePoints`: up to seven points outside the shell join the input (OutsidePoints.h) and
  // the result never keeps them; where the recovery then leaves a face missing, or fails, it is
  // done again without them.
  RecoveredTriangulation(const std::vector<Vec3>& points, const std::vector<Tri>& faces,
    const std::function<bool()>& abort = {}, int axes = 0, bool outsidePoints = true);
  ~RecoveredTriangulation();

  // False when there is no 3D triangulation (fewer than four points not in one plane, or
  // duplicates) or the run was aborted; nothing below is meaningful then.
  bool Valid() const;
  const RecoveryStats& Stats() const;
  // Whether the cells are those with the points outside (false: the plain input, asked for or
  // fallen back to).
  bool WithOutsidePoints() const;

  // Cells by id, positively oriented; some ids are not cells of the result (removed by a
  // recovery, or with a vertex of the enclosing box) and are never returned by CellsOf.
  Id CellSlots() const;
  // The vertices the recovery added have the ids that follow the shell's points (NewPoints); a
  // vertex of the enclosing box is -1 (such cells are not the result's).
  Tet Cell(Id cell) const;
  // The interior points the recovery added, in id order. A later recovery can replace every tet
  // of one, so some may be in no cell.
  std::vector<Vec3> NewPoints() const;
  // The cells with face f, in id order, -1 where there is none.
  std::array<Id, 2> CellsOf(const Tri& f);

  // When every shell face is a face of the triangulation and the faces split the cells cleanly
  // into inside and outside: the inside cells (in id order) and true. Otherwise false.
  bool Inside(std::vector<Tet>& tets, std::vector<TetNeighbours>& neighbours);
  // With faces still missing: the inside cells but those that meet a missing face, and true when
  // nothing reaches the outside through what is left (the gap left is around the missing faces,
  // with any hole a recovery left next to one: cells removed outside the shell can leave a hole
  // that reaches in where a face stayed missing).
  // `neighbours` gets their face adjacency among themselves (across the face opposite vertex i,
  // an index into `tets`, -1 where the cell beyond is not one of them).
  bool InsideAroundMissing(std::vector<Tet>& tets, std::vector<TetNeighbours>& neighbours);

private:
  class Impl;
  std::unique_ptr<Impl> P;
};
}

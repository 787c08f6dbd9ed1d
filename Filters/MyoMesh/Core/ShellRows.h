// Inside or outside a closed surface for many points on lines parallel to the x axis (a lattice's
// rows), exactly: the faces a row crosses are found once, and each point on it is then placed
// by the parity of the crossings beyond it.
//
// A row that passes exactly through an edge or a vertex of the surface is taken as if moved off
// it by an infinitesimal (y + e, z + e^2) (simulation of simplicity), so that it crosses exactly
// one of the faces that meet there: the answer is the one for a row in general position, for
// every point off the surface.
#pragma once

#include "Types.h"

#include <utility>
#include <vector>

namespace myomesh
{
class ShellRows
{
public:
  // `faces` a closed, consistently oriented surface on `points` (both kept by reference);
  // `cell` the size of the grid over (y, z) that finds the faces near a row.
  ShellRows(const std::vector<Vec3>& points, const std::vector<Tri>& faces, double cell);

  struct Row
  {
    double y = 0.0, z = 0.0;
    std::vector<Id> faces; // crossed, in face order
    std::vector<int> sides; // per face: the sign of its normal's x component
  };
  // The faces the row through (y, z) crosses.
  Row At(double y, double z) const;
  // +1 when p (on the row: p.y == row.y, p.z == row.z) is inside the surface, -1 outside, 0 on a
  // face the row crosses.
  int Side(const Row& row, const Vec3& p) const;
  // The same for any point.
  int Side(const Vec3& p) const { return this->Side(this->At(p[1], p[2]), p); }
  // Where along x the row may be inside: the crossings sorted by their rounded positions, paired
  // (0, 1), (2, 3), ..., each pair widened to its first face's low x and its second face's high
  // x. The division that places a crossing rounds badly on a face nearly along x; the face's own
  // x range does not, so a span holds every inside point between its crossings. The caller tries
  // the lattice points in the spans with Side(), which decides.
  std::vector<std::pair<double, double>> InsideSpans(const Row& row) const;

private:
  const std::vector<Vec3>& Points;
  const std::vector<Tri>& Faces;
  double Lo[2] = { 0, 0 };
  double Cell = 1.0;
  long Dims[2] = { 1, 1 };
  std::vector<std::vector<Id>> Grid; // faces whose (y, z) box meets each cell
};
}

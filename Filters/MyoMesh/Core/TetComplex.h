// Tetrahedra with tet-to-tet adjacency: the structure local edits (cavity growth, flips, later
// bisection) work on. Dead tets keep their slot so ids stay stable during a run.
#pragma once

#include "Types.h"

namespace myomesh
{
// The face of a tetrahedron opposite its vertex i, oriented outwards for a positive tetrahedron.
inline Tri OutwardFace(const Tet& t, int i)
{
  switch (i)
  {
    case 0:
      return Tri{ t[1], t[2], t[3] };
    case 1:
      return Tri{ t[0], t[3], t[2] };
    case 2:
      return Tri{ t[0], t[1], t[3] };
    default:
      return Tri{ t[0], t[2], t[1] };
  }
}

class TetComplex
{
public:
  static constexpr Id None = -1;

  Id Add(const Tet& tet, TetOrigin origin);
  void Kill(Id tet);

  Id Size() const { return static_cast<Id>(this->Tets.size()); }
  Id AliveCount() const { return this->Alive; }
  bool IsAlive(Id tet) const { return this->Live[tet]; }
  const Tet& Vertices(Id tet) const { return this->Tets[tet]; }
  TetOrigin Origin(Id tet) const { return this->Origins[tet]; }
  void SetOrigin(Id tet, TetOrigin origin) { this->Origins[tet] = origin; }

  // Neighbour across the face opposite vertex `face` (None on the boundary or not yet known).
  Id Neighbor(Id tet, int face) const { return this->Neighbors[tet][face]; }
  void Link(Id tet, int face, Id other, int otherFace);
  void Unlink(Id tet, int face) { this->Neighbors[tet][face] = None; }

  // Index (0..3) of the face of `tet` with the same vertices as `tri`, or -1.
  int FaceIndex(Id tet, const Tri& tri) const;

private:
  std::vector<Tet> Tets;
  std::vector<std::array<Id, 4>> Neighbors;
  std::vector<TetOrigin> Origins;
  std::vector<bool> Live;
  Id Alive = 0;
};
}

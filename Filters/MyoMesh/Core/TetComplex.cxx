#include "TetComplex.h"

namespace myomesh
{
Id TetComplex::Add(const Tet& tet, TetOrigin origin)
{
  this->Tets.push_back(tet);
  this->Neighbors.push_back({ None, None, None, None });
  this->Origins.push_back(origin);
  this->Live.push_back(true);
  ++this->Alive;
  return this->Size() - 1;
}

void TetComplex::Kill(Id tet)
{
  for (int f = 0; f < 4; ++f)
  {
    const Id other = this->Neighbors[tet][f];
    if (other != None)
    {
      for (int g = 0; g < 4; ++g)
      {
        if (this->Neighbors[other][g] == tet)
        {
          this->Neighbors[other][g] = None;
        }
      }
      this->Neighbors[tet][f] = None;
    }
  }
  this->Live[tet] = false;
  --this->Alive;
}

void TetComplex::Link(Id tet, int face, Id other, int otherFace)
{
  this->Neighbors[tet][face] = other;
  this->Neighbors[other][otherFace] = tet;
}

int TetComplex::FaceIndex(Id tet, const Tri& tri) const
{
  const Tet& t = this->Tets[tet];
  for (int i = 0; i < 4; ++i)
  {
    if (t[i] != tri[0] && t[i] != tri[1] && t[i] != tri[2])
    {
      return i;
    }
  }
  return -1;
}
}

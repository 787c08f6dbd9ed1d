#include "Types.h"

#include <algorithm>
#include <utility>

namespace myomesh
{
bool ClosedSurface(const std::vector<Tri>& triangles)
{
  std::vector<std::pair<Id, Id>> forward, backward;
  for (const Tri& f : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      forward.emplace_back(f[k], f[(k + 1) % 3]);
      backward.emplace_back(f[(k + 1) % 3], f[k]);
    }
  }
  std::sort(forward.begin(), forward.end());
  std::sort(backward.begin(), backward.end());
  return std::adjacent_find(forward.begin(), forward.end()) == forward.end() && forward == backward;
}

const char* ToString(TetOrigin origin)
{
  switch (origin)
  {
    case TetOrigin::Front:
      return "front";
    case TetOrigin::AuxiliaryFront:
      return "auxiliary front";
    case TetOrigin::Cavity:
      return "cavity";
    case TetOrigin::Flip:
      return "flip";
    case TetOrigin::Steiner:
      return "Steiner cavity";
    case TetOrigin::Refined:
      return "refined";
    case TetOrigin::Delaunay:
      return "Delaunay cavity";
    case TetOrigin::Improved:
      return "improved (flip)";
    case TetOrigin::Sliver:
      return "sliver point";
    case TetOrigin::Quality:
      return "quality point";
  }
  return "unknown";
}
}

#include "Types.h"

#include <algorithm>
#include <utility>

namespace myomesh
{
bool ClosedSurface(const std::vector<Tri>& triangles)
{
  // Every directed edge once and its reverse too. With no edge twice, the reversed edges are as
  // many as the edges and all distinct, so finding each of them among the edges is enough: one
  // sort, not two (the sliver pass's kernels ask this for every cavity).
  std::vector<std::pair<Id, Id>> edges;
  edges.reserve(3 * triangles.size());
  for (const Tri& f : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.emplace_back(f[k], f[(k + 1) % 3]);
    }
  }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end())
  {
    return false;
  }
  for (const auto& e : edges)
  {
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first)))
    {
      return false;
    }
  }
  return true;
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

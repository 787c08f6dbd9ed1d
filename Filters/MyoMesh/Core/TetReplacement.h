// Internal to the core: the neighbour bookkeeping of a local re-triangulation (a flip, an edge
// removal) on tets with face adjacency (neighbour i across the face opposite vertex i, -1 for
// none). The new tets' faces are matched among themselves and to the faces the removed tets had
// towards the rest; nothing is hashed, the sets are a few dozen faces.
#pragma once

#include "Frontier.h"
#include "TetComplex.h"

#include <algorithm>

namespace myomesh
{
using TetNeighbours = std::array<Id, 4>;

// Which face of `tet` has the vertices of `key`, or -1.
inline int FaceIndexOf(const Tet& tet, const FaceKey& key)
{
  for (int i = 0; i < 4; ++i)
  {
    if (FaceKey(OutwardFace(tet, i)) == key)
    {
      return i;
    }
  }
  return -1;
}

// A face of a removed tet towards a tet that stays (or towards nothing: tet -1).
struct OuterFace
{
  FaceKey key;
  Id tet;
};

inline std::vector<OuterFace> OuterFaces(
  const std::vector<Tet>& tets, const std::vector<TetNeighbours>& neighbours, const std::vector<Id>& removed)
{
  std::vector<OuterFace> outer;
  for (Id r : removed)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Id n = neighbours[r][i];
      if (std::find(removed.begin(), removed.end(), n) == removed.end())
      {
        outer.push_back({ FaceKey(OutwardFace(tets[r], i)), n });
      }
    }
  }
  return outer;
}

// Links the tets from `first` to the end of `tets` (their neighbours still unset) to one another
// and to the outer faces of what they replace. An outer face none of them covers is left open:
// the tet beyond it loses that neighbour.
inline void LinkNewTets(const std::vector<Tet>& tets, std::vector<TetNeighbours>& neighbours,
  const std::vector<OuterFace>& outer, Id first)
{
  const Id end = static_cast<Id>(tets.size());
  std::vector<char> covered(outer.size(), 0);
  for (Id t = first; t < end; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      const FaceKey key(OutwardFace(tets[t], i));
      Id match = -1;
      for (Id u = first; u < end && match < 0; ++u)
      {
        if (u != t && FaceIndexOf(tets[u], key) >= 0)
        {
          match = u;
        }
      }
      if (match < 0)
      {
        for (std::size_t k = 0; k < outer.size(); ++k)
        {
          if (outer[k].key == key)
          {
            covered[k] = 1;
            match = outer[k].tet;
            if (match >= 0)
            {
              neighbours[match][FaceIndexOf(tets[match], key)] = t;
            }
            break;
          }
        }
      }
      neighbours[t][i] = match;
    }
  }
  for (std::size_t k = 0; k < outer.size(); ++k)
  {
    if (!covered[k] && outer[k].tet >= 0)
    {
      neighbours[outer[k].tet][FaceIndexOf(tets[outer[k].tet], outer[k].key)] = -1;
    }
  }
}
}

#include "SurfaceTopology.h"

#include "ShellDiagnostics.h"

#include <algorithm>
#include <numeric>

namespace myomesh
{
namespace
{
// Half-edge h = 3 t + k runs from triangles[t][k] to triangles[t][(k + 1) % 3];
// corner h is vertex triangles[t][k].
inline Id From(const std::vector<Tri>& tris, Id h)
{
  return tris[h / 3][h % 3];
}
inline Id To(const std::vector<Tri>& tris, Id h)
{
  return tris[h / 3][(h % 3 + 1) % 3];
}

std::string PointText(const CleanSurface& s, Id v)
{
  return FormatPointWithId(s.pointInputIds[v], s.points[v]);
}

// twin[h]: the other half-edge on h's edge, or -1 on the boundary. Fails on edges of > 2 triangles.
bool PairHalfEdges(const CleanSurface& s, std::vector<Id>& twin, std::string& error)
{
  const std::vector<Tri>& tris = s.triangles;
  const Id numberOfHalfEdges = 3 * static_cast<Id>(tris.size());
  struct Key
  {
    Id lo, hi, h;
    bool operator<(const Key& o) const
    {
      return lo != o.lo ? lo < o.lo : (hi != o.hi ? hi < o.hi : h < o.h);
    }
  };
  std::vector<Key> keys(numberOfHalfEdges);
  for (Id h = 0; h < numberOfHalfEdges; ++h)
  {
    const Id a = From(tris, h), b = To(tris, h);
    keys[h] = Key{ std::min(a, b), std::max(a, b), h };
  }
  std::sort(keys.begin(), keys.end());
  twin.assign(numberOfHalfEdges, -1);
  for (std::size_t begin = 0; begin < keys.size();)
  {
    std::size_t end = begin + 1;
    while (end < keys.size() && keys[end].lo == keys[begin].lo && keys[end].hi == keys[begin].hi)
    {
      ++end;
    }
    if (end - begin > 2)
    {
      std::string triangles;
      for (std::size_t k = begin; k < end && k < begin + 6; ++k)
      {
        triangles += (k == begin ? "" : ", ") + std::to_string(keys[k].h / 3);
      }
      error = "non-manifold edge between points " + std::to_string(s.pointInputIds[keys[begin].lo]) +
        " and " + std::to_string(s.pointInputIds[keys[begin].hi]) + " of the " + s.name + ", at " +
        FormatPoint(s.points[keys[begin].lo]) + " and " + FormatPoint(s.points[keys[begin].hi]) +
        ": it is shared by " + std::to_string(end - begin) +
        " triangles (" + triangles + (end - begin > 6 ? ", ..." : "") +
        ") but a surface edge may belong to at most two";
      return false;
    }
    if (end - begin == 2)
    {
      twin[keys[begin].h] = keys[begin + 1].h;
      twin[keys[begin + 1].h] = keys[begin].h;
    }
    begin = end;
  }
  return true;
}

struct UnionFind
{
  std::vector<Id> parent;
  explicit UnionFind(Id n)
    : parent(n)
  {
    std::iota(parent.begin(), parent.end(), Id(0));
  }
  Id Find(Id x)
  {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void Unite(Id a, Id b)
  {
    a = Find(a);
    b = Find(b);
    if (a != b)
    {
      parent[std::max(a, b)] = std::min(a, b);
    }
  }
};

// The corners of the triangles around a vertex, joined across the edges they share, must form a
// single fan; two fans mean the surface pinches at that vertex (e.g. two cones tip to tip).
bool CheckVertexFans(const CleanSurface& s, const std::vector<Id>& twin, std::string& error)
{
  const std::vector<Tri>& tris = s.triangles;
  const Id numberOfCorners = 3 * static_cast<Id>(tris.size());
  UnionFind corners(numberOfCorners);
  for (Id h = 0; h < numberOfCorners; ++h)
  {
    const Id g = twin[h];
    if (g < h)
    {
      continue; // boundary, or pair already joined
    }
    const Id next = 3 * (h / 3) + (h % 3 + 1) % 3;
    const Id gNext = 3 * (g / 3) + (g % 3 + 1) % 3;
    // h runs a->b; g runs b->a (consistent) or a->b (inconsistent): pair corners by vertex.
    if (From(tris, g) == From(tris, h))
    {
      corners.Unite(h, g);
      corners.Unite(next, gNext);
    }
    else
    {
      corners.Unite(h, gNext);
      corners.Unite(next, g);
    }
  }
  std::vector<Id> fans(s.points.size(), 0);
  std::vector<Id> fanCorners(2 * s.points.size(), -1);
  for (Id c = 0; c < numberOfCorners; ++c)
  {
    if (corners.Find(c) == c)
    {
      const Id v = From(tris, c);
      if (fans[v] < 2)
      {
        fanCorners[2 * v + fans[v]] = c;
      }
      ++fans[v];
    }
  }
  for (Id v = 0; v < static_cast<Id>(s.points.size()); ++v)
  {
    if (fans[v] > 1)
    {
      error = "non-manifold vertex: " + PointText(s, v) + " of the " + s.name + " is where " +
        std::to_string(fans[v]) + " separate fans of triangles meet (e.g. triangles " +
        std::to_string(fanCorners[2 * v] / 3) + " and " + std::to_string(fanCorners[2 * v + 1] / 3) +
        "), so the surface pinches there";
      return false;
    }
  }
  return true;
}

// Breadth-first over shared edges from triangle 0: counts pieces and decides each triangle's flip.
bool OrientByTraversal(
  const CleanSurface& s, const std::vector<Id>& twin, std::vector<char>& flipped, std::string& error)
{
  const std::vector<Tri>& tris = s.triangles;
  const Id numberOfTriangles = static_cast<Id>(tris.size());
  std::vector<char> visited(numberOfTriangles, 0);
  flipped.assign(numberOfTriangles, 0);
  std::vector<Id> queue;
  queue.reserve(numberOfTriangles);
  Id pieces = 0;
  Id secondPieceTriangle = -1;
  for (Id seed = 0; seed < numberOfTriangles; ++seed)
  {
    if (visited[seed])
    {
      continue;
    }
    if (++pieces == 2)
    {
      secondPieceTriangle = seed;
    }
    visited[seed] = 1;
    queue.assign(1, seed);
    for (std::size_t q = 0; q < queue.size(); ++q)
    {
      const Id t = queue[q];
      for (int k = 0; k < 3; ++k)
      {
        const Id h = 3 * t + k;
        const Id g = twin[h];
        if (g < 0)
        {
          continue;
        }
        const Id u = g / 3;
        // Agreeing neighbours run their shared edge in opposite directions.
        const bool sameDirection = From(tris, g) == From(tris, h);
        const char wanted = static_cast<char>(flipped[t] ^ (sameDirection ? 1 : 0));
        if (!visited[u])
        {
          visited[u] = 1;
          flipped[u] = wanted;
          queue.push_back(u);
        }
        else if (flipped[u] != wanted)
        {
          const Id a = From(tris, h), b = To(tris, h);
          error = "the " + s.name +
            " is not orientable (like a Moebius strip): its triangles cannot all be oriented "
            "consistently; the conflict shows between triangles " +
            std::to_string(t) + " and " + std::to_string(u) + " at their edge between " +
            PointText(s, a) + " and " + PointText(s, b);
          return false;
        }
      }
    }
  }
  if (pieces > 1)
  {
    const Id v = tris[secondPieceTriangle][0];
    error = "the " + s.name + " consists of " + std::to_string(pieces) +
      " separate connected pieces, but it must be one connected surface (the second piece "
      "contains triangle " +
      std::to_string(secondPieceTriangle) + ", with " + PointText(s, v) + ")";
    return false;
  }
  return true;
}

// Boundary half-edges taken in the orientation the triangles will have after flipping.
bool TraceBoundaryLoops(const CleanSurface& s, const std::vector<Id>& twin,
  const std::vector<char>& flipped, std::vector<std::vector<Id>>& loops, std::string& error)
{
  const std::vector<Tri>& tris = s.triangles;
  std::vector<Id> next(s.points.size(), -1);
  Id boundaryEdges = 0;
  for (Id h = 0; h < static_cast<Id>(twin.size()); ++h)
  {
    if (twin[h] >= 0)
    {
      continue;
    }
    Id a = From(tris, h), b = To(tris, h);
    if (flipped[h / 3])
    {
      std::swap(a, b);
    }
    if (next[a] >= 0)
    {
      // Cannot happen on an oriented manifold surface; kept so bad input never loops forever.
      error = "the boundary of the " + s.name + " branches at " + PointText(s, a);
      return false;
    }
    next[a] = b;
    ++boundaryEdges;
  }
  loops.clear();
  std::vector<char> done(s.points.size(), 0);
  for (Id start = 0; start < static_cast<Id>(s.points.size()); ++start)
  {
    if (next[start] < 0 || done[start])
    {
      continue;
    }
    std::vector<Id> loop;
    Id v = start;
    do
    {
      if (done[v] || next[v] < 0 || static_cast<Id>(loop.size()) > boundaryEdges)
      {
        error = "the boundary of the " + s.name + " is not a set of closed loops near " +
          PointText(s, v);
        return false;
      }
      done[v] = 1;
      loop.push_back(v);
      v = next[v];
    } while (v != start);
    loops.push_back(std::move(loop));
  }
  return true;
}
}

bool OrientConsistently(CleanSurface& surface, SurfaceTopology& topology, std::string& error)
{
  std::vector<Id> twin;
  if (!PairHalfEdges(surface, twin, error) || !CheckVertexFans(surface, twin, error) ||
    !OrientByTraversal(surface, twin, topology.flipped, error) ||
    !TraceBoundaryLoops(surface, twin, topology.flipped, topology.boundaryLoops, error))
  {
    return false;
  }
  for (std::size_t t = 0; t < surface.triangles.size(); ++t)
  {
    if (topology.flipped[t])
    {
      std::swap(surface.triangles[t][1], surface.triangles[t][2]);
    }
  }
  return true;
}
}

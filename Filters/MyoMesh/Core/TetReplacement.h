// Internal to the core: the neighbour bookkeeping of a local re-triangulation (a flip, an edge
// removal) on tets with face adjacency (neighbour i across the face opposite vertex i, -1 for
// none). The new tets' faces are matched among themselves and to the faces the removed tets had
// towards the rest; nothing is hashed, the sets are a few dozen faces.
#pragma once

#include "Frontier.h"
#include "Predicates.h"
#include "Quality.h"
#include "Stamps.h"
#include "TetComplex.h"

#include <algorithm>
#include <cstdint>

namespace myomesh
{

// Which face of `tet` has the vertices of `key`, or -1: the one opposite its vertex off the key.
inline int FaceIndexOf(const Tet& tet, const FaceKey& key)
{
  int off = -1, on = 0;
  for (int q = 0; q < 4; ++q)
  {
    if (tet[q] == key.v[0] || tet[q] == key.v[1] || tet[q] == key.v[2])
    {
      ++on;
    }
    else
    {
      off = q;
    }
  }
  return on == 3 ? off : -1;
}

// Face adjacency of a whole mesh, found once (the local edits keep it up to date): the other tet
// with a face's three vertices is among the tets at any of them. A hash map of the open
// faces cost a node allocation per face, a twentieth of the Delaunay start on the shared ico-xl.
// A face of more than two tets (an invalid mesh) pairs the first two in tet order.
inline std::vector<TetNeighbours> FaceNeighbours(const std::vector<Tet>& tets)
{
  const Id n = static_cast<Id>(tets.size());
  std::vector<TetNeighbours> neighbours(tets.size(), { -1, -1, -1, -1 });
  Id vertices = 0;
  for (const Tet& t : tets)
  {
    vertices = std::max(vertices, 1 + *std::max_element(t.begin(), t.end()));
  }
  std::vector<Id> start(static_cast<std::size_t>(vertices) + 1, 0);
  for (const Tet& t : tets)
  {
    for (Id v : t)
    {
      ++start[v + 1];
    }
  }
  for (Id v = 0; v < vertices; ++v)
  {
    start[v + 1] += start[v];
  }
  std::vector<Id> at(start.begin(), start.end() - 1);
  std::vector<Id> incident(4 * tets.size());
  for (Id t = 0; t < n; ++t)
  {
    for (Id v : tets[t])
    {
      incident[at[v]++] = t; // ascending tet ids at every vertex
    }
  }
  for (Id t = 0; t < n; ++t)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (neighbours[t][i] >= 0)
      {
        continue;
      }
      const FaceKey key(OutwardFace(tets[t], i));
      Id v = key.v[0];
      for (Id w : { key.v[1], key.v[2] })
      {
        if (start[w + 1] - start[w] < start[v + 1] - start[v])
        {
          v = w;
        }
      }
      // The other tet comes later (an earlier one would have set this face already).
      const Id from = static_cast<Id>(
        std::upper_bound(incident.begin() + start[v], incident.begin() + start[v + 1], t) - incident.begin());
      for (Id k = from; k < start[v + 1]; ++k)
      {
        const Id u = incident[k];
        const int j = FaceIndexOf(tets[u], key);
        if (j >= 0 && neighbours[u][j] < 0)
        {
          neighbours[t][i] = u;
          neighbours[u][j] = t;
          break;
        }
      }
    }
  }
  return neighbours;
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
// Tets edited in place by local re-triangulations (the quality flips, the sliver points): face
// adjacency, which are alive, each one's radius ratio; Compact keeps the live ones at the end.
class EditableTets
{
public:
  // `measure` is what Quality holds per tet (the radius ratio unless told otherwise), `best` its
  // value for the regular tet.
  // `adjacency`, when it holds one per tet, is the tets' face adjacency (taken over instead of
  // found again); Compact can hand it back.
  EditableTets(const std::vector<Vec3>& points, std::vector<Tet>& tets,
    std::vector<TetOrigin>& origins, TetMeasure measure = RadiusRatio, double best = 1.0,
    std::vector<TetNeighbours>* adjacency = nullptr)
    : P(points)
    , T(tets)
    , O(origins)
    , Alive(tets.size(), 1)
    , Neighbours(adjacency && adjacency->size() == tets.size() ? std::move(*adjacency) : FaceNeighbours(tets))
    , Measured(measure)
    , Best(best)
  {
    if (adjacency)
    {
      adjacency->clear(); // taken over, or not the tets' any more: stale until Compact
    }
    for (const Tet& t : tets)
    {
      this->Quality.push_back(this->RR(t));
    }
  }

  double RR(const Tet& t) const { return this->Measured(P[t[0]], P[t[1]], P[t[2]], P[t[3]]); }

  double Worst() const
  {
    double worst = this->Best;
    for (std::size_t t = 0; t < this->Alive.size(); ++t)
    {
      if (this->Alive[t])
      {
        worst = std::min(worst, this->Quality[t]);
      }
    }
    return worst;
  }

  // Keeps the live tets, in order; `adjacency` (when given) gets their face adjacency, the edits'
  // own: finding it again from scratch was a sixth of the quality mode on land-xl, once per step.
  void Compact(std::vector<TetNeighbours>* adjacency = nullptr)
  {
    std::vector<Id> index(adjacency ? this->T.size() : 0, -1);
    std::size_t kept = 0;
    for (std::size_t t = 0; t < this->T.size(); ++t)
    {
      if (this->Alive[t])
      {
        if (adjacency)
        {
          index[t] = static_cast<Id>(kept);
        }
        this->T[kept] = this->T[t];
        this->O[kept] = this->O[t];
        ++kept;
      }
    }
    this->T.resize(kept);
    this->O.resize(kept);
    if (adjacency)
    {
      adjacency->assign(kept, { -1, -1, -1, -1 });
      for (std::size_t t = 0; t < index.size(); ++t)
      {
        if (index[t] >= 0)
        {
          for (int i = 0; i < 4; ++i)
          {
            const Id n = this->Neighbours[t][i];
            (*adjacency)[index[t]][i] = n >= 0 ? index[n] : -1;
          }
        }
      }
    }
  }

  // The removed tets' outer faces are exactly the added tets' faces that no two added tets share.
  void Replace(const std::vector<Id>& removed, const std::vector<Tet>& added, TetOrigin origin)
  {
    const std::vector<OuterFace> outer = OuterFaces(this->T, this->Neighbours, removed);
    for (Id r : removed)
    {
      this->Alive[r] = 0;
    }
    const Id first = static_cast<Id>(this->T.size());
    for (const Tet& tet : added)
    {
      this->T.push_back(tet);
      this->O.push_back(origin);
      this->Alive.push_back(1);
      this->Quality.push_back(this->RR(tet));
      this->Neighbours.push_back({ -1, -1, -1, -1 });
    }
    LinkNewTets(this->T, this->Neighbours, outer, first);
  }

  // A cavity (sorted), its faces (facing in) and the new point whose cone over them replaces it.
  struct Cone
  {
    std::vector<Id> cavity;
    std::vector<Tri> faces;
    Vec3 point{ 0, 0, 0 };
    double quality = 0.0; // of the cone, by the caller's measure
  };

  // Appends the cone's point to `points` (the vector this mesh reads its points from) and
  // replaces the cavity by the cone.
  void ApplyCone(std::vector<Vec3>& points, const Cone& cone, TetOrigin origin)
  {
    points.push_back(cone.point);
    const Id s = static_cast<Id>(points.size() - 1);
    std::vector<Tet> tets;
    for (const Tri& f : cone.faces)
    {
      tets.push_back(Tet{ f[0], f[1], f[2], s });
    }
    this->Replace(cone.cavity, tets, origin);
  }

  // Adds to the (sorted) cavity the tets behind its faces that p does not see from inside, until
  // p sees every face; false when that would cross the boundary (p outside the mesh, or too near
  // its boundary) or pass `limit` tets. Each tet's faces are looked at once, when it joins
  // (looking at every face of the cavity again after each growth made this the largest cost of
  // the shared land-xl's mesh).
  bool GrowUntilSeen(const Vec3& p, std::vector<Id>& cavity, std::size_t limit) const
  {
    this->MarkCavity(cavity);
    std::vector<Id> open = cavity;
    const auto grow = [&]() {
      while (!open.empty())
      {
        const Id c = open.back();
        open.pop_back();
        for (int i = 0; i < 4; ++i)
        {
          const Id n = this->Neighbours[c][i];
          if (n >= 0 && this->InCavity.Has(static_cast<std::size_t>(n)))
          {
            continue;
          }
          const Tri f = OutwardFace(this->T[c], i);
          if (exact::Orient3D(P[f[1]], P[f[0]], P[f[2]], p) > 0)
          {
            continue;
          }
          if (n < 0)
          {
            return false;
          }
          cavity.push_back(n);
          this->InCavity.Add(static_cast<std::size_t>(n));
          if (cavity.size() > limit)
          {
            return false;
          }
          open.push_back(n);
        }
      }
      return true;
    };
    const bool seen = grow();
    std::sort(cavity.begin(), cavity.end());
    return seen;
  }

  // The cavity's faces, facing in, when the cavity (sorted) is one a cone can replace: every
  // vertex on its faces (none would be lost) and every edge of them bounding exactly two.
  bool CavityFaces(const std::vector<Id>& cavity, std::vector<Tri>& faces) const
  {
    // Stamps and a small count table rather than sets, maps or sorted lists: a cavity has a few
    // dozen faces, and the sliver pass asks this for every cavity it tries (the node
    // allocations of sets were a sixteenth of the shared land-xl's run, the sorts of lists a
    // twentieth).
    faces.clear();
    this->MarkCavity(cavity);
    for (Id c : cavity)
    {
      for (int i = 0; i < 4; ++i)
      {
        const Id n = this->Neighbours[c][i];
        if (n < 0 || !this->InCavity.Has(static_cast<std::size_t>(n)))
        {
          const Tri f = OutwardFace(this->T[c], i);
          faces.push_back(Tri{ f[1], f[0], f[2] });
        }
      }
    }
    // The face vertices numbered 0, 1, ... in order of appearance.
    this->OnFaces.Start(this->P.size());
    if (this->PointLocal.size() < this->P.size())
    {
      this->PointLocal.resize(this->P.size(), 0);
    }
    std::size_t count = 0;
    for (const Tri& f : faces)
    {
      for (Id v : f)
      {
        const std::size_t u = static_cast<std::size_t>(v);
        if (!this->OnFaces.Has(u))
        {
          this->OnFaces.Add(u);
          this->PointLocal[u] = count++;
        }
      }
    }
    for (Id c : cavity)
    {
      for (Id v : this->T[c])
      {
        if (!this->OnFaces.Has(static_cast<std::size_t>(v)))
        {
          return false; // inside the cavity: a cone would lose it
        }
      }
    }
    // How many faces use each edge, in a count per pair of face vertices (zero between calls).
    std::vector<std::uint8_t>& uses = this->EdgeUses;
    if (uses.size() < count * count)
    {
      uses.assign(count * count, 0);
    }
    const auto at = [&](Id x, Id y) -> std::uint8_t& {
      const std::size_t i = this->PointLocal[static_cast<std::size_t>(x)];
      const std::size_t j = this->PointLocal[static_cast<std::size_t>(y)];
      return uses[std::min(i, j) * count + std::max(i, j)];
    };
    for (const Tri& f : faces)
    {
      for (int k = 0; k < 3; ++k)
      {
        std::uint8_t& n = at(f[k], f[(k + 1) % 3]);
        n = static_cast<std::uint8_t>(std::min(n + 1, 3));
      }
    }
    bool closed = true;
    for (const Tri& f : faces)
    {
      for (int k = 0; k < 3; ++k)
      {
        std::uint8_t& n = at(f[k], f[(k + 1) % 3]);
        closed = closed && (n == 2 || n == 0); // 0: counted and reset at its other face
        n = 0;
      }
    }
    return closed;
  }

private:
  // Makes the cavity's tets the stamped set: membership in O(1). The binary searches in the
  // sorted cavity these replace were a twentieth of the shared land-xl's run, nearly all in the
  // sliver pass's cavities.
  void MarkCavity(const std::vector<Id>& cavity) const
  {
    this->InCavity.Start(this->T.size());
    for (Id c : cavity)
    {
      this->InCavity.Add(static_cast<std::size_t>(c));
    }
  }

  // CavityFaces' scratch and the cavity stamps, kept between calls: a mesh is edited by one
  // thread at a time. So even the const queries (GrowUntilSeen, CavityFaces) write these and
  // must not run on one instance from two threads at once.
  mutable Stamps OnFaces; // points: the last CavityFaces' face vertices
  mutable std::vector<std::size_t> PointLocal; // their numbers among that call's face vertices
  mutable std::vector<std::uint8_t> EdgeUses;
  mutable Stamps InCavity; // tets: the last cavity marked

protected:
  const std::vector<Vec3>& P;
  std::vector<Tet>& T;
  TetMeasure Measured;
  double Best;
  std::vector<TetOrigin>& O;

public:
  std::vector<char> Alive;
  std::vector<double> Quality;

protected:
  std::vector<TetNeighbours> Neighbours; // across face i of each tet, -1 on the boundary
};
}

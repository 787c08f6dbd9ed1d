// Closing what the fronts leave: connected cavities of frontier faces (Schönhardt prisms and
// other regions no skirt node can fill). First the flat gaps in it (four faces on four coplanar
// points) are flipped away; then each is tried, in order of preference:
//   1. directly, from its own vertices (best radius ratio first);
//   2. after a flip: when two adjacent cavity faces are coplanar, the tets behind them are
//      absorbed and the larger cavity re-meshed from its vertices — no new point;
//   3. with one Steiner point in the cavity's kernel (found by a small exact LP), coned to all faces;
//   4. otherwise the cavity absorbs all its neighbouring tets and the above is tried again,
//      a bounded number of times, before the run fails naming the cavity.
#include "FrontMesher.h"

#include "Kernel.h"
#include "Predicates.h"
#include "Quality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace myomesh
{
class CavityCloser
{
public:
  explicit CavityCloser(FrontMesher& mesher)
    : M(mesher)
  {
  }

  bool CloseAll(std::string& error);

private:
  enum class Outcome
  {
    Direct,
    Flip,
    Steiner,
    Failed
  };
  Outcome Close(std::vector<Id> region, std::string& error);

  std::vector<Id> Component(Id seed) const;
  std::vector<Id> Vertices(const std::vector<Id>& faces) const;
  // Fills from the cavity's own vertices while possible; the region list follows the frontier.
  // With pointLimit > PointsAdded, a face with no vertex to use gets a new point in front of it.
  void FillFromVertices(std::vector<Id>& region, TetOrigin origin, Id pointLimit = 0);
  // Both return the vertices of the absorbed tets (empty when there were none).
  std::vector<Id> AbsorbCoplanarNeighbours(const std::vector<Id>& region);
  // A cavity that is only a flat gap (four faces on four coplanar points) that FlipFlatQuads could
  // not remove: the two tets behind one side are taken out (returned: their vertices), so the gap
  // is re-meshed from that side with the other diagonal.
  std::vector<Id> AbsorbFlatGapSide(const std::vector<Id>& region);
  // The 2-2 flip of one side of a flat gap (four frontier faces on four coplanar points), when
  // the two tets behind that side share their apex.
  bool FlipQuad(const std::array<Id, 4>& quad);
  // Otherwise the diagonal of one side goes: the tets around it (an open ring, from one face of
  // the side to the other) are replaced by a triangulation of the ring's polygon, closed by the
  // other side's diagonal, joined to the diagonal's two ends.
  bool RemoveDiagonal(const std::array<Id, 4>& quad);
  // Every flat gap inside a larger cavity; returns how many were flipped away.
  Id FlipFlatQuads(const std::vector<Id>& region);
  bool ConeFromKernel(const std::vector<Id>& faces);
  // Cones the region's connected pieces from their kernels, one after the other, until one has
  // none; true when any was coned.
  bool ConePieces(const std::vector<Id>& region);
  bool KernelPoint(const std::vector<Id>& faces, Vec3& point) const;
  // A new point in front of one face (the face's ideal apex, pulled closer while it collides).
  bool CarveWithPoint(const std::vector<Id>& faces);
  bool PlaceIdealPoint(Id slot);
  Id PointsAdded = 0;
  std::vector<Id> AbsorbFaceNeighbours(const std::vector<Id>& region);
  // Every tet with a vertex on the cavity: grows the cavity by one ring in all directions.
  std::vector<Id> AbsorbAround(const std::vector<Id>& region);
  std::vector<Id> Absorb(const std::set<Id>& owners);
  // The grown cavity: the component of a surviving region face or of a face around the absorbed tets.
  std::vector<Id> Regrown(const std::vector<Id>& region, const std::vector<Id>& absorbed) const;
  std::vector<Id> Alive(const std::vector<Id>& region) const;
  // Each face once: the region lists name a face again when a step appends the faces it made.
  static std::vector<Id> Distinct(std::vector<Id> faces);
  // What is still open of the region after a step closed part of it: the connected part of its
  // live faces that holds the first of them (empty when all are closed).
  std::vector<Id> StillOpen(const std::vector<Id>& region) const;
  std::string Describe(const std::vector<Id>& region) const;

  // A Delaunay cell folded onto a cavity face by less than 2 degrees would leave a gap no tet fills.
  static constexpr double CavityFoldCosine = 0.99939082701909576;
  // Four points whose tet is flatter than this count as coplanar for the flip.
  static constexpr double FlatRadiusRatio = 1e-6;
  // The flattest tet the closing steps make: MesherOptions::flatRadiusRatio, or any exactly
  // positive one in the last resort (AnyPositive).
  double Accepted() const
  {
    return this->AnyPositive ? std::numeric_limits<double>::min() : M.Options.flatRadiusRatio;
  }
  bool AnyPositive = false;
  // Up to this many faces a cavity is filled by the best tet over all its faces and vertices.
  static constexpr std::size_t SmallCavity = 64;
  FrontMesher& M;
};

std::vector<Id> CavityCloser::Component(Id seed) const
{
  // Faces connected through shared edges.
  std::vector<Id> out{ seed };
  std::set<Id> seen{ seed };
  for (std::size_t k = 0; k < out.size(); ++k)
  {
    const Tri& f = M.Front->Face(out[k]).tri;
    for (int e = 0; e < 3; ++e)
    {
      const Id u = f[e], v = f[(e + 1) % 3];
      for (Id other : M.Front->Incident(u))
      {
        const Tri& g = M.Front->Face(other).tri;
        if ((g[0] == v || g[1] == v || g[2] == v) && seen.insert(other).second)
        {
          out.push_back(other);
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Id> CavityCloser::Vertices(const std::vector<Id>& faces) const
{
  std::vector<Id> out;
  for (Id s : faces)
  {
    for (Id v : M.Front->Face(s).tri)
    {
      out.push_back(v);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Id> CavityCloser::StillOpen(const std::vector<Id>& region) const
{
  const std::vector<Id> alive = this->Alive(region);
  return alive.empty() ? alive : this->Component(alive[0]);
}

std::vector<Id> CavityCloser::Distinct(std::vector<Id> faces)
{
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

std::vector<Id> CavityCloser::Alive(const std::vector<Id>& region) const
{
  std::vector<Id> out;
  for (Id s : region)
  {
    if (M.Front->Face(s).alive)
    {
      out.push_back(s);
    }
  }
  return out;
}

void CavityCloser::FillFromVertices(std::vector<Id>& region, TetOrigin origin, Id pointLimit)
{
  // Inside a cavity any vertex may do; closing tets (ears) go first so the cavity shrinks
  // instead of being split into slivers.
  CandidateRules rules;
  rules.surfaceRule = false;
  rules.clippingPlanes = false;
  rules.closingBonus = 0.3;
  rules.minimumRadiusRatio = this->Accepted();
  for (bool progress = true; progress;)
  {
    progress = false;
    region = this->Alive(region);
    if (region.empty() || M.Aborted())
    {
      return;
    }
    if (region.size() <= SmallCavity)
    {
      // Small: every vertex for every face, and the best tet of all goes first.
      const std::vector<Id> candidates = this->Vertices(region);
      Id bestSlot = -1, bestD = -1;
      double bestValue = 0.0;
      for (Id slot : region)
      {
        if (M.Aborted())
        {
          return;
        }
        double value = 0.0;
        const Id d = M.BestCandidate(slot, candidates, rules, Objective::InverseRadiusRatio, &value);
        if (d >= 0 && (bestSlot < 0 || value < bestValue))
        {
          bestSlot = slot;
          bestD = d;
          bestValue = value;
        }
      }
      if (bestSlot >= 0)
      {
        M.BuildTet(bestSlot, bestD, origin);
        region.insert(region.end(), M.NewSlots.begin(), M.NewSlots.end());
        progress = true;
      }
      else if (this->PointsAdded < pointLimit && this->CarveWithPoint(region))
      {
        region.insert(region.end(), M.NewSlots.begin(), M.NewSlots.end());
        progress = true;
      }
      continue;
    }
    // Large: one pass over the faces, each with the vertices near it; faces made on the way
    // join the end of the pass.
    std::vector<Id> candidates;
    for (std::size_t k = 0; k < region.size(); ++k)
    {
      const Id slot = region[k];
      if (M.Aborted())
      {
        return;
      }
      if (!M.Front->Face(slot).alive)
      {
        continue;
      }
      const Tri& tri = M.Front->Face(slot).tri;
      M.NearbyCandidates(tri, 2.0 * M.LongestEdge(tri), candidates);
      const Id d = M.BestCandidate(slot, candidates, rules, Objective::InverseRadiusRatio);
      if (d >= 0)
      {
        M.BuildTet(slot, d, origin);
      }
      else if (!(this->PointsAdded < pointLimit && this->PlaceIdealPoint(slot)))
      {
        continue;
      }
      region.insert(region.end(), M.NewSlots.begin(), M.NewSlots.end());
      progress = true;
    }
  }
}

std::vector<Id> CavityCloser::AbsorbCoplanarNeighbours(const std::vector<Id>& region)
{
  // Two cavity faces sharing an edge in one plane: the diagonal between them is what blocks the
  // prism. Re-meshing it together with the tets behind them amounts to flipping that diagonal.
  std::set<Id> owners;
  for (Id s : region)
  {
    const FrontFace& f = M.Front->Face(s);
    for (Id t : region)
    {
      if (t <= s)
      {
        continue;
      }
      const FrontFace& g = M.Front->Face(t);
      int shared = 0;
      Id other = -1;
      for (Id v : g.tri)
      {
        if (v == f.tri[0] || v == f.tri[1] || v == f.tri[2])
        {
          ++shared;
        }
        else
        {
          other = v;
        }
      }
      // Coplanar, or as good as: the four points of a planar quad of the input (a trapezoid between
      // two rings at the same angles) are rarely exactly coplanar after rounding, and the flat gap
      // between the quad's two diagonals is just as impossible to fill with a tet.
      if (shared != 2)
      {
        continue;
      }
      const Vec3 &a = M.Points[f.tri[0]], &b = M.Points[f.tri[1]], &c = M.Points[f.tri[2]],
                 &d = M.Points[other];
      if (exact::Orient3D(a, b, c, d) != 0 && RadiusRatio(a, b, c, d) >= FlatRadiusRatio)
      {
        continue;
      }
      if (f.owner >= 0)
      {
        owners.insert(f.owner);
      }
      if (g.owner >= 0)
      {
        owners.insert(g.owner);
      }
    }
  }
  return this->Absorb(owners);
}

bool CavityCloser::FlipQuad(const std::array<Id, 4>& quad)
{
  // Pair the faces: each face shares an edge with every other; a side is the pair whose
  // shared edge is a diagonal, i.e. both faces have the same owner apex beyond the quad.
  for (std::size_t i = 0; i < 4; ++i)
  {
    for (std::size_t j = i + 1; j < 4; ++j)
    {
      const FrontFace& f = M.Front->Face(quad[i]);
      const FrontFace& g = M.Front->Face(quad[j]);
      if (f.owner < 0 || g.owner < 0 || f.owner == g.owner)
      {
        continue;
      }
      const Tet& tf = M.Tets.Vertices(f.owner);
      const Tet& tg = M.Tets.Vertices(g.owner);
      const Id pf = tf[f.ownerFace], pg = tg[g.ownerFace];
      if (pf != pg)
      {
        continue;
      }
      // The other two faces, closed from the common apex.
      std::vector<Id> others;
      for (std::size_t k = 0; k < 4; ++k)
      {
        if (k != i && k != j)
        {
          others.push_back(quad[k]);
        }
      }
      bool positive = true;
      for (Id o : others)
      {
        const Tri& t = M.Front->Face(o).tri;
        positive = positive &&
          exact::Orient3D(M.Points[t[0]], M.Points[t[1]], M.Points[t[2]], M.Points[pf]) > 0 &&
          RadiusRatio(M.Points[t[0]], M.Points[t[1]], M.Points[t[2]], M.Points[pf]) >=
            this->Accepted();
      }
      if (!positive)
      {
        continue;
      }
      const Tri keep0 = M.Front->Face(others[0]).tri, keep1 = M.Front->Face(others[1]).tri;
      M.RemoveTet(f.owner);
      M.RemoveTet(g.owner);
      for (const Tri& t : { keep0, keep1 })
      {
        const Id slot = M.Front->Find(t);
        if (slot >= 0)
        {
          M.BuildTet(slot, pf, TetOrigin::Flip);
        }
      }
      return true;
    }
  }
  return false;
}

bool CavityCloser::RemoveDiagonal(const std::array<Id, 4>& quad)
{
  // The quad's points, and for each face the one point it lacks.
  std::array<Id, 4> pts{};
  std::array<Id, 4> missing{};
  {
    std::vector<Id> all;
    for (Id s : quad)
    {
      const Tri& t = M.Front->Face(s).tri;
      all.insert(all.end(), t.begin(), t.end());
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    if (all.size() != 4)
    {
      return false;
    }
    std::copy(all.begin(), all.end(), pts.begin());
    for (int k = 0; k < 4; ++k)
    {
      const Tri& t = M.Front->Face(quad[k]).tri;
      for (Id p : pts)
      {
        if (p != t[0] && p != t[1] && p != t[2])
        {
          missing[k] = p;
        }
      }
    }
  }
  constexpr int MaximumRing = 12;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      // Faces i and j form one side when the diagonal they share is held by tets on both.
      const FrontFace& fi = M.Front->Face(quad[i]);
      const FrontFace& fj = M.Front->Face(quad[j]);
      if (fi.owner < 0 || fj.owner < 0 || fi.owner == fj.owner)
      {
        continue;
      }
      const Id b = missing[j], d = missing[i]; // face i is (a, c, b), face j is (a, c, d)
      Id a = -1, c = -1;
      for (Id p : pts)
      {
        if (p != b && p != d)
        {
          (a < 0 ? a : c) = p;
        }
      }
      // Walk around a-c from face i's tet to face j's tet.
      std::vector<Id> ring{ fi.owner };
      std::vector<Id> polygon{ b };
      bool closed = false;
      while (static_cast<int>(ring.size()) <= MaximumRing)
      {
        const Id current = ring.back();
        const Tet& t = M.Tets.Vertices(current);
        Id x = -1;
        int prevIndex = -1;
        for (int k = 0; k < 4; ++k)
        {
          if (t[k] == polygon.back())
          {
            prevIndex = k;
          }
          else if (t[k] != a && t[k] != c)
          {
            x = t[k];
          }
        }
        if (x < 0 || prevIndex < 0)
        {
          break;
        }
        polygon.push_back(x);
        if (x == d)
        {
          closed = current == fj.owner;
          break;
        }
        const Id next = M.Tets.Neighbor(current, prevIndex);
        if (next < 0 || !M.Tets.IsAlive(next) ||
          std::find(ring.begin(), ring.end(), next) != ring.end())
        {
          break;
        }
        ring.push_back(next);
      }
      if (!closed || polygon.size() < 3)
      {
        continue;
      }
      // Best triangulation of the polygon (its closing edge d-b is the other side's diagonal):
      // each triangle makes a tet with a and one with c, of opposite senses; the worst radius
      // ratio is maximised.
      const int n = static_cast<int>(polygon.size());
      const Vec3 &pa = M.Points[a], &pc = M.Points[c];
      for (int sense : { 1, -1 })
      {
        auto tetQuality = [&](int x, int y, int z) {
          const Vec3 &p = M.Points[polygon[x]], &q = M.Points[polygon[y]], &r = M.Points[polygon[z]];
          if (exact::Orient3D(p, q, r, pa) != sense || exact::Orient3D(p, q, r, pc) != -sense)
          {
            return -1.0;
          }
          return std::min(RadiusRatio(p, q, r, pa), RadiusRatio(p, q, r, pc));
        };
        std::vector<double> best(n * n, -1.0);
        std::vector<int> split(n * n, -1);
        for (int x = 0; x + 1 < n; ++x)
        {
          best[x * n + x + 1] = 2.0; // an edge of the polygon: nothing to fill
        }
        for (int len = 2; len < n; ++len)
        {
          for (int x = 0; x + len < n; ++x)
          {
            const int z = x + len;
            for (int y = x + 1; y < z; ++y)
            {
              const double q = std::min({ best[x * n + y], best[y * n + z], tetQuality(x, y, z) });
              if (q > best[x * n + z])
              {
                best[x * n + z] = q;
                split[x * n + z] = y;
              }
            }
          }
        }
        if (!(best[n - 1] >= this->Accepted()))
        {
          continue;
        }
        std::vector<Tet> added;
        std::vector<std::pair<int, int>> stack{ { 0, n - 1 } };
        while (!stack.empty())
        {
          const auto [x, z] = stack.back();
          stack.pop_back();
          if (z - x < 2)
          {
            continue;
          }
          const int y = split[x * n + z];
          const Id p = polygon[x], q = polygon[y], r = polygon[z];
          added.push_back(sense > 0 ? Tet{ p, q, r, a } : Tet{ q, p, r, a });
          added.push_back(sense > 0 ? Tet{ q, p, r, c } : Tet{ p, q, r, c });
          stack.push_back({ x, y });
          stack.push_back({ y, z });
        }
        for (Id t : ring)
        {
          M.RemoveTet(t);
        }
        for (const Tet& t : added)
        {
          M.InsertTet(t, TetOrigin::Flip);
        }
        return true;
      }
    }
  }
  return false;
}

Id CavityCloser::FlipFlatQuads(const std::vector<Id>& region)
{
  // Where two parts of the front met across a planar quad (a trapezoid between two rings at the
  // same angles is planar in exact arithmetic), one side took one diagonal and the other side the
  // other: four faces on four points enclosing no volume, inside a larger cavity. The 2-2 flip
  // of one side removes them without touching the rest of the cavity.
  Id flipped = 0;
  std::set<std::array<Id, 4>> tried;
  for (Id s : region)
  {
    if (!M.Front->Face(s).alive)
    {
      continue;
    }
    const Tri f = M.Front->Face(s).tri;
    for (int e = 0; e < 3; ++e)
    {
      const Id u = f[e], v = f[(e + 1) % 3], w = f[(e + 2) % 3];
      const std::vector<Id> incident = M.Front->Incident(u);
      for (Id other : incident)
      {
        if (other == s || !M.Front->Face(other).alive)
        {
          continue;
        }
        const Tri& g = M.Front->Face(other).tri;
        if (g[0] != v && g[1] != v && g[2] != v)
        {
          continue;
        }
        const Id x = g[0] != u && g[0] != v ? g[0] : (g[1] != u && g[1] != v ? g[1] : g[2]);
        if (x == w)
        {
          continue;
        }
        const Vec3 &a = M.Points[u], &b = M.Points[v], &c = M.Points[w], &d = M.Points[x];
        if (exact::Orient3D(a, b, c, d) != 0 && RadiusRatio(a, b, c, d) >= FlatRadiusRatio)
        {
          continue;
        }
        std::array<Id, 4> key{ u, v, w, x };
        std::sort(key.begin(), key.end());
        if (!tried.insert(key).second)
        {
          continue;
        }
        // The frontier faces on exactly these four points: a flat gap has four.
        std::vector<Id> quad;
        for (Id p : key)
        {
          for (Id h : M.Front->Incident(p))
          {
            const Tri& t = M.Front->Face(h).tri;
            if (std::binary_search(key.begin(), key.end(), t[0]) &&
              std::binary_search(key.begin(), key.end(), t[1]) &&
              std::binary_search(key.begin(), key.end(), t[2]))
            {
              quad.push_back(h);
            }
          }
        }
        std::sort(quad.begin(), quad.end());
        quad.erase(std::unique(quad.begin(), quad.end()), quad.end());
        if (quad.size() == 4 &&
          (this->FlipQuad({ quad[0], quad[1], quad[2], quad[3] }) ||
            this->RemoveDiagonal({ quad[0], quad[1], quad[2], quad[3] })))
        {
          ++flipped;
          ++M.Stats.flatGapsRemoved;
        }
        if (!M.Front->Face(s).alive)
        {
          break;
        }
      }
      if (!M.Front->Face(s).alive)
      {
        break;
      }
    }
  }
  return flipped;
}

std::vector<Id> CavityCloser::AbsorbFlatGapSide(const std::vector<Id>& region)
{
  const std::vector<Id> v = this->Vertices(region);
  if (region.size() != 4 || v.size() != 4)
  {
    return {};
  }
  const Vec3 &p0 = M.Points[v[0]], &p1 = M.Points[v[1]], &p2 = M.Points[v[2]], &p3 = M.Points[v[3]];
  if (exact::Orient3D(p0, p1, p2, p3) != 0 && RadiusRatio(p0, p1, p2, p3) >= FlatRadiusRatio)
  {
    return {}; // a tet-shaped hole: one tet fills it
  }
  // Take out the tets behind the two faces of one side (normals alike).
  auto normal = [&](Id slot) {
    const Tri& t = M.Front->Face(slot).tri;
    const Vec3 &a = M.Points[t[0]], &b = M.Points[t[1]], &c = M.Points[t[2]];
    const Vec3 u{ b[0] - a[0], b[1] - a[1], b[2] - a[2] }, w{ c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    return Vec3{ u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
  };
  for (std::size_t j = 1; j < 4; ++j)
  {
    const Vec3 n0 = normal(region[0]), nj = normal(region[j]);
    const FrontFace& f = M.Front->Face(region[0]);
    const FrontFace& g = M.Front->Face(region[j]);
    if (n0[0] * nj[0] + n0[1] * nj[1] + n0[2] * nj[2] > 0 && f.owner >= 0 && g.owner >= 0)
    {
      return this->Absorb({ f.owner, g.owner });
    }
  }
  return {};
}

std::vector<Id> CavityCloser::Absorb(const std::set<Id>& owners)
{
  std::vector<Id> verts;
  for (Id t : owners)
  {
    const Tet& tet = M.Tets.Vertices(t);
    verts.insert(verts.end(), tet.begin(), tet.end());
    M.RemoveTet(t);
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  return verts;
}

std::vector<Id> CavityCloser::Regrown(
  const std::vector<Id>& region, const std::vector<Id>& absorbed) const
{
  const std::vector<Id> alive = this->Alive(region);
  if (!alive.empty())
  {
    return this->Component(alive[0]);
  }
  for (Id v : absorbed)
  {
    const auto& incident = M.Front->Incident(v);
    if (!incident.empty())
    {
      return this->Component(*std::min_element(incident.begin(), incident.end()));
    }
  }
  return {};
}

bool CavityCloser::KernelPoint(const std::vector<Id>& faces, Vec3& point) const
{
  std::vector<Tri> tris;
  for (Id s : faces)
  {
    tris.push_back(M.Front->Face(s).tri);
  }
  // Any depth at all in the last resort: the exact test on the rounded centre decides.
  return this->AnyPositive ? KernelCentre(M.Points, tris, point, 0.0)
                           : KernelCentre(M.Points, tris, point);
}

bool CavityCloser::CarveWithPoint(const std::vector<Id>& faces)
{
  // Largest faces first: they leave the most room for a well-shaped tet.
  std::vector<std::pair<double, Id>> order;
  for (Id slot : faces)
  {
    const Tri& f = M.Front->Face(slot).tri;
    const Vec3 &a = M.Points[f[0]], &b = M.Points[f[1]], &c = M.Points[f[2]];
    const Vec3 u{ b[0] - a[0], b[1] - a[1], b[2] - a[2] }, w{ c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const Vec3 n{ u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    order.emplace_back(-std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), slot);
  }
  std::sort(order.begin(), order.end());
  for (const auto& entry : order)
  {
    if (this->PlaceIdealPoint(entry.second))
    {
      return true;
    }
  }
  return false;
}

bool CavityCloser::PlaceIdealPoint(Id slot)
{
  const Tri f = M.Front->Face(slot).tri;
  // Copies: the trial point below may move Points.
  const Vec3 a = M.Points[f[0]], b = M.Points[f[1]], c = M.Points[f[2]];
  const Vec3 u{ b[0] - a[0], b[1] - a[1], b[2] - a[2] }, w{ c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const Vec3 n{ u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0.0))
  {
    return false;
  }
  auto dist = [](const Vec3& p, const Vec3& q) {
    return std::sqrt(
      (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  };
  const double edge = (dist(a, b) + dist(b, c) + dist(c, a)) / 3.0;
  const Vec3 centre{ (a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0,
    (a[2] + b[2] + c[2]) / 3.0 };
  // sqrt(2/3) * edge is the height of the regular tetrahedron on an equilateral face; where
  // that collides, a flatter tet may still fit.
  for (double factor : { 0.8165, 0.55, 0.35, 0.2, 0.1 })
  {
    Vec3 p;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = centre[k] + factor * edge * n[k] / len;
    }
    if (exact::Orient3D(a, b, c, p) <= 0)
    {
      continue;
    }
    const Id s = M.AddPoint(p);
    if (!M.Intersects(Tet{ f[0], f[1], f[2], s }, { true, true, true, false }))
    {
      M.BuildTet(slot, s, TetOrigin::Steiner);
      ++this->PointsAdded;
      return true;
    }
    M.DropLastPoint();
  }
  return false;
}

bool CavityCloser::ConePieces(const std::vector<Id>& region)
{
  bool coned = false;
  for (std::vector<Id> rest = region; !(rest = this->Alive(rest)).empty();)
  {
    if (!this->ConeFromKernel(this->Component(rest[0])))
    {
      break;
    }
    coned = true;
  }
  return coned;
}

bool CavityCloser::ConeFromKernel(const std::vector<Id>& faces)
{
  Vec3 point;
  if (!this->KernelPoint(faces, point))
  {
    return false;
  }
  // A kernel of any depth is taken in the last resort; a tet whose radius ratio rounds to 0 is
  // still refused there, as everywhere.
  if (this->AnyPositive)
  {
    for (Id slot : faces)
    {
      const Tri& f = M.Front->Face(slot).tri;
      if (!(RadiusRatio(M.Points[f[0]], M.Points[f[1]], M.Points[f[2]], point) >= this->Accepted()))
      {
        return false;
      }
    }
  }
  const Id s = M.AddPoint(point);
  // The point sees every face, so the cone fills the cavity; the frontier test still guards
  // against anything else of the frontier reaching into it.
  for (Id slot : faces)
  {
    const Tri& f = M.Front->Face(slot).tri;
    std::array<bool, 4> newFace{ true, true, true, false };
    if (M.Intersects(Tet{ f[0], f[1], f[2], s }, newFace))
    {
      M.DropLastPoint();
      return false;
    }
  }
  for (Id slot : faces)
  {
    if (M.Front->Face(slot).alive)
    {
      M.BuildTet(slot, s, TetOrigin::Steiner);
    }
  }
  return true;
}

std::vector<Id> CavityCloser::AbsorbFaceNeighbours(const std::vector<Id>& region)
{
  std::set<Id> owners;
  for (Id s : region)
  {
    if (M.Front->Face(s).alive && M.Front->Face(s).owner >= 0)
    {
      owners.insert(M.Front->Face(s).owner);
    }
  }
  return this->Absorb(owners);
}

std::vector<Id> CavityCloser::AbsorbAround(const std::vector<Id>& cavity)
{
  const std::vector<Id> region = this->Alive(cavity);
  const std::vector<Id> verts = this->Vertices(region);
  std::set<Id> owners;
  // Walk the tets around each cavity vertex through their adjacency, starting from the tets
  // behind the cavity faces.
  std::vector<Id> stack;
  for (Id s : region)
  {
    if (M.Front->Face(s).owner >= 0)
    {
      stack.push_back(M.Front->Face(s).owner);
    }
  }
  while (!stack.empty())
  {
    const Id t = stack.back();
    stack.pop_back();
    if (!M.Tets.IsAlive(t) || !owners.insert(t).second)
    {
      continue;
    }
    for (int f = 0; f < 4; ++f)
    {
      const Id n = M.Tets.Neighbor(t, f);
      if (n < 0 || owners.count(n))
      {
        continue;
      }
      const Tet& nt = M.Tets.Vertices(n);
      for (Id v : nt)
      {
        if (std::binary_search(verts.begin(), verts.end(), v))
        {
          stack.push_back(n);
          break;
        }
      }
    }
  }
  return this->Absorb(owners);
}

std::string CavityCloser::Describe(const std::vector<Id>& region) const
{
  std::ostringstream os;
  os.precision(17);
  const std::vector<Id> verts = this->Vertices(region);
  os << "a cavity of " << Distinct(region).size() << " faces and " << verts.size() << " points could not be closed (points";
  for (std::size_t i = 0; i < verts.size() && i < 8; ++i)
  {
    const Vec3& p = M.Points[verts[i]];
    os << " " << verts[i] << " (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  }
  if (verts.size() > 8)
  {
    os << " ...";
  }
  os << ")";
  return os.str();
}

bool CavityCloser::CloseAll(std::string& error)
{
  Id seed = 0;
  while (M.Front->Count() > 0)
  {
    while (!M.Front->Face(seed).alive)
    {
      ++seed;
    }
    ++M.Stats.cavities;
    const Outcome outcome = this->Close(this->Component(seed), error);
    switch (outcome)
    {
      case Outcome::Direct:
        ++M.Stats.cavitiesClosedDirectly;
        break;
      case Outcome::Flip:
        ++M.Stats.cavitiesClosedByFlip;
        break;
      case Outcome::Steiner:
        ++M.Stats.cavitiesClosedBySteiner;
        break;
      case Outcome::Failed:
        return false;
    }
    seed = 0;
  }
  return true;
}

CavityCloser::Outcome CavityCloser::Close(std::vector<Id> region, std::string& error)
{
  bool flipped = false;
  bool coneUsed = false;
  int growth = 0;
  const Id pointsBefore = this->PointsAdded;
  const Id pointBudget = this->PointsAdded + 16 + static_cast<Id>(region.size());
  const std::size_t initialSize = region.size();
  for (;;)
  {
    if (M.Aborted())
    {
      error = "aborted";
      return Outcome::Failed;
    }
    const TetOrigin origin = flipped || growth > 0 ? TetOrigin::Flip : TetOrigin::Cavity;
    // Flat gaps first in a small cavity; a large one is mostly filled by its Delaunay cells first
    // (flipping there first cost the benchmark's ico-l its 61 s run: no mesh in 600 s).
    auto flipFlatGaps = [&]() {
      if (this->FlipFlatQuads(region) > 0)
      {
        flipped = true;
        region = this->StillOpen(region);
      }
    };
    if (region.size() <= SmallCavity)
    {
      flipFlatGaps();
      if (region.empty())
      {
        break;
      }
    }
    if (!flipped && growth == 0)
    {
      // A cavity that is nothing but a flat gap neither flip could remove.
      const std::vector<Id> absorbed = this->AbsorbFlatGapSide(region);
      if (!absorbed.empty())
      {
        flipped = true;
        region = this->Regrown(region, absorbed);
      }
    }
    if (region.size() > SmallCavity)
    {
      // Large: what the Delaunay cells cover first, then the small pieces left.
      M.FillByDelaunay(region, this->Accepted(), CavityFoldCosine);
      region = this->StillOpen(region);
      flipFlatGaps();
      if (region.empty())
      {
        break;
      }
    }
    this->FillFromVertices(region, origin);
    if (region.empty())
    {
      break;
    }
    if (!flipped && growth == 0)
    {
      const std::vector<Id> absorbed = this->AbsorbCoplanarNeighbours(region);
      if (!absorbed.empty())
      {
        flipped = true;
        region = this->Regrown(region, absorbed);
        continue;
      }
    }
    // What is left may be several pieces; a star-shaped one takes a single point in its kernel.
    const bool coned = this->ConePieces(region);
    coneUsed = coneUsed || coned;
    region = this->Alive(region);
    if (region.empty())
    {
      break;
    }
    if (coned)
    {
      continue;
    }
    // Growing: a crack where two parts of the front met, or a sliver over nearly coplanar input
    // faces, becomes an ordinary cavity once the tets next to it are taken out (first those
    // across its faces, then whole rings around its vertices); a small chunk of the shell is
    // star-shaped and takes one point.
    // Past a few hundred faces the cavity is no longer local and growing further only costs time.
    if (growth < M.Options.maximumCavityGrowth && region.size() <= 8 * initialSize + 400)
    {
      ++growth;
      ++M.Stats.cavityGrowths;
      const std::vector<Id> absorbed =
        growth == 1 ? this->AbsorbFaceNeighbours(region) : this->AbsorbAround(region);
      region = this->Regrown(region, absorbed);
      if (this->ConeFromKernel(region))
      {
        coneUsed = true;
        region.clear();
        break;
      }
      continue;
    }
    // Last resort: the front goes on inside the cavity, placing points where no vertex will do.
    if (this->PointsAdded < pointBudget)
    {
      this->FillFromVertices(region, TetOrigin::Steiner, pointBudget);
      if (region.empty())
      {
        break;
      }
    }
    // Last of all, tets flatter than flatRadiusRatio where only such tets close a small
    // cavity: from its own vertices, else from a point of a kernel thinner than the usual
    // minimum. Over two input faces that meet at nearly 180 degrees the only tet is a sliver on
    // both (segmentation surfaces: marching cubes of a mask, 2026-12-20: a cavity of four faces,
    // radius ratio 5e-7, every growth refilled the same way; elsewhere an octahedron whose
    // kernel is 9e-4 of its size deep), and failing the run for it cost 5-17 more runs. The tets
    // are exactly positive, and the sliver pass after meshing repairs them where it can
    // (SliverRemoval.h).
    if (Distinct(this->Alive(region)).size() <= SmallCavity)
    {
      this->AnyPositive = true;
      const Id tetsBefore = M.Tets.AliveCount();
      this->FillFromVertices(region, origin);
      coneUsed = this->ConePieces(region) || coneUsed;
      this->AnyPositive = false;
      M.Stats.lastResortTets += M.Tets.AliveCount() - tetsBefore;
      region = this->Alive(region);
      if (region.empty())
      {
        break;
      }
    }
    error = this->Describe(this->Alive(region));
    return Outcome::Failed;
  }
  if (this->PointsAdded > pointsBefore || coneUsed)
  {
    return Outcome::Steiner;
  }
  return flipped || growth > 0 ? Outcome::Flip : Outcome::Direct;
}

bool FrontMesher::CloseCavities(std::string& error)
{
  CavityCloser closer(*this);
  return closer.CloseAll(error);
}
}

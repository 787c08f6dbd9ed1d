// 2-3 flips, 3-2 flips and edge removal (rings of up to 7 tets), worst tetrahedron first.
//
// A flip replaces the tets around an interior face (2-3) or an interior edge with three tets
// around it (3-2) by the other tetrahedralization of the same convex set. The boundary is never
// involved: a 2-3 flip needs its face shared by two tets, a 3-2 flip needs its edge closed by a
// ring of three tets, so neither face nor edge lies on an input surface or the base ring.
#include "Improvement.h"

#include "Frontier.h"
#include "Predicates.h"
#include "Quality.h"
#include "QualityOrder.h"
#include "TetComplex.h"
#include "TetReplacement.h"

#include <algorithm>
#include <array>
#include <limits>

namespace myomesh
{
namespace
{
// When each vertex was last involved in a flip and when each tet last found none, counted in
// flips.
struct FlipHistory
{
  explicit FlipHistory(std::size_t points)
    : touchedAt(points, 0)
  {
  }
  long flips = 0;
  std::vector<long> touchedAt;
  std::vector<long> failedAt; // -1: not tried since it was made
  // Per tet and edge (in the order of Edges), when the ring around that edge last offered no
  // flip at all: -1 unknown, Boundary for an edge on the boundary (flips never reach it). Every
  // tet of a ring tried that ring again before (land-xl: a fifth of the Delaunay start went to
  // these walks, most of it waiting for memory); a ring changes only when a flip removes one of
  // its tets, and that touches both of the edge's vertices.
  static constexpr int Boundary = std::numeric_limits<int>::max();
  std::vector<std::array<int, 6>> ringFailedAt;
};

constexpr int Edges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

// The index in Edges of the edge between local vertices i and j.
int EdgeIndex(int i, int j)
{
  static const int index[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 }, { 2, 4, 5, -1 } };
  return index[i][j];
}

class FlipMesh : public EditableTets
{
public:
  using EditableTets::EditableTets;

  // The tet across face i of t, or -1 (boundary).
  Id Across(Id t, int i) const { return this->Neighbours[t][i]; }

  // Asks the memory for what Improve(t) reads first: t's own records (`neighbourhood` false), or
  // (true, once those have arrived) its neighbours' and its vertices'. The tets go worst first,
  // in no order in memory, and the searches spent most of their time waiting for these loads.
  void Prefetch(Id t, const FlipHistory& history, bool neighbourhood) const
  {
    const auto ask = [](const void* p) { __builtin_prefetch(p); };
    if (!neighbourhood)
    {
      ask(&this->T[t]);
      ask(&this->Neighbours[t]);
      if (static_cast<std::size_t>(t) < history.ringFailedAt.size())
      {
        ask(&history.ringFailedAt[t]);
        ask(&history.failedAt[t]);
      }
      return;
    }
    for (int i = 0; i < 4; ++i)
    {
      ask(&history.touchedAt[this->T[t][i]]);
      const Id n = this->Neighbours[t][i];
      if (n >= 0)
      {
        ask(&this->T[n]);
        ask(&this->Neighbours[n]);
      }
    }
  }

  // Tries every flip that involves t; applies the best if it raises the worst radius ratio.
  bool Improve(Id t, ImprovementStats& stats, FlipHistory& history)
  {
    history.failedAt.resize(this->T.size(), -1);
    history.ringFailedAt.resize(this->T.size(), { -1, -1, -1, -1, -1, -1 });
    const long failed = history.failedAt[t];
    if (failed >= 0)
    {
      bool moved = false;
      for (Id v : this->T[t])
      {
        moved = moved || history.touchedAt[v] > failed;
      }
      if (!moved)
      {
        return false;
      }
    }
    Candidate best;
    for (int i = 0; i < 4; ++i)
    {
      this->Try23(t, i, best);
    }
    for (int e = 0; e < 6; ++e)
    {
      const Id a = this->T[t][Edges[e][0]], b = this->T[t][Edges[e][1]];
      const int failedRing = history.ringFailedAt[t][e];
      if (failedRing >= 0 && std::min(history.touchedAt[a], history.touchedAt[b]) <= failedRing)
      {
        continue;
      }
      // Only a search that had nothing to beat shows that the ring offers no flip at all.
      const bool open = best.removed.empty();
      const RingOutcome outcome = this->Try32(t, a, b, best);
      if (outcome == RingOutcome::Boundary || (open && best.removed.empty()))
      {
        const int mark =
          outcome == RingOutcome::Boundary ? FlipHistory::Boundary : static_cast<int>(history.flips);
        for (Id r : this->Ring)
        {
          const Tet& rt = this->T[r];
          const int i = static_cast<int>(std::find(rt.begin(), rt.end(), a) - rt.begin());
          const int j = static_cast<int>(std::find(rt.begin(), rt.end(), b) - rt.begin());
          history.ringFailedAt[r][EdgeIndex(i, j)] = mark;
        }
      }
    }
    if (best.removed.empty())
    {
      history.failedAt[t] = history.flips;
      return false;
    }
    ++history.flips;
    for (Id r : best.removed)
    {
      for (Id v : this->T[r])
      {
        history.touchedAt[v] = history.flips;
      }
    }
    this->Replace(best.removed, best.added, TetOrigin::Improved);
    ++(best.removed.size() == 2 ? stats.flips23 : stats.flips32);
    if (best.removed.size() > 3)
    {
      ++stats.edgeRemovals;
    }
    return true;
  }

private:
  struct Candidate
  {
    double gain = 0.0; // new worst radius ratio minus old worst
    std::vector<Id> removed;
    std::vector<Tet> added;
  };

  // The radius ratios of the new tets are computed only while the choice is still open: most
  // candidates lose on their first or second tet.
  void Consider(const std::vector<Id>& removed, const std::vector<Tet>& added, Candidate& best) const
  {
    double before = this->Best;
    for (Id r : removed)
    {
      before = std::min(before, this->Quality[r]);
    }
    const double needed = std::max(1e-9, best.gain); // the gain must exceed this
    double after = this->Best;
    for (const Tet& n : added)
    {
      after = std::min(after, this->RR(n));
      if (!(after - before > needed))
      {
        return;
      }
    }
    const double gain = after - before;
    if (gain > 1e-9 && gain > best.gain)
    {
      best.gain = gain;
      best.removed = removed;
      best.added = added;
    }
  }

  void Try23(Id t, int i, Candidate& best) const
  {
    const Id n = this->Across(t, i);
    if (n < 0)
    {
      return;
    }
    const Tri f = OutwardFace(this->T[t], i);
    const Id d = this->T[t][i];
    Id e = -1;
    for (Id v : this->T[n])
    {
      if (v != f[0] && v != f[1] && v != f[2])
      {
        e = v;
      }
    }
    // Valid exactly when the segment d-e crosses the inside of the shared face: the three new
    // tets then have one orientation.
    int sign = 0;
    std::vector<Tet>& added = this->Added;
    added.clear();
    for (int k = 0; k < 3; ++k)
    {
      const Id x = f[k], y = f[(k + 1) % 3];
      const int o = exact::Orient3D(P[x], P[y], P[d], P[e]);
      if (o == 0 || (sign != 0 && o != sign))
      {
        return;
      }
      sign = o;
      added.push_back(o > 0 ? Tet{ x, y, d, e } : Tet{ y, x, d, e });
    }
    this->Pair.assign({ t, n });
    this->Consider(this->Pair, added, best);
  }

  // Edge removal: the n tets around an interior edge a-b (a closed ring, n = 3..7) are replaced by
  // 2(n-2) tets, a triangulation of the ring's polygon joined to a and to b. n = 3 is the 3-2
  // flip, n = 4 the 4-4 flip; for larger rings every fan of the polygon is tried.
  enum class RingOutcome
  {
    Boundary, // the edge is on the boundary: no ring
    Tried
  };

  RingOutcome Try32(Id t, Id a, Id b, Candidate& best) const
  {
    std::vector<Id>& ring = this->Ring;
    std::vector<Id>& polygon = this->Polygon; // the third vertex of each face crossed, in ring order
    ring.assign(1, t);
    polygon.clear();
    Id current = t;
    for (int step = 0; step <= MaximumRing; ++step)
    {
      const Tet& ct = this->T[current];
      Id next = -1;
      for (int i = 0; i < 4 && next < 0; ++i)
      {
        if (ct[i] == a || ct[i] == b)
        {
          continue;
        }
        const Id across = this->Across(current, i);
        if (across < 0)
        {
          return RingOutcome::Boundary;
        }
        if (ring.size() == 1 || across != ring[ring.size() - 2])
        {
          next = across;
          for (Id v : ct)
          {
            if (v != a && v != b && v != ct[i])
            {
              polygon.push_back(v);
            }
          }
        }
      }
      if (next < 0)
      {
        return RingOutcome::Tried;
      }
      if (next == t)
      {
        break;
      }
      ring.push_back(next);
      current = next;
    }
    const std::size_t n = ring.size();
    if (n < 3 || n > static_cast<std::size_t>(MaximumRing) || polygon.size() != n)
    {
      return RingOutcome::Tried;
    }
    // Every fan of the polygon (for n = 3 there is one triangle).
    for (std::size_t k = 0; k < (n == 3 ? 1 : n); ++k)
    {
      std::vector<Tet>& added = this->Added;
      added.clear();
      int signA = 0, signB = 0;
      bool valid = true;
      for (std::size_t m = 1; m + 1 < n && valid; ++m)
      {
        const Id p = polygon[k], q = polygon[(k + m) % n], r = polygon[(k + m + 1) % n];
        const int oa = exact::Orient3D(P[p], P[q], P[r], P[a]);
        const int ob = exact::Orient3D(P[p], P[q], P[r], P[b]);
        // a and b strictly on either side of every triangle, the same side for all of them.
        if (oa == 0 || ob == 0 || oa == ob || (signA != 0 && (oa != signA || ob != signB)))
        {
          valid = false;
          break;
        }
        signA = oa;
        signB = ob;
        added.push_back(oa > 0 ? Tet{ p, q, r, a } : Tet{ q, p, r, a });
        added.push_back(ob > 0 ? Tet{ p, q, r, b } : Tet{ q, p, r, b });
      }
      if (valid)
      {
        this->Consider(ring, added, best);
      }
    }
    return RingOutcome::Tried;
  }

  static constexpr int MaximumRing = 7;
  // Scratch lists of the candidate being built, kept to spare an allocation per candidate.
  mutable std::vector<Id> Ring, Polygon, Pair;
  mutable std::vector<Tet> Added;
};

}

namespace
{
ImprovementStats Flip(FlipMesh& mesh, std::size_t pointCount, double threshold, int maximumPasses,
  std::vector<TetNeighbours>* adjacency)
{
  ImprovementStats stats;
  stats.minimumRadiusRatioBefore = mesh.Worst();
  // A tet that found no flip finds none again until a flip touches one of its vertices (every
  // tet a flip of it would involve shares an edge with it), so it is not re-tried before that:
  // the same flips, without repeating the failed searches of earlier passes.
  FlipHistory history(pointCount);
  std::vector<std::pair<double, Id>> scratch;
  for (int pass = 0; pass < maximumPasses; ++pass)
  {
    std::vector<std::pair<double, Id>> order;
    for (Id t = 0; t < static_cast<Id>(mesh.Alive.size()); ++t)
    {
      if (mesh.Alive[t] && mesh.Quality[t] < threshold)
      {
        order.emplace_back(mesh.Quality[t], t);
      }
    }
    SortByQuality(order, scratch);
    bool changed = false;
    constexpr std::size_t Ahead = 8;
    for (std::size_t k = 0; k < order.size(); ++k)
    {
      if (k + 2 * Ahead < order.size())
      {
        mesh.Prefetch(order[k + 2 * Ahead].second, history, false);
      }
      if (k + Ahead < order.size())
      {
        mesh.Prefetch(order[k + Ahead].second, history, true);
      }
      const Id t = order[k].second;
      if (mesh.Alive[t] && mesh.Improve(t, stats, history))
      {
        changed = true;
      }
    }
    ++stats.passes;
    if (!changed)
    {
      break;
    }
  }
  stats.minimumRadiusRatioAfter = mesh.Worst();
  mesh.Compact(adjacency);
  return stats;
}
}

ImprovementStats ImproveByFlips(const std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, double threshold, int maximumPasses,
  std::vector<TetNeighbours>* adjacency)
{
  FlipMesh mesh(points, tets, origins, RadiusRatio, 1.0, adjacency);
  return Flip(mesh, points.size(), threshold, maximumPasses, adjacency);
}

ImprovementStats ImproveDihedralsByFlips(const std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, double threshold, int maximumPasses,
  std::vector<TetNeighbours>* adjacency)
{
  FlipMesh mesh(points, tets, origins, MinDihedralAngle, 180.0, adjacency);
  return Flip(mesh, points.size(), threshold, maximumPasses, adjacency);
}
}

// Why bisection of interior edges (rather than Delaunay insertion of points at circumcentres):
//  - it cannot break the mesh: the midpoint of an edge lies inside every tet around the edge, so
//    splitting them all through it leaves no hanging node and no inverted child (checked exactly
//    anyway, since the rounded midpoint is off the segment by an ulp), and no cavity has to be
//    searched or kept away from the boundary;
//  - an edge on no boundary face can be split without touching a boundary face, which is what
//    keeps the two surfaces exactly as they came;
//  - longest first, the split edge is the longest edge of most tets around it, so the children
//    keep the parent's shape (the argument of Rivara's bisection); the flips and the smoothing of
//    the new points that follow do the rest.
#include "EdgeSplitting.h"

#include "Predicates.h"
#include "Quality.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace myomesh
{
namespace
{
// An edge is split only when it is at least this fraction of the longest edge of every tet
// around it.
constexpr double LongestEdgeRatio = 0.75;

// See the quality guard in SplitLongInteriorEdges.
constexpr double GuardRadiusRatio = 0.2;

double Length2(const Vec3& p, const Vec3& q)
{
  return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
}
}

EdgeSplittingStats SplitLongInteriorEdges(std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, const std::vector<Tri>& boundaryFaces, double maximumEdgeLength,
  std::size_t maximumNumberOfTets)
{
  EdgeSplittingStats stats;
  if (!(maximumEdgeLength > 0.0))
  {
    return stats;
  }
  const double h = maximumEdgeLength;
  const double h2 = h * h;
  double floor = 1.0; // see the quality guard below
  double volume = 0.0;
  for (const Tet& t : tets)
  {
    const Vec3 &p0 = points[t[0]], &p1 = points[t[1]], &p2 = points[t[2]], &p3 = points[t[3]];
    floor = std::min(floor, RadiusRatio(p0, p1, p2, p3));
    volume += SignedVolume(p0, p1, p2, p3);
  }
  floor = std::max(floor, GuardRadiusRatio);
  // Refuse at once what would pass the bound: the volume over that of the regular tet with edge
  // H, times 2 (measured on the phantom: 1.8 times that estimate at H = 1 mm, 0.8 times at
  // 0.3 mm). Finding out by splitting took 218 s and 4.7 GB at H = 0.05 mm.
  stats.estimatedTets = static_cast<std::size_t>(
    std::min(1e18, std::max(2.0 * volume / (h * h * h / (6.0 * std::sqrt(2.0))), 0.0)));
  if (stats.estimatedTets > maximumNumberOfTets)
  {
    stats.stoppedBySize = true;
    return stats;
  }
  std::unordered_set<EdgeKey> boundaryEdges;
  for (const Tri& f : boundaryFaces)
  {
    for (int i = 0; i < 3; ++i)
    {
      boundaryEdges.insert(MakeEdgeKey(f[i], f[(i + 1) % 3]));
    }
  }
  std::unordered_map<EdgeKey, std::vector<Id>> edgeTets;
  auto forEachEdge = [](const Tet& t, auto&& visit) {
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        visit(t[i], t[j]);
      }
    }
  };
  // (squared length, smaller id, larger id): the longest first, ties by ids, so the order and
  // therefore the mesh are the same on every run.
  using Entry = std::tuple<double, Id, Id>;
  std::priority_queue<Entry> queue;
  auto consider = [&](Id a, Id b) {
    const double l2 = Length2(points[a], points[b]);
    if (l2 > h2 && !boundaryEdges.count(MakeEdgeKey(a, b)))
    {
      queue.emplace(l2, std::min(a, b), std::max(a, b));
    }
  };
  for (Id t = 0; t < static_cast<Id>(tets.size()); ++t)
  {
    forEachEdge(tets[t], [&](Id a, Id b) { edgeTets[MakeEdgeKey(a, b)].push_back(t); });
  }
  for (const auto& e : edgeTets)
  {
    consider(static_cast<Id>(e.first >> 32), static_cast<Id>(e.first & 0xffffffffu));
  }
  auto detach = [&](Id t) {
    forEachEdge(tets[t], [&](Id a, Id b) {
      std::vector<Id>& list = edgeTets[MakeEdgeKey(a, b)];
      list.erase(std::find(list.begin(), list.end(), t));
    });
  };
  auto attach = [&](Id t) { forEachEdge(tets[t], [&](Id a, Id b) { edgeTets[MakeEdgeKey(a, b)].push_back(t); }); };

  while (!queue.empty())
  {
    const auto [l2, a, b] = queue.top();
    queue.pop();
    const auto it = edgeTets.find(MakeEdgeKey(a, b));
    if (it == edgeTets.end() || it->second.empty())
    {
      continue; // already split (its halves are in the queue)
    }
    const std::vector<Id> star = it->second;
    // Only an edge close to the longest of every tet around it: cutting a tet across a short
    // edge while a long (boundary) edge stays makes needles and slivers, and repeating it next
    // to a surface whose edges may not be cut makes them flat (measured on the phantom with
    // H = 2 mm and no such rule: 89 686 tets, mean radius ratio 0.16, minimum 0).
    bool longest = true;
    for (Id t : star)
    {
      forEachEdge(tets[t], [&](Id u, Id v) {
        longest = longest && Length2(points[u], points[v]) <= l2 / (LongestEdgeRatio * LongestEdgeRatio);
      });
    }
    if (!longest)
    {
      ++stats.notLongest;
      continue;
    }
    if (tets.size() + star.size() > maximumNumberOfTets)
    {
      stats.stoppedBySize = true;
      break;
    }
    const Vec3& p = points[a];
    const Vec3& q = points[b];
    const Vec3 m{ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) };
    // Children: the tet with a moved to the midpoint (-1 stands for it), and with b moved there.
    // Quality guard: a child may be worse than its parents only while it stays at or above
    // `floor` (the mesh's worst tet before, but at least GuardRadiusRatio), so the splitting never
    // takes the worst tet of the mesh below min(its worst before, GuardRadiusRatio). Without it,
    // paper-quadric2 with H = 1.5 x the mean surface edge went from 10.4 to 5.4 degrees minimum
    // dihedral; with it, 10.4 stays (ico-m, whose tets are mediocre everywhere, then gets no
    // split at all).
    const auto at = [&](Id v) -> const Vec3& { return v < 0 ? m : points[v]; };
    std::vector<std::pair<Tet, Tet>> children;
    bool positive = true;
    double parents = 1.0, kids = 1.0;
    for (Id t : star)
    {
      Tet first = tets[t], second = tets[t];
      std::replace(first.begin(), first.end(), a, Id(-1));
      std::replace(second.begin(), second.end(), b, Id(-1));
      for (const Tet& c : { first, second })
      {
        positive = positive && exact::Orient3D(at(c[0]), at(c[1]), at(c[2]), at(c[3])) > 0;
        kids = std::min(kids, RadiusRatio(at(c[0]), at(c[1]), at(c[2]), at(c[3])));
      }
      const Tet& parent = tets[t];
      parents = std::min(parents,
        RadiusRatio(points[parent[0]], points[parent[1]], points[parent[2]], points[parent[3]]));
      children.emplace_back(first, second);
    }
    if (!positive || kids < std::min(parents, floor))
    {
      ++stats.refused;
      continue;
    }
    std::vector<Id> around; // every vertex of the star: each makes a new edge with the midpoint
    for (Id t : star)
    {
      around.insert(around.end(), tets[t].begin(), tets[t].end());
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    const Id mid = static_cast<Id>(points.size());
    points.push_back(m);
    std::vector<Id> made; // the children's slots
    for (std::size_t k = 0; k < star.size(); ++k)
    {
      const Id t = star[k];
      detach(t);
      std::replace(children[k].first.begin(), children[k].first.end(), Id(-1), mid);
      std::replace(children[k].second.begin(), children[k].second.end(), Id(-1), mid);
      tets[t] = children[k].first;
      origins[t] = TetOrigin::Refined;
      attach(t);
      tets.push_back(children[k].second);
      origins.push_back(TetOrigin::Refined);
      attach(static_cast<Id>(tets.size() - 1));
      made.push_back(t);
      made.push_back(static_cast<Id>(tets.size() - 1));
    }
    edgeTets.erase(MakeEdgeKey(a, b));
    ++stats.splitEdges;
    // The new edges at the midpoint, and the old edges of the children again: one passed over
    // for a longer edge of a tet it shares with this one may be the longest now.
    for (Id v : around)
    {
      consider(v, mid);
    }
    for (Id t : made)
    {
      forEachEdge(tets[t], [&](Id u, Id v) {
        if (u != mid && v != mid)
        {
          consider(u, v);
        }
      });
    }
  }
  return stats;
}
}

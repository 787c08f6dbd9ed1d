#include "Smoothing.h"

#include "Predicates.h"
#include "Quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace myomesh
{
namespace
{
// The worst measure of the star with point v at p when it exceeds `toBeat`; otherwise some value
// at most `toBeat` (-1 when a tet would not be positive). The tet `first` (the worst where v is
// now) is looked at first: most positions that do not raise it are known after one tet.
double StarQuality(std::vector<Vec3>& points, const std::vector<Tet>& tets,
  const std::vector<Id>& star, Id first, Id v, const Vec3& p, TetMeasure measure, double toBeat)
{
  const Vec3 saved = points[v];
  points[v] = p;
  double worst = std::numeric_limits<double>::max();
  const auto look = [&](Id t) {
    const Tet& k = tets[t];
    const Vec3 &a = points[k[0]], &b = points[k[1]], &c = points[k[2]], &d = points[k[3]];
    if (exact::Orient3D(a, b, c, d) <= 0)
    {
      worst = -1.0;
      return false;
    }
    worst = std::min(worst, measure(a, b, c, d));
    return worst > toBeat;
  };
  if (look(first))
  {
    for (Id t : star)
    {
      if (t != first && !look(t))
      {
        break;
      }
    }
  }
  points[v] = saved;
  return worst;
}
}

SmoothingStats SmoothInteriorPoints(std::vector<Vec3>& points, const std::vector<Tet>& tets,
  Id firstMovable, int maximumPasses, TetMeasure measure, double onlyBelow)
{
  SmoothingStats stats;
  const Id n = static_cast<Id>(points.size());
  if (firstMovable >= n)
  {
    return stats;
  }
  std::vector<std::vector<Id>> stars(static_cast<std::size_t>(n - firstMovable));
  for (Id t = 0; t < static_cast<Id>(tets.size()); ++t)
  {
    for (Id v : tets[t])
    {
      if (v >= firstMovable)
      {
        stars[v - firstMovable].push_back(t);
      }
    }
  }
  // When each point last moved and when each movable point last stayed, counted in moves: a
  // point that stayed stays again until a vertex of its star moves (everything it looks at is
  // in its star), so it is not looked at again before that.
  std::vector<Id> movedAt(static_cast<std::size_t>(n), -1);
  // Each tet's measure where its vertices are now, NaN until needed again after one of them
  // moved: every tet was measured again for each of its interior vertices, every pass.
  std::vector<double> measured(tets.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<Id> stayedAt(static_cast<std::size_t>(n - firstMovable), -1);
  Id moves = 0;
  for (int pass = 0; pass < maximumPasses; ++pass)
  {
    ++stats.passes;
    Id moved = 0;
    for (Id v = firstMovable; v < n; ++v)
    {
      const std::vector<Id>& star = stars[v - firstMovable];
      if (star.empty())
      {
        continue;
      }
      Id& stayed = stayedAt[v - firstMovable];
      if (stayed >= 0)
      {
        bool changed = false;
        for (std::size_t s = 0; s < star.size() && !changed; ++s)
        {
          for (Id u : tets[star[s]])
          {
            changed = changed || movedAt[u] >= stayed;
          }
        }
        if (!changed)
        {
          continue;
        }
      }
      stayed = moves;
      const Vec3 x = points[v];
      // The neighbours' mean, the worst tet (its quality is the star's), and the star's mean edge
      // to scale the steps. The mesh is valid, so every tet of the star is positive here.
      Vec3 mean{ 0, 0, 0 };
      int count = 0;
      double edge = 0.0, worstQuality = std::numeric_limits<double>::max();
      Id worst = star[0];
      for (Id t : star)
      {
        const Tet& k = tets[t];
        for (Id u : k)
        {
          if (u != v)
          {
            for (int i = 0; i < 3; ++i)
            {
              mean[i] += points[u][i];
            }
            ++count;
            edge += std::sqrt((points[u][0] - x[0]) * (points[u][0] - x[0]) +
              (points[u][1] - x[1]) * (points[u][1] - x[1]) + (points[u][2] - x[2]) * (points[u][2] - x[2]));
          }
        }
        if (std::isnan(measured[t]))
        {
          measured[t] = measure(points[k[0]], points[k[1]], points[k[2]], points[k[3]]);
        }
        const double q = measured[t];
        if (q < worstQuality)
        {
          worstQuality = q;
          worst = t;
        }
      }
      if (!(worstQuality < onlyBelow))
      {
        continue;
      }
      for (double& m : mean)
      {
        m /= count;
      }
      edge /= count;
      // Away from the face opposite v in its worst tet: that is what fattens a sliver at v.
      Tri opposite{};
      int j = 0;
      for (Id u : tets[worst])
      {
        if (u != v)
        {
          opposite[j++] = u;
        }
      }
      const Vec3 &a = points[opposite[0]], &b = points[opposite[1]], &c = points[opposite[2]];
      Vec3 normal{ (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
        (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) };
      const double length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
      const double side = (x[0] - a[0]) * normal[0] + (x[1] - a[1]) * normal[1] + (x[2] - a[2]) * normal[2];
      std::vector<Vec3> tries;
      for (double t : { 1.0, 0.5, 0.25 })
      {
        tries.push_back({ x[0] + t * (mean[0] - x[0]), x[1] + t * (mean[1] - x[1]), x[2] + t * (mean[2] - x[2]) });
      }
      if (length > 0.0 && side != 0.0)
      {
        const double s = side > 0.0 ? 1.0 : -1.0;
        for (double t : { 0.2, 0.1, 0.05 })
        {
          const double step = s * t * edge / length;
          tries.push_back({ x[0] + step * normal[0], x[1] + step * normal[1], x[2] + step * normal[2] });
        }
      }
      const double current = worstQuality;
      double best = current;
      Vec3 bestPosition = x;
      for (const Vec3& p : tries)
      {
        const double q = StarQuality(points, tets, star, worst, v, p, measure, best);
        if (q > best)
        {
          best = q;
          bestPosition = p;
        }
      }
      if (best > current)
      {
        points[v] = bestPosition;
        for (Id t : star)
        {
          measured[t] = std::numeric_limits<double>::quiet_NaN();
        }
        movedAt[v] = moves++;
        stayed = -1;
        ++moved;
      }
    }
    stats.moved += moved;
    if (moved == 0)
    {
      break;
    }
  }
  return stats;
}
}

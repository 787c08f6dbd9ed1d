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
// The worst measure of the star with point v at p, or -1 when a tet would not be positive.
double StarQuality(std::vector<Vec3>& points, const std::vector<Tet>& tets,
  const std::vector<Id>& star, Id v, const Vec3& p, TetMeasure measure)
{
  const Vec3 saved = points[v];
  points[v] = p;
  double worst = std::numeric_limits<double>::max();
  for (Id t : star)
  {
    const Tet& k = tets[t];
    const Vec3 &a = points[k[0]], &b = points[k[1]], &c = points[k[2]], &d = points[k[3]];
    if (exact::Orient3D(a, b, c, d) <= 0)
    {
      worst = -1.0;
      break;
    }
    worst = std::min(worst, measure(a, b, c, d));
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
        const double q = measure(points[k[0]], points[k[1]], points[k[2]], points[k[3]]);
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
        const double q = StarQuality(points, tets, star, v, p, measure);
        if (q > best)
        {
          best = q;
          bestPosition = p;
        }
      }
      if (best > current)
      {
        points[v] = bestPosition;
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

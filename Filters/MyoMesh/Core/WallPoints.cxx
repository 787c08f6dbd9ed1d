#include "WallPoints.h"

#include "Predicates.h"
#include "Quality.h"
#include "VectorMath.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

namespace myomesh
{
namespace
{
// The shell's triangles by grid cell, each in every cell its box grown by its clearance meets:
// a point's cell lists every triangle it could be too close to.
class TriangleGrid
{
public:
  TriangleGrid(const Shell& shell, const std::vector<double>& clearance, double cell, const Vec3& origin)
    : Cell(cell)
    , Origin(origin)
  {
    for (std::size_t f = 0; f < shell.faces.size(); ++f)
    {
      Vec3 lo, hi;
      BoundingBox(shell.points, shell.faces[f], lo, hi);
      std::array<long, 3> a, b;
      for (int k = 0; k < 3; ++k)
      {
        a[k] = this->Index(lo[k] - clearance[f], k);
        b[k] = this->Index(hi[k] + clearance[f], k);
      }
      for (long i = a[0]; i <= b[0]; ++i)
      {
        for (long j = a[1]; j <= b[1]; ++j)
        {
          for (long k = a[2]; k <= b[2]; ++k)
          {
            this->Cells[Key(i, j, k)].push_back(static_cast<Id>(f));
          }
        }
      }
    }
  }

  const std::vector<Id>* Near(const Vec3& p) const
  {
    const auto it = this->Cells.find(Key(this->Index(p[0], 0), this->Index(p[1], 1), this->Index(p[2], 2)));
    return it == this->Cells.end() ? nullptr : &it->second;
  }

private:
  long Index(double x, int axis) const { return static_cast<long>(std::floor((x - this->Origin[axis]) / this->Cell)); }
  static std::uint64_t Key(long i, long j, long k)
  {
    // 21 bits per axis: a grid of two million cells a side.
    const auto u = [](long x) { return static_cast<std::uint64_t>(x + (1L << 20)) & 0x1fffffu; };
    return (u(i) << 42) | (u(j) << 21) | u(k);
  }
  double Cell;
  Vec3 Origin;
  std::unordered_map<std::uint64_t, std::vector<Id>> Cells;
};
}

std::vector<Vec3> WallPoints(const Shell& shell, const std::vector<Vec3>& points,
  const std::vector<Tet>& tets, const WallPointOptions& options)
{
  std::vector<Vec3> wall;
  if (shell.faces.empty() || tets.empty() || !(options.spacing > 0.0))
  {
    return wall;
  }
  std::vector<double> edge(shell.faces.size()), clearance(shell.faces.size());
  for (std::size_t f = 0; f < shell.faces.size(); ++f)
  {
    const Tri& t = shell.faces[f];
    double sum = 0.0, shortest = 1e300;
    for (int k = 0; k < 3; ++k)
    {
      const double l = Norm(Sub(shell.points[t[k]], shell.points[t[(k + 1) % 3]]));
      sum += l;
      shortest = std::min(shortest, l);
    }
    edge[f] = sum / 3.0;
    clearance[f] = options.clearance * shortest;
  }
  std::vector<double> sorted = edge;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double a = options.spacing * sorted[sorted.size() / 2];
  if (!(a > 0.0))
  {
    return wall;
  }
  double volume = 0.0;
  for (const Tet& t : tets)
  {
    volume += SignedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
  }
  // Two lattice points per cube.
  if (!(2.0 * volume / (a * a * a) <= static_cast<double>(options.maximumPoints)))
  {
    return wall;
  }
  // The lattice's origin: off the shell's box corner by fractions of a cube no input shape is
  // likely to share, so that no lattice plane holds a row of surface points.
  Vec3 lo, hi;
  lo = hi = shell.points[0];
  for (const Vec3& p : shell.points)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  const Vec3 origin{ lo[0] - 0.3137 * a, lo[1] - 0.2719 * a, lo[2] - 0.4171 * a };
  const TriangleGrid grid(shell, clearance, 2.0 * a, origin);
  // (k, j, i, sublattice): the lattice order, the same on every run.
  using Key = std::tuple<long, long, long, int>;
  std::vector<std::pair<Key, Vec3>> found;
  for (const Tet& t : tets)
  {
    Vec3 tlo, thi;
    BoundingBox(points, t, tlo, thi);
    for (int s = 0; s < 2; ++s)
    {
      const double shift = 0.5 * s * a;
      std::array<long, 3> from, to;
      for (int k = 0; k < 3; ++k)
      {
        from[k] = static_cast<long>(std::ceil((tlo[k] - origin[k] - shift) / a));
        to[k] = static_cast<long>(std::floor((thi[k] - origin[k] - shift) / a));
      }
      for (long k = from[2]; k <= to[2]; ++k)
      {
        for (long j = from[1]; j <= to[1]; ++j)
        {
          for (long i = from[0]; i <= to[0]; ++i)
          {
            const Vec3 p{ origin[0] + shift + i * a, origin[1] + shift + j * a, origin[2] + shift + k * a };
            // Strictly inside: a point on a face is inside two tets or none, and a lattice point
            // so placed is dropped rather than found twice.
            if (!exact::StrictlyInsideTet(points[t[0]], points[t[1]], points[t[2]], points[t[3]], p))
            {
              continue;
            }
            bool clear = true;
            if (const std::vector<Id>* near = grid.Near(p))
            {
              for (Id f : *near)
              {
                const Tri& tri = shell.faces[f];
                if (SquaredDistanceToTriangle(p, shell.points[tri[0]], shell.points[tri[1]],
                      shell.points[tri[2]]) < clearance[f] * clearance[f])
                {
                  clear = false;
                  break;
                }
              }
            }
            if (clear)
            {
              found.emplace_back(Key(k, j, i, s), p);
            }
          }
        }
      }
    }
  }
  std::sort(found.begin(), found.end(),
    [](const std::pair<Key, Vec3>& x, const std::pair<Key, Vec3>& y) { return x.first < y.first; });
  wall.reserve(found.size());
  for (const auto& entry : found)
  {
    wall.push_back(entry.second);
  }
  return wall;
}
}

#include "WallPoints.h"

#include "Predicates.h"
#include "Quality.h"
#include "ShellRows.h"
#include "SurfaceEnclosure.h"
#include "VectorMath.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <unordered_map>

namespace myomesh
{
namespace
{
// Ids by grid cell, each in every cell its box meets: a point's cell lists every box that may
// hold it.
class BoxGrid
{
public:
  BoxGrid(double cell, const Vec3& origin)
    : Cell(cell)
    , Origin(origin)
  {
  }

  void Add(Id id, const Vec3& lo, const Vec3& hi, double grow)
  {
    std::array<long, 3> a, b;
    for (int k = 0; k < 3; ++k)
    {
      a[k] = this->Index(lo[k] - grow, k);
      b[k] = this->Index(hi[k] + grow, k);
    }
    for (long i = a[0]; i <= b[0]; ++i)
    {
      for (long j = a[1]; j <= b[1]; ++j)
      {
        for (long k = a[2]; k <= b[2]; ++k)
        {
          this->Cells[Key(i, j, k)].push_back(id);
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

// The point over the short edge of a needle triangle (longest edge at least `ratio` times the
// shortest, largest angle at most `angle` degrees), `height` times that edge inside; false for
// any other triangle.
bool NeedlePoint(const Vec3& a, const Vec3& b, const Vec3& c, double ratio, double angle,
  double height, Vec3& point, double& shortest)
{
  const std::array<const Vec3*, 3> v{ &a, &b, &c };
  std::array<double, 3> length; // edge k runs from vertex k to vertex k + 1
  for (int k = 0; k < 3; ++k)
  {
    length[k] = Norm(Sub(*v[(k + 1) % 3], *v[k]));
  }
  const int s = static_cast<int>(std::min_element(length.begin(), length.end()) - length.begin());
  const int l = static_cast<int>(std::max_element(length.begin(), length.end()) - length.begin());
  shortest = length[s];
  const double longest = length[l];
  const double p = length[(l + 1) % 3], q = length[(l + 2) % 3];
  // The largest angle is opposite the longest edge (law of cosines).
  const double cosine = (p * p + q * q - longest * longest) / (2.0 * p * q);
  const Vec3 n = Cross(Sub(b, a), Sub(c, a));
  const double area = Norm(n);
  if (!(area > 0.0) || longest < ratio * shortest ||
    cosine < std::cos(angle * 3.14159265358979323846 / 180.0))
  {
    return false;
  }
  const Vec3 &u = *v[s], &w = *v[(s + 1) % 3];
  for (int k = 0; k < 3; ++k)
  {
    // The shell's faces are oriented out of the myocardium: inside is against the normal.
    point[k] = 0.5 * (u[k] + w[k]) - height * shortest * n[k] / area;
  }
  return true;
}
}

std::vector<Vec3> WallPoints(const Shell& shell, const WallPointOptions& options)
{
  std::vector<Vec3> wall;
  if (shell.faces.empty() || !(options.spacing > 0.0))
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
  const double volume = SignedVolume(shell.points, shell.faces, {}).volume;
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
  BoxGrid grid(2.0 * a, origin);
  for (std::size_t f = 0; f < shell.faces.size(); ++f)
  {
    Vec3 flo, fhi;
    BoundingBox(shell.points, shell.faces[f], flo, fhi);
    grid.Add(static_cast<Id>(f), flo, fhi, clearance[f]);
  }
  const auto clear = [&](const Vec3& p) {
    if (const std::vector<Id>* near = grid.Near(p))
    {
      for (Id f : *near)
      {
        const Tri& tri = shell.faces[f];
        if (SquaredDistanceToTriangle(p, shell.points[tri[0]], shell.points[tri[1]],
              shell.points[tri[2]]) < clearance[f] * clearance[f])
        {
          return false;
        }
      }
    }
    return true;
  };
  // (k, j, i, sublattice): the lattice order, the same on every run. Row by row along x: the
  // faces a row crosses are found once, and only its points near where it is inside are tried
  // (a thin wall in a large box would otherwise test the whole box).
  const ShellRows rows(shell.points, shell.faces, 2.0 * a);
  using Key = std::tuple<long, long, long, int>;
  std::vector<std::pair<Key, Vec3>> found;
  for (int s = 0; s < 2; ++s)
  {
    const double shift = 0.5 * s * a;
    const auto first = [&](int axis) {
      return static_cast<long>(std::ceil((lo[axis] - origin[axis] - shift) / a));
    };
    const auto last = [&](int axis) {
      return static_cast<long>(std::floor((hi[axis] - origin[axis] - shift) / a));
    };
    for (long k = first(2); k <= last(2); ++k)
    {
      for (long j = first(1); j <= last(1); ++j)
      {
        const double y = origin[1] + shift + j * a, z = origin[2] + shift + k * a;
        const ShellRows::Row row = rows.At(y, z);
        // The points within a step of where the row is inside (ascending, each tried once).
        long next = std::numeric_limits<long>::min();
        for (const auto& span : rows.InsideSpans(row))
        {
          const long from = std::max(next,
            static_cast<long>(std::floor((span.first - origin[0] - shift) / a)) - 1);
          const long to = static_cast<long>(std::ceil((span.second - origin[0] - shift) / a)) + 1;
          for (long i = from; i <= to; ++i)
          {
            const Vec3 p{ origin[0] + shift + i * a, y, z };
            if (rows.Side(row, p) > 0 && clear(p))
            {
              found.emplace_back(Key(k, j, i, s), p);
            }
          }
          next = std::max(next, to + 1);
        }
      }
    }
  }
  std::sort(found.begin(), found.end(),
    [](const std::pair<Key, Vec3>& x, const std::pair<Key, Vec3>& y) { return x.first < y.first; });
  // A point over the short edge of each needle triangle (the fans at the apex of a surface made
  // of rings), inside the shell and clear of every triangle; the lattice points closer to it
  // than its clearance go.
  std::vector<Vec3> needles;
  std::vector<double> reach;
  if (options.needleRatio > 0.0)
  {
    for (const Tri& tri : shell.faces)
    {
      Vec3 p;
      double shortest = 0.0;
      if (NeedlePoint(shell.points[tri[0]], shell.points[tri[1]], shell.points[tri[2]],
            options.needleRatio, options.needleAngle, options.needleHeight, p, shortest) &&
        rows.Side(p) > 0 && clear(p))
      {
        needles.push_back(p);
        reach.push_back(options.clearance * shortest);
      }
    }
  }
  BoxGrid crowding(2.0 * a, origin);
  for (std::size_t i = 0; i < needles.size(); ++i)
  {
    crowding.Add(static_cast<Id>(i), needles[i], needles[i], reach[i]);
  }
  wall.reserve(found.size() + needles.size());
  for (const auto& entry : found)
  {
    const std::vector<Id>* near = crowding.Near(entry.second);
    const bool crowded = near && std::any_of(near->begin(), near->end(), [&](Id i) {
      const Vec3 d = Sub(entry.second, needles[i]);
      return Dot(d, d) < reach[i] * reach[i];
    });
    if (!crowded)
    {
      wall.push_back(entry.second);
    }
  }
  wall.insert(wall.end(), needles.begin(), needles.end());
  return wall;
}
}

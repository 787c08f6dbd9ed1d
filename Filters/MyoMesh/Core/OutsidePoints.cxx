#include "OutsidePoints.h"

#include "Predicates.h"
#include "VectorMath.h"

#include <algorithm>
#include <cmath>

namespace myomesh
{
namespace
{
// The direction of largest spread of the points, by power iteration on their covariance from
// a fixed start (deterministic; any unit vector will do where the spread is the same in every
// direction).
Vec3 PrincipalAxis(const std::vector<Vec3>& points, const Vec3& mean)
{
  double c[3][3] = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } };
  for (const Vec3& p : points)
  {
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        c[i][j] += (p[i] - mean[i]) * (p[j] - mean[j]);
      }
    }
  }
  Vec3 axis{ 0.2672612419124244, 0.5345224838248488, 0.8017837257372732 };
  for (int step = 0; step < 50; ++step)
  {
    Vec3 next{ 0, 0, 0 };
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        next[i] += c[i][j] * axis[j];
      }
    }
    const double length = Norm(next);
    if (!(length > 0.0))
    {
      break;
    }
    axis = { next[0] / length, next[1] / length, next[2] / length };
  }
  return axis;
}

// +1 or -1 when the segment p-q crosses triangle t through its inside (the side q is on), 0 when
// it misses it, 2 when it meets an edge or a vertex or lies in its plane.
int Crossing(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const int sp = exact::Orient3D(a, b, c, p), sq = exact::Orient3D(a, b, c, q);
  if (sp == 0 || sq == 0)
  {
    return sp == sq ? 2 : (sp == 0 ? 2 : 0); // p in the plane: on it or not, unsafe either way
  }
  if (sp == sq)
  {
    return 0;
  }
  const int s0 = exact::Orient3D(p, q, a, b), s1 = exact::Orient3D(p, q, b, c),
            s2 = exact::Orient3D(p, q, c, a);
  if ((s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0))
  {
    return sq;
  }
  if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0))
  {
    return 2; // through an edge or a vertex
  }
  return 0;
}
}

std::vector<Vec3> OutsidePoints(const std::vector<Vec3>& points, const std::vector<Tri>& faces)
{
  std::vector<Vec3> found;
  if (points.size() < 4 || faces.empty())
  {
    return found;
  }
  Vec3 mean{ 0, 0, 0 }, lo = points[0], hi = points[0];
  for (const Vec3& p : points)
  {
    for (int k = 0; k < 3; ++k)
    {
      mean[k] += p[k] / static_cast<double>(points.size());
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  const Vec3 axis = PrincipalAxis(points, mean);
  double spread = 0.0;
  for (const Vec3& p : points)
  {
    const double s = Dot(Sub(p, mean), axis);
    spread += s * s / static_cast<double>(points.size());
  }
  spread = std::sqrt(spread);
  const double beyond = hi[0] + (hi[0] - lo[0]) + 1.0;
  for (double k : { 0.0, -0.5, 0.5, -1.0, 1.0, -1.5, 1.5 })
  {
    const Vec3 p{ mean[0] + k * spread * axis[0], mean[1] + k * spread * axis[1],
      mean[2] + k * spread * axis[2] };
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      continue;
    }
    bool clear = true;
    for (const Vec3& s : points)
    {
      const Vec3 d = Sub(s, p);
      if (!(Dot(d, d) >= 0.0625 * spread * spread))
      {
        clear = false;
        break;
      }
    }
    // Along +x: only faces whose y and z ranges hold p's can meet the segment.
    const Vec3 q{ beyond, p[1], p[2] };
    int crossings = 0;
    for (std::size_t f = 0; f < faces.size() && clear; ++f)
    {
      const Vec3 &a = points[faces[f][0]], &b = points[faces[f][1]], &c = points[faces[f][2]];
      if (std::max({ a[0], b[0], c[0] }) < p[0] || std::min({ a[1], b[1], c[1] }) > p[1] ||
        std::max({ a[1], b[1], c[1] }) < p[1] || std::min({ a[2], b[2], c[2] }) > p[2] ||
        std::max({ a[2], b[2], c[2] }) < p[2])
      {
        continue;
      }
      const int crossing = Crossing(p, q, a, b, c);
      if (crossing == 2)
      {
        clear = false;
      }
      crossings += crossing != 0;
    }
    if (clear && crossings % 2 == 0)
    {
      found.push_back(p);
    }
  }
  return found;
}
}

#include "OutsidePoints.h"

#include "Predicates.h"
#include "ShellParity.h"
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
}

std::vector<Vec3> OutsidePoints(const std::vector<Vec3>& points, const std::vector<Tri>& faces)
{
  std::vector<Vec3> found;
  if (points.size() < 4 || faces.empty())
  {
    return found;
  }
  Vec3 mean{ 0, 0, 0 };
  for (const Vec3& p : points)
  {
    for (int k = 0; k < 3; ++k)
    {
      mean[k] += p[k] / static_cast<double>(points.size());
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
  // Along +x only: that ray decides which candidates pass, and with them the cells; the other
  // rays would let others through where +x meets an edge.
  const ShellParity parity(points, points.size(), faces);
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
    if (clear && parity.RaySide(p, 0, 1) > 0)
    {
      found.push_back(p);
    }
  }
  return found;
}
}

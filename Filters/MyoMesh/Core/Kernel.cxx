#include "Kernel.h"

#include "Predicates.h"
#include "VectorMath.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <algorithm>
#include <cmath>

namespace myomesh
{
bool KernelCentre(
  const std::vector<Vec3>& points, const std::vector<Tri>& faces, Vec3& centre, double minimumDepth)
{
  // Maximise t with n_i . x - t >= n_i . p_i, |n_i| = 1. The local frame keeps the LP well posed
  // at any offset or scale of the input.
  std::vector<Id> verts;
  for (const Tri& f : faces)
  {
    verts.insert(verts.end(), f.begin(), f.end());
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  if (verts.empty())
  {
    return false;
  }
  Vec3 origin{ 0, 0, 0 };
  for (Id v : verts)
  {
    for (int k = 0; k < 3; ++k)
    {
      origin[k] += points[v][k] / static_cast<double>(verts.size());
    }
  }
  double scale = 0.0;
  for (Id v : verts)
  {
    for (int k = 0; k < 3; ++k)
    {
      scale = std::max(scale, std::abs(points[v][k] - origin[k]));
    }
  }
  if (!(scale > 0.0))
  {
    return false;
  }
  auto local = [&](Id v) {
    Vec3 q;
    for (int k = 0; k < 3; ++k)
    {
      q[k] = (points[v][k] - origin[k]) / scale;
    }
    return q;
  };
  using Program = CGAL::Quadratic_program<double>;
  Program lp(CGAL::LARGER, false, 0, false, 0);
  int row = 0;
  for (const Tri& f : faces)
  {
    const Vec3 a = local(f[0]), b = local(f[1]), c = local(f[2]);
    Vec3 n = Cross(Sub(b, a), Sub(c, a));
    const double len = Norm(n);
    if (!(len > 0.0))
    {
      return false;
    }
    for (int k = 0; k < 3; ++k)
    {
      n[k] /= len;
      lp.set_a(k, row, n[k]);
    }
    lp.set_a(3, row, -1.0);
    lp.set_b(row, Dot(n, a));
    ++row;
  }
  lp.set_l(3, true, 0.0);
  lp.set_u(3, true, 1.0);
  lp.set_c(3, -1.0);
  const auto solution = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (!solution.is_optimal())
  {
    return false;
  }
  double x[4];
  int k = 0;
  for (auto it = solution.variable_values_begin(); it != solution.variable_values_end() && k < 4;
       ++it, ++k)
  {
    x[k] = CGAL::to_double(*it);
  }
  // A thinner kernel would only give flat tets.
  if (k < 4 || !(x[3] > minimumDepth))
  {
    return false;
  }
  for (int d = 0; d < 3; ++d)
  {
    centre[d] = origin[d] + scale * x[d];
  }
  // The centre was rounded: only the exact test decides.
  for (const Tri& f : faces)
  {
    if (exact::Orient3D(points[f[0]], points[f[1]], points[f[2]], centre) <= 0)
    {
      return false;
    }
  }
  return true;
}
}

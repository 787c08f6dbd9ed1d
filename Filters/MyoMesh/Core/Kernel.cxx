#include "Kernel.h"

#include "Predicates.h"
#include "Quality.h"
#include "VectorMath.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace myomesh
{
double DualDepthBound(const std::vector<Vec3>& n, const std::vector<double>& b, double* primal)
{
  // The dual: min { -b . y + y_cap : sum y_i n_i = 0, sum y_i + y_cap = 1, y >= 0 }, solved by
  // a small simplex in doubles (two phases, Bland's rule); any y >= 0 bounds the depth from
  // above (weak duality), and the residual of y's equations pays for its rounding.
  const std::size_t m = n.size() + 1;      // the faces' y, then y_cap
  const std::size_t cols = m + 4 + 1;      // + 4 artificials + right-hand side
  std::vector<double> T(5 * cols, 0.0);    // rows 0-3: the equations, row 4: the objective
  auto at = [&](std::size_t r, std::size_t c) -> double& { return T[r * cols + c]; };
  for (std::size_t j = 0; j < m; ++j)
  {
    for (int k = 0; k < 3; ++k)
    {
      at(k, j) = j + 1 < m ? n[j][k] : 0.0;
    }
    at(3, j) = 1.0;
  }
  at(3, cols - 1) = 1.0;
  std::vector<std::size_t> basis(4);
  for (std::size_t r = 0; r < 4; ++r)
  {
    at(r, m + r) = 1.0;
    basis[r] = m + r;
  }
  auto pivot = [&](std::size_t r, std::size_t c) {
    const double p = at(r, c);
    for (std::size_t j = 0; j < cols; ++j)
    {
      at(r, j) /= p;
    }
    for (std::size_t i = 0; i < 5; ++i)
    {
      if (i != r && at(i, c) != 0.0)
      {
        const double f = at(i, c);
        for (std::size_t j = 0; j < cols; ++j)
        {
          at(i, j) -= f * at(r, j);
        }
      }
    }
    basis[r] = c;
  };
  // Reduced costs in row 4 for cost vector `cost` over the columns usable (< `usable`).
  auto price = [&](const std::vector<double>& cost) {
    for (std::size_t j = 0; j < cols; ++j)
    {
      at(4, j) = j + 1 < cols ? cost[j] : 0.0;
    }
    for (std::size_t r = 0; r < 4; ++r)
    {
      const double cb = cost[basis[r]];
      for (std::size_t j = 0; j < cols; ++j)
      {
        at(4, j) -= cb * at(r, j);
      }
    }
  };
  auto run = [&](std::size_t usable) {
    constexpr double eps = 1e-12;
    for (int step = 0; step < 500; ++step)
    {
      std::size_t enter = cols;
      for (std::size_t j = 0; j < usable && enter == cols; ++j)
      {
        if (at(4, j) < -eps)
        {
          enter = j;
        }
      }
      if (enter == cols)
      {
        return true;
      }
      std::size_t leave = 4;
      double best = 0.0;
      for (std::size_t r = 0; r < 4; ++r)
      {
        if (at(r, enter) > eps)
        {
          const double ratio = at(r, cols - 1) / at(r, enter);
          if (leave == 4 || ratio < best || (ratio == best && basis[r] < basis[leave]))
          {
            leave = r;
            best = ratio;
          }
        }
      }
      if (leave == 4)
      {
        return false; // unbounded: cannot be for these programs
      }
      pivot(leave, enter);
    }
    return false;
  };
  std::vector<double> cost(cols, 0.0);
  for (std::size_t r = 0; r < 4; ++r)
  {
    cost[m + r] = 1.0;
  }
  price(cost);
  if (!run(m + 4) || at(4, cols - 1) < -1e-9) // phase 1 left an artificial above zero
  {
    return std::numeric_limits<double>::infinity();
  }
  std::fill(cost.begin(), cost.end(), 0.0);
  for (std::size_t j = 0; j + 1 < m; ++j)
  {
    cost[j] = -b[j];
  }
  cost[m - 1] = 1.0;
  for (std::size_t r = 0; r < 4; ++r)
  {
    if (basis[r] >= m)
    {
      return std::numeric_limits<double>::infinity(); // a degenerate artificial left: give up
    }
  }
  price(cost);
  if (!run(m))
  {
    return std::numeric_limits<double>::infinity();
  }
  // The simplex multipliers of the four equations, the reduced costs of the artificials' columns
  // negated, solve the dual of this program: the primal, x = -pi_xyz and t = pi_4.
  if (primal)
  {
    for (std::size_t r = 0; r < 3; ++r)
    {
      primal[r] = at(4, m + r);
    }
    primal[3] = -at(4, m + 3);
  }
  // y from the basis, clipped at 0; the bound and the residual of its equations.
  std::vector<double> y(m, 0.0);
  for (std::size_t r = 0; r < 4; ++r)
  {
    y[basis[r]] = std::max(0.0, at(r, cols - 1));
  }
  double bound = y[m - 1], residual = 0.0;
  double eq[4] = { 0.0, 0.0, 0.0, -1.0 };
  for (std::size_t j = 0; j + 1 < m; ++j)
  {
    bound -= b[j] * y[j];
    for (int k = 0; k < 3; ++k)
    {
      eq[k] += y[j] * n[j][k];
    }
    eq[3] += y[j];
  }
  eq[3] += y[m - 1];
  for (double e : eq)
  {
    residual += std::abs(e);
  }
  return bound + residual;
}

namespace
{
// The centre x of the local frame back in the input's, and the exact test that decides, since
// it was rounded: strictly on the inner side of every face.
bool Inside(const std::vector<Vec3>& points, const std::vector<Tri>& faces, const Vec3& origin,
  double scale, const double* x, Vec3& centre)
{
  for (int d = 0; d < 3; ++d)
  {
    centre[d] = origin[d] + scale * x[d];
  }
  for (const Tri& f : faces)
  {
    if (exact::Orient3D(points[f[0]], points[f[1]], points[f[2]], centre) <= 0)
    {
      return false;
    }
  }
  return true;
}

// From an optimum x (depth t), towards the vertices' centroid (the frame's origin) as far as the
// depth stays at least `keep` * t. The optimum is a vertex of the set of optima, which can be
// a flat polygon or segment (a flat box's), so the optimum lies next to a face and the cone
// from it has a flat tet there; measured on 101 default runs (see the README), keeping 90 % of the depth gave a
// higher mean radius ratio on 77 and fewer tets under 10 degrees on 71 (worse on 11 and 7).
constexpr double KeptDepth = 0.9;

// The depth of x, the distance to its nearest face plane in the frame (negative outside).
double Depth(const std::vector<Vec3>& n, const std::vector<double>& b, const double* x)
{
  double depth = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n.size(); ++i)
  {
    depth = std::min(depth, n[i][0] * x[0] + n[i][1] * x[1] + n[i][2] * x[2] - b[i]);
  }
  return depth;
}

void TowardsCentroid(
  const std::vector<Vec3>& n, const std::vector<double>& b, double* x, double keep)
{
  const double t = x[3];
  double lambda = 1.0;
  for (std::size_t i = 0; i < n.size(); ++i)
  {
    // depth_i(l) = n . (1 - l) x - b = (s - b) - l s, which must stay >= keep * t.
    const double s = n[i][0] * x[0] + n[i][1] * x[1] + n[i][2] * x[2];
    if (s > 0.0)
    {
      lambda = std::min(lambda, std::max(0.0, (s - b[i] - keep * t) / s));
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    x[k] *= 1.0 - lambda;
  }
}

// The optimum x (depth x[3] > 0) moved towards the centroid, or where that point fails the exact
// test, x itself: the centre, if either passes.
bool CentreFrom(const std::vector<Vec3>& points, const std::vector<Tri>& faces,
  const Vec3& origin, double scale, const std::vector<Vec3>& normals,
  const std::vector<double>& offsets, const double* x, double minimumDepth, Vec3& centre)
{
  double moved[4] = { x[0], x[1], x[2], x[3] };
  TowardsCentroid(normals, offsets, moved, std::max(KeptDepth, minimumDepth / x[3]));
  return Inside(points, faces, origin, scale, moved, centre) ||
    Inside(points, faces, origin, scale, x, centre);
}
}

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
  std::vector<Vec3> normals;
  std::vector<double> offsets;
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
    }
    normals.push_back(n);
    offsets.push_back(Dot(n, a));
  }
  // The exact LP was most of the sliver pass (26 % of the default run on the shared land-xl).
  // Where the faces close a polyhedron, the kernel lies inside it, so |x| <= 1 in this frame,
  // and the doubles' simplex on the LP's dual bounds the depth (to the rounding of the bound's
  // own sum, far below the margin here): a bound below the depth asked for means the exact LP
  // would find no kernel or one too thin, the same answer, sooner. The same simplex gives a
  // primal centre; where that centre is deep enough and passes the exact test below, it is as
  // good an answer as the exact LP's (rounded to doubles as well, and tested the same way). The
  // exact LP runs only where neither decides.
  const bool closed = ClosedSurface(faces);
  double primal[4] = { 0.0, 0.0, 0.0, -1.0 };
  const double bound =
    closed ? DualDepthBound(normals, offsets, primal) : std::numeric_limits<double>::infinity();
  if (minimumDepth > 0.0 && bound < (1.0 - 1e-6) * minimumDepth)
  {
    return false;
  }
  // The simplex's own t is not trusted: on degenerate programs (faces in one plane) a pivot on
  // a rounded zero leaves x off by far more than its t says (a review found centres at half the
  // depth claimed). The depth of x itself, from the faces, is what is asked for.
  if (std::isfinite(bound))
  {
    primal[3] = Depth(normals, offsets, primal);
    if (primal[3] > minimumDepth && CentreFrom(points, faces, origin, scale, normals,
                                      offsets, primal, minimumDepth, centre))
    {
      return true;
    }
  }
  // The same program, exactly (built only here: it is run on a few calls in ten thousand).
  CGAL::Quadratic_program<double> lp(CGAL::LARGER, false, 0, false, 0);
  for (std::size_t i = 0; i < normals.size(); ++i)
  {
    const int row = static_cast<int>(i);
    for (int k = 0; k < 3; ++k)
    {
      lp.set_a(k, row, normals[i][k]);
    }
    lp.set_a(3, row, -1.0);
    lp.set_b(row, offsets[i]);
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
  return CentreFrom(
    points, faces, origin, scale, normals, offsets, x, minimumDepth, centre);
}

double ConeQuality(
  const std::vector<Vec3>& points, const std::vector<Tri>& faces, const Vec3& apex, Id skip)
{
  double worst = 1.0;
  for (const Tri& f : faces)
  {
    if (f[0] == skip || f[1] == skip || f[2] == skip)
    {
      continue;
    }
    const Vec3 &a = points[f[0]], &b = points[f[1]], &c = points[f[2]];
    if (exact::Orient3D(a, b, c, apex) <= 0)
    {
      return -1.0;
    }
    worst = std::min(worst, RadiusRatio(a, b, c, apex));
  }
  return worst;
}
}

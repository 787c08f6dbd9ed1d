#include "ShellRows.h"

#include "Predicates.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace myomesh
{
namespace
{
using Vec2 = std::array<double, 2>;

Vec2 Project(const Vec3& p)
{
  return { p[1], p[2] };
}

// The orientation of (u, v, p) with p moved to (p + e, p + e^2) for an infinitesimal e: never
// 0 for u != v. Its expansion is orient(u, v, p) + e (u.z - v.z) + e^2 (v.y - u.y), and the
// signs of those differences of doubles are exact.
int PerturbedOrient(const Vec2& u, const Vec2& v, const Vec2& p)
{
  const int o = exact::Orient2D(u, v, p);
  if (o != 0)
  {
    return o;
  }
  if (u[1] != v[1])
  {
    return u[1] > v[1] ? 1 : -1;
  }
  return v[0] > u[0] ? 1 : -1;
}
}

ShellRows::ShellRows(const std::vector<Vec3>& points, const std::vector<Tri>& faces, double cell)
  : Points(points)
  , Faces(faces)
{
  if (points.empty())
  {
    return;
  }
  double hi[2] = { points[0][1], points[0][2] };
  this->Lo[0] = hi[0];
  this->Lo[1] = hi[1];
  for (const Vec3& p : points)
  {
    for (int k = 0; k < 2; ++k)
    {
      this->Lo[k] = std::min(this->Lo[k], p[k + 1]);
      hi[k] = std::max(hi[k], p[k + 1]);
    }
  }
  // Never many more cells than faces: a few tiny triangles in a huge box would cost memory.
  this->Cell = cell > 0.0 ? cell : 1.0;
  const double most = 4.0 * static_cast<double>(faces.size()) + 4096.0;
  while ((std::floor((hi[0] - this->Lo[0]) / this->Cell) + 1.0) *
      (std::floor((hi[1] - this->Lo[1]) / this->Cell) + 1.0) > most)
  {
    this->Cell *= 1.25;
  }
  for (int k = 0; k < 2; ++k)
  {
    this->Dims[k] = static_cast<long>(std::floor((hi[k] - this->Lo[k]) / this->Cell)) + 1;
  }
  this->Grid.resize(static_cast<std::size_t>(this->Dims[0] * this->Dims[1]));
  const auto index = [this](double x, int k) {
    const double c = std::floor((x - this->Lo[k]) / this->Cell);
    return std::clamp(static_cast<long>(c), 0L, this->Dims[k] - 1);
  };
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    long a[2], b[2];
    for (int k = 0; k < 2; ++k)
    {
      const double x0 = points[faces[f][0]][k + 1], x1 = points[faces[f][1]][k + 1],
                   x2 = points[faces[f][2]][k + 1];
      a[k] = index(std::min({ x0, x1, x2 }), k);
      b[k] = index(std::max({ x0, x1, x2 }), k);
    }
    for (long i = a[0]; i <= b[0]; ++i)
    {
      for (long j = a[1]; j <= b[1]; ++j)
      {
        this->Grid[static_cast<std::size_t>(i * this->Dims[1] + j)].push_back(static_cast<Id>(f));
      }
    }
  }
}

ShellRows::Row ShellRows::At(double y, double z) const
{
  Row row;
  row.y = y;
  row.z = z;
  if (this->Grid.empty())
  {
    return row;
  }
  const double ci = std::floor((y - this->Lo[0]) / this->Cell);
  const double cj = std::floor((z - this->Lo[1]) / this->Cell);
  if (!(ci >= 0.0 && cj >= 0.0 && ci < static_cast<double>(this->Dims[0]) &&
        cj < static_cast<double>(this->Dims[1])))
  {
    return row; // outside the surface's (y, z) box: the row crosses nothing
  }
  const Vec2 p{ y, z };
  const long cell = static_cast<long>(ci) * this->Dims[1] + static_cast<long>(cj);
  for (Id f : this->Grid[static_cast<std::size_t>(cell)])
  {
    const Tri& t = this->Faces[f];
    const Vec2 a = Project(this->Points[t[0]]);
    const Vec2 b = Project(this->Points[t[1]]);
    const Vec2 c = Project(this->Points[t[2]]);
    // The face's normal has x component orient(a, b, c) (in y, z); a face along x is never
    // crossed by the moved row.
    const int o = exact::Orient2D(a, b, c);
    if (o != 0 && PerturbedOrient(a, b, p) == o && PerturbedOrient(b, c, p) == o &&
      PerturbedOrient(c, a, p) == o)
    {
      row.faces.push_back(f);
      row.sides.push_back(o);
    }
  }
  return row;
}

int ShellRows::Side(const Row& row, const Vec3& p) const
{
  // A face is crossed beyond p (at larger x) exactly when p is on the side of its plane its
  // normal's x component points away from.
  bool inside = false;
  for (std::size_t k = 0; k < row.faces.size(); ++k)
  {
    const Tri& t = this->Faces[row.faces[k]];
    const int s = exact::Orient3D(this->Points[t[0]], this->Points[t[1]], this->Points[t[2]], p);
    if (s == 0)
    {
      return 0;
    }
    inside = inside != (s == -row.sides[k]);
  }
  return inside ? 1 : -1;
}

std::vector<std::pair<double, double>> ShellRows::InsideSpans(const Row& row) const
{
  // (the rounded crossing, the face's x range): a span runs from the first face's low end to
  // the second's high end, so it holds the true crossings however the division rounded.
  std::vector<std::array<double, 3>> xs;
  for (Id f : row.faces)
  {
    const Tri& t = this->Faces[f];
    const Vec3 &a = this->Points[t[0]], &b = this->Points[t[1]], &c = this->Points[t[2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double ny = u[2] * v[0] - u[0] * v[2], nz = u[0] * v[1] - u[1] * v[0];
    const double nx = u[1] * v[2] - u[2] * v[1];
    // On the face's plane; a face nearly along x rounds badly, but the crossing is a point of
    // the face, so within its x range.
    const double lo = std::min({ a[0], b[0], c[0] }), hi = std::max({ a[0], b[0], c[0] });
    const double x = a[0] - ((row.y - a[1]) * ny + (row.z - a[2]) * nz) / nx;
    xs.push_back({ std::isfinite(x) ? std::clamp(x, lo, hi) : lo, lo, hi });
  }
  std::sort(xs.begin(), xs.end());
  std::vector<std::pair<double, double>> spans;
  for (std::size_t k = 0; k + 1 < xs.size(); k += 2)
  {
    spans.emplace_back(xs[k][1], xs[k + 1][2]);
  }
  return spans;
}
}

#include "ShellParity.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>

namespace myomesh
{
namespace
{
// +1 or -1 when the segment p-q crosses triangle a-b-c through its inside (the side q is on), 0
// when it misses it, 2 when it meets an edge or a vertex or p lies in the plane. (q, beyond the
// box, lies in the plane only where the segment meets it outside the face.)
int Crossing(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const int sp = exact::Orient3D(a, b, c, p), sq = exact::Orient3D(a, b, c, q);
  if (sp == 0)
  {
    return 2;
  }
  if (sq == 0)
  {
    return 0;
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
    return 2;
  }
  return 0;
}
}

// Square cells over the points' y-z box. The cell of a coordinate is a monotone function of it,
// so a face whose box holds p is listed in p's cell; the exact tests do the rest.
struct ShellParity::Grid
{
  // A face whose box spans more cells than this in y or z (a long fan triangle of a cap) is
  // tested by every ray instead: listed in every cell it would cost up to Cells^2 entries.
  static constexpr int MaximumSpan = 16;
  int Cells = 1;
  double Low[2]{}, Scale[2]{};
  std::vector<std::size_t> First; // CSR: faces of cell c are Ids[First[c], First[c + 1])
  std::vector<std::size_t> Ids;
  std::vector<std::size_t> Big;

  int Cell(int k, double x) const
  {
    const double s = std::floor((x - this->Low[k]) * this->Scale[k]);
    return static_cast<int>(std::min(std::max(s, 0.0), static_cast<double>(this->Cells - 1)));
  }
};

ShellParity::ShellParity(
  const std::vector<Vec3>& points, std::size_t pointCount, const std::vector<Tri>& faces)
  : Points(points)
  , Faces(faces)
  , Low{ 0, 0, 0 }
  , High{ 0, 0, 0 }
{
  for (std::size_t v = 0; v < pointCount; ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->Low[k] = v == 0 ? points[v][k] : std::min(this->Low[k], points[v][k]);
      this->High[k] = v == 0 ? points[v][k] : std::max(this->High[k], points[v][k]);
    }
  }
}

ShellParity::~ShellParity() = default;

int ShellParity::RaySide(const Vec3& p, int axis, int sign) const
{
  Vec3 q = p;
  const double span = this->High[axis] - this->Low[axis];
  q[axis] = sign > 0 ? this->High[axis] + span + 1.0 : this->Low[axis] - span - 1.0;
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  int crossings = 0;
  auto test = [&](std::size_t f) {
    const Vec3 &a = this->Points[this->Faces[f][0]], &b = this->Points[this->Faces[f][1]],
               &c = this->Points[this->Faces[f][2]];
    const double far = sign > 0 ? std::max({ a[axis], b[axis], c[axis] }) : -std::min({ a[axis], b[axis], c[axis] });
    if (far < sign * p[axis] || std::min({ a[u], b[u], c[u] }) > p[u] ||
      std::max({ a[u], b[u], c[u] }) < p[u] || std::min({ a[w], b[w], c[w] }) > p[w] ||
      std::max({ a[w], b[w], c[w] }) < p[w])
    {
      return true;
    }
    const int crossing = Crossing(p, q, a, b, c);
    crossings += crossing != 0;
    return crossing != 2;
  };
  if (axis == 0 && sign > 0)
  {
    if (!this->XRays)
    {
      auto grid = std::make_unique<Grid>();
      grid->Cells = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(this->Faces.size()) / 4.0)));
      for (int k = 0; k < 2; ++k)
      {
        const double span2 = this->High[k + 1] - this->Low[k + 1];
        grid->Low[k] = this->Low[k + 1];
        grid->Scale[k] = span2 > 0 ? grid->Cells / span2 : 0.0;
      }
      auto range = [&](std::size_t f, int k, int& from, int& to) {
        const Tri& t = this->Faces[f];
        from = grid->Cell(k, std::min({ this->Points[t[0]][k + 1], this->Points[t[1]][k + 1], this->Points[t[2]][k + 1] }));
        to = grid->Cell(k, std::max({ this->Points[t[0]][k + 1], this->Points[t[1]][k + 1], this->Points[t[2]][k + 1] }));
      };
      const std::size_t cells = static_cast<std::size_t>(grid->Cells) * static_cast<std::size_t>(grid->Cells);
      grid->First.assign(cells + 1, 0);
      for (int pass = 0; pass < 2; ++pass)
      {
        std::vector<std::size_t> next(grid->First.begin(), grid->First.end() - 1);
        for (std::size_t f = 0; f < this->Faces.size(); ++f)
        {
          int y0, y1, z0, z1;
          range(f, 0, y0, y1);
          range(f, 1, z0, z1);
          if (y1 - y0 >= Grid::MaximumSpan || z1 - z0 >= Grid::MaximumSpan)
          {
            if (pass == 0)
            {
              grid->Big.push_back(f);
            }
            continue;
          }
          for (int y = y0; y <= y1; ++y)
          {
            for (int z = z0; z <= z1; ++z)
            {
              const std::size_t c = static_cast<std::size_t>(y) * grid->Cells + z;
              if (pass == 0)
              {
                ++grid->First[c + 1];
              }
              else
              {
                grid->Ids[next[c]++] = f;
              }
            }
          }
        }
        if (pass == 0)
        {
          for (std::size_t c = 0; c < cells; ++c)
          {
            grid->First[c + 1] += grid->First[c];
          }
          grid->Ids.resize(grid->First[cells]);
        }
      }
      this->XRays = std::move(grid);
    }
    const std::size_t c =
      static_cast<std::size_t>(this->XRays->Cell(0, p[1])) * this->XRays->Cells + this->XRays->Cell(1, p[2]);
    for (std::size_t k = this->XRays->First[c]; k < this->XRays->First[c + 1]; ++k)
    {
      if (!test(this->XRays->Ids[k]))
      {
        return 0;
      }
    }
    for (std::size_t f : this->XRays->Big)
    {
      if (!test(f))
      {
        return 0;
      }
    }
  }
  else
  {
    for (std::size_t f = 0; f < this->Faces.size(); ++f)
    {
      if (!test(f))
      {
        return 0;
      }
    }
  }
  return crossings % 2 == 1 ? -1 : 1;
}

int ShellParity::Side(const Vec3& p) const
{
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int sign : { 1, -1 })
    {
      const int side = this->RaySide(p, axis, sign);
      if (side != 0)
      {
        return side;
      }
    }
  }
  return 0;
}
}

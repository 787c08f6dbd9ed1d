#include "Frontier.h"

#include <cmath>
#include <limits>

namespace myomesh
{
namespace
{
const std::vector<Id> NoFaces;
}

Frontier::Frontier(const std::vector<Vec3>& points, double cellSize)
  : Points(points)
{
  // The grid is anchored at the lower corner of the points so that far offsets cost nothing.
  Vec3 hi = points.empty() ? Vec3{ 0, 0, 0 } : points[0];
  this->Origin = hi;
  for (const Vec3& p : points)
  {
    for (int d = 0; d < 3; ++d)
    {
      this->Origin[d] = std::min(this->Origin[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  // Cells about the size of a triangle, but never more than a few per input point: a shell of
  // tiny triangles in a huge box would otherwise cost memory for empty cells.
  const double maximumCells = 8.0 * static_cast<double>(points.size()) + 4096.0;
  double size = cellSize > 0.0 ? cellSize : 1.0;
  auto cells = [&](double s) {
    double n = 1.0;
    for (int d = 0; d < 3; ++d)
    {
      n *= std::floor((hi[d] - this->Origin[d]) / s) + 1.0;
    }
    return n;
  };
  while (cells(size) > maximumCells)
  {
    size *= 1.25;
  }
  this->InverseCell = 1.0 / size;
  // Cell centres and translated vertices are rounded at the magnitude of the coordinates, which
  // far from the origin can exceed a small cell's relative margin.
  for (int d = 0; d < 3; ++d)
  {
    this->Slack = std::max(this->Slack,
      64.0 * std::numeric_limits<double>::epsilon() * std::max(std::fabs(this->Origin[d]), std::fabs(hi[d])));
  }
  for (int d = 0; d < 3; ++d)
  {
    this->Dims[d] = static_cast<std::int64_t>(std::floor((hi[d] - this->Origin[d]) * this->InverseCell)) + 1;
  }
  this->Grid.resize(static_cast<std::size_t>(this->Dims[0] * this->Dims[1] * this->Dims[2]));
}

std::int64_t Frontier::Clamp(double x, int d) const
{
  const double c = std::floor((x - this->Origin[d]) * this->InverseCell);
  if (!(c > 0.0))
  {
    return 0; // NaN too
  }
  return c >= static_cast<double>(this->Dims[d]) ? this->Dims[d] - 1 : static_cast<std::int64_t>(c);
}

void Frontier::CellRange(const Vec3& lo, const Vec3& hi, std::array<std::int64_t, 3>& a,
  std::array<std::int64_t, 3>& b) const
{
  for (int d = 0; d < 3; ++d)
  {
    a[d] = this->Clamp(lo[d], d);
    b[d] = this->Clamp(hi[d], d);
  }
}

namespace
{
// Whether triangle (p, q, r) may meet the box of centre c and half-size h: the separating axis
// test (the box's face normals are settled by the caller's box range, leaving the triangle's
// plane and the nine edge-cross-axis directions). Conservative: h carries a margin far above the
// rounding of these products, so a face is never left out of a cell it touches.
bool TriangleMayMeetBox(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& c, double h)
{
  const Vec3 v[3] = { { p[0] - c[0], p[1] - c[1], p[2] - c[2] },
    { q[0] - c[0], q[1] - c[1], q[2] - c[2] }, { r[0] - c[0], r[1] - c[1], r[2] - c[2] } };
  const Vec3 e[3] = { { v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2] },
    { v[2][0] - v[1][0], v[2][1] - v[1][1], v[2][2] - v[1][2] },
    { v[0][0] - v[2][0], v[0][1] - v[2][1], v[0][2] - v[2][2] } };
  auto separates = [&](const Vec3& axis) {
    const double d0 = axis[0] * v[0][0] + axis[1] * v[0][1] + axis[2] * v[0][2];
    const double d1 = axis[0] * v[1][0] + axis[1] * v[1][1] + axis[2] * v[1][2];
    const double d2 = axis[0] * v[2][0] + axis[1] * v[2][1] + axis[2] * v[2][2];
    const double reach = h * (std::fabs(axis[0]) + std::fabs(axis[1]) + std::fabs(axis[2]));
    return std::min({ d0, d1, d2 }) > reach || std::max({ d0, d1, d2 }) < -reach;
  };
  const Vec3 normal{ e[0][1] * e[1][2] - e[0][2] * e[1][1], e[0][2] * e[1][0] - e[0][0] * e[1][2],
    e[0][0] * e[1][1] - e[0][1] * e[1][0] };
  if (separates(normal))
  {
    return false;
  }
  for (const Vec3& edge : e)
  {
    // unit x, y, z crossed with the edge
    if (separates(Vec3{ 0.0, -edge[2], edge[1] }) || separates(Vec3{ edge[2], 0.0, -edge[0] }) ||
      separates(Vec3{ -edge[1], edge[0], 0.0 }))
    {
      return false;
    }
  }
  return true;
}
}

template <typename F>
void Frontier::ForCells(Id slot, F&& f)
{
  const Vec3& lo = this->Boxes[slot].lo;
  const Vec3& hi = this->Boxes[slot].hi;
  std::array<std::int64_t, 3> a, b;
  this->CellRange(lo, hi, a, b);
  // A face across many cells (a long face through the wall: hundreds of cells of its box) is
  // kept only in the cells it may touch, which bounds memory by its area rather than its box.
  // Not for a face reaching outside the grid: the clamped border cells stand for all outside.
  bool inside = true;
  for (int d = 0; d < 3; ++d)
  {
    inside = inside && lo[d] >= this->Origin[d] &&
      hi[d] < this->Origin[d] + static_cast<double>(this->Dims[d]) / this->InverseCell;
  }
  const bool test = inside && (b[0] - a[0] + 1) * (b[1] - a[1] + 1) * (b[2] - a[2] + 1) > 8;
  const double cell = 1.0 / this->InverseCell;
  const double half = 0.5 * cell * (1.0 + 1e-6) + this->Slack;
  const Tri& t = this->Faces[slot].tri;
  for (std::int64_t i = a[0]; i <= b[0]; ++i)
  {
    for (std::int64_t j = a[1]; j <= b[1]; ++j)
    {
      for (std::int64_t k = a[2]; k <= b[2]; ++k)
      {
        if (test)
        {
          const Vec3 centre{ this->Origin[0] + (static_cast<double>(i) + 0.5) * cell,
            this->Origin[1] + (static_cast<double>(j) + 0.5) * cell,
            this->Origin[2] + (static_cast<double>(k) + 0.5) * cell };
          if (!TriangleMayMeetBox(
                this->Points[t[0]], this->Points[t[1]], this->Points[t[2]], centre, half))
          {
            continue;
          }
        }
        f(this->Grid[static_cast<std::size_t>((i * this->Dims[1] + j) * this->Dims[2] + k)]);
      }
    }
  }
}

Id Frontier::Add(const FrontFace& face)
{
  Id slot;
  if (!this->FreeSlots.empty())
  {
    slot = this->FreeSlots.back();
    this->FreeSlots.pop_back();
    this->Faces[slot] = face;
  }
  else
  {
    slot = static_cast<Id>(this->Faces.size());
    this->Faces.push_back(face);
    this->Boxes.emplace_back();
    this->Stamp.push_back(0);
  }
  Box& box = this->Boxes[slot];
  box.lo = this->Points[face.tri[0]];
  box.hi = box.lo;
  for (int v = 1; v < 3; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      box.lo[d] = std::min(box.lo[d], this->Points[face.tri[v]][d]);
      box.hi[d] = std::max(box.hi[d], this->Points[face.tri[v]][d]);
    }
  }
  std::array<std::int64_t, 3> a, b;
  this->CellRange(box.lo, box.hi, a, b);
  for (int d = 0; d < 3; ++d)
  {
    box.cells[d] = static_cast<std::int32_t>(a[d]);
    box.cells[3 + d] = static_cast<std::int32_t>(b[d]);
  }
  this->Faces[slot].alive = true;
  this->Faces[slot].serial = this->NextSerial++;
  for (Id v : face.tri)
  {
    if (static_cast<std::size_t>(v) >= this->ByVertex.size())
    {
      this->ByVertex.resize(v + 1);
    }
    this->ByVertex[v].push_back(slot);
  }
  this->ForCells(slot, [slot](std::vector<Id>& cell) { cell.push_back(slot); });
  ++this->Live;
  return slot;
}

void Frontier::Remove(Id slot)
{
  FrontFace& face = this->Faces[slot];
  for (Id v : face.tri)
  {
    auto& list = this->ByVertex[v];
    list.erase(std::find(list.begin(), list.end(), slot));
  }
  // Order within a cell is free (every query's user is order-independent): swap and pop
  // instead of shifting the rest of a crowded cell.
  this->ForCells(slot, [slot](std::vector<Id>& cell) {
    *std::find(cell.begin(), cell.end(), slot) = cell.back();
    cell.pop_back();
  });
  face.alive = false;
  this->FreeSlots.push_back(slot);
  --this->Live;
}

Frontier::CellBox Frontier::Cells(const Vec3& lo, const Vec3& hi) const
{
  CellBox box;
  this->CellRange(lo, hi, box.a, box.b);
  return box;
}

bool Frontier::SharesCells(Id slot, const CellBox& cells) const
{
  const auto& own = this->Boxes[slot].cells;
  for (int d = 0; d < 3; ++d)
  {
    if (own[3 + d] < cells.a[d] || own[d] > cells.b[d])
    {
      return false;
    }
  }
  return true;
}

Id Frontier::Find(const Tri& tri) const
{
  // A vertex has a handful of frontier faces: scanning them beats hashing the sorted triple.
  for (Id slot : this->Incident(tri[0]))
  {
    const Tri& g = this->Faces[slot].tri;
    const bool has1 = g[0] == tri[1] || g[1] == tri[1] || g[2] == tri[1];
    const bool has2 = g[0] == tri[2] || g[1] == tri[2] || g[2] == tri[2];
    if (has1 && has2)
    {
      return slot;
    }
  }
  return -1;
}

const std::vector<Id>& Frontier::Incident(Id vertex) const
{
  return static_cast<std::size_t>(vertex) < this->ByVertex.size() ? this->ByVertex[vertex] : NoFaces;
}
}

#include "Frontier.h"

#include <cmath>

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

template <typename F>
void Frontier::ForCells(Id slot, F&& f)
{
  const Vec3& lo = this->Boxes[slot].lo;
  const Vec3& hi = this->Boxes[slot].hi;
  std::array<std::int64_t, 3> a, b;
  this->CellRange(lo, hi, a, b);
  for (std::int64_t i = a[0]; i <= b[0]; ++i)
  {
    for (std::int64_t j = a[1]; j <= b[1]; ++j)
    {
      for (std::int64_t k = a[2]; k <= b[2]; ++k)
      {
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

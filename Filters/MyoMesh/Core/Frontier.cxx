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
  for (int d = 0; d < 3; ++d)
  {
    this->CoarseDims[d] = (this->Dims[d] + CoarseFactor - 1) / CoarseFactor;
  }
  this->Coarse.resize(
    static_cast<std::size_t>(this->CoarseDims[0] * this->CoarseDims[1] * this->CoarseDims[2]));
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

Frontier::CellBox Frontier::Cells(const Vec3& lo, const Vec3& hi) const
{
  CellBox box;
  for (int d = 0; d < 3; ++d)
  {
    box.a[d] = static_cast<std::int32_t>(this->Clamp(lo[d], d));
    box.b[d] = static_cast<std::int32_t>(this->Clamp(hi[d], d));
  }
  return box;
}

bool Frontier::Large(Id slot) const
{
  const CellBox& c = this->Boxes[slot].cells;
  return static_cast<std::int64_t>(c.b[0] - c.a[0] + 1) * (c.b[1] - c.a[1] + 1) * (c.b[2] - c.a[2] + 1) >
    LargeFace;
}

template <typename F>
void Frontier::ForCells(Id slot, F&& f)
{
  const CellBox& cells = this->Boxes[slot].cells;
  if (this->Large(slot))
  {
    ForEachCell(this->Coarse, this->CoarseDims, cells, CoarseFactor, f);
  }
  else
  {
    ForEachCell(this->Grid, this->Dims, cells, 1, f);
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
    this->Seen.Grow(this->Faces.size());
  }
  Box& box = this->Boxes[slot];
  BoundingBox(this->Points, face.tri, box.lo, box.hi);
  box.cells = this->Cells(box.lo, box.hi);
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

bool Frontier::SharesCells(Id slot, const CellBox& cells) const
{
  const CellBox& own = this->Boxes[slot].cells;
  for (int d = 0; d < 3; ++d)
  {
    if (own.b[d] < cells.a[d] || own.a[d] > cells.b[d])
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

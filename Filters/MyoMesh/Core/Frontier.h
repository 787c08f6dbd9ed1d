// The frontier: every face that separates the unmeshed region from the rest (front faces of built
// tets and the input faces not yet reached), with a uniform-grid index that follows it as it moves.
#pragma once

#include "Stamps.h"
#include "Types.h"

#include <algorithm>
#include <unordered_map>

namespace myomesh
{
// Unoriented identity of a triangle.
struct FaceKey
{
  Id v[3];
  explicit FaceKey(const Tri& t)
  {
    v[0] = t[0];
    v[1] = t[1];
    v[2] = t[2];
    std::sort(v, v + 3);
  }
  bool operator==(const FaceKey& o) const { return v[0] == o.v[0] && v[1] == o.v[1] && v[2] == o.v[2]; }
  bool operator<(const FaceKey& o) const
  {
    return v[0] != o.v[0] ? v[0] < o.v[0] : (v[1] != o.v[1] ? v[1] < o.v[1] : v[2] < o.v[2]);
  }
};

struct FaceKeyHash
{
  std::size_t operator()(const FaceKey& k) const
  {
    std::uint64_t h = static_cast<std::uint64_t>(k.v[0]) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.v[1]) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.v[2]) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

// Same vertices in the same cyclic order.
inline bool SameOrientation(const Tri& a, const Tri& b)
{
  for (int s = 0; s < 3; ++s)
  {
    if (a[0] == b[s] && a[1] == b[(s + 1) % 3] && a[2] == b[(s + 2) % 3])
    {
      return true;
    }
  }
  return false;
}

struct FrontFace
{
  Tri tri;          // right-hand normal points into the unmeshed region
  Id owner = -1;    // tet behind the face, -1 for an input (boundary) face
  int ownerFace = -1;
  Id boundaryFace = -1; // index into Shell::faces when the face is an input face
  bool alive = false;
  bool auxiliary = false; // found no candidate on the main front
  std::uint8_t attempts = 0; // times the main front found no candidate for it
  Id serial = -1;         // distinguishes faces that reuse a slot
};

class Frontier
{
public:
  Frontier(const std::vector<Vec3>& points, double cellSize);

  Id Add(const FrontFace& face);
  void Remove(Id slot);
  Id Find(const Tri& tri) const;

  const FrontFace& Face(Id slot) const { return this->Faces[slot]; }
  // Bounding box of a live face, kept with it: culling by box then reads one record, not three
  // scattered points.
  const Vec3& BoxLow(Id slot) const { return this->Boxes[slot].lo; }
  const Vec3& BoxHigh(Id slot) const { return this->Boxes[slot].hi; }
  FrontFace& Face(Id slot) { return this->Faces[slot]; }
  Id Slots() const { return static_cast<Id>(this->Faces.size()); }
  Id Count() const { return this->Live; }

  // Frontier faces incident to a vertex (empty when the vertex is enclosed).
  const std::vector<Id>& Incident(Id vertex) const;
  bool OnFrontier(Id vertex) const { return !this->Incident(vertex).empty(); }

  // Calls f(slot) once for every live face whose box shares a grid cell with [lo, hi], and
  // maybe for more (SharesCells tells them apart), in no particular order: a user must not
  // depend on the order or on the extra faces.
  template <typename F>
  void Query(const Vec3& lo, const Vec3& hi, F&& f);

  // The grid cells a box covers (clamped to the grid: points outside it, none are expected,
  // only share the border cells, which keeps every query a superset of the faces it must see),
  // and whether face `slot`'s box covers any of them. The candidate sets of the front are
  // "vertices of the faces sharing a cell of the box with it", whatever cells the index keeps a
  // face in, so that they do not change when the index does.
  struct CellBox
  {
    std::array<std::int32_t, 3> a, b; // first and last cell per axis (kept small: one per face)
  };
  CellBox Cells(const Vec3& lo, const Vec3& hi) const;
  bool SharesCells(Id slot, const CellBox& cells) const;

  // Points may be appended (Steiner points); the index reads them through this reference.
  const std::vector<Vec3>& Points;

private:
  // f(cell) for the cells of `grid` (dimensions `dims`) that hold the fine cells of `range`, a
  // coarse cell being `scale` fine cells per axis.
  template <typename F>
  static void ForEachCell(std::vector<std::vector<Id>>& grid, const std::array<std::int64_t, 3>& dims,
    const CellBox& range, std::int64_t scale, F&& f);
  // f(cell) for the cells face `slot` is kept in.
  template <typename F>
  void ForCells(Id slot, F&& f);
  std::int64_t Clamp(double x, int d) const;

  std::vector<FrontFace> Faces;
  struct Box
  {
    Vec3 lo, hi;
    CellBox cells;
  };
  std::vector<Box> Boxes;
  std::vector<Id> FreeSlots;
  std::vector<std::vector<Id>> ByVertex;
  // A dense grid over the shell's box: a lookup is an index, not a hash. A face whose box covers
  // more than LargeFace cells (a long face through the wall: hundreds of cells) is kept in a
  // coarse grid instead, of CoarseFactor^3 cells per coarse cell, which bounds its entries.
  std::vector<std::vector<Id>> Grid;
  std::array<std::int64_t, 3> Dims{ 1, 1, 1 };
  static constexpr std::int64_t LargeFace = 64;
  static constexpr std::int64_t CoarseFactor = 4;
  std::vector<std::vector<Id>> Coarse;
  std::array<std::int64_t, 3> CoarseDims{ 1, 1, 1 };
  bool Large(Id slot) const;
  Stamps Seen; // the faces one query has reported
  Vec3 Origin;
  double InverseCell;
  Id Live = 0;
  Id NextSerial = 0;
};

template <typename F>
void Frontier::ForEachCell(std::vector<std::vector<Id>>& grid,
  const std::array<std::int64_t, 3>& dims, const CellBox& range, std::int64_t scale, F&& f)
{
  for (std::int64_t i = range.a[0] / scale; i <= range.b[0] / scale; ++i)
  {
    for (std::int64_t j = range.a[1] / scale; j <= range.b[1] / scale; ++j)
    {
      const std::int64_t row = (i * dims[1] + j) * dims[2];
      for (std::int64_t k = range.a[2] / scale; k <= range.b[2] / scale; ++k)
      {
        f(grid[static_cast<std::size_t>(row + k)]);
      }
    }
  }
}

template <typename F>
void Frontier::Query(const Vec3& lo, const Vec3& hi, F&& f)
{
  this->Seen.Start(this->Faces.size());
  const CellBox range = this->Cells(lo, hi);
  auto visit = [&](const std::vector<Id>& cell) {
    for (Id slot : cell)
    {
      if (!this->Seen.Has(static_cast<std::size_t>(slot)))
      {
        this->Seen.Add(static_cast<std::size_t>(slot));
        f(slot);
      }
    }
  };
  ForEachCell(this->Grid, this->Dims, range, 1, visit);
  ForEachCell(this->Coarse, this->CoarseDims, range, CoarseFactor, visit);
}
}

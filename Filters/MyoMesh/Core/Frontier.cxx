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
  this->Origin = points.empty() ? Vec3{ 0, 0, 0 } : points[0];
  for (const Vec3& p : points)
  {
    for (int d = 0; d < 3; ++d)
    {
      this->Origin[d] = std::min(this->Origin[d], p[d]);
    }
  }
  this->InverseCell = 1.0 / cellSize;
}

std::array<std::int64_t, 3> Frontier::CellOf(const Vec3& p) const
{
  std::array<std::int64_t, 3> c;
  for (int d = 0; d < 3; ++d)
  {
    c[d] = static_cast<std::int64_t>(std::floor((p[d] - this->Origin[d]) * this->InverseCell));
  }
  return c;
}

void Frontier::Cells(const Tri& t, std::vector<CellKey>& out) const
{
  out.clear();
  Vec3 lo = this->Points[t[0]], hi = lo;
  for (int v = 1; v < 3; ++v)
  {
    for (int d = 0; d < 3; ++d)
    {
      lo[d] = std::min(lo[d], this->Points[t[v]][d]);
      hi[d] = std::max(hi[d], this->Points[t[v]][d]);
    }
  }
  const auto a = this->CellOf(lo);
  const auto b = this->CellOf(hi);
  for (std::int64_t i = a[0]; i <= b[0]; ++i)
  {
    for (std::int64_t j = a[1]; j <= b[1]; ++j)
    {
      for (std::int64_t k = a[2]; k <= b[2]; ++k)
      {
        out.push_back(Pack(i, j, k));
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
    this->Stamp.push_back(0);
  }
  this->Faces[slot].alive = true;
  this->Faces[slot].serial = this->NextSerial++;
  this->ByKey[FaceKey(face.tri)] = slot;
  for (Id v : face.tri)
  {
    if (static_cast<std::size_t>(v) >= this->ByVertex.size())
    {
      this->ByVertex.resize(v + 1);
    }
    this->ByVertex[v].push_back(slot);
  }
  this->Cells(face.tri, this->Scratch);
  for (CellKey c : this->Scratch)
  {
    this->Grid[c].push_back(slot);
  }
  ++this->Live;
  return slot;
}

void Frontier::Remove(Id slot)
{
  FrontFace& face = this->Faces[slot];
  this->ByKey.erase(FaceKey(face.tri));
  for (Id v : face.tri)
  {
    auto& list = this->ByVertex[v];
    list.erase(std::find(list.begin(), list.end(), slot));
  }
  this->Cells(face.tri, this->Scratch);
  for (CellKey c : this->Scratch)
  {
    auto it = this->Grid.find(c);
    auto& list = it->second;
    list.erase(std::find(list.begin(), list.end(), slot));
    if (list.empty())
    {
      this->Grid.erase(it);
    }
  }
  face.alive = false;
  this->FreeSlots.push_back(slot);
  --this->Live;
}

Id Frontier::Find(const Tri& tri) const
{
  auto it = this->ByKey.find(FaceKey(tri));
  return it == this->ByKey.end() ? -1 : it->second;
}

const std::vector<Id>& Frontier::Incident(Id vertex) const
{
  return static_cast<std::size_t>(vertex) < this->ByVertex.size() ? this->ByVertex[vertex] : NoFaces;
}
}

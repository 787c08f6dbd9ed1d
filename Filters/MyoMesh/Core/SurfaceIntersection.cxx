#include "SurfaceIntersection.h"

#include "Predicates.h"
#include "VectorMath.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <tuple>

namespace myomesh
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// A triangle's bounding box in the interface box_intersection_d expects. Bounds are the vertex
// coordinates themselves, so no rounding can drop a candidate (FindNearContact grows them by its
// reach). Ids must be unique across both ranges (CGAL skips pairs of equal ids); `index` is the
// triangle within its own surface.
struct TriangleBox
{
  using NT = double;
  using ID = std::size_t;
  double lo[3];
  double hi[3];
  std::size_t uniqueId;
  Id index;
  bool inFirstRange; // which range of a two-range search the box came from

  static int dimension() { return 3; }
  double min_coord(int d) const { return lo[d]; }
  double max_coord(int d) const { return hi[d]; }
  std::size_t id() const { return uniqueId; }
};

TriangleBox MakeBox(const std::vector<Vec3>& points, const Tri& t, Id index, std::size_t uniqueId,
  bool inFirstRange = true)
{
  TriangleBox box;
  for (int d = 0; d < 3; ++d)
  {
    box.lo[d] = std::min({ points[t[0]][d], points[t[1]][d], points[t[2]][d] });
    box.hi[d] = std::max({ points[t[0]][d], points[t[1]][d], points[t[2]][d] });
  }
  box.uniqueId = uniqueId;
  box.index = index;
  box.inFirstRange = inFirstRange;
  return box;
}

// Sorting pointers instead of the boxes themselves is faster (as CGAL's own mesh routines do).
std::vector<const TriangleBox*> Pointers(const std::vector<TriangleBox>& boxes)
{
  std::vector<const TriangleBox*> pointers(boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k)
  {
    pointers[k] = &boxes[k];
  }
  return pointers;
}

// Below this many boxes the segment tree scans directly; CGAL's self_intersections uses 2000.
constexpr std::ptrdiff_t Cutoff = 2000;

// Thrown out of the box callback to stop the search at the first hit.
struct FoundContact
{
};

K::Point_3 ToCGAL(const Vec3& v)
{
  return K::Point_3(v[0], v[1], v[2]);
}

// The mean of the intersection's vertices: only for telling the user where to look.
Vec3 PointNearIntersection(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& p, const Vec3& q,
  const Vec3& r)
{
  std::vector<K::Point_3> vertices;
  try
  {
    const auto result = CGAL::intersection(
      K::Triangle_3(ToCGAL(a), ToCGAL(b), ToCGAL(c)), K::Triangle_3(ToCGAL(p), ToCGAL(q), ToCGAL(r)));
    if (result)
    {
      if (const auto* point = boost::get<K::Point_3>(&*result))
      {
        vertices.push_back(*point);
      }
      else if (const auto* segment = boost::get<K::Segment_3>(&*result))
      {
        vertices = { segment->source(), segment->target() };
      }
      else if (const auto* triangle = boost::get<K::Triangle_3>(&*result))
      {
        vertices = { triangle->vertex(0), triangle->vertex(1), triangle->vertex(2) };
      }
      else if (const auto* polygon = boost::get<std::vector<K::Point_3>>(&*result))
      {
        vertices = *polygon;
      }
    }
  }
  catch (...)
  {
    vertices.clear(); // the construction is only for the message; fall back below
  }
  if (vertices.empty())
  {
    vertices = { ToCGAL(a), ToCGAL(b), ToCGAL(c) };
  }
  const double n = static_cast<double>(vertices.size());
  Vec3 mean = { 0.0, 0.0, 0.0 };
  for (const auto& v : vertices)
  {
    mean[0] += v.x() / n;
    mean[1] += v.y() / n;
    mean[2] += v.z() / n;
  }
  return mean;
}

// Runs the box search and the exact test on each candidate, stopping at the first conflict.
// `conflict(a, b, contact)` tests a candidate pair and, when it conflicts, fills contact's ids.
template <typename Search, typename Conflict>
bool FirstContact(Search search, Conflict conflict, TriangleContact& contact)
{
  auto callback = [&](const TriangleBox* a, const TriangleBox* b) {
    if (conflict(*a, *b, contact))
    {
      throw FoundContact();
    }
  };
  try
  {
    search(callback);
  }
  catch (const FoundContact&)
  {
    return true;
  }
  return false;
}
}

bool FindSelfIntersection(
  const std::vector<Vec3>& points, const std::vector<Tri>& triangles, TriangleContact& contact)
{
  std::vector<TriangleBox> boxes;
  boxes.reserve(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    boxes.push_back(MakeBox(points, triangles[t], static_cast<Id>(t), t));
  }
  const auto conflict = [&](const TriangleBox& a, const TriangleBox& b, TriangleContact& found) {
    found.first = a.index;
    found.second = b.index;
    return exact::TrianglesConflict(points, triangles[a.index], triangles[b.index]);
  };
  std::vector<const TriangleBox*> pointers = Pointers(boxes);
  const auto search = [&](auto& callback) {
    CGAL::box_self_intersection_d(pointers.begin(), pointers.end(), std::ref(callback), Cutoff);
  };
  if (!FirstContact(search, conflict, contact))
  {
    return false;
  }
  if (contact.first > contact.second)
  {
    std::swap(contact.first, contact.second);
  }
  const Tri& t = triangles[contact.first];
  const Tri& u = triangles[contact.second];
  contact.near = PointNearIntersection(
    points[t[0]], points[t[1]], points[t[2]], points[u[0]], points[u[1]], points[u[2]]);
  return true;
}

bool FindSubsetIntersection(const std::vector<Vec3>& points, const std::vector<Tri>& triangles,
  const std::vector<Id>& subset, TriangleContact& contact)
{
  if (subset.empty())
  {
    return false;
  }
  std::vector<TriangleBox> subsetBoxes, allBoxes;
  subsetBoxes.reserve(subset.size());
  allBoxes.reserve(triangles.size());
  for (const Id t : subset)
  {
    // Same unique id as in allBoxes, so a triangle is never paired with itself.
    subsetBoxes.push_back(MakeBox(points, triangles[t], t, static_cast<std::size_t>(t)));
  }
  // Only triangles reaching into the subset's bounding box can meet it: the others need no sorting.
  TriangleBox reach = subsetBoxes.front();
  for (const TriangleBox& box : subsetBoxes)
  {
    for (int d = 0; d < 3; ++d)
    {
      reach.lo[d] = std::min(reach.lo[d], box.lo[d]);
      reach.hi[d] = std::max(reach.hi[d], box.hi[d]);
    }
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const TriangleBox box = MakeBox(points, triangles[t], static_cast<Id>(t), t, false);
    bool overlaps = true;
    for (int d = 0; d < 3; ++d)
    {
      overlaps = overlaps && box.lo[d] <= reach.hi[d] && reach.lo[d] <= box.hi[d];
    }
    if (overlaps)
    {
      allBoxes.push_back(box);
    }
  }
  const auto conflict = [&](const TriangleBox& a, const TriangleBox& b, TriangleContact& found) {
    found.first = a.inFirstRange ? a.index : b.index;
    found.second = a.inFirstRange ? b.index : a.index;
    return exact::TrianglesConflict(points, triangles[a.index], triangles[b.index]);
  };
  std::vector<const TriangleBox*> subsetPointers = Pointers(subsetBoxes);
  std::vector<const TriangleBox*> allPointers = Pointers(allBoxes);
  const auto search = [&](auto& callback) {
    CGAL::box_intersection_d(subsetPointers.begin(), subsetPointers.end(), allPointers.begin(),
      allPointers.end(), std::ref(callback), Cutoff);
  };
  if (!FirstContact(search, conflict, contact))
  {
    return false;
  }
  const Tri& t = triangles[contact.first];
  const Tri& u = triangles[contact.second];
  contact.near = PointNearIntersection(
    points[t[0]], points[t[1]], points[t[2]], points[u[0]], points[u[1]], points[u[2]]);
  return true;
}

bool FindIntersection(const std::vector<Vec3>& pointsA, const std::vector<Tri>& trianglesA,
  const std::vector<Vec3>& pointsB, const std::vector<Tri>& trianglesB, TriangleContact& contact)
{
  std::vector<TriangleBox> boxesA, boxesB;
  boxesA.reserve(trianglesA.size());
  boxesB.reserve(trianglesB.size());
  for (std::size_t t = 0; t < trianglesA.size(); ++t)
  {
    boxesA.push_back(MakeBox(pointsA, trianglesA[t], static_cast<Id>(t), t));
  }
  for (std::size_t t = 0; t < trianglesB.size(); ++t)
  {
    boxesB.push_back(
      MakeBox(pointsB, trianglesB[t], static_cast<Id>(t), trianglesA.size() + t, false));
  }
  const auto conflict = [&](const TriangleBox& a, const TriangleBox& b, TriangleContact& found) {
    const bool aIsFromA = a.inFirstRange;
    found.first = aIsFromA ? a.index : b.index;
    found.second = aIsFromA ? b.index : a.index;
    const Tri& t = trianglesA[found.first];
    const Tri& u = trianglesB[found.second];
    return exact::TrianglesIntersect(pointsA[t[0]], pointsA[t[1]], pointsA[t[2]], pointsB[u[0]],
      pointsB[u[1]], pointsB[u[2]]);
  };
  std::vector<const TriangleBox*> pointersA = Pointers(boxesA);
  std::vector<const TriangleBox*> pointersB = Pointers(boxesB);
  const auto search = [&](auto& callback) {
    CGAL::box_intersection_d(pointersA.begin(), pointersA.end(), pointersB.begin(), pointersB.end(),
      std::ref(callback), Cutoff);
  };
  if (!FirstContact(search, conflict, contact))
  {
    return false;
  }
  const Tri& t = trianglesA[contact.first];
  const Tri& u = trianglesB[contact.second];
  contact.near = PointNearIntersection(
    pointsA[t[0]], pointsA[t[1]], pointsA[t[2]], pointsB[u[0]], pointsB[u[1]], pointsB[u[2]]);
  return true;
}

namespace
{
double LongestEdge(const std::vector<Vec3>& points, const Tri& t)
{
  const Vec3 &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
  return std::max({ Norm(Sub(b, a)), Norm(Sub(c, b)), Norm(Sub(a, c)) });
}

// Relative to `origin`, so that far from the coordinates' origin the differences keep their bits.
K::Point_3 Local(const Vec3& v, const Vec3& origin)
{
  return K::Point_3(v[0] - origin[0], v[1] - origin[1], v[2] - origin[2]);
}

// Differences of coordinates this many roundings of their size apart are noise: a point put on
// a triangle far from the origin lands that far off it.
constexpr double RoundingUnits = 64.0;

// Whether all of u's points are on one side of t's plane, farther from it than `distance` (then
// so is all of u, and the two triangles are farther apart than that).
bool BeyondPlane(const std::vector<Vec3>& pointsT, const Tri& t, const std::vector<Vec3>& pointsU,
  const Tri& u, double distance)
{
  const Vec3& o = pointsT[t[0]];
  const Vec3 n = Cross(Sub(pointsT[t[1]], o), Sub(pointsT[t[2]], o));
  const double length = Norm(n);
  if (!(length > 0.0))
  {
    return false;
  }
  int above = 0, below = 0;
  for (const Id v : u)
  {
    const double h = Dot(n, Sub(pointsU[v], o)) / length;
    above += h > distance;
    below += h < -distance;
  }
  return above == 3 || below == 3;
}

// The distance between two disjoint triangles is reached at a vertex of one against the other,
// or between two of their edges.
void TriangleDistance(const std::vector<Vec3>& pointsA, const Tri& t, const std::vector<Vec3>& pointsB,
  const Tri& u, NearContact& out)
{
  const Vec3& origin = pointsA[t[0]];
  K::Point_3 a[3], b[3];
  for (int k = 0; k < 3; ++k)
  {
    a[k] = Local(pointsA[t[k]], origin);
    b[k] = Local(pointsB[u[k]], origin);
  }
  const K::Triangle_3 ta(a[0], a[1], a[2]), tb(b[0], b[1], b[2]);
  double best = std::numeric_limits<double>::infinity();
  const auto keep = [&](double squared, Id aPoint, Id bPoint, std::array<Id, 2> aEdge, std::array<Id, 2> bEdge) {
    if (squared < best)
    {
      best = squared;
      out.aPoint = aPoint;
      out.bPoint = bPoint;
      out.aEdge = aEdge;
      out.bEdge = bEdge;
    }
  };
  for (int k = 0; k < 3; ++k)
  {
    keep(CGAL::to_double(CGAL::squared_distance(a[k], tb)), t[k], -1, { -1, -1 }, { -1, -1 });
    keep(CGAL::to_double(CGAL::squared_distance(b[k], ta)), -1, u[k], { -1, -1 }, { -1, -1 });
  }
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      const K::Segment_3 ea(a[i], a[(i + 1) % 3]), eb(b[j], b[(j + 1) % 3]);
      keep(CGAL::to_double(CGAL::squared_distance(ea, eb)), -1, -1, { t[i], t[(i + 1) % 3] },
        { u[j], u[(j + 1) % 3] });
    }
  }
  out.distance = std::sqrt(best);
}
}

bool FindNearContact(const std::vector<Vec3>& pointsA, const std::vector<Tri>& trianglesA,
  const std::vector<Vec3>& pointsB, const std::vector<Tri>& trianglesB, double gap,
  NearContact& contact)
{
  // Each triangle's own reach: gap times its size, or RoundingUnits roundings of its
  // coordinates, whichever is larger; a pair is near when it is closer than the larger reach of
  // the two, so growing each box by its own reach makes the boxes of every near pair meet.
  struct Reaches
  {
    std::vector<TriangleBox> boxes;
    std::vector<double> size, reach;
  };
  const auto grownBoxes = [gap](const std::vector<Vec3>& points, const std::vector<Tri>& triangles,
                            std::size_t firstId, bool inFirstRange) {
    Reaches r;
    r.boxes.reserve(triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      double largest = 0.0;
      for (const Id v : triangles[t])
      {
        for (const double x : points[v])
        {
          largest = std::max(largest, std::abs(x));
        }
      }
      r.size.push_back(LongestEdge(points, triangles[t]));
      r.reach.push_back(
        std::max(gap * r.size.back(), RoundingUnits * std::numeric_limits<double>::epsilon() * largest));
      TriangleBox box = MakeBox(points, triangles[t], static_cast<Id>(t), firstId + t, inFirstRange);
      for (int d = 0; d < 3; ++d)
      {
        box.lo[d] -= r.reach.back();
        box.hi[d] += r.reach.back();
      }
      r.boxes.push_back(box);
    }
    return r;
  };
  const Reaches a = grownBoxes(pointsA, trianglesA, 0, true);
  const Reaches b = grownBoxes(pointsB, trianglesB, trianglesA.size(), false);
  const std::vector<double> &sizeA = a.size, &sizeB = b.size, &reachA = a.reach, &reachB = b.reach;
  bool found = false;
  const auto callback = [&](const TriangleBox* x, const TriangleBox* y) {
    const Id first = x->inFirstRange ? x->index : y->index;
    const Id second = x->inFirstRange ? y->index : x->index;
    const double within = std::max(reachA[first], reachB[second]);
    const Tri& t = trianglesA[first];
    const Tri& u = trianglesB[second];
    // Most pairs whose grown boxes meet are far apart: one triangle lies wholly beyond the
    // other's plane by more than twice the reach (twice: for the rounding of this test).
    if (BeyondPlane(pointsA, t, pointsB, u, 2.0 * within) ||
      BeyondPlane(pointsB, u, pointsA, t, 2.0 * within))
    {
      return;
    }
    NearContact candidate;
    TriangleDistance(pointsA, t, pointsB, u, candidate);
    candidate.size = std::max(sizeA[first], sizeB[second]);
    candidate.reach = within;
    // The nearest pair, ties by ids: the same answer in any order of the search.
    if (candidate.distance < within &&
      (!found ||
        std::make_tuple(candidate.distance, first, second) <
          std::make_tuple(contact.distance, contact.first, contact.second)))
    {
      candidate.first = first;
      candidate.second = second;
      contact = candidate;
      found = true;
    }
  };
  std::vector<const TriangleBox*> pointersA = Pointers(a.boxes);
  std::vector<const TriangleBox*> pointersB = Pointers(b.boxes);
  CGAL::box_intersection_d(pointersA.begin(), pointersA.end(), pointersB.begin(), pointersB.end(),
    callback, Cutoff);
  return found;
}
}

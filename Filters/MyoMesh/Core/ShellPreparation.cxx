#include "ShellPreparation.h"

#include "BaseRing.h"
#include "Concurrency.h"
#include "Predicates.h"
#include "ShellDiagnostics.h"
#include "SurfaceCleaning.h"
#include "SurfaceEnclosure.h"
#include "SurfaceIntersection.h"
#include "SurfaceTopology.h"

#include <algorithm>
#include <cmath>
#include <exception>

namespace myomesh
{
namespace
{
// One wall after the per-surface steps: clean, consistently and then outward oriented.
struct Wall
{
  CleanSurface surface;
  std::vector<std::vector<Id>> loops;
  std::vector<char> flipped; // against the user's orientation
  // The base loop (empty when closed), running the way its edges run in the outward triangles.
  std::vector<Id> base;
};

std::string PointText(const Wall& wall, Id v)
{
  return FormatPointWithId(wall.surface.pointInputIds[v], wall.surface.points[v]);
}

bool PrepareTopology(const TriangleSurface& input, const std::string& name, Wall& wall,
  std::string& error)
{
  if (!CleanSurfaceInput(input, name, wall.surface, error))
  {
    return false;
  }
  SurfaceTopology topology;
  if (!OrientConsistently(wall.surface, topology, error))
  {
    return false;
  }
  wall.loops = std::move(topology.boundaryLoops);
  wall.flipped = std::move(topology.flipped);
  return true;
}

std::string DescribeLoops(const Wall& wall)
{
  std::string text;
  const std::size_t shown = std::min<std::size_t>(wall.loops.size(), 6);
  for (std::size_t k = 0; k < shown; ++k)
  {
    text += (k == 0 ? "" : "; ") + std::string("a loop of ") +
      std::to_string(wall.loops[k].size()) + " edges through " +
      PointText(wall, wall.loops[k].front());
  }
  return text + (wall.loops.size() > shown ? "; ..." : "");
}

// A real segmentation is either closed or open at the base only: one loop each, or none for both.
bool CheckBoundaryLoops(const Wall& endo, const Wall& epi, std::string& error)
{
  for (const Wall* wall : { &endo, &epi })
  {
    if (wall->loops.size() > 1)
    {
      error = "the " + wall->surface.name + " is a surface with holes: it has " +
        std::to_string(wall->loops.size()) +
        " boundary loops, but may have at most one (the open base): " + DescribeLoops(*wall);
      return false;
    }
  }
  if (endo.loops.size() != epi.loops.size())
  {
    const Wall& open = endo.loops.empty() ? epi : endo;
    const Wall& closed = endo.loops.empty() ? endo : epi;
    error = "the " + open.surface.name + " is a surface with a hole (" + DescribeLoops(open) +
      ") but the " + closed.surface.name +
      " is closed: both surfaces must be closed, or both open at the base with one boundary loop each";
    return false;
  }
  return true;
}

bool CheckSelfIntersection(const Wall& wall, std::string& error)
{
  TriangleContact contact;
  if (FindSelfIntersection(wall.surface.points, wall.surface.triangles, contact))
  {
    error = "the " + wall.surface.name + " is a self-intersecting surface: its triangles " +
      std::to_string(contact.first) + " and " + std::to_string(contact.second) +
      " intersect near " + FormatPoint(contact.near);
    return false;
  }
  return true;
}

// Outward means a positive enclosed volume (with the base capped when open).
bool OrientOutwards(Wall& wall, std::string& error)
{
  wall.base = wall.loops.empty() ? std::vector<Id>() : wall.loops.front();
  const EnclosedVolume enclosed =
    SignedVolume(wall.surface.points, wall.surface.triangles, wall.base);
  // Relative to the scale of its own rounding errors, so any size and offset works.
  if (!(std::abs(enclosed.volume) > 1e-10 * enclosed.magnitude))
  {
    error = "the " + wall.surface.name + " encloses no volume" +
      (wall.base.empty() ? "" : " even with its base capped") + " (it is flat); near " +
      PointText(wall, wall.surface.triangles.front()[0]);
    return false;
  }
  if (enclosed.volume < 0)
  {
    for (Tri& t : wall.surface.triangles)
    {
      std::swap(t[1], t[2]);
    }
    for (char& f : wall.flipped)
    {
      f = static_cast<char>(!f);
    }
    if (!wall.base.empty())
    {
      std::reverse(wall.base.begin() + 1, wall.base.end());
    }
  }
  return true;
}

bool CheckNotIdentical(const Wall& endo, const Wall& epi, std::string& error)
{
  if (endo.surface.points.size() != epi.surface.points.size())
  {
    return true;
  }
  std::vector<Vec3> a = endo.surface.points, b = epi.surface.points;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  if (a == b)
  {
    error = "the endocardium and epicardium are identical surfaces (the same " +
      std::to_string(a.size()) + " points): pass the inner wall as endocardium and the outer "
      "wall as epicardium";
    return false;
  }
  return true;
}

bool CheckNoCrossing(const Wall& endo, const Wall& epi, std::string& error)
{
  TriangleContact contact;
  if (FindIntersection(endo.surface.points, endo.surface.triangles, epi.surface.points,
        epi.surface.triangles, contact))
  {
    error = "the endocardium and epicardium are surfaces intersecting each other: endocardium "
            "triangle " +
      std::to_string(contact.first) + " and epicardium triangle " + std::to_string(contact.second) +
      " meet near " + FormatPoint(contact.near);
    return false;
  }
  return true;
}

// Walls closer than this fraction of their triangles' size (or than 64 roundings of their
// coordinates, FindNearContact) are refused as touching. The tets across such a gap would be flat
// to rounding (RoundingFlatRadiusRatio): a fuzzed endocardial point placed on an epicardial
// triangle in floating point, 1e-14 inside it, made every run fail (0.5-6.3 s, 15 runs), with
// errors that named neither surface; so did one placed 1.6e-11 of the triangle's size inside it
// at an offset of 1e6, where that is a rounding of the coordinates.
constexpr double RoundingGap = 1e-12;

// Where a near contact is, in the user's terms: `point(inEndocardium, id)` names a point and
// `triangle(inEndocardium, id)` gives a triangle's input id.
template <typename PointText, typename TriangleId>
std::string NearContactText(const NearContact& near, PointText point, TriangleId triangle)
{
  if (near.aPoint >= 0)
  {
    return point(true, near.aPoint) + " is " + FormatNumber(near.distance) +
      " from epicardium triangle " + std::to_string(triangle(false, near.second));
  }
  if (near.bPoint >= 0)
  {
    return point(false, near.bPoint) + " is " + FormatNumber(near.distance) +
      " from endocardium triangle " + std::to_string(triangle(true, near.first));
  }
  return "the edge from " + point(true, near.aEdge[0]) + " to " + point(true, near.aEdge[1]) +
    " passes " + FormatNumber(near.distance) + " from the edge from " + point(false, near.bEdge[0]) +
    " to " + point(false, near.bEdge[1]);
}

bool CheckNoNearContact(const Wall& endo, const Wall& epi, std::string& error)
{
  NearContact near;
  if (!FindNearContact(endo.surface.points, endo.surface.triangles, epi.surface.points,
        epi.surface.triangles, RoundingGap, near))
  {
    return true;
  }
  const auto point = [&](bool inEndocardium, Id v) {
    return std::string(inEndocardium ? "endocardium " : "epicardium ") +
      PointText(inEndocardium ? endo : epi, v);
  };
  const auto triangle = [](bool, Id t) { return t; };
  error = "the endocardium and epicardium touch to within rounding: " +
    NearContactText(near, point, triangle) + " (endocardium triangle " +
    std::to_string(near.first) + " against epicardium triangle " + std::to_string(near.second) +
    ", the longer of whose longest edges is " + FormatNumber(near.size) +
    "); across a wall thinner than " + FormatNumber(near.reach) + " there (" +
    FormatNumber(RoundingGap) +
    " of the triangles' size, or 64 roundings of their coordinates) every tetrahedron would be "
    "flat to rounding";
  return false;
}

// A point of the wall away from its base: for an open wall the non-base vertices farthest from the
// base centroid come first (the apex region), so a test against the other wall's cap is clear-cut.
std::vector<Id> ProbeOrder(const Wall& wall)
{
  const std::vector<Vec3>& points = wall.surface.points;
  std::vector<Id> order;
  if (wall.base.empty())
  {
    order.push_back(0);
    return order;
  }
  std::vector<char> onBase(points.size(), 0);
  for (const Id v : wall.base)
  {
    onBase[v] = 1;
  }
  const Vec3 centre = LoopCentroid(points, wall.base);
  std::vector<std::pair<double, Id>> byDistance;
  for (Id v = 0; v < static_cast<Id>(points.size()); ++v)
  {
    const double dx = points[v][0] - centre[0], dy = points[v][1] - centre[1],
                 dz = points[v][2] - centre[2];
    byDistance.push_back({ onBase[v] ? -1.0 : dx * dx + dy * dy + dz * dz, v });
  }
  const std::size_t kept = std::min<std::size_t>(byDistance.size(), 8);
  std::partial_sort(byDistance.begin(), byDistance.begin() + kept, byDistance.end(),
    [](const std::pair<double, Id>& a, const std::pair<double, Id>& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
  for (std::size_t k = 0; k < kept; ++k)
  {
    order.push_back(byDistance[k].second);
  }
  return order;
}

// Side of `wall`'s points against the (capped) `other`: +1 inside, -1 outside. The walls do not
// meet, so only a probe on the other's conceptual cap is undecided; the next probe is tried then.
int SideOf(const Wall& wall, const Wall& other)
{
  const EnclosureTest test(other.surface.points, other.surface.triangles, other.base);
  for (const Id v : ProbeOrder(wall))
  {
    const int side = test.Side(wall.surface.points[v]);
    if (side != 0)
    {
      return side;
    }
  }
  return 0;
}

bool CheckNesting(const Wall& endo, const Wall& epi, std::string& error)
{
  if (SideOf(endo, epi) > 0)
  {
    return true;
  }
  const std::string where = " (endocardium " + PointText(endo, ProbeOrder(endo).front()) + ")";
  if (SideOf(epi, endo) > 0)
  {
    error = "the endocardium is not inside the epicardium, but the epicardium is inside the "
            "endocardium: the inputs look swapped (pass the inner wall as endocardium and the "
            "outer wall as epicardium)" +
      where;
  }
  else
  {
    error = "the endocardium is not inside the epicardium: the two surfaces are disjoint (neither "
            "encloses the other)" +
      where;
  }
  return false;
}

// Endocardial points first; endocardial faces reversed so they face the blood pool.
void AssembleWalls(const Wall& endo, const Wall& epi, Shell& shell)
{
  shell = Shell();
  const Id offset = static_cast<Id>(endo.surface.points.size());
  shell.numberOfEndocardialPoints = offset;
  for (const Wall* wall : { &endo, &epi })
  {
    const PointLabel label = wall == &endo ? PointLabel::Endocardium : PointLabel::Epicardium;
    shell.points.insert(shell.points.end(), wall->surface.points.begin(), wall->surface.points.end());
    shell.pointInputIds.insert(shell.pointInputIds.end(), wall->surface.pointInputIds.begin(),
      wall->surface.pointInputIds.end());
    shell.pointLabels.insert(shell.pointLabels.end(), wall->surface.points.size(), label);
  }
  for (std::size_t t = 0; t < endo.surface.triangles.size(); ++t)
  {
    const Tri& f = endo.surface.triangles[t];
    shell.faces.push_back(Tri{ f[0], f[2], f[1] });
    shell.faceLabels.push_back(FaceLabel::Endocardium);
    shell.faceInputIds.push_back(static_cast<Id>(t));
  }
  for (std::size_t t = 0; t < epi.surface.triangles.size(); ++t)
  {
    const Tri& f = epi.surface.triangles[t];
    shell.faces.push_back(Tri{ f[0] + offset, f[1] + offset, f[2] + offset });
    shell.faceLabels.push_back(FaceLabel::Epicardium);
    shell.faceInputIds.push_back(static_cast<Id>(t));
  }
}

// "endocardium point 5 at (...)" for a shell point.
std::string ShellPointText(const Shell& shell, Id v)
{
  const bool endo = v < shell.numberOfEndocardialPoints;
  return std::string(endo ? "endocardium " : "epicardium ") +
    FormatPointWithId(shell.pointInputIds[v], shell.points[v]);
}

std::string ShellFaceText(const Shell& shell, Id f)
{
  switch (shell.faceLabels[f])
  {
    case FaceLabel::Endocardium:
      return "endocardium triangle " + std::to_string(shell.faceInputIds[f]);
    case FaceLabel::Epicardium:
      return "epicardium triangle " + std::to_string(shell.faceInputIds[f]);
    default:
      return "the base-ring triangle joining " + ShellPointText(shell, shell.faces[f][0]) + ", " +
        ShellPointText(shell, shell.faces[f][1]) + " and " + ShellPointText(shell, shell.faces[f][2]);
  }
}

// The ring must be a proper part of a closed, oriented, non-self-intersecting boundary.
bool CheckBaseRing(const Shell& shell, const std::vector<Id>& ringFaces, std::string& error)
{
  for (const Id f : ringFaces)
  {
    const Tri& t = shell.faces[f];
    if (exact::Collinear(shell.points[t[0]], shell.points[t[1]], shell.points[t[2]]))
    {
      error = "the base ring between the endocardial and epicardial base loops would need a "
              "degenerate (zero-area) triangle: " +
        ShellFaceText(shell, f) + " has collinear points";
      return false;
    }
  }
  TriangleContact contact;
  if (FindSubsetIntersection(shell.points, shell.faces, ringFaces, contact))
  {
    error = "the base ring between the endocardial and epicardial base loops crosses the "
            "myocardium boundary: " +
      ShellFaceText(shell, contact.first) + " intersects " + ShellFaceText(shell, contact.second) +
      " near " + FormatPoint(contact.near) +
      " (are the two base loops far apart, or folded over each other?)";
    return false;
  }
  CleanSurface boundary;
  boundary.name = "myocardium boundary";
  boundary.points = shell.points;
  boundary.pointInputIds = shell.pointInputIds;
  boundary.triangles = shell.faces;
  SurfaceTopology topology;
  std::string detail;
  if (!OrientConsistently(boundary, topology, detail) || !topology.boundaryLoops.empty() ||
    std::count(topology.flipped.begin(), topology.flipped.end(), 1) != 0)
  {
    error = "the base ring does not join the two base loops into a closed, consistently oriented "
            "surface" +
      (detail.empty() ? std::string() : ": " + detail);
    return false;
  }
  return true;
}

bool AddBaseRing(const Wall& endo, const Wall& epi, Shell& shell, Id& ringTriangles,
  std::string& error)
{
  const Id offset = shell.numberOfEndocardialPoints;
  std::vector<Id> epiLoop = epi.base;
  for (Id& v : epiLoop)
  {
    v += offset;
  }
  std::vector<Tri> ring;
  if (!TriangulateBaseRing(shell.points, endo.base, epiLoop, ring, error))
  {
    return false;
  }
  for (const Id v : endo.base)
  {
    shell.pointLabels[v] = PointLabel::BaseRing;
  }
  for (const Id v : epiLoop)
  {
    shell.pointLabels[v] = PointLabel::BaseRing;
  }
  std::vector<Id> ringFaces;
  for (const Tri& t : ring)
  {
    ringFaces.push_back(static_cast<Id>(shell.faces.size()));
    shell.faces.push_back(t);
    shell.faceLabels.push_back(FaceLabel::BaseRing);
    shell.faceInputIds.push_back(-1);
  }
  ringTriangles = static_cast<Id>(ring.size());
  shell.open = true;
  return CheckBaseRing(shell, ringFaces, error);
}

// Cheap combinatorial checks come first, so the user hears about the most basic problem; the
// self-intersection tests precede the volume-based orientation, whose sign means nothing for a
// self-intersecting surface; crossing precedes nesting, which is only decidable for disjoint walls;
// walls that are nested but closer than rounding come last.
bool PrepareShellSteps(const TriangleSurface& endocardium, const TriangleSurface& epicardium,
  Shell& shell, std::string& error, PreparationStats* stats)
{
  Wall endo, epi;
  bool nearOk = true;
  std::string nearError;
  std::exception_ptr nearThrew;
  // The two walls' own steps, and the two checks between them, are independent: each pair runs
  // on two cores (a tenth of the shared ico-xl's run on one). The error is the one the steps
  // would give one after the other: the first pair's, the endocardium's before the epicardium's.
  // An exception counts where the sequential steps would have met it: RunBoth rethrows the
  // first's, and the second's is dropped when the first failed, as the steps would have stopped
  // before the second.
  const auto both = [&error](const auto& first, const auto& second) {
    bool firstOk = false, secondOk = false;
    std::string firstError, secondError;
    std::exception_ptr secondThrew;
    RunBoth([&] { firstOk = first(firstError); },
      [&] {
        try
        {
          secondOk = second(secondError);
        }
        catch (...)
        {
          secondThrew = std::current_exception();
        }
      });
    if (firstOk && secondThrew)
    {
      std::rethrow_exception(secondThrew);
    }
    error = !firstOk ? firstError : secondError;
    return firstOk && secondOk;
  };
  if (!both([&](std::string& e) { return PrepareTopology(endocardium, "endocardium", endo, e); },
        [&](std::string& e) { return PrepareTopology(epicardium, "epicardium", epi, e); }) ||
    !CheckBoundaryLoops(endo, epi, error) || !CheckNotIdentical(endo, epi, error) ||
    !both([&](std::string& e) { return CheckSelfIntersection(endo, e); },
      [&](std::string& e) { return CheckSelfIntersection(epi, e); }) ||
    !both([&](std::string& e) { return OrientOutwards(endo, e); },
      [&](std::string& e) { return OrientOutwards(epi, e); }) ||
    !both(
      [&](std::string& e) {
        // The walls' near contact, after the crossing on the same core (only disjoint walls can
        // be near): its answer is kept for after the nesting, whose error comes first.
        if (!CheckNoCrossing(endo, epi, e))
        {
          return false;
        }
        // Its exception too waits: it counts only where the nesting passed.
        try
        {
          nearOk = CheckNoNearContact(endo, epi, nearError);
        }
        catch (...)
        {
          nearThrew = std::current_exception();
        }
        return true;
      },
      [&](std::string& e) { return CheckNesting(endo, epi, e); }))
  {
    return false;
  }
  if (nearThrew)
  {
    std::rethrow_exception(nearThrew);
  }
  if (!nearOk)
  {
    error = nearError;
    return false;
  }
  AssembleWalls(endo, epi, shell);
  Id ringTriangles = 0;
  if (!endo.base.empty() && !AddBaseRing(endo, epi, shell, ringTriangles, error))
  {
    return false;
  }
  const EnclosedVolume enclosed = SignedVolume(shell.points, shell.faces, {});
  if (!(enclosed.volume > 0))
  {
    // Nested, non-crossing walls always give a positive volume; this guards the reasoning.
    error = "the prepared myocardium boundary has a non-positive volume (" +
      std::to_string(enclosed.volume) + "): the walls are not nested as expected";
    return false;
  }
  if (stats)
  {
    stats->mergedPoints = endo.surface.mergedPoints + epi.surface.mergedPoints;
    stats->flippedTriangles = std::count(endo.flipped.begin(), endo.flipped.end(), 1) +
      std::count(epi.flipped.begin(), epi.flipped.end(), 1);
    stats->baseRingTriangles = ringTriangles;
  }
  return true;
}
}

std::string DescribeCloseWalls(const Shell& shell, double gap)
{
  std::vector<Tri> endo, epi;
  std::vector<Id> endoFace, epiFace;
  for (std::size_t f = 0; f < shell.faces.size(); ++f)
  {
    if (shell.faceLabels[f] == FaceLabel::Endocardium)
    {
      endo.push_back(shell.faces[f]);
      endoFace.push_back(shell.faceInputIds[f]);
    }
    else if (shell.faceLabels[f] == FaceLabel::Epicardium)
    {
      epi.push_back(shell.faces[f]);
      epiFace.push_back(shell.faceInputIds[f]);
    }
  }
  NearContact near;
  if (!FindNearContact(shell.points, endo, shell.points, epi, gap, near))
  {
    return std::string();
  }
  const auto point = [&](bool, Id v) {
    return std::string(v < shell.numberOfEndocardialPoints ? "endocardium " : "epicardium ") +
      FormatPointWithId(shell.pointInputIds[v], shell.points[v]);
  };
  const auto triangle = [&](bool inEndocardium, Id t) {
    return inEndocardium ? endoFace[t] : epiFace[t];
  };
  return "the walls come close there: " + NearContactText(near, point, triangle) + ", " +
    FormatNumber(near.distance / near.size) + " of their triangles' size (" +
    FormatNumber(near.size) + "); walls this close are the likely cause, move them apart there";
}

bool PrepareShell(const TriangleSurface& endocardium, const TriangleSurface& epicardium, Shell& shell,
  std::string& error, PreparationStats* stats)
{
  error.clear();
  if (stats)
  {
    *stats = PreparationStats();
  }
  // Whatever the input, the caller gets an answer rather than an exception (e.g. out of memory,
  // or a CGAL precondition on some input nobody foresaw).
  try
  {
    return PrepareShellSteps(endocardium, epicardium, shell, error, stats);
  }
  catch (const std::exception& exception)
  {
    error = std::string("shell preparation failed unexpectedly: ") + exception.what();
  }
  catch (...)
  {
    error = "shell preparation failed unexpectedly";
  }
  return false;
}
}

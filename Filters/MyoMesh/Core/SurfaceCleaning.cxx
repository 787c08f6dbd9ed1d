#include "SurfaceCleaning.h"

#include "Predicates.h"
#include "Quality.h"
#include "ShellDiagnostics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace myomesh
{
namespace
{
bool IsFinite(const Vec3& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Adding +0.0 turns -0.0 into +0.0 and leaves every other value alone, so equal points store equal bits.
Vec3 WithoutNegativeZero(const Vec3& p)
{
  return Vec3{ p[0] + 0.0, p[1] + 0.0, p[2] + 0.0 };
}

bool CheckIdsAndCoordinates(
  const TriangleSurface& input, const std::string& name, std::vector<char>& used, std::string& error)
{
  const Id numberOfPoints = static_cast<Id>(input.points.size());
  if (input.points.empty() || input.triangles.empty())
  {
    error = "the " + name + " is empty (it has " + std::to_string(input.points.size()) +
      " points and " + std::to_string(input.triangles.size()) + " triangles)";
    return false;
  }
  used.assign(input.points.size(), 0);
  for (std::size_t t = 0; t < input.triangles.size(); ++t)
  {
    for (const Id v : input.triangles[t])
    {
      if (v < 0 || v >= numberOfPoints)
      {
        error = "triangle " + std::to_string(t) + " of the " + name + " uses point id " +
          std::to_string(v) + ", which is out of range (the " + name + " has " +
          std::to_string(numberOfPoints) + " points, ids 0 to " + std::to_string(numberOfPoints - 1) +
          ")";
        return false;
      }
      used[v] = 1;
    }
  }
  for (Id v = 0; v < numberOfPoints; ++v)
  {
    if (used[v] && !IsFinite(input.points[v]))
    {
      error = "point " + std::to_string(v) + " of the " + name +
        " has a non-finite (NaN or infinite) coordinate: " + FormatPoint(input.points[v]);
      return false;
    }
  }
  return true;
}

// Sorting makes the merge O(n log n) and independent of hashing; ties keep the smallest user id first.
void MergeCoincidentPoints(const TriangleSurface& input, const std::vector<char>& used,
  CleanSurface& clean)
{
  const Id numberOfPoints = static_cast<Id>(input.points.size());
  std::vector<Vec3> normalized(input.points.size());
  std::vector<Id> order;
  order.reserve(input.points.size());
  for (Id v = 0; v < numberOfPoints; ++v)
  {
    if (used[v])
    {
      normalized[v] = WithoutNegativeZero(input.points[v]);
      order.push_back(v);
    }
  }
  std::sort(order.begin(), order.end(), [&](Id a, Id b) {
    return normalized[a] != normalized[b] ? normalized[a] < normalized[b] : a < b;
  });
  // representative[v]: the first user point at v's position.
  std::vector<Id> representative(input.points.size(), -1);
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    const bool sameAsPrevious = k > 0 && normalized[order[k]] == normalized[order[k - 1]];
    representative[order[k]] = sameAsPrevious ? representative[order[k - 1]] : order[k];
  }
  // New ids follow the user's order of first occurrences.
  std::vector<Id> newId(input.points.size(), -1);
  clean.points.clear();
  clean.pointInputIds.clear();
  clean.mergedPoints = 0;
  for (Id v = 0; v < numberOfPoints; ++v)
  {
    if (!used[v])
    {
      continue;
    }
    if (representative[v] == v)
    {
      newId[v] = static_cast<Id>(clean.points.size());
      clean.points.push_back(normalized[v]);
      clean.pointInputIds.push_back(v);
    }
    else
    {
      ++clean.mergedPoints;
    }
  }
  clean.triangles.resize(input.triangles.size());
  for (std::size_t t = 0; t < input.triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      clean.triangles[t][k] = newId[representative[input.triangles[t][k]]];
    }
  }
}

bool CheckDegenerateTriangles(
  const TriangleSurface& input, const CleanSurface& clean, std::string& error)
{
  for (std::size_t t = 0; t < clean.triangles.size(); ++t)
  {
    const Tri& tri = clean.triangles[t];
    const Vec3 &a = clean.points[tri[0]], &b = clean.points[tri[1]], &c = clean.points[tri[2]];
    const bool repeated = tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2];
    const bool collinear = repeated || exact::Collinear(a, b, c);
    // Too thin to carry a tet the mesher keeps: collinear up to rounding (a point placed on an
    // edge in floating point), or a cap or needle so thin that every tet on it would be flat to
    // rounding, so the mesher could only fail, after all its runs, without naming the triangle.
    const double bound = collinear ? 0.0 : FaceRadiusRatioBound(a, b, c);
    if (collinear || bound < RoundingFlatRadiusRatio)
    {
      const Tri& original = input.triangles[t];
      std::string why = repeated ? " are not three distinct points" : " are collinear";
      if (!collinear)
      {
        why = bound > 0.0
          ? " are nearly collinear: every tetrahedron on it would have a radius ratio under " +
            FormatNumber(bound) + ", flat to rounding (below " +
            FormatNumber(RoundingFlatRadiusRatio) + ")"
          : " are collinear to within rounding: its area rounds to zero, so every tetrahedron "
            "on it would be flat to rounding";
      }
      error = std::string(collinear ? "degenerate (zero-area) triangle "
                                    : "degenerate (too thin to mesh) triangle ") +
        std::to_string(t) + " of the " + clean.name + ": its points " +
        std::to_string(original[0]) + ", " + std::to_string(original[1]) + ", " +
        std::to_string(original[2]) + " at " + FormatPoint(a) + ", " + FormatPoint(b) + ", " +
        FormatPoint(c) + why;
      return false;
    }
  }
  return true;
}

bool CheckDuplicateTriangles(const CleanSurface& clean, std::string& error)
{
  std::vector<std::pair<Tri, Id>> sorted(clean.triangles.size());
  for (std::size_t t = 0; t < clean.triangles.size(); ++t)
  {
    Tri key = clean.triangles[t];
    std::sort(key.begin(), key.end());
    sorted[t] = { key, static_cast<Id>(t) };
  }
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 1; k < sorted.size(); ++k)
  {
    if (sorted[k].first == sorted[k - 1].first)
    {
      const Tri& key = sorted[k].first;
      error = "duplicate triangles " + std::to_string(sorted[k - 1].second) + " and " +
        std::to_string(sorted[k].second) + " of the " + clean.name + ": both join " +
        FormatPointWithId(clean.pointInputIds[key[0]], clean.points[key[0]]) + ", " +
        FormatPointWithId(clean.pointInputIds[key[1]], clean.points[key[1]]) + " and " +
        FormatPointWithId(clean.pointInputIds[key[2]], clean.points[key[2]]);
      return false;
    }
  }
  return true;
}
}

bool CleanSurfaceInput(
  const TriangleSurface& input, const std::string& name, CleanSurface& clean, std::string& error)
{
  clean = CleanSurface();
  clean.name = name;
  std::vector<char> used;
  if (!CheckIdsAndCoordinates(input, name, used, error))
  {
    return false;
  }
  MergeCoincidentPoints(input, used, clean);
  return CheckDegenerateTriangles(input, clean, error) && CheckDuplicateTriangles(clean, error);
}
}

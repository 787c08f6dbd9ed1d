// An independent check of a tetrahedral mesh of a shell. It uses only the exact orientation
// predicate and its own face bookkeeping, nothing of the mesher, so a mesher bug cannot hide
// itself.
//
// Why these checks suffice: when every tetrahedron is positive and every interior face is shared by
// two tetrahedra on opposite sides, the boundary of the chain of tetrahedra is exactly the set of
// faces used once. If those are exactly the expected boundary, oriented outwards, then every point
// of the domain is covered by exactly one tetrahedron (the covering number equals the winding
// number of the boundary, which is 1 inside and 0 outside): no overlaps, no gaps. The volume
// comparison is an extra, floating-point confirmation of the same fact.
#include "MeshValidation.h"

#include "Concurrency.h"
#include "Predicates.h"
#include "Quality.h"
#include "VectorMath.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <tuple>

namespace myomesh
{
namespace
{
constexpr int MaximumReportedProblems = 12;
constexpr double VolumeTolerance = 1e-9;

// Vertex ids of a face as a set.
using FaceKey = std::array<Id, 3>;

FaceKey Key(Id a, Id b, Id c)
{
  FaceKey key{ a, b, c };
  std::sort(key.begin(), key.end());
  return key;
}

// One tetrahedron seen from one of its faces (the one opposite its vertex `index`); its face's
// key is computed from the tetrahedron when needed: stored, it made the table five times larger,
// and the table is the largest allocation of the Delaunay start's peak (checking the recovered
// cells).
struct FaceUse
{
  std::uint64_t tet : 62;
  std::uint64_t index : 2;
};

// Every tetrahedron's faces sorted by vertex set, so that the uses of a face are adjacent, in
// tetrahedron order. A map of face records, each with its own list of uses, allocated two blocks
// per face: a tenth of the Delaunay start on the shared ico-xl, whose recovery is checked here.
// Then one sort of all uses, still a tenth there (a million records, and a binary search of them
// per expected boundary face). Now the uses are placed by their face's smallest vertex (two
// passes over the tets, no copy) and each vertex's few are sorted: the same order as the one
// sort, since the smallest vertex is the key's first.
class FaceTable
{
public:
  // The faces of the tets whose vertex ids are all in [0, numberOfPoints).
  FaceTable(const std::vector<Tet>& tets, Id numberOfPoints)
    : Tets(tets)
    , First(static_cast<std::size_t>(numberOfPoints) + 1, 0)
  {
    const auto valid = [numberOfPoints](const Tet& t) {
      return std::all_of(t.begin(), t.end(), [numberOfPoints](Id v) { return v >= 0 && v < numberOfPoints; });
    };
    for (const Tet& t : tets)
    {
      if (valid(t))
      {
        for (int i = 0; i < 4; ++i)
        {
          ++this->First[static_cast<std::size_t>(Smallest(t, i)) + 1];
        }
      }
    }
    for (std::size_t v = 1; v < this->First.size(); ++v)
    {
      this->First[v] += this->First[v - 1];
    }
    this->Uses.resize(this->First.back());
    // The uses whose smallest vertex is in [low, high): placed, then each vertex's sorted. The two
    // halves of the vertices write disjoint parts of Uses and of `next`, so they run on two cores
    // (the table was two thirds of this check on the shared ico-xl).
    std::vector<std::size_t> next(this->First.begin(), this->First.end() - 1);
    const auto place = [&](std::size_t low, std::size_t high) {
      for (Id tet = 0; tet < static_cast<Id>(tets.size()); ++tet)
      {
        if (valid(tets[tet]))
        {
          for (int i = 0; i < 4; ++i)
          {
            const auto s = static_cast<std::size_t>(Smallest(tets[tet], i));
            if (s >= low && s < high)
            {
              this->Uses[next[s]++] = { static_cast<std::uint64_t>(tet), static_cast<std::uint64_t>(i) };
            }
          }
        }
      }
      std::vector<std::pair<FaceKey, std::uint64_t>> keyed; // (key, tet * 4 + index)
      for (std::size_t v = low; v < high; ++v)
      {
        // Each use's key once, not once per comparison.
        keyed.clear();
        for (std::size_t k = this->First[v]; k < this->First[v + 1]; ++k)
        {
          const FaceUse& u = this->Uses[k];
          keyed.push_back({ this->KeyOf(u), static_cast<std::uint64_t>(u.tet) * 4 + u.index });
        }
        std::sort(keyed.begin(), keyed.end());
        for (std::size_t k = 0; k < keyed.size(); ++k)
        {
          this->Uses[this->First[v] + k] = { keyed[k].second / 4, keyed[k].second % 4 };
        }
      }
    };
    // Split where half of the uses are: they gather at low ids, being keyed by their smallest
    // vertex (97 % below the middle id on the phantom's mesh).
    const std::size_t points = this->First.size() - 1;
    const std::size_t half = static_cast<std::size_t>(
      std::upper_bound(this->First.begin(), this->First.end(), this->First.back() / 2) -
      this->First.begin() - 1);
    RunBoth([&] { place(0, half); }, [&] { place(half, points); });
  }

  // f(key, first use, number of uses) for every face, in key order.
  template <typename F>
  void ForEachFace(F&& f) const
  {
    for (std::size_t k = 0; k < this->Uses.size();)
    {
      const FaceKey key = this->KeyOf(this->Uses[k]);
      std::size_t end = k + 1;
      while (end < this->Uses.size() && this->KeyOf(this->Uses[end]) == key)
      {
        ++end;
      }
      f(key, &this->Uses[k], end - k);
      k = end;
    }
  }
  // Uses of a face whose vertex ids are in range.
  std::size_t Count(const FaceKey& key) const
  {
    const auto v = static_cast<std::size_t>(key[0]);
    const auto range = std::equal_range(this->Uses.begin() + static_cast<std::ptrdiff_t>(this->First[v]),
      this->Uses.begin() + static_cast<std::ptrdiff_t>(this->First[v + 1]), key, ByKey{ this });
    return static_cast<std::size_t>(range.second - range.first);
  }
  // The face's vertices as that tetrahedron sees it, and its vertex off the face.
  Tri Face(const FaceUse& use) const { return this->Face(use.tet, use.index); }
  Id Opposite(const FaceUse& use) const { return this->Tets[use.tet][use.index]; }

private:
  struct ByKey
  {
    const FaceTable* table;
    bool operator()(const FaceUse& u, const FaceKey& k) const { return table->KeyOf(u) < k; }
    bool operator()(const FaceKey& k, const FaceUse& u) const { return k < table->KeyOf(u); }
  };
  FaceKey KeyOf(const FaceUse& use) const { return Key(this->Face(use)); }
  static Id Smallest(const Tet& t, int i)
  {
    return std::min({ t[(i + 1) % 4], t[(i + 2) % 4], t[(i + 3) % 4] });
  }
  Tri Face(Id tet, int i) const
  {
    const Tet& t = this->Tets[tet];
    return Tri{ t[(i + 1) % 4], t[(i + 2) % 4], t[(i + 3) % 4] };
  }
  static FaceKey Key(const Tri& f) { return myomesh::Key(f[0], f[1], f[2]); }
  const std::vector<Tet>& Tets;
  std::vector<std::size_t> First; // the uses of faces whose smallest vertex is v: [First[v], First[v+1])
  std::vector<FaceUse> Uses;
};

double SignedVolume6(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) +
    u[2] * (v[0] * w[1] - v[1] * w[0]);
}

// Collects the first few problems into the report's message; counts are kept by the caller.
class ProblemLog
{
public:
  std::ostringstream& Add()
  {
    ++this->Count;
    if (this->Count <= MaximumReportedProblems)
    {
      return this->Stream;
    }
    this->Discard.str("");
    return this->Discard;
  }
  std::string Text() const
  {
    std::string text = this->Stream.str();
    if (this->Count > MaximumReportedProblems)
    {
      text +=
        "... and " + std::to_string(this->Count - MaximumReportedProblems) + " more problems\n";
    }
    return text;
  }

private:
  int Count = 0;
  std::ostringstream Stream;
  std::ostringstream Discard;
};

std::ostream& operator<<(std::ostream& os, const Tri& t)
{
  return os << "(" << t[0] << "," << t[1] << "," << t[2] << ")";
}
// Tetrahedra: ids in range and exactly positive (counted in nonPositiveTets). Returns 6 times the
// signed mesh volume.
long double CheckTets(
  const std::vector<Vec3>& points, const std::vector<Tet>& tets, Id& nonPositiveTets, ProblemLog& log)
{
  const Id numberOfPoints = static_cast<Id>(points.size());
  auto validId = [numberOfPoints](Id id) { return id >= 0 && id < numberOfPoints; };
  long double meshVolume6 = 0.0L;
  for (Id t = 0; t < static_cast<Id>(tets.size()); ++t)
  {
    const Tet& tet = tets[t];
    if (!std::all_of(tet.begin(), tet.end(), validId))
    {
      ++nonPositiveTets;
      log.Add() << "tet " << t << " has a vertex id out of range [0," << numberOfPoints << ")\n";
      continue;
    }
    const Vec3 &a = points[tet[0]], &b = points[tet[1]], &c = points[tet[2]], &d = points[tet[3]];
    if (exact::Orient3D(a, b, c, d) <= 0)
    {
      ++nonPositiveTets;
      log.Add() << "tet " << t << " (" << tet[0] << "," << tet[1] << "," << tet[2] << "," << tet[3]
                << ") is " << (exact::Orient3D(a, b, c, d) == 0 ? "flat" : "inverted") << "\n";
    }
    meshVolume6 += SignedVolume6(a, b, c, d);
  }
  return meshVolume6;
}
}

Id FirstFlatToRounding(
  const std::vector<Vec3>& points, const std::vector<Tet>& tets, double minimumRadiusRatio)
{
  for (Id t = 0; t < static_cast<Id>(tets.size()); ++t)
  {
    const Vec3 &a = points[tets[t][0]], &b = points[tets[t][1]], &c = points[tets[t][2]],
               &d = points[tets[t][3]];
    const Vec3 ab = Sub(b, a), ac = Sub(c, a), ad = Sub(d, a);
    if (!(Dot(Cross(ab, ac), ad) > 0.0) || !(Dot(ab, Cross(ac, ad)) > 0.0) ||
      !(RadiusRatio(a, b, c, d) >= minimumRadiusRatio))
    {
      return t;
    }
  }
  return -1;
}

ValidationReport ValidateMesh(
  const std::vector<Vec3>& points, const std::vector<Tet>& tets, const std::vector<Tri>& boundary)
{
  ValidationReport report;
  report.tets = static_cast<Id>(tets.size());
  ProblemLog log;
  const Id numberOfPoints = static_cast<Id>(points.size());
  auto validId = [numberOfPoints](Id id) { return id >= 0 && id < numberOfPoints; };

  // Tetrahedra: ids in range and exactly positive; their faces, keyed by vertex set.
  const long double meshVolume6 = CheckTets(points, tets, report.nonPositiveTets, log);
  const FaceTable faces(tets, static_cast<Id>(points.size()));
  report.meshVolume = static_cast<double>(meshVolume6 / 6.0L);

  // Expected boundary: each face once, ids in range. The enclosed volume by the divergence theorem,
  // as a sum of cones from one reference point near the shell (any point gives the same sum; a near
  // one avoids cancellation when the shell is far from the origin).
  std::vector<std::pair<FaceKey, Id>> expected; // vertex set -> index into boundary, sorted
  expected.reserve(boundary.size());
  for (Id f = 0; f < static_cast<Id>(boundary.size()); ++f)
  {
    const Tri& face = boundary[f];
    if (std::all_of(face.begin(), face.end(), validId))
    {
      expected.emplace_back(Key(face[0], face[1], face[2]), f);
    }
  }
  std::sort(expected.begin(), expected.end());
  std::vector<char> repeated(boundary.size(), 0); // a later copy of an earlier face
  for (std::size_t k = 1; k < expected.size(); ++k)
  {
    if (expected[k].first == expected[k - 1].first)
    {
      repeated[expected[k].second] = 1;
    }
  }
  expected.erase(std::unique(expected.begin(), expected.end(),
                   [](const auto& x, const auto& y) { return x.first == y.first; }),
    expected.end());
  long double shellVolume6 = 0.0L;
  const Vec3* reference = nullptr;
  for (Id f = 0; f < static_cast<Id>(boundary.size()); ++f)
  {
    const Tri& face = boundary[f];
    if (!std::all_of(face.begin(), face.end(), validId))
    {
      ++report.missingBoundaryFaces;
      log.Add() << "boundary face " << f << " " << face << " has a vertex id out of range\n";
      continue;
    }
    if (repeated[f])
    {
      // Listed twice: it cannot be a face of exactly one tetrahedron of a valid mesh of this shell.
      ++report.missingBoundaryFaces;
      log.Add() << "boundary face " << f << " " << face << " is listed twice\n";
      continue;
    }
    if (!reference)
    {
      reference = &points[face[0]];
    }
    shellVolume6 += SignedVolume6(*reference, points[face[0]], points[face[1]], points[face[2]]);
  }
  report.shellVolume = static_cast<double>(shellVolume6 / 6.0L);
  auto findExpected = [&expected](const FaceKey& key) {
    const auto it = std::lower_bound(expected.begin(), expected.end(), key,
      [](const std::pair<FaceKey, Id>& e, const FaceKey& k) { return e.first < k; });
    return it != expected.end() && it->first == key ? it->second : Id(-1);
  };

  // Faces used once must be expected boundary faces with the tetrahedron inside; faces used twice
  // need their tetrahedra on opposite sides; no face may be used more often.
  faces.ForEachFace([&](const FaceKey& key, const FaceUse* uses, std::size_t count) {
    const Tri face = faces.Face(uses[0]);
    const Vec3 &a = points[face[0]], &b = points[face[1]], &c = points[face[2]];
    if (count > 2)
    {
      ++report.overusedFaces;
      std::ostringstream& os = log.Add();
      os << "face " << face << " is shared by " << count << " tets:";
      for (std::size_t k = 0; k < count; ++k)
      {
        os << " " << uses[k].tet;
      }
      os << "\n";
    }
    else if (count == 2)
    {
      const int side0 = exact::Orient3D(a, b, c, points[faces.Opposite(uses[0])]);
      const int side1 = exact::Orient3D(a, b, c, points[faces.Opposite(uses[1])]);
      if (side0 * side1 >= 0)
      {
        ++report.foldedFaces;
        log.Add() << "interior face " << face << ": tets " << uses[0].tet << " and "
                  << uses[1].tet << " lie on the same side (folded)\n";
      }
    }
    else // used once
    {
      const Id f = findExpected(key);
      if (f < 0)
      {
        ++report.extraBoundaryFaces;
        log.Add() << "face " << face << " of tet " << uses[0].tet
                  << " is on the boundary but is not an expected boundary face\n";
        return;
      }
      const Tri& outward = boundary[f];
      const Vec3 &p = points[outward[0]], &q = points[outward[1]], &r = points[outward[2]];
      if (exact::Orient3D(p, q, r, points[faces.Opposite(uses[0])]) >= 0)
      {
        ++report.misorientedBoundaryFaces;
        log.Add() << "boundary face " << f << " " << outward << ": tet " << uses[0].tet
                  << " is on its outer side\n";
      }
    }
  });
  for (const auto& entry : expected)
  {
    const std::size_t count = faces.Count(entry.first);
    if (count != 1)
    {
      ++report.missingBoundaryFaces;
      log.Add() << "boundary face " << entry.second << " " << boundary[entry.second]
                << " is used by " << count << " tets instead of 1\n";
    }
  }

  // A boundary oriented inwards or empty encloses no positive volume: nothing can match it.
  if (report.shellVolume > 0.0)
  {
    report.relativeVolumeError =
      std::abs(report.meshVolume - report.shellVolume) / report.shellVolume;
  }
  else
  {
    report.relativeVolumeError = std::numeric_limits<double>::infinity();
    log.Add() << "the expected boundary encloses a non-positive volume " << report.shellVolume
              << "\n";
  }
  if (!(report.relativeVolumeError < VolumeTolerance) && report.shellVolume > 0.0)
  {
    log.Add() << "mesh volume " << report.meshVolume << " differs from the enclosed volume "
              << report.shellVolume << " by " << report.relativeVolumeError << " (relative)\n";
  }

  report.valid = report.nonPositiveTets == 0 && report.overusedFaces == 0 &&
    report.missingBoundaryFaces == 0 && report.extraBoundaryFaces == 0 &&
    report.misorientedBoundaryFaces == 0 && report.foldedFaces == 0 &&
    report.relativeVolumeError < VolumeTolerance;
  report.message = log.Text();
  if (report.foldedFaces > 0)
  {
    // First in the message: the folded faces' own lines may be past the dozen it lists.
    report.message = std::to_string(report.foldedFaces) + " folded interior faces\n" + report.message;
  }
  return report;
}
}

namespace myomesh
{
namespace
{
// An input triangle prepared for point-on-triangle tests.
struct InputTriangle
{
  Vec3 p, q, r;
  Vec3 normal; // (q - p) x (r - p)
  double normal2 = 0.0;
  double scale = 0.0; // longest edge
  Vec3 low, high;     // bounding box
};

// Relative distance of x from the triangle (plane distance and barycentric excess, each divided
// by the longest edge); 0 on the closed triangle.
double RelativeDistance(const InputTriangle& t, const Vec3& x)
{
  if (!(t.normal2 > 0.0) || !(t.scale > 0.0))
  {
    return std::numeric_limits<double>::infinity();
  }
  const double plane = std::abs(Dot(t.normal, Sub(x, t.p))) / std::sqrt(t.normal2);
  // Barycentric coordinates of the projection; a negative one times the triangle's height over
  // that edge is the distance outside it, bounded here by |lambda| * scale.
  const double lp = Dot(Cross(Sub(t.q, x), Sub(t.r, x)), t.normal) / t.normal2;
  const double lq = Dot(Cross(Sub(t.r, x), Sub(t.p, x)), t.normal) / t.normal2;
  const double lr = 1.0 - lp - lq;
  const double outside = std::max({ 0.0, -lp, -lq, -lr });
  return std::max(plane / t.scale, outside);
}
}

RefinedValidationReport ValidateRefinedMesh(const std::vector<Vec3>& points,
  const std::vector<Tet>& tets, const std::vector<Vec3>& inputPoints,
  const std::vector<Tri>& inputBoundary, double tolerance)
{
  RefinedValidationReport report;
  report.tets = static_cast<Id>(tets.size());
  ProblemLog log;

  const long double meshVolume6 = CheckTets(points, tets, report.nonPositiveTets, log);
  const FaceTable faces(tets, static_cast<Id>(points.size()));
  report.meshVolume = static_cast<double>(meshVolume6 / 6.0L);

  // The input triangles, their enclosed volume, and a uniform grid over their bounding boxes.
  std::vector<InputTriangle> input;
  input.reserve(inputBoundary.size());
  long double shellVolume6 = 0.0L;
  Vec3 low{ std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  Vec3 high{ -low[0], -low[1], -low[2] };
  double meanScale = 0.0;
  for (const Tri& f : inputBoundary)
  {
    InputTriangle t;
    t.p = inputPoints[f[0]];
    t.q = inputPoints[f[1]];
    t.r = inputPoints[f[2]];
    t.normal = Cross(Sub(t.q, t.p), Sub(t.r, t.p));
    t.normal2 = Dot(t.normal, t.normal);
    t.scale = std::max({ Norm(Sub(t.q, t.p)), Norm(Sub(t.r, t.q)), Norm(Sub(t.p, t.r)) });
    for (int d = 0; d < 3; ++d)
    {
      t.low[d] = std::min({ t.p[d], t.q[d], t.r[d] }) - tolerance * t.scale;
      t.high[d] = std::max({ t.p[d], t.q[d], t.r[d] }) + tolerance * t.scale;
      low[d] = std::min(low[d], t.low[d]);
      high[d] = std::max(high[d], t.high[d]);
    }
    meanScale += t.scale / std::max<std::size_t>(1, inputBoundary.size());
    shellVolume6 += SignedVolume6(inputPoints[inputBoundary[0][0]], t.p, t.q, t.r);
    input.push_back(t);
  }
  report.shellVolume = static_cast<double>(shellVolume6 / 6.0L);
  const double cell = meanScale > 0 ? meanScale : 1.0;
  int dims[3];
  for (int d = 0; d < 3; ++d)
  {
    dims[d] = input.empty() ? 1 : std::max(1, std::min(256, int((high[d] - low[d]) / cell) + 1));
  }
  auto cellIndex = [&](const Vec3& x, int d) {
    const int i = static_cast<int>(std::floor((x[d] - low[d]) / cell));
    return std::max(0, std::min(dims[d] - 1, i));
  };
  std::vector<std::vector<Id>> grid(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
  for (Id k = 0; k < static_cast<Id>(input.size()); ++k)
  {
    const InputTriangle& t = input[k];
    for (int i = cellIndex(t.low, 0); i <= cellIndex(t.high, 0); ++i)
      for (int j = cellIndex(t.low, 1); j <= cellIndex(t.high, 1); ++j)
        for (int l = cellIndex(t.low, 2); l <= cellIndex(t.high, 2); ++l)
          grid[(static_cast<std::size_t>(l) * dims[1] + j) * dims[0] + i].push_back(k);
  }

  std::vector<long double> coveredArea(input.size(), 0.0L);
  faces.ForEachFace([&](const FaceKey&, const FaceUse* uses, std::size_t count) {
    const Tri face = faces.Face(uses[0]);
    const Vec3 &a = points[face[0]], &b = points[face[1]], &c = points[face[2]];
    if (count > 2)
    {
      ++report.overusedFaces;
      log.Add() << "face " << face << " is shared by " << count << " tets\n";
      return;
    }
    if (count == 2)
    {
      const int side0 = exact::Orient3D(a, b, c, points[faces.Opposite(uses[0])]);
      const int side1 = exact::Orient3D(a, b, c, points[faces.Opposite(uses[1])]);
      if (side0 * side1 >= 0)
      {
        ++report.foldedFaces;
        log.Add() << "interior face " << face << " is folded\n";
      }
      return;
    }
    ++report.boundaryFaces;
    const Vec3 centroid{ (a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0,
      (a[2] + b[2] + c[2]) / 3.0 };
    const auto& candidates =
      grid[(static_cast<std::size_t>(cellIndex(centroid, 2)) * dims[1] + cellIndex(centroid, 1)) *
          dims[0] +
        cellIndex(centroid, 0)];
    Id found = -1;
    double distance = 0.0;
    for (Id k : candidates)
    {
      const double dist =
        std::max({ RelativeDistance(input[k], a), RelativeDistance(input[k], b),
          RelativeDistance(input[k], c) });
      if (dist <= tolerance)
      {
        found = k;
        distance = dist;
        break;
      }
    }
    if (found < 0)
    {
      ++report.boundaryFacesOffInput;
      log.Add() << "boundary face " << face << " of tet " << uses[0].tet
                << " lies on no input triangle\n";
      return;
    }
    report.maximumPointDistance = std::max(report.maximumPointDistance, distance);
    const InputTriangle& t = input[found];
    if (exact::Orient3D(t.p, t.q, t.r, points[faces.Opposite(uses[0])]) >= 0)
    {
      ++report.misorientedBoundaryFaces;
      log.Add() << "boundary face " << face << ": tet " << uses[0].tet
                << " is on the outer side of input triangle " << found << "\n";
    }
    coveredArea[found] += 0.5L * Norm(Cross(Sub(b, a), Sub(c, a)));
  });
  for (std::size_t k = 0; k < input.size(); ++k)
  {
    const long double area = 0.5L * std::sqrt(static_cast<long double>(input[k].normal2));
    const double error = area > 0 ? static_cast<double>(std::abs(coveredArea[k] - area) / area)
                                  : std::numeric_limits<double>::infinity();
    report.maximumRelativeAreaError = std::max(report.maximumRelativeAreaError, error);
    if (!(error <= 1e-9))
    {
      ++report.inputTrianglesNotCovered;
      log.Add() << "input triangle " << k << " is covered by boundary faces of total area "
                << static_cast<double>(coveredArea[k]) << " instead of "
                << static_cast<double>(area) << "\n";
    }
  }

  if (report.shellVolume > 0.0)
  {
    report.relativeVolumeError =
      std::abs(report.meshVolume - report.shellVolume) / report.shellVolume;
  }
  else
  {
    report.relativeVolumeError = std::numeric_limits<double>::infinity();
  }
  if (!(report.relativeVolumeError < VolumeTolerance))
  {
    log.Add() << "mesh volume " << report.meshVolume << " differs from the enclosed volume "
              << report.shellVolume << " by " << report.relativeVolumeError << " (relative)\n";
  }
  report.valid = report.nonPositiveTets == 0 && report.overusedFaces == 0 &&
    report.foldedFaces == 0 && report.boundaryFacesOffInput == 0 &&
    report.misorientedBoundaryFaces == 0 && report.inputTrianglesNotCovered == 0 &&
    report.relativeVolumeError < VolumeTolerance;
  report.message = log.Text();
  return report;
}
}

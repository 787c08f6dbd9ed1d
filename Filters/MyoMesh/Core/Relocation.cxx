// Why moving points, after subdividing: bisection can only put a new point at an edge's
// midpoint, while the field's features (the partial-volume peak in the middle of a blurred wall,
// the edge of a defect) lie where they lie. Measured on the phantom
// (scripts/perfusion_benchmark.py): on the clinically blurred image, the 7 561 tetrahedra of
// interpolation-error subdivision (threshold 5) miss the image by 2.87 percentage points (RMS),
// and by 1.96 once their interior points are moved; uniform refinement needs about 23 000 for
// that.
//
// Why this search: the star's error is smooth in the point's position but has no closed-form
// gradient (the field is an image), so a compass search (six axis directions, four step sizes
// from a quarter of the point's shortest edge down to a thirty-second) finds a local minimum with
// a few dozen evaluations (43 per point in the first pass of the core test) and no tuning per
// image. Why the quality floor, and per tetrahedron: the error
// alone would flatten the tetrahedra across the wall without bound, and a floor on the star's
// worst tetrahedron only (tried) lets every other one sink to it once the star has one bad
// tetrahedron (threshold 0.6 on the blurred image: the smallest dihedral angle 1.03 -> 0.12
// degrees, 355 -> 1253 tetrahedra under 10 degrees; per tetrahedron 1.31 degrees and 359).
#include "Relocation.h"

#include "Predicates.h"
#include "Quality.h"
#include "VectorMath.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace myomesh
{
namespace
{
// Barycentric coordinates of the centroids of a tetrahedron's eight midpoint subtetrahedra (four
// at the corners, four splitting the central octahedron along the diagonal between the midpoints
// of edges 0-2 and 1-3), each of volume V/8: the centroid rule on each gives an error measure
// that sees a peak inside the tetrahedron.
constexpr double kRule[8][4] = { { 0.625, 0.125, 0.125, 0.125 }, { 0.125, 0.625, 0.125, 0.125 },
  { 0.125, 0.125, 0.625, 0.125 }, { 0.125, 0.125, 0.125, 0.625 }, { 0.375, 0.25, 0.125, 0.25 },
  { 0.25, 0.125, 0.25, 0.375 }, { 0.125, 0.25, 0.375, 0.25 }, { 0.25, 0.375, 0.25, 0.125 } };

class Relocator
{
public:
  Relocator(RefinableMesh& mesh, const RelocationOptions& options, const FieldSampler& sample,
    const MesherCallbacks& callbacks)
    : Mesh(mesh)
    , Options(options)
    , Sample(sample)
    , Callbacks(callbacks)
  {
    this->Stars.resize(mesh.points.size());
    for (Id t = 0; t < static_cast<Id>(mesh.tets.size()); ++t)
    {
      for (Id v : mesh.tets[t])
      {
        this->Stars[v].push_back(t);
      }
    }
  }

  RelocationStats Run()
  {
    RefinableMesh& mesh = this->Mesh;
    const Id n = static_cast<Id>(mesh.points.size());
    // Sequence numbers: when each point last moved, and when each was last looked at.
    std::vector<Id> movedAt(n, 0), triedAt(n, -1);
    Id clock = 0;
    std::vector<Id> interior;
    for (Id p = mesh.numberOfShellPoints; p < n; ++p)
    {
      if (mesh.pointLabels[p] == PointLabel::Interior && !this->Stars[p].empty())
      {
        interior.push_back(p);
      }
    }
    this->Stats.candidates = static_cast<Id>(interior.size());
    const double work = static_cast<double>(interior.size()) * std::max(1, this->Options.sweeps);
    for (int sweep = 0; sweep < this->Options.sweeps && !this->Stats.aborted; ++sweep)
    {
      bool anyMoved = false;
      for (std::size_t k = 0; k < interior.size(); ++k)
      {
        const Id p = interior[k];
        if (k % 256 == 0)
        {
          if (this->Callbacks.abort && this->Callbacks.abort())
          {
            this->Stats.aborted = true;
            break;
          }
          if (this->Callbacks.progress)
          {
            this->Callbacks.progress((sweep * static_cast<double>(interior.size()) + k) / work);
          }
        }
        if (triedAt[p] >= 0 && !this->StarMovedSince(p, triedAt[p], movedAt))
        {
          continue;
        }
        triedAt[p] = ++clock;
        if (this->Relocate(p))
        {
          movedAt[p] = ++clock;
          anyMoved = true;
        }
      }
      if (!anyMoved)
      {
        break;
      }
    }
    for (Id p : interior)
    {
      this->Stats.moved += movedAt[p] > 0 ? 1 : 0;
    }
    return this->Stats;
  }

private:
  bool StarMovedSince(Id p, Id when, const std::vector<Id>& movedAt) const
  {
    for (Id t : this->Stars[p])
    {
      for (Id v : this->Mesh.tets[t])
      {
        if (movedAt[v] > when)
        {
          return true;
        }
      }
    }
    return false;
  }

  // The corners of tet t with its vertex p at x.
  std::array<const Vec3*, 4> Corners(Id t, Id p, const Vec3& x) const
  {
    const Tet& tet = this->Mesh.tets[t];
    std::array<const Vec3*, 4> v;
    for (int k = 0; k < 4; ++k)
    {
      v[k] = tet[k] == p ? &x : &this->Mesh.points[tet[k]];
    }
    return v;
  }

  // Whether every tetrahedron around p stays positive with p at x and keeps a radius ratio of
  // at least floors[i] (i: its place in p's star).
  bool KeepsShape(Id p, const Vec3& x, const std::vector<double>& floors) const
  {
    const std::vector<Id>& star = this->Stars[p];
    for (std::size_t i = 0; i < star.size(); ++i)
    {
      const std::array<const Vec3*, 4> v = this->Corners(star[i], p, x);
      if (exact::Orient3D(*v[0], *v[1], *v[2], *v[3]) <= 0 ||
        RadiusRatio(*v[0], *v[1], *v[2], *v[3]) < floors[i])
      {
        return false;
      }
    }
    return true;
  }

  // Squared L2 error over the tetrahedra around p with p at x (value fx), by the centroids of
  // the eight midpoint subtetrahedra. It stops summing once the sum reaches `bound` (a trial
  // that cannot win needs no more samples), so the result is exact only below it.
  double StarError(Id p, const Vec3& x, double fx, double bound)
  {
    const RefinableMesh& mesh = this->Mesh;
    double error = 0.0;
    for (Id t : this->Stars[p])
    {
      const std::array<const Vec3*, 4> v = this->Corners(t, p, x);
      std::array<double, 4> f;
      for (int k = 0; k < 4; ++k)
      {
        f[k] = mesh.tets[t][k] == p ? fx : mesh.values[mesh.tets[t][k]];
      }
      double misses = 0.0;
      for (const auto& b : kRule)
      {
        Vec3 q{ 0.0, 0.0, 0.0 };
        double interpolated = 0.0;
        for (int k = 0; k < 4; ++k)
        {
          for (int d = 0; d < 3; ++d)
          {
            q[d] += b[k] * (*v[k])[d];
          }
          interpolated += b[k] * f[k];
        }
        const double miss = interpolated - this->Sample(q);
        misses += miss * miss;
      }
      // Clamped: a tetrahedron positive by the exact test can still round to a volume <= 0 when
      // it is nearly flat, and a negative term would break the early exit's monotone sum.
      error += std::max(0.0, SignedVolume(*v[0], *v[1], *v[2], *v[3])) * (misses / 8.0);
      if (error >= bound)
      {
        break;
      }
    }
    return error;
  }

  // Compass search from p's position; true when p moved.
  bool Relocate(Id p)
  {
    RefinableMesh& mesh = this->Mesh;
    Vec3 x = mesh.points[p];
    double fx = mesh.values[p];
    // What each tet around p may not fall below: min(floor, its radius ratio now).
    std::vector<double> floors;
    double shortest2 = std::numeric_limits<double>::max();
    for (Id t : this->Stars[p])
    {
      const std::array<const Vec3*, 4> v = this->Corners(t, p, x);
      floors.push_back(std::min(this->Options.qualityFloor, RadiusRatio(*v[0], *v[1], *v[2], *v[3])));
      for (Id u : mesh.tets[t])
      {
        if (u != p)
        {
          const Vec3 d = Sub(mesh.points[u], x);
          shortest2 = std::min(shortest2, Dot(d, d));
        }
      }
    }
    double error = this->StarError(p, x, fx, std::numeric_limits<double>::infinity());
    bool moved = false;
    double step = 0.25 * std::sqrt(shortest2);
    for (int level = 0; level < 4; ++level, step *= 0.5)
    {
      // At most eight steps at one size: the search goes on at the next, smaller one.
      for (int steps = 0; steps < 8; ++steps)
      {
        bool improved = false;
        for (int d = 0; d < 3 && !improved; ++d)
        {
          for (double sign : { -1.0, 1.0 })
          {
            Vec3 y = x;
            y[d] += sign * step;
            ++this->Stats.evaluations;
            if (!this->KeepsShape(p, y, floors))
            {
              continue;
            }
            const double fy = this->Sample(y);
            const double bound = error * (1.0 - 1e-9);
            const double e = this->StarError(p, y, fy, bound);
            if (e < bound)
            {
              x = y;
              fx = fy;
              error = e;
              improved = moved = true;
              break;
            }
          }
        }
        if (!improved)
        {
          break;
        }
      }
    }
    if (moved)
    {
      mesh.points[p] = x;
      mesh.values[p] = fx;
    }
    return moved;
  }

  RefinableMesh& Mesh;
  const RelocationOptions& Options;
  const FieldSampler& Sample;
  const MesherCallbacks& Callbacks;
  RelocationStats Stats;
  std::vector<std::vector<Id>> Stars;
};
}

RelocationStats RelocateInteriorPoints(RefinableMesh& mesh, const RelocationOptions& options,
  const FieldSampler& sample, const MesherCallbacks& callbacks)
{
  Relocator relocator(mesh, options, sample, callbacks);
  return relocator.Run();
}
}

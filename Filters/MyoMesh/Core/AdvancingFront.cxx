// The advancing front of the seed method: one tetrahedron, then growth through the adjacency of
// what is already built, node candidates from the skirts of the active face's vertices.
#include "FrontMesher.h"

#include "EdgeSplitting.h"
#include "Improvement.h"
#include "MeshValidation.h"
#include "QualityRefinement.h"
#include "SliverRemoval.h"
#include "Smoothing.h"
#include "TetReplacement.h"
#include "VectorMath.h"
#include "WallPoints.h"
#include "WallThickness.h"
#include "Predicates.h"
#include "Quality.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <iterator>
#include <limits>
#include <tuple>

namespace myomesh
{
namespace
{
std::uint64_t SplitMix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

void InsertSorted(std::vector<Id>& list, Id value)
{
  auto it = std::lower_bound(list.begin(), list.end(), value);
  if (it == list.end() || *it != value)
  {
    list.insert(it, value);
  }
}

Tri Reversed(const Tri& t)
{
  return Tri{ t[0], t[2], t[1] };
}

}

FrontMesher::FrontMesher(
  const Shell& shell, const MesherOptions& options, const MesherCallbacks& callbacks)
  : Input(shell)
  , Options(options)
  , Callbacks(callbacks)
  , Points(shell.points)
  , Labels(shell.pointLabels)
{
  const Id n = static_cast<Id>(this->Points.size());
  this->PointSurface.resize(n);
  for (Id i = 0; i < n; ++i)
  {
    this->PointSurface[i] = i < shell.numberOfEndocardialPoints ? 1 : 2;
  }
  this->Skirt.resize(n);
  double edgeSum = 0.0;
  Id edges = 0;
  for (const Tri& f : shell.faces)
  {
    for (int e = 0; e < 3; ++e)
    {
      const Id u = f[e], v = f[(e + 1) % 3];
      InsertSorted(this->Skirt[u], v);
      InsertSorted(this->Skirt[v], u);
      const Vec3& p = this->Points[u];
      const Vec3& q = this->Points[v];
      edgeSum += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
        (p[2] - q[2]) * (p[2] - q[2]));
      ++edges;
    }
  }
  this->MeanEdge = edges ? edgeSum / edges : 1.0;
  if (!(this->MeanEdge > 0.0))
  {
    this->MeanEdge = 1.0;
  }
  this->Front = std::make_unique<Frontier>(this->Points, 1.5 * this->MeanEdge);

  const Vec3& o = this->Points.empty() ? Vec3{ 0, 0, 0 } : this->Points[0];
  for (std::size_t i = 0; i < shell.faces.size(); ++i)
  {
    const Tri& f = shell.faces[i];
    // Volume relative to a shell point: exact enough for progress and the final check.
    const Vec3 &a = this->Points[f[0]], &b = this->Points[f[1]], &c = this->Points[f[2]];
    this->ShellVolume += SignedVolume(o, a, b, c);
  }
  this->WorkLimit = 40 * static_cast<Id>(shell.faces.size()) + 100000;
  // Small shells get the budget of 250 faces: their cavities cost more per face.
  this->TestLimit = options.maximumTestsPerFace * std::max<Id>(250, static_cast<Id>(shell.faces.size()));
  this->PointLimit = 8 * n + 1000;
}

namespace
{
// Squared distance from p to the box [lo, hi]: a lower bound of its distance to anything inside,
// so exact distances are computed only for points that may be close.
double SquaredDistanceToBox(const Vec3& p, const Vec3& lo, const Vec3& hi)
{
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double e = p[k] < lo[k] ? lo[k] - p[k] : (p[k] > hi[k] ? p[k] - hi[k] : 0.0);
    d2 += e * e;
  }
  return d2;
}
}

Id FrontMesher::AddPoint(const Vec3& p)
{
  this->Points.push_back(p);
  this->PointSurface.push_back(0);
  this->Labels.push_back(PointLabel::Interior);
  this->Skirt.emplace_back();
  return static_cast<Id>(this->Points.size()) - 1;
}

void FrontMesher::AddInteriorPoints(const std::vector<Vec3>& points)
{
  for (const Vec3& p : points)
  {
    this->AddPoint(p);
  }
  this->Seeds += static_cast<Id>(points.size());
  this->PointLimit += static_cast<Id>(points.size());
}

void FrontMesher::DropLastPoint()
{
  this->Points.pop_back();
  this->PointSurface.pop_back();
  this->Labels.pop_back();
  this->Skirt.pop_back();
}

Id FrontMesher::IdealApex(Id slot, double minimumRadiusRatio)
{
  const Tri f = this->Front->Face(slot).tri;
  // Copies: the trial point below may move Points.
  const Vec3 a = this->Points[f[0]], b = this->Points[f[1]], c = this->Points[f[2]];
  const Vec3 u = Sub(b, a), w = Sub(c, a);
  const Vec3 n{ u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
  const double len = std::sqrt(Dot(n, n));
  if (!(len > 0.0))
  {
    return -1;
  }
  const double h = (std::sqrt(Dot(u, u)) + std::sqrt(Dot(w, w)) + std::sqrt(Dot(Sub(c, b), Sub(c, b)))) / 3.0;
  const Vec3 centre{ (a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0, (a[2] + b[2] + c[2]) / 3.0 };
  CandidateRules rules;
  rules.minimumRadiusRatio = minimumRadiusRatio;
  std::vector<Id> near, fresh;
  std::vector<double> ranked;
  // The lower apexes' boxes mostly hold the same vertices again. Nothing changes between the
  // three looks (a trial point is dropped again), so a vertex that failed one look fails the
  // next: only the new ones are tested. The others still count what testing them again would
  // have cost (one judgement, and an intersection test where a ranked one comes before the
  // winner or there is none), so that the work limit and the stall rule see the same numbers.
  this->ApexFailed.resize(this->Points.size(), 0);
  this->ApexValue.resize(this->Points.size(), 0.0);
  if (++this->ApexCall == 0)
  {
    std::fill(this->ApexFailed.begin(), this->ApexFailed.end(), 0);
    this->ApexCall = 1;
  }
  // sqrt(2/3) h is the apex height of the regular tet on an equilateral face; lower apexes are
  // tried where the front ahead is closer than that.
  for (double factor : { 0.8165, 0.6, 0.4 })
  {
    const double height = factor * h;
    Vec3 p;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = centre[k] + height * n[k] / len;
    }
    // An existing frontier node near the ideal apex, from anywhere on the front (the other wall
    // included), is preferred to a new point.
    const double reach = 0.9 * height;
    const Vec3 lo{ p[0] - reach, p[1] - reach, p[2] - reach }, hi{ p[0] + reach, p[1] + reach, p[2] + reach };
    near.clear();
    const double wanted2 = 0.25 * height * height;
    bool crowded = false;
    this->PointMarks.Start(this->Points.size());
    const Frontier::CellBox cells = this->Front->Cells(lo, hi);
    this->Front->Query(lo, hi, [&](Id other) {
      if (!this->Front->SharesCells(other, cells))
      {
        return;
      }
      const Tri& g = this->Front->Face(other).tri;
      for (Id v : g)
      {
        this->CollectOnce(v, near);
      }
      if (other != slot && !crowded)
      {
        crowded = SquaredDistanceToBox(p, this->Front->BoxLow(other), this->Front->BoxHigh(other)) < wanted2 &&
          SquaredDistanceToTriangle(p, this->Points[g[0]], this->Points[g[1]], this->Points[g[2]]) <
            wanted2;
      }
    });
    fresh.clear();
    for (Id v : near)
    {
      if (this->ApexFailed[v] != this->ApexCall)
      {
        fresh.push_back(v);
      }
    }
    double value = 0.0;
    const Id existing =
      this->BestCandidate(slot, fresh, rules, this->Options.objective, &value, &ranked);
    for (Id v : near)
    {
      if (this->ApexFailed[v] == this->ApexCall)
      {
        const double x = this->ApexValue[v];
        const bool tested = x != std::numeric_limits<double>::infinity() &&
          (existing < 0 || x < value || (x == value && v < existing));
        this->Stats.candidateTests += tested ? 2 : 1;
      }
    }
    if (existing >= 0)
    {
      return existing;
    }
    for (std::size_t k = 0; k < fresh.size(); ++k)
    {
      this->ApexFailed[fresh[k]] = this->ApexCall;
      this->ApexValue[fresh[k]] = ranked[k];
    }
    // A new point must keep clear of the rest of the frontier, or the faces it makes only move
    // the problem into a thinner gap.
    if (crowded ||
      static_cast<Id>(this->Points.size()) >= this->PointLimit)
    {
      continue;
    }
    if (exact::Orient3D(a, b, c, p) <= 0)
    {
      continue;
    }
    const Id s = this->AddPoint(p);
    if (!this->Intersects(Tet{ f[0], f[1], f[2], s }, { true, true, true, false }))
    {
      ++this->Stats.frontPoints;
      return s;
    }
    this->DropLastPoint();
  }
  return -1;
}

void FrontMesher::AddBoundaryFrontier()
{
  if (this->BoundaryAdded)
  {
    return;
  }
  this->BoundaryAdded = true;
  this->BoundaryFaces.reserve(this->Input.faces.size());
  for (std::size_t i = 0; i < this->Input.faces.size(); ++i)
  {
    this->BoundaryFaces[FaceKey(this->Input.faces[i])] = static_cast<Id>(i);
    this->AddBoundaryToFrontier(static_cast<Id>(i));
  }
}

void FrontMesher::AddBoundaryToFrontier(Id shellFace)
{
  FrontFace face;
  face.tri = Reversed(this->Input.faces[shellFace]); // the myocardium is behind the outward normal
  face.boundaryFace = shellFace;
  this->Front->Add(face);
}

bool FrontMesher::StepLimitReached() const
{
  return this->Options.maximumNumberOfSteps >= 0 &&
    this->Tets.AliveCount() >= this->Options.maximumNumberOfSteps;
}

bool FrontMesher::Aborted()
{
  if (!this->Stopped && this->Callbacks.abort && this->Callbacks.abort())
  {
    this->Stopped = true;
  }
  if (this->Stats.candidateTests > this->TestLimit)
  {
    this->Exhausted = true;
  }
  else if (this->Stats.candidateTests >= this->NextProgressCheck)
  {
    this->CheckProgress();
  }
  return this->Stopped || this->Exhausted;
}

void FrontMesher::CheckProgress()
{
  // A failing front does not run out of room at the end: it stalls early and spends the rest of
  // its budget on slivers. Measured with the budget in sixty-fourths on the shared cases and the
  // benchmark's (candidate tests, filled volume): the runs that fail stop gaining below 85 % of
  // the volume (land-m 83 %, ico-l 79 %, ico-xl 11.5 %, land-xl 9.5 %: they then gain 0.0-0.5 %
  // per eighth of the budget until it is spent), while every run that succeeds either gains more
  // than 3.6 % per eighth (the benchmark's ico-m while its front is below 15 %) or is above 91 %.
  // So a run whose best filled fraction is under 90 % and rose by less than a quarter of 1 % of
  // the volume over the last thirty-second of the budget (the rate of 1 % per eighth) fails now,
  // as if exhausted. The short window: an eighth (the rule until 2026-12-20) let the runs that
  // stall early spend three thirty-seconds more for nothing (land-xl 20 % of its budget, now
  // 11 %; traced on 38 default runs, 53 front runs), while the slowest successful run still gains
  // 0.72 % in its slowest thirty-second (the benchmark's ico-m at 15 % filled), 2.9 times the
  // threshold. Its best fraction, not the current one: growing a cavity removes tets, and that is
  // not a stall. In candidate tests, not seconds, so that the outcome is the same on every
  // machine.
  const double filled = this->ShellVolume > 0.0 ? this->FilledVolume / this->ShellVolume : 1.0;
  this->BestFilled = std::max(this->BestFilled, filled);
  this->Progress.push_back({ this->Stats.candidateTests, this->BestFilled });
  this->NextProgressCheck = this->Stats.candidateTests + std::max<Id>(1, this->TestLimit / 64);
  const Id window = std::max<Id>(1, this->TestLimit / 32);
  while (this->ProgressWindowStart + 1 < this->Progress.size() &&
    this->Progress[this->ProgressWindowStart + 1].tests <= this->Stats.candidateTests - window)
  {
    ++this->ProgressWindowStart;
  }
  const ProgressSample& then = this->Progress[this->ProgressWindowStart];
  if (this->Stats.candidateTests - then.tests >= window && this->BestFilled < 0.9 &&
    this->BestFilled - then.bestFilled < 0.0025)
  {
    this->Exhausted = true;
    this->StalledAfter = this->Stats.candidateTests - then.tests;
  }
}

double FrontMesher::ObjectiveValue(const Tri& face, Id d, Objective objective) const
{
  const Vec3 &a = this->Points[face[0]], &b = this->Points[face[1]], &c = this->Points[face[2]];
  const Vec3& p = this->Points[d];
  const double rr = RadiusRatio(a, b, c, p);
  if (!(rr > 0.0))
  {
    return std::numeric_limits<double>::max();
  }
  switch (objective)
  {
    case Objective::InverseRadiusRatio:
      return 1.0 / rr;
    case Objective::DistanceOverRadiusRatioSquared:
    default:
      return DistanceToPlane(a, b, c, p) / (rr * rr);
  }
}

void FrontMesher::SkirtCandidates(const Tri& face, std::vector<Id>& out)
{
  out.clear();
  this->PointMarks.Start(this->Points.size());
  for (Id v : face)
  {
    for (Id w : this->Skirt[v])
    {
      this->CollectOnce(w, out);
    }
  }
}

void FrontMesher::NearbyCandidates(const Tri& face, double reach, std::vector<Id>& out)
{
  out.clear();
  Vec3 lo = this->Points[face[0]], hi = lo;
  for (Id v : face)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], this->Points[v][k]);
      hi[k] = std::max(hi[k], this->Points[v][k]);
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    lo[k] -= reach;
    hi[k] += reach;
  }
  this->PointMarks.Start(this->Points.size());
  const Frontier::CellBox cells = this->Front->Cells(lo, hi);
  this->Front->Query(lo, hi, [&](Id slot) {
    if (!this->Front->SharesCells(slot, cells))
    {
      return;
    }
    for (Id v : this->Front->Face(slot).tri)
    {
      this->CollectOnce(v, out);
    }
  });
}

double FrontMesher::LongestEdge(const Tri& face) const
{
  double longest = 0.0;
  for (int e = 0; e < 3; ++e)
  {
    const Vec3& p = this->Points[face[e]];
    const Vec3& q = this->Points[face[(e + 1) % 3]];
    longest = std::max(longest,
      std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
        (p[2] - q[2]) * (p[2] - q[2])));
  }
  return longest;
}

bool FrontMesher::PassesLocalRules(
  Id slot, Id d, const CandidateRules& rules, std::array<bool, 4>& newFace)
{
  const Tri& f = this->Front->Face(slot).tri;
  if (d == f[0] || d == f[1] || d == f[2] || !this->Front->OnFrontier(d))
  {
    return false;
  }
  const Vec3 &a = this->Points[f[0]], &b = this->Points[f[1]], &c = this->Points[f[2]];
  const Vec3& p = this->Points[d];
  // (a) not behind (or on) the active face.
  if (exact::Orient3D(a, b, c, p) <= 0)
  {
    return false;
  }
  const Tet tet{ f[0], f[1], f[2], d };
  newFace[3] = false;
  for (int i = 0; i < 3; ++i)
  {
    const Tri face = OutwardFace(tet, i);
    const Id match = this->Front->Find(face);
    if (match >= 0)
    {
      // An existing frontier face must be closed from its open side: opposite orientation.
      if (SameOrientation(this->Front->Face(match).tri, face))
      {
        return false;
      }
      newFace[i] = false;
      continue;
    }
    newFace[i] = true;
    if (rules.minimumGapCosine <= 1.0 && this->FoldsOntoFrontier(face, slot, rules.minimumGapCosine))
    {
      return false;
    }
    // (b) three vertices on one input surface must be one of its triangles.
    if (rules.surfaceRule)
    {
      const int s = this->PointSurface[face[0]];
      if (s != 0 && s == this->PointSurface[face[1]] && s == this->PointSurface[face[2]])
      {
        return false;
      }
    }
    // The base ring counts as a surface too, in every stage: its faces join the two loops, so a
    // face on three loop vertices that is not one of them lies across it, in its plane for a flat
    // base, where it leaves a gap of no volume against the ring's own faces.
    if (this->OnBaseRing(face))
    {
      return false;
    }
  }
  // (c) not behind the clipping plane of a frontier face adjacent to the active face across an
  // edge, when that face leans over the active one (the open region is convex there).
  if (rules.clippingPlanes)
  {
    for (int e = 0; e < 3; ++e)
    {
      const Id u = f[e], v = f[(e + 1) % 3];
      for (Id other : this->Front->Incident(u))
      {
        if (other == slot)
        {
          continue;
        }
        const Tri& g = this->Front->Face(other).tri;
        if (g[0] != v && g[1] != v && g[2] != v)
        {
          continue;
        }
        const Id w = g[0] != u && g[0] != v ? g[0] : (g[1] != u && g[1] != v ? g[1] : g[2]);
        if (exact::Orient3D(a, b, c, this->Points[w]) > 0 &&
          exact::Orient3D(this->Points[g[0]], this->Points[g[1]], this->Points[g[2]], p) < 0)
        {
          return false;
        }
      }
    }
  }
  return true;
}

bool FrontMesher::OnBaseRing(const Tri& face) const
{
  return this->Input.open && this->Labels[face[0]] == PointLabel::BaseRing &&
    this->Labels[face[1]] == PointLabel::BaseRing && this->Labels[face[2]] == PointLabel::BaseRing;
}

bool FrontMesher::FoldsOntoFrontier(const Tri& face, Id activeSlot, double cosine) const
{
  for (int e = 0; e < 3; ++e)
  {
    const Id u = face[e], v = face[(e + 1) % 3], w = face[(e + 2) % 3];
    const Vec3 &pu = this->Points[u], &pv = this->Points[v];
    const Vec3 axis = Sub(pv, pu);
    const double axis2 = Dot(axis, axis);
    if (!(axis2 > 0.0))
    {
      continue;
    }
    auto across = [&](Id x) {
      const Vec3 r = Sub(this->Points[x], pu);
      const double t = Dot(r, axis) / axis2;
      return Vec3{ r[0] - t * axis[0], r[1] - t * axis[1], r[2] - t * axis[2] };
    };
    const Vec3 pw = across(w);
    const double nw = std::sqrt(Dot(pw, pw));
    for (Id other : this->Front->Incident(u))
    {
      if (other == activeSlot)
      {
        continue;
      }
      const Tri& g = this->Front->Face(other).tri;
      if (g[0] != v && g[1] != v && g[2] != v)
      {
        continue;
      }
      const Id x = g[0] != u && g[0] != v ? g[0] : (g[1] != u && g[1] != v ? g[1] : g[2]);
      if (x == w)
      {
        continue;
      }
      const Vec3 px = across(x);
      const double nx = std::sqrt(Dot(px, px));
      if (nw > 0.0 && nx > 0.0 && Dot(pw, px) > cosine * nw * nx)
      {
        return true;
      }
    }
  }
  return false;
}

bool FrontMesher::TooClose(const Tet& tet, const std::array<bool, 4>& newFace, double distance)
{
  Vec3 lo = this->Points[tet[0]], hi = lo;
  for (Id v : tet)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], this->Points[v][k] - distance);
      hi[k] = std::max(hi[k], this->Points[v][k] + distance);
    }
  }
  Tri faces[4];
  Vec3 faceLo[4], faceHi[4];
  int count = 0;
  for (int i = 0; i < 4; ++i)
  {
    if (newFace[i])
    {
      faces[count] = OutwardFace(tet, i);
      BoundingBox(this->Points, faces[count], faceLo[count], faceHi[count]);
      ++count;
    }
  }
  const double d2 = distance * distance;
  this->PointMarks.Start(this->Points.size());
  bool close = false;
  this->Front->Query(lo, hi, [&](Id slot) {
    for (Id v : this->Front->Face(slot).tri)
    {
      if (close || this->PointMarks.Has(static_cast<std::size_t>(v)) || v == tet[0] ||
        v == tet[1] || v == tet[2] || v == tet[3])
      {
        continue;
      }
      this->PointMarks.Add(static_cast<std::size_t>(v));
      const Vec3& p = this->Points[v];
      for (int i = 0; i < count && !close; ++i)
      {
        const Tri& f = faces[i];
        close = SquaredDistanceToBox(p, faceLo[i], faceHi[i]) < d2 &&
          SquaredDistanceToTriangle(p, this->Points[f[0]], this->Points[f[1]], this->Points[f[2]]) < d2;
      }
    }
  });
  return close;
}

bool FrontMesher::Blocks(const Frontier& front, Id slot, const Tet& tet, const Tri* faces,
  int count, const Vec3& lo, const Vec3& hi, const exact::TetSeparation& separation) const
{
  // The grid cells hold faces near the box, not in it: most are culled by their own box.
  const Vec3& glo = front.BoxLow(slot);
  const Vec3& ghi = front.BoxHigh(slot);
  for (int k = 0; k < 3; ++k)
  {
    if (ghi[k] < lo[k] || glo[k] > hi[k])
    {
      return false;
    }
  }
  const Tri& g = front.Face(slot).tri;
  // Most faces near a candidate lie behind one of its planes (the active face's, mostly): the
  // same answer as the tests below, in a few orientations.
  if (separation.Apart(g))
  {
    return false;
  }
  for (int i = 0; i < count; ++i)
  {
    if (exact::TrianglesConflict(this->Points, faces[i], g))
    {
      return true;
    }
  }
  // A frontier vertex strictly inside would mean a piece of frontier inside the new tet.
  const Vec3 &a = this->Points[tet[0]], &b = this->Points[tet[1]], &c = this->Points[tet[2]],
             &d = this->Points[tet[3]];
  for (int k = 0; k < 3; ++k)
  {
    const Id v = g[k];
    if (v != tet[0] && v != tet[1] && v != tet[2] && v != tet[3] &&
      exact::StrictlyInsideTet(a, b, c, d, this->Points[v]))
    {
      return true;
    }
  }
  return false;
}

bool FrontMesher::Intersects(const Tet& tet, const std::array<bool, 4>& newFace)
{
  return this->IntersectsAny(*this->Front, tet, newFace);
}

bool FrontMesher::IntersectsAny(
  Frontier& front, const Tet& tet, const std::array<bool, 4>& newFace)
{
  ++this->Stats.candidateTests;
  // Recent blockers are slots of the main frontier.
  const bool remember = &front == this->Front.get();
  Vec3 lo, hi;
  BoundingBox(this->Points, tet, lo, hi);
  Tri faces[4];
  int count = 0;
  for (int i = 0; i < 4; ++i)
  {
    if (newFace[i])
    {
      faces[count++] = OutwardFace(tet, i);
    }
  }
  const exact::TetSeparation separation(this->Points, tet, &this->SeparationSigns);
  // The candidates of one active face are mostly refused by the same few frontier faces, so
  // the faces that refused recent candidates are asked first. Only the order of the tests
  // changes, not their outcome: the mesh is the same, found sooner.
  for (std::size_t k = 0; remember && k < this->RecentBlockers.size(); ++k)
  {
    const Blocker& recent = this->RecentBlockers[k];
    const FrontFace& face = front.Face(recent.slot);
    if (face.alive && face.serial == recent.serial &&
      this->Blocks(front, recent.slot, tet, faces, count, lo, hi, separation))
    {
      return true;
    }
  }
  Id blocker = -1;
  front.Query(lo, hi, [&](Id slot) {
    if (blocker < 0 && this->Blocks(front, slot, tet, faces, count, lo, hi, separation))
    {
      blocker = slot;
    }
  });
  if (blocker < 0 || !remember)
  {
    return blocker >= 0;
  }
  const Blocker found{ blocker, front.Face(blocker).serial };
  if (this->RecentBlockers.size() < RecentBlockerCount)
  {
    this->RecentBlockers.push_back(found);
  }
  else
  {
    this->RecentBlockers[this->NextBlocker] = found;
    this->NextBlocker = (this->NextBlocker + 1) % RecentBlockerCount;
  }
  return true;
}

Id FrontMesher::BestCandidate(Id slot, const std::vector<Id>& candidates, const CandidateRules& rules,
  Objective objective, double* bestValue, std::vector<double>* rankedValues)
{
  if (rankedValues)
  {
    rankedValues->assign(candidates.size(), std::numeric_limits<double>::infinity());
  }
  const Tri f = this->Front->Face(slot).tri;
  struct Ranked
  {
    double value;
    Id d;
    std::array<bool, 4> newFace;
  };
  std::vector<Ranked> ranked;
  this->Stats.candidateTests += static_cast<Id>(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i)
  {
    const Id d = candidates[i];
    Ranked r;
    if (this->PassesLocalRules(slot, d, rules, r.newFace) &&
      RadiusRatio(this->Points[f[0]], this->Points[f[1]], this->Points[f[2]], this->Points[d]) >=
        rules.minimumRadiusRatio)
    {
      r.value = this->ObjectiveValue(f, d, objective);
      const int closed = 3 - (r.newFace[0] + r.newFace[1] + r.newFace[2]);
      for (int k = 0; k < closed; ++k)
      {
        r.value *= rules.closingBonus;
      }
      r.d = d;
      ranked.push_back(r);
      // A value of max is never tested for intersections (below): reported as unranked.
      if (rankedValues && r.value != std::numeric_limits<double>::max())
      {
        (*rankedValues)[i] = r.value;
      }
    }
  }
  // Only the best few pay for the intersection test: sort, then stop at the first that passes.
  // Ties go to the smaller point id, so the result does not depend on the candidate order.
  std::sort(ranked.begin(), ranked.end(), [](const Ranked& x, const Ranked& y) {
    return x.value < y.value || (x.value == y.value && x.d < y.d);
  });
  for (const Ranked& r : ranked)
  {
    if (r.value == std::numeric_limits<double>::max())
    {
      break;
    }
    if (!this->Intersects(Tet{ f[0], f[1], f[2], r.d }, r.newFace) &&
      !(rules.clearance > 0.0 &&
        this->TooClose(Tet{ f[0], f[1], f[2], r.d }, r.newFace, rules.clearance * this->LongestEdge(f))))
    {
      if (bestValue)
      {
        *bestValue = r.value;
      }
      return r.d;
    }
  }
  return -1;
}

Id FrontMesher::BuildTet(Id slot, Id d, TetOrigin origin)
{
  const FrontFace active = this->Front->Face(slot);
  const Tet tet{ active.tri[0], active.tri[1], active.tri[2], d };
  const Id id = this->Tets.Add(tet, origin);
  if (active.owner >= 0)
  {
    this->Tets.Link(id, 3, active.owner, active.ownerFace);
  }
  this->Front->Remove(slot);
  this->NewSlots.clear();
  for (int i = 0; i < 3; ++i)
  {
    this->JoinFace(id, i);
  }
  this->Register(tet);
  if (this->Callbacks.progress && (this->Tets.Size() % 1024) == 0 && this->ShellVolume > 0.0)
  {
    this->Callbacks.progress(std::min(1.0, std::max(0.0, this->FilledVolume / this->ShellVolume)));
  }
  return id;
}

Id FrontMesher::InsertTet(const Tet& tet, TetOrigin origin)
{
  const Id id = this->Tets.Add(tet, origin);
  this->NewSlots.clear();
  for (int i = 0; i < 4; ++i)
  {
    this->JoinFace(id, i);
  }
  this->Register(tet);
  return id;
}

void FrontMesher::InsertTets(
  const std::vector<Tet>& tets, const std::vector<TetNeighbours>& shared, TetOrigin origin)
{
  // One at a time, every face two of them share would be put in the frontier's grid by the
  // first and taken out by the second: a tenth of the Delaunay start on the shared ico-xl.
  const Id first = this->Tets.Size();
  for (const Tet& tet : tets)
  {
    this->Tets.Add(tet, origin);
    this->Register(tet);
  }
  this->NewSlots.clear();
  for (Id k = 0; k < static_cast<Id>(tets.size()); ++k)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Id n = shared[k][i];
      if (n < 0)
      {
        this->JoinFace(first + k, i);
      }
      else if (n > k)
      {
        this->Tets.Link(first + k, i, first + n, FaceIndexOf(tets[n], FaceKey(OutwardFace(tets[k], i))));
      }
    }
  }
}

void FrontMesher::JoinFace(Id id, int i)
{
  const Tri face = OutwardFace(this->Tets.Vertices(id), i);
  const Id match = this->Front->Find(face);
  if (match >= 0)
  {
    const FrontFace& other = this->Front->Face(match);
    if (other.owner >= 0)
    {
      this->Tets.Link(id, i, other.owner, other.ownerFace);
    }
    this->Front->Remove(match);
    return;
  }
  FrontFace created;
  created.tri = face; // outward from the new tet: into the unmeshed region
  created.owner = id;
  created.ownerFace = i;
  this->NewSlots.push_back(this->Front->Add(created));
}

void FrontMesher::Register(const Tet& tet)
{
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      InsertSorted(this->Skirt[tet[i]], tet[j]);
      InsertSorted(this->Skirt[tet[j]], tet[i]);
    }
  }
  this->FilledVolume += SignedVolume(this->Points[tet[0]], this->Points[tet[1]],
    this->Points[tet[2]], this->Points[tet[3]]);
}

void FrontMesher::RemoveTet(Id t)
{
  const Tet tet = this->Tets.Vertices(t);
  for (int i = 0; i < 4; ++i)
  {
    const Tri face = OutwardFace(tet, i);
    const Id match = this->Front->Find(face);
    if (match >= 0)
    {
      // Open on both sides once the tet is gone.
      this->Front->Remove(match);
      continue;
    }
    const Id neighbor = this->Tets.Neighbor(t, i);
    if (neighbor >= 0)
    {
      FrontFace opened;
      opened.tri = Reversed(face);
      opened.owner = neighbor;
      opened.ownerFace = this->Tets.FaceIndex(neighbor, face);
      this->Front->Add(opened);
    }
    else
    {
      auto it = this->BoundaryFaces.find(FaceKey(face));
      if (it != this->BoundaryFaces.end())
      {
        this->AddBoundaryToFrontier(it->second);
      }
    }
  }
  this->FilledVolume -= SignedVolume(this->Points[tet[0]], this->Points[tet[1]],
    this->Points[tet[2]], this->Points[tet[3]]);
  this->Tets.Kill(t);
}

bool FrontMesher::PlaceInitialTet(std::string& error)
{
  std::vector<Id> epicardial;
  for (std::size_t i = 0; i < this->Input.faces.size(); ++i)
  {
    if (this->Input.faceLabels[i] == FaceLabel::Epicardium)
    {
      epicardial.push_back(static_cast<Id>(i));
    }
  }
  std::vector<Id> endocardial;
  for (Id i = 0; i < this->Input.numberOfEndocardialPoints; ++i)
  {
    endocardial.push_back(i);
  }
  if (epicardial.empty() || endocardial.empty())
  {
    error = "the shell has no epicardial faces or no endocardial points";
    return false;
  }
  const std::size_t first = SplitMix64(this->Options.seed) % epicardial.size();
  const CandidateRules rules;
  // Exhaustive search of the endocardial node; if the seeded triangle sees none, the next does.
  for (std::size_t k = 0; k < epicardial.size(); ++k)
  {
    const Id face = epicardial[(first + k) % epicardial.size()];
    const Id slot = this->Front->Find(this->Input.faces[face]);
    const Id d = this->BestCandidate(slot, endocardial, rules, this->Options.objective);
    if (d >= 0)
    {
      for (int k = 0; k < 3; ++k)
      {
        this->SeedPoint[k] = (this->Points[this->Front->Face(slot).tri[0]][k] +
          this->Points[this->Front->Face(slot).tri[1]][k] + this->Points[this->Front->Face(slot).tri[2]][k]) / 3.0;
      }
      this->BuildTet(slot, d, TetOrigin::Front);
      for (Id s : this->NewSlots)
      {
        this->Activate(s);
      }
      return true;
    }
  }
  error = "no epicardial triangle sees an endocardial node: cannot place the initial tetrahedron";
  return false;
}

void FrontMesher::Activate(Id slot)
{
  const Tri& f = this->Front->Face(slot).tri;
  double distance2 = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const double c =
      (this->Points[f[0]][k] + this->Points[f[1]][k] + this->Points[f[2]][k]) / 3.0 -
      this->SeedPoint[k];
    distance2 += c * c;
  }
  this->Active.push({ distance2, this->Front->Face(slot).serial, slot });
}

const FrontMesher::ActiveEntry* FrontMesher::TopActive()
{
  while (!this->Active.empty())
  {
    const ActiveEntry& top = this->Active.top();
    const FrontFace& face = this->Front->Face(top.slot);
    if (face.alive && face.serial == top.serial)
    {
      return &top;
    }
    this->Active.pop();
  }
  return nullptr;
}

bool FrontMesher::Advance(TetOrigin origin)
{
  // The front keeps clear of the rest of the frontier; only the last look may close a gap.
  CandidateRules rules;
  rules.clearance = this->Options.frontClearance;
  // The last look at a face: any frontier vertex near it, and flatter tets, so that a thin crack
  // where two parts of the front meet is closed while the front is still there.
  CandidateRules lastLook;
  lastLook.minimumRadiusRatio = this->Options.flatRadiusRatio;
  std::vector<Id> candidates;
  while (const ActiveEntry* top = this->TopActive())
  {
    if (this->StepLimitReached() || this->Aborted() || this->Tets.Size() > this->WorkLimit)
    {
      return false;
    }
    const ActiveEntry entry = *top;
    this->Active.pop();
    const FrontFace& face = this->Front->Face(entry.slot);
    const bool last = face.attempts >= 2;
    if (last)
    {
      this->NearbyCandidates(face.tri, 2.0 * this->LongestEdge(face.tri), candidates);
    }
    else
    {
      this->SkirtCandidates(face.tri, candidates);
    }
    double value = 0.0;
    Id d = this->BestCandidate(
      entry.slot, candidates, last ? lastLook : rules, this->Options.objective, &value);
    const double wanted = this->Options.frontPointRadiusRatio;
    if (wanted > 0.0)
    {
      const Tri& t = face.tri;
      if (d < 0 ||
        RadiusRatio(this->Points[t[0]], this->Points[t[1]], this->Points[t[2]], this->Points[d]) <
          wanted)
      {
        const Id apex = this->IdealApex(entry.slot, wanted);
        if (apex >= 0)
        {
          d = apex;
        }
        else if (!last)
        {
          // A poor tet now is a crack later: the face waits for its neighbours to move first.
          d = -1;
        }
      }
    }
    if (d < 0)
    {
      FrontFace& stuck = this->Front->Face(entry.slot);
      if (stuck.attempts == 0)
      {
        // Again once the front has moved a little past it: its neighbours may make room.
        ++stuck.attempts;
        const double back = std::sqrt(entry.value) + 2.0 * this->LongestEdge(stuck.tri);
        this->Active.push({ back * back, entry.serial, entry.slot });
      }
      else if (stuck.attempts == 1)
      {
        ++stuck.attempts;
        this->Active.push({ std::numeric_limits<double>::max(), entry.serial, entry.slot });
      }
      else
      {
        stuck.auxiliary = true;
        ++this->Stats.auxiliaryFrontFaces;
      }
      continue;
    }
    this->BuildTet(entry.slot, d, origin);
    for (Id s : this->NewSlots)
    {
      this->Activate(s);
    }
  }
  return true;
}

bool FrontMesher::RetryAuxiliaryFaces()
{
  // The faces the skirts could not serve get a wider, purely geometric search: every frontier
  // vertex near the face, without the surface rule (b).
  CandidateRules rules;
  rules.surfaceRule = false;
  rules.clippingPlanes = false;
  std::vector<Id> candidates;
  bool built = false;
  for (Id slot = 0; slot < this->Front->Slots(); ++slot)
  {
    const FrontFace& face = this->Front->Face(slot);
    if (this->Aborted())
    {
      return built;
    }
    if (!face.alive)
    {
      continue;
    }
    this->NearbyCandidates(face.tri, 2.0 * this->LongestEdge(face.tri), candidates);
    const Id d = this->BestCandidate(slot, candidates, rules, this->Options.objective);
    if (d < 0)
    {
      continue;
    }
    this->BuildTet(slot, d, TetOrigin::AuxiliaryFront);
    built = true;
    for (Id s : this->NewSlots)
    {
      this->Activate(s);
    }
    if (!this->Advance(TetOrigin::AuxiliaryFront))
    {
      return built;
    }
  }
  return built;
}

bool FrontMesher::StartFromDelaunay()
{
  if (this->Options.method != Method::DelaunayThenFront)
  {
    return false;
  }
  if (this->Options.recoverBoundary && this->Tets.Size() == 0 && this->RecoverShell())
  {
    return true; // the whole mesh: no front
  }
  this->AddBoundaryFrontier();
  std::vector<Id> all;
  for (Id s = 0; s < this->Front->Slots(); ++s)
  {
    if (this->Front->Face(s).alive)
    {
      all.push_back(s);
    }
  }
  // Folds tighter than 0.05 degrees only: the 2 degrees of the cavity stage reject most cells
  // next to fine curved surfaces (ico-l: 5049 cells, a tenth of the volume, left to a slow front),
  // while the folds that matter, over a rounded planar quad, are at rounding level.
  if (this->FillByDelaunay(all, this->Options.flatRadiusRatio, 0.99999961923064) == 0)
  {
    return false; // nothing to start from: the ordinary initial tetrahedron
  }
  // Every face the cells leave open is a front face, taken in order of distance from the centre
  // of the shell's box: the open faces left near the surfaces go last.
  Vec3 lo = this->Points[0], hi = lo;
  for (const Vec3& p : this->Points)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    this->SeedPoint[k] = 0.5 * (lo[k] + hi[k]);
  }
  for (Id s = 0; s < this->Front->Slots(); ++s)
  {
    if (this->Front->Face(s).alive && this->Front->Face(s).owner >= 0)
    {
      this->Activate(s);
    }
  }
  return true;
}

void FrontMesher::Snapshot(MeshResult& result)
{
  FrontSnapshot& snap = result.front;
  snap = FrontSnapshot();
  const ActiveEntry* top = this->TopActive();
  const Id activeSlot = top ? top->slot : -1;
  for (Id slot = 0; slot < this->Front->Slots(); ++slot)
  {
    const FrontFace& face = this->Front->Face(slot);
    if (face.alive && face.owner >= 0)
    {
      if (slot == activeSlot)
      {
        snap.activeFace = static_cast<Id>(snap.faces.size());
      }
      snap.faces.push_back(face.tri);
    }
  }
  if (activeSlot >= 0)
  {
    std::vector<Id> candidates;
    this->SkirtCandidates(this->Front->Face(activeSlot).tri, candidates);
    std::sort(candidates.begin(), candidates.end());
    const CandidateRules rules;
    for (Id d : candidates)
    {
      std::array<bool, 4> newFace;
      const Tri& f = this->Front->Face(activeSlot).tri;
      if (d == f[0] || d == f[1] || d == f[2])
      {
        continue;
      }
      const bool valid = this->PassesLocalRules(activeSlot, d, rules, newFace) &&
        !this->Intersects(Tet{ f[0], f[1], f[2], d }, newFace);
      snap.candidates.push_back(d);
      snap.candidateValid.push_back(valid);
    }
  }
}

std::string FrontMesher::ExhaustedMessage() const
{
  // How far it got tells a thrashing front (most of the volume filled, a few cracks left) from
  // one that never got going.
  const double filled = this->ShellVolume > 0.0 ? 100.0 * this->FilledVolume / this->ShellVolume : 0.0;
  char percent[32];
  std::snprintf(percent, sizeof(percent), "%.1f", filled);
  const std::string reached = std::to_string(this->Tets.AliveCount()) + " tetrahedra built, " +
    percent + " % of the volume, and " + std::to_string(this->Front->Count()) + " frontier faces left";
  const std::string budget = ", MaximumTestsPerFace " +
    std::to_string(this->Options.maximumTestsPerFace) + " per input face)";
  if (this->StalledAfter > 0)
  {
    return "the run stalled: its last " + std::to_string(this->StalledAfter) +
      " candidate tests (at least a thirty-second of its work limit of " + std::to_string(this->TestLimit) +
      budget + " filled less than 0.25 % of the volume, with " + reached;
  }
  return "the run exceeded its work limit (" + std::to_string(this->TestLimit) + " candidate tests" +
    budget + " with " + reached;
}

bool FrontMesher::Run(MeshResult& result, std::string& error)
{
  result = MeshResult();
  if (!this->StartFromDelaunay())
  {
    this->AddBoundaryFrontier();
    if (!this->PlaceInitialTet(error))
    {
      return false;
    }
  }
  if (!this->Recovered.empty())
  {
    this->Result(result);
    return true;
  }
  bool finished = this->Advance(TetOrigin::Front);
  while (finished && this->Front->Count() > 0 && this->RetryAuxiliaryFaces())
  {
    finished = !this->StepLimitReached() && !this->Stopped && !this->Exhausted;
  }
  if (this->Tets.Size() > this->WorkLimit)
  {
    error = "the advancing front exceeded its work limit (" + std::to_string(this->WorkLimit) +
      " tetrahedra built) without closing the shell";
    return false;
  }
  if (finished && !this->Stopped && !this->StepLimitReached())
  {
    if (!this->CloseCavities(error))
    {
      if (this->Exhausted)
      {
        error = this->ExhaustedMessage() + ", while closing cavities";
      }
      return false;
    }
  }
  if (this->Exhausted)
  {
    error = this->ExhaustedMessage();
    return false;
  }
  if (this->Stopped)
  {
    error = "aborted";
    return false;
  }
  this->Result(result);
  return true;
}

void FrontMesher::LinkedAdjacency(MeshResult& result) const
{
  // The live tets in result order, and each one's links remapped to it; handed on only when it
  // is provably the mesh's face adjacency: every link to a live tet that has that face and links
  // back, and exactly the shell's faces left unlinked (then no interior face is missing one).
  std::vector<Id> index(static_cast<std::size_t>(this->Tets.Size()), -1);
  Id kept = 0;
  for (Id t = 0; t < this->Tets.Size(); ++t)
  {
    if (this->Tets.IsAlive(t))
    {
      index[t] = kept++;
    }
  }
  std::vector<TetNeighbours> adjacency(static_cast<std::size_t>(kept), { -1, -1, -1, -1 });
  std::size_t open = 0;
  for (Id t = 0; t < this->Tets.Size(); ++t)
  {
    if (index[t] < 0)
    {
      continue;
    }
    for (int i = 0; i < 4; ++i)
    {
      const Id n = this->Tets.Neighbor(t, i);
      if (n < 0)
      {
        ++open;
        continue;
      }
      const int j = index[n] < 0
        ? -1
        : FaceIndexOf(this->Tets.Vertices(n), FaceKey(OutwardFace(this->Tets.Vertices(t), i)));
      if (j < 0 || this->Tets.Neighbor(n, j) != t)
      {
        return;
      }
      adjacency[index[t]][i] = index[n];
    }
  }
  if (open == this->Input.faces.size())
  {
    result.adjacency = std::move(adjacency);
  }
}

void FrontMesher::Result(MeshResult& result)
{
  result.complete = !this->Recovered.empty() || this->Front->Count() == 0;
  if (!result.complete && this->Options.recordFront)
  {
    this->Snapshot(result);
  }
  // The tets of the mesh, in the order they were made: the recovery's whole mesh, or the live
  // tets built.
  const auto forEachTet = [this](const auto& visit) {
    if (!this->Recovered.empty())
    {
      for (const Tet& tet : this->Recovered)
      {
        visit(tet, TetOrigin::Delaunay);
      }
      return;
    }
    for (Id t = 0; t < this->Tets.Size(); ++t)
    {
      if (this->Tets.IsAlive(t))
      {
        visit(this->Tets.Vertices(t), this->Tets.Origin(t));
      }
    }
  };

  // Compact: alive tets only, and only the points they use: a Steiner point whose tets were
  // absorbed by a grown cavity does not stay behind. Input points keep their ids.
  std::vector<Id> newId(this->Points.size(), -1);
  for (Id i = 0; i < static_cast<Id>(this->Input.points.size()); ++i)
  {
    newId[i] = i;
  }
  forEachTet([&](const Tet& tet, TetOrigin) {
    for (Id v : tet)
    {
      if (v >= static_cast<Id>(this->Input.points.size()))
      {
        newId[v] = 0; // in use; numbered below
      }
    }
  });
  Id next = static_cast<Id>(this->Input.points.size());
  const Id seedsEnd = next + this->Seeds;
  for (Id i = next; i < static_cast<Id>(this->Points.size()); ++i)
  {
    if (newId[i] == 0)
    {
      this->Stats.wallPoints += i < seedsEnd ? 1 : 0;
      newId[i] = next++;
      result.points.push_back(this->Points[i]);
    }
  }
  result.points.insert(result.points.begin(), this->Points.begin(),
    this->Points.begin() + static_cast<std::ptrdiff_t>(this->Input.points.size()));
  result.pointLabels.assign(this->Labels.begin(),
    this->Labels.begin() + static_cast<std::ptrdiff_t>(this->Input.points.size()));
  result.pointLabels.resize(result.points.size(), PointLabel::Interior);
  forEachTet([&](const Tet& made, TetOrigin origin) {
    Tet tet = made;
    for (Id& v : tet)
    {
      v = newId[v];
    }
    result.tets.push_back(tet);
    result.tetOrigins.push_back(origin);
  });
  if (!this->Recovered.empty())
  {
    result.adjacency = std::move(this->RecoveredNeighbours); // every tet kept, in order
  }
  else if (result.complete)
  {
    this->LinkedAdjacency(result);
  }
  this->Stats.tets = static_cast<Id>(result.tets.size());
  this->Stats.points = static_cast<Id>(result.points.size());
  this->Stats.steinerPoints = static_cast<Id>(result.points.size() - this->Input.points.size());
  result.stats = this->Stats;
}

namespace
{
// Bound of the interior point insertion (about 2 GB of mesh): a MaximumEdgeLength far below the
// triangles' size is refused with an error rather than exhausting memory.
constexpr std::size_t MaximumSplitTets = 20000000;
// Passes of one round of the quality refinement (the benchmark's cases stop inserting after
// 5-12), and rounds of it with the smoothing and flips in between.
constexpr int RefinementPasses = 12;
constexpr int RefinementRounds = 6;
// The flips by dihedral angle take the tets under this times the target angle.
constexpr double AngleFlipFactor = 1.4;

double SmallestDihedral(const std::vector<Vec3>& points, const std::vector<Tet>& tets)
{
  double smallest = 180.0;
  for (const Tet& t : tets)
  {
    smallest = std::min(smallest, MinDihedralAngle(points[t[0]], points[t[1]], points[t[2]], points[t[3]]));
  }
  return smallest;
}

// Progress and abort through the steps after a run: in the quality mode they take longer than
// the runs (the benchmark's land-l: 1.5 s to the end of the second run, 5.3 s after it), so they
// report their share of the progress, from `from` to `to`, and an abort between them is honoured.
struct Stages
{
  const MesherCallbacks& callbacks;
  double from = 1.0, to = 1.0;
  // Reports `fraction` of this share; false when the user aborted.
  bool Reached(double fraction) const
  {
    if (this->callbacks.progress)
    {
      this->callbacks.progress(this->from + (this->to - this->from) * fraction);
    }
    return !(this->callbacks.abort && this->callbacks.abort());
  }
};

// The quality points (after the smoothing, so that the worst tet they may not make worse is the
// finished mesh's: run before it, the core test's small LV ended at 10.9° instead of 14.4°), in
// rounds: the points, then the smoothing and flips again. Those raise radius ratios, which can
// cost dihedral angle (phantom-24: 9.1° after the points, 5.3° after the smoothing), so they are
// kept only when the smallest angle is not smaller; and a round after the first is kept only when
// it raises the smallest angle (ico-4: 12.6° after one round, 14.5° after two, 17.4° after three;
// phantom-24 gains nothing after the first, and kept its rounds' points for nothing: 3732 tets
// became 5729).
// False when the user aborted (between rounds).
bool RefineToAngle(const Shell& shell, double target, MeshResult& result, ImprovementStats& improved,
  const Stages& stages, std::vector<TetNeighbours>& adjacency)
{
  // Flips by dihedral angle first and in every round (after the smoothing's flips by radius
  // ratio): the same points, better connected. They take in the tets up to 1.4 times the target,
  // whose flips make room for the worst: the shared thin shell ends at 10.2° without them, 12.7°
  // with the tets under the target, 20.65° with those under 25° (gmsh HXT's, without a point).
  const ImprovementStats first = ImproveDihedralsByFlips(
    result.points, result.tets, result.tetOrigins, AngleFlipFactor * target, FlipPasses, &adjacency);
  improved.flips23 += first.flips23;
  improved.flips32 += first.flips32;
  double worst = SmallestDihedral(result.points, result.tets);
  // At most as many points, over all rounds, as the mesh had tets: the benchmark's cases take
  // 0.1-0.36 per tet (ico-4 2 539 for 15 352, paper-phantom 357 for 990), and the bound keeps a
  // surface where the rounds go on from growing the mesh without limit.
  const std::size_t budget = result.tets.size();
  std::size_t used = 0;
  for (int round = 0; round < RefinementRounds && used < budget; ++round)
  {
    if (!stages.Reached(0.2 + 0.1 * round))
    {
      return false;
    }
    // A state to go back to, with its adjacency: restoring it whole spares the next step a
    // FaceNeighbours of the whole mesh.
    struct State
    {
      std::vector<Vec3> points;
      std::vector<Tet> tets;
      std::vector<TetOrigin> origins;
      std::vector<TetNeighbours> adjacency;
    };
    const auto take = [&]() { return State{ result.points, result.tets, result.tetOrigins, adjacency }; };
    const auto restore = [&](State& state) {
      result.points = std::move(state.points);
      result.tets = std::move(state.tets);
      result.tetOrigins = std::move(state.origins);
      adjacency = std::move(state.adjacency);
    };
    State before = take();
    const QualityRefinementStats refined = RefineBadTets(result.points, result.tets,
      result.tetOrigins, target, budget - used, RefinementPasses, &adjacency);
    if (refined.inserted == 0)
    {
      return true;
    }
    State afterRefinement = take();
    const SmoothingStats smoothed =
      SmoothInteriorPoints(result.points, result.tets, static_cast<Id>(shell.points.size()));
    ImprovementStats again;
    if (smoothed.moved > 0)
    {
      again = ImproveByFlips(
        result.points, result.tets, result.tetOrigins, FlipThreshold, FlipPasses, &adjacency);
    }
    const ImprovementStats byAngle = ImproveDihedralsByFlips(
      result.points, result.tets, result.tetOrigins, AngleFlipFactor * target, FlipPasses, &adjacency);
    again.flips23 += byAngle.flips23;
    again.flips32 += byAngle.flips32;
    const double smoothedWorst = SmallestDihedral(result.points, result.tets);
    const bool smoothingKept = !(smoothedWorst < refined.minimumDihedralAfter);
    if (!smoothingKept)
    {
      restore(afterRefinement);
    }
    const double now = smoothingKept ? smoothedWorst : refined.minimumDihedralAfter;
    if (round > 0 && !(now > worst))
    {
      restore(before);
      return true;
    }
    worst = now;
    used += static_cast<std::size_t>(refined.inserted);
    result.stats.qualityPoints += refined.inserted;
    if (smoothingKept)
    {
      result.stats.smoothingMoves += smoothed.moved;
      improved.flips23 += again.flips23;
      improved.flips32 += again.flips32;
    }
    result.pointLabels.resize(result.points.size(), PointLabel::Interior);
    result.stats.steinerPoints = static_cast<Id>(result.points.size() - shell.points.size());
    result.stats.points = static_cast<Id>(result.points.size());
  }
  return true;
}

constexpr double MinimumWallFraction = 0.02;

enum class Seeded
{
  Meshed,
  TooFewPoints,
  Failed,
  Aborted
};

// The quality mode's run: the Delaunay start with the points of WallPoints.h inside the wall
// (found without a mesh). Its cells are then of the triangles' size throughout, where those of
// the surface points alone reach across the wall and no later insertion repairs them (the
// benchmark's ico-l: 2.71 degrees and 20 444 tets under 10 without these points, 16.17 degrees
// and none with them). Where there are too few points or the run fails (not seen on any case
// measured), the ordinary runs follow.
Seeded SeedWall(const Shell& shell, const MesherOptions& options,
  const std::function<void(double)>& progress, const MesherCallbacks& callbacks, MeshResult& result)
{
  const std::vector<Vec3> wall = WallPoints(shell);
  // A few points where the wall is barely thicker than the lattice's cube make no layer and only
  // disturb the cells around them (ico-s: 5 points, 24.92 -> 22.75 degrees); from 10 points on
  // paper-phantom (2.8 % of its 354) the mesh with them was as good or better on every case.
  if (wall.size() < MinimumWallFraction * static_cast<double>(shell.points.size()))
  {
    return Seeded::TooFewPoints;
  }
  MesherOptions o = options;
  o.method = Method::DelaunayThenFront;
  o.recoverBoundary = true;
  // Not here: on the benchmark's land-xl they changed 37 of the recovered edges, and the
  // refinement after it then added 21 586 points instead of 3 147 (63 s instead of 32 s).
  o.delaunayOutsidePoints = false;
  MesherCallbacks run = callbacks;
  if (callbacks.progress)
  {
    run.progress = progress;
  }
  FrontMesher mesher(shell, o, run);
  mesher.AddInteriorPoints(wall);
  std::string error;
  if (mesher.Run(result, error) && result.complete)
  {
    result.stats.attempts = 1;
    result.stats.method = Method::DelaunayThenFront;
    return Seeded::Meshed;
  }
  result = MeshResult();
  return error == "aborted" || (callbacks.abort && callbacks.abort()) ? Seeded::Aborted : Seeded::Failed;
}

// Walls nearer than this fraction of their triangles' size are named in the error of a failed
// mesh (DescribeCloseWalls).
constexpr double CloseWallsGap = 1e-6;

// The points in the user's terms: a surface and its own point id, or an interior point.
std::string FlatToRoundingError(const Shell& shell, const MeshResult& result, Id tet)
{
  std::string where;
  for (Id v : result.tets[tet])
  {
    const Vec3& p = result.points[v];
    char text[160];
    const bool input = v < static_cast<Id>(shell.points.size());
    std::snprintf(text, sizeof text, "%s%s %lld at (%.17g, %.17g, %.17g)", where.empty() ? "" : ", ",
      !input ? "interior point" : v < shell.numberOfEndocardialPoints ? "endocardium point" : "epicardium point",
      static_cast<long long>(input ? shell.pointInputIds[v] : v), p[0], p[1], p[2]);
    where += text;
  }
  const Tet& t = result.tets[tet];
  char ratio[32];
  std::snprintf(ratio, sizeof ratio, "%.3g",
    RadiusRatio(result.points[t[0]], result.points[t[1]], result.points[t[2]], result.points[t[3]]));
  return "tetrahedron " + std::to_string(tet) + " is flat to rounding (radius ratio " + ratio +
    ", points " + where + ") and no step mended it";
}

// After a successful run: the interior points for maximumEdgeLength, then the quality pass.
bool FinishMesh(const Shell& shell, const MesherOptions& options, MeshResult& result,
  std::string& error, const Stages& stages)
{
  if (!result.complete)
  {
    return true;
  }
  const auto aborted = [&](double fraction) {
    if (stages.Reached(fraction))
    {
      return false;
    }
    error = "aborted";
    return true;
  };
  if (options.maximumEdgeLength > 0.0)
  {
    const EdgeSplittingStats split = SplitLongInteriorEdges(result.points, result.tets,
      result.tetOrigins, shell.faces, options.maximumEdgeLength, MaximumSplitTets);
    if (split.stoppedBySize)
    {
      error = "MaximumEdgeLength " + std::to_string(options.maximumEdgeLength) +
        " asks for more than the " + std::to_string(MaximumSplitTets) +
        " tetrahedra allowed (estimated from the volume: " + std::to_string(split.estimatedTets) +
        ")";
      return false;
    }
    result.pointLabels.resize(result.points.size(), PointLabel::Interior);
    result.stats.interiorEdgeSplits = split.splitEdges;
    result.stats.steinerPoints = static_cast<Id>(result.points.size() - shell.points.size());
    result.stats.points = static_cast<Id>(result.points.size());
    result.stats.tets = static_cast<Id>(result.tets.size());
  }
  if (aborted(0.0))
  {
    return false;
  }
  // A point for each sliver, the flips first (they add no point). In the paper's output too the
  // tets flatter than flatRadiusRatio are repaired, by flips of those alone where they can be
  // (the Delaunay start on UV spheres: 92 points on paper-phantom without them, none with).
  // The face adjacency goes from step to step with the tets (each keeps it up to date).
  std::vector<TetNeighbours> adjacency = std::move(result.adjacency);
  result.adjacency.clear();
  if (options.maximumEdgeLength > 0.0)
  {
    adjacency.clear(); // the tets were split above
  }
  ImprovementStats improved = ImproveByFlips(result.points, result.tets, result.tetOrigins,
    options.improveQuality ? FlipThreshold : options.flatRadiusRatio, FlipPasses, &adjacency);
  const SliverRemovalStats slivers = RemoveSlivers(result.points, result.tets, result.tetOrigins,
    std::max(options.flatRadiusRatio, options.improveQuality ? options.sliverRadiusRatio : 0.0),
    SliverLayers, &adjacency);
  result.stats.sliverPoints = slivers.removed;
  result.pointLabels.resize(result.points.size(), PointLabel::Interior);
  result.stats.steinerPoints = static_cast<Id>(result.points.size() - shell.points.size());
  result.stats.points = static_cast<Id>(result.points.size());
  if (aborted(0.1))
  {
    return false;
  }
  if (options.improveQuality)
  {
    // Then the interior points move, then the flips their new positions allow.
    const SmoothingStats smoothed =
      SmoothInteriorPoints(result.points, result.tets, static_cast<Id>(shell.points.size()));
    result.stats.smoothingMoves = smoothed.moved;
    if (smoothed.moved > 0)
    {
      const ImprovementStats again = ImproveByFlips(
        result.points, result.tets, result.tetOrigins, FlipThreshold, FlipPasses, &adjacency);
      improved.flips23 += again.flips23;
      improved.flips32 += again.flips32;
    }
    if (options.targetDihedralAngle > 0.0)
    {
      if (!RefineToAngle(shell, options.targetDihedralAngle, result, improved, stages, adjacency) ||
        aborted(0.85))
      {
        error = "aborted";
        return false;
      }
      // Last, every interior point moved to raise the smallest dihedral angle of its star (the
      // smoothing above raises radius ratios), then the angle flips its new places allow. Each
      // move raises its star's worst angle, so the mesh's worst never goes down. Measured on
      // land-xl: 186 -> 33 tets under 10 degrees, 4.82 -> 6.31 degrees, in 20 s more; every
      // benchmark case's smallest angle rose or stayed. Only points whose star has an angle
      // under twice the target are tried: land-xl 72.9 -> 60.8 s, 30 tets under 10 degrees
      // instead of 33 (at 1.4 times the target land-m lost 17.26 -> 15.47 degrees).
      const SmoothingStats polished = SmoothInteriorPoints(result.points, result.tets,
        static_cast<Id>(shell.points.size()), 4, MinDihedralAngle, 2.0 * options.targetDihedralAngle);
      result.stats.smoothingMoves += polished.moved;
      const ImprovementStats byAngle = ImproveDihedralsByFlips(result.points, result.tets,
        result.tetOrigins, AngleFlipFactor * options.targetDihedralAngle, FlipPasses, &adjacency);
      improved.flips23 += byAngle.flips23;
      improved.flips32 += byAngle.flips32;
    }
  }
  result.stats.flips23 = improved.flips23;
  result.stats.flips32 = improved.flips32;
  result.stats.tets = static_cast<Id>(result.tets.size());
  return !aborted(1.0);
}
}

bool MeshShell(const Shell& shell, const MesherOptions& options, MeshResult& result,
  std::string& error, const MesherCallbacks& callbacks)
{
  // Which cavities the front leaves depends on where it starts and how close it may pass other
  // parts of the frontier, and a cavity that defeats every closing step in one run is often not
  // there in another. So a failed run is repeated, a fixed sequence of variants: the same input
  // still gives the same mesh. Only failures are repeated; an abort or a step limit is final.
  // Then the other method: the seams and cracks the front leaves where its arms meet are not
  // there when the Delaunay cells fill the shell first, and the reverse. A Delaunay start does
  // not use the seed; its variants differ in clearance and in whether the front that finishes it
  // may place points (what it leaves are gaps next to the surfaces, where a placed point can make
  // a thin region thinner: ico-l meshes in 35 s without them and not in 300 s with them), and
  // the four with the shell edges recovered come before the four without: the recovered start
  // leaves fewer and smaller gaps (the shared ico-l meshes in 2.4 s that way, not at all
  // without; since it uses interior points every shared case up to land-xl recovers
  // completely), but where it does not, not always ones the front can close (the shared land-m
  // meshed only without, before the points).
  // Last, runs that accept any positive tet (exactly positive orientation, radius ratio not
  // rounded to 0) where a cavity or the Delaunay start would refuse one flatter than
  // flatRadiusRatio. Where two parts of the front meet along points that
  // are coplanar in exact arithmetic but off the plane by rounding (the shared land-m: endo- and
  // epicardial rings at the same angles put whole meridians in one plane), the crack left is
  // that flat, only such tets fill it, and the quality pass flips most of them away afterwards
  // (land-m: minimum radius ratio 1e-3 in the result). Not the default: elsewhere a flat tet
  // taken early stays where growing the cavity would have closed it well (paper-quadric2: a
  // 0.00 degree tet, 1st-percentile radius ratio 0.194 -> 0.015).
  struct Variant
  {
    double clearance;
    std::uint64_t seedOffset;
    Method method;
    bool frontPoints;
    bool anyPositive = false;
    bool recover = false; // a Delaunay start with the shell edges recovered
    int axes = 0;         // MesherOptions::delaunayAxes
    bool operator==(const Variant& v) const
    {
      return clearance == v.clearance && seedOffset == v.seedOffset && method == v.method &&
        frontPoints == v.frontPoints && anyPositive == v.anyPositive && recover == v.recover &&
        axes == v.axes;
    }
  };
  const double c = options.frontClearance;
  std::vector<Variant> variants;
  auto add = [&](Method method) {
    std::vector<Variant> sequence;
    if (method == Method::AdvancingFront)
    {
      sequence = { { c, 0, method, true }, { 0.0, 0, method, true }, { c, 1, method, true },
        { 0.0, 1, method, true }, { c, 2, method, true } };
    }
    else
    {
      // The recovered start first, then the plain one (see above).
      for (const bool recover : { true, false })
      {
        if (recover && !options.recoverBoundary)
        {
          continue;
        }
        if (options.frontPointRadiusRatio > 0.0)
        {
          sequence.insert(sequence.end(),
            { { c, 0, method, true, false, recover }, { c, 0, method, false, false, recover },
              { 0.0, 0, method, true, false, recover }, { 0.0, 0, method, false, false, recover } });
        }
        else
        {
          // Points already off.
          sequence.insert(sequence.end(),
            { { c, 0, method, true, false, recover }, { 0.0, 0, method, true, false, recover } });
        }
      }
    }
    for (const Variant& v : sequence)
    {
      // frontClearance 0 makes some variants the same run again.
      if (std::find(variants.begin(), variants.end(), v) == variants.end())
      {
        variants.push_back(v);
      }
    }
  };
  add(options.method);
  if (options.retryFailedRuns)
  {
    add(options.method == Method::AdvancingFront ? Method::DelaunayThenFront
                                                 : Method::AdvancingFront);
  }
  if (options.retryFailedRuns && options.flatRadiusRatio > 0.0)
  {
    // Measured on land-m: the Delaunay start without front points meshes it (with them it does
    // not), so it goes first.
    const Method d = Method::DelaunayThenFront;
    for (const Variant& v : { Variant{ c, 0, d, false, true }, Variant{ c, 0, d, true, true },
           Variant{ 0.0, 0, d, false, true }, Variant{ c, 0, Method::AdvancingFront, true, true } })
    {
      if (std::find(variants.begin(), variants.end(), v) == variants.end())
      {
        variants.push_back(v);
      }
    }
  }
  if (options.retryFailedRuns && options.recoverBoundary)
  {
    // Last, the recovered Delaunay start with the coordinates in the five other orders
    // (RecoveredTriangulation): staggered LVs with 8 points per ring and 24, 27, 28 or 30 rings
    // left 1-4 shell edges missing that every variant above failed to close; with the axes in
    // another order each of them meshes (8 x 27 only with y and z or x and y swapped; measured
    // 2026-12-20, README *Measured*, "Staggered LVs").
    const Method d = Method::DelaunayThenFront;
    for (const int axes : { 1, 2, 3, 4, 5 })
    {
      variants.push_back(Variant{ c, 0, d, true, false, true, axes });
    }
  }
  const int attempts = options.retryFailedRuns ? static_cast<int>(variants.size()) : 1;
  const bool quality = options.improveQuality && options.targetDihedralAngle > 0.0;
  // In the quality mode the runs are the first part of the work (0-0.7 of the progress), the
  // refinement and smoothing the rest; a failed seeded run is followed by the ordinary ones,
  // whose progress must not go back.
  double shown = 0.0;
  const std::function<void(double)> meshing = [&](double f) {
    if (0.7 * f > shown)
    {
      shown = 0.7 * f;
      callbacks.progress(shown);
    }
  };
  int runs = 0;
  const double wall = WallThicknessInEdges(shell);
  std::string first;
  // The quality pass reports its own progress (0.7-1); where its mesh is refused as flat to
  // rounding, the next variant's must not go back below what it showed.
  MesherCallbacks finishing = callbacks;
  if (callbacks.progress && quality)
  {
    finishing.progress = [&](double f) {
      if (f > shown)
      {
        shown = f;
        callbacks.progress(f);
      }
    };
  }
  // FinishMesh, then the rule for tets flat to rounding: 1 done, 0 refused as flat (the next
  // variant runs; `first` keeps the first such error), -1 failed.
  const auto finish = [&](const Stages& stages) {
    if (!FinishMesh(shell, options, result, error, stages))
    {
      return -1;
    }
    const Id flat = FirstFlatToRounding(result.points, result.tets, RoundingFlatRadiusRatio);
    if (flat < 0)
    {
      return 1;
    }
    error = FlatToRoundingError(shell, result, flat);
    if (first.empty())
    {
      first = error;
    }
    return 0;
  };
  if (quality)
  {
    const Seeded seeded = SeedWall(shell, options, meshing, callbacks, result);
    if (seeded == Seeded::Aborted)
    {
      error = "aborted";
      return false;
    }
    if (seeded == Seeded::Meshed)
    {
      result.stats.wallThickness = wall;
      const int finished = finish(Stages{ finishing, 0.7, 1.0 });
      if (finished != 0)
      {
        return finished > 0;
      }
    }
    runs += seeded == Seeded::TooFewPoints ? 0 : 1;
  }
  // A run that spends its whole work budget is thrashing, not unlucky: on land-m, before this
  // rule, all five front runs spent theirs (12 million candidate tests each). So after one, the
  // remaining variants of that kind (method, flat-tet acceptance, recovery and axes) are skipped (land-m: 127 s
  // -> 47 s, the same mesh).
  std::vector<std::tuple<Method, bool, bool, int>> exhausted;
  bool outsideFellBack = false; // see the runs below
  // The front starts from one tet across the wall and grows along it, so where the wall is many
  // triangles thick its faces span the wall while the surfaces beside them are fine, and it
  // stalls. Measured on 108 pairs (the shared and benchmark cases, 47 made with VTK's sources, 32
  // segmentation-like ones): no front run meshed a wall more than 5.23 of the finer surface's
  // median edges thick (the ratio WallThicknessInEdges gives), while the Delaunay start meshed
  // all 21 above 6; their first front run stalled, up to 59 million candidate tests long, before
  // it. Between 4 and 6 edges the first front run failed on 27 of 29 pairs (sixteenth stop; the
  // two it meshed get the Delaunay start's mesh now). So there the front's runs are skipped as if
  // the first had spent its budget: the same mesh, without the wait.
  if (options.retryFailedRuns && options.maximumNumberOfSteps < 0 && attempts > 1 &&
    options.maximumFrontWallThickness > 0.0 && wall > options.maximumFrontWallThickness &&
    variants[0].method == Method::AdvancingFront)
  {
    exhausted.emplace_back(variants[0].method, variants[0].anyPositive, variants[0].recover, variants[0].axes);
  }
  for (int k = 0; k < attempts; ++k)
  {
    const std::tuple<Method, bool, bool, int> kind{ variants[k].method, variants[k].anyPositive,
      variants[k].recover, variants[k].axes };
    if (std::find(exhausted.begin(), exhausted.end(), kind) != exhausted.end())
    {
      continue;
    }
    ++runs;
    MesherOptions o = options;
    o.frontClearance = variants[k].clearance;
    o.seed = options.seed + variants[k].seedOffset;
    o.method = variants[k].method;
    if (!variants[k].frontPoints)
    {
      o.frontPointRadiusRatio = 0.0;
    }
    o.recoverBoundary = variants[k].recover;
    // The other orders keep the signs options.delaunayAxes asks for.
    const int base = options.delaunayAxes;
    o.delaunayAxes = base - base % 6 + (base % 6 + variants[k].axes) % 6;
    if (variants[k].anyPositive)
    {
      // Not 0: a tet so flat that its radius ratio rounds to 0 is refused even then (measured on
      // land-m: with 0 a 0.00 degree tet was left, with this the worst is 0.24 degrees).
      o.flatRadiusRatio = std::numeric_limits<double>::min();
    }
    MesherCallbacks run = callbacks;
    if (callbacks.progress && quality)
    {
      run.progress = meshing;
    }
    // The points outside the shell (OutsidePoints.h) go with the first order of the axes only:
    // the other orders, the last variants, were added to break the plain input's ties. Where
    // the recovery with them fell back to the plain input (faces left missing), it does on every
    // later variant, whose input is the same, so those start plain instead of building both
    // starts again.
    if (variants[k].axes != 0 || outsideFellBack)
    {
      o.delaunayOutsidePoints = false;
    }
    FrontMesher mesher(shell, o, run);
    const bool meshed = mesher.Run(result, error);
    if (o.recoverBoundary && o.method == Method::DelaunayThenFront && o.delaunayOutsidePoints &&
      !mesher.UsedOutsidePoints())
    {
      outsideFellBack = true;
    }
    if (meshed)
    {
      result.stats.attempts = runs;
      result.stats.method = o.method;
      result.stats.wallThickness = wall;
      // A tet the sliver pass could not mend and that is flat to rounding: the next variant, and
      // the error if none is left (evalmesh.py counted such tets inverted or flat).
      const int finished =
        finish(quality ? Stages{ finishing, 0.7, 1.0 } : Stages{ callbacks, 1.0, 1.0 });
      if (finished != 0)
      {
        return finished > 0;
      }
      continue;
    }
    if (error == "aborted" || (callbacks.abort && callbacks.abort()))
    {
      return false;
    }
    if (mesher.WorkLimitReached())
    {
      exhausted.push_back(kind);
    }
    if (first.empty())
    {
      first = error;
    }
  }
  if (runs > 1)
  {
    error = first + " (and in " + std::to_string(runs - 1) +
      " more runs from other starting triangles, front clearances and the other method)";
  }
  // Valid walls that nearly touch are where the runs fail most (fuzzed: every pair at 1e-11 and
  // 1e-9 of the triangles' size, 7 of 10 at 1e-7; all 22 from 3e-7 up meshed): say where.
  const std::string close = DescribeCloseWalls(shell, CloseWallsGap);
  if (!close.empty())
  {
    error += "; " + close;
  }
  return false;
}
}

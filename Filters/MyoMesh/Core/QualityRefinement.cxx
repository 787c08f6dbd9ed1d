#include "QualityRefinement.h"

#include "Predicates.h"
#include "Quality.h"
#include "TetComplex.h"
#include "TetReplacement.h"
#include "VectorMath.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace myomesh
{
namespace
{
bool Circumcentre(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, Vec3& centre)
{
  const Vec3 u = Sub(b, a), v = Sub(c, a), w = Sub(d, a);
  const double det = 2.0 * Dot(u, Cross(v, w));
  if (!(std::abs(det) > 0.0))
  {
    return false;
  }
  const Vec3 vw = Cross(v, w), wu = Cross(w, u), uv = Cross(u, v);
  const double uu = Dot(u, u), vv = Dot(v, v), ww = Dot(w, w);
  for (int k = 0; k < 3; ++k)
  {
    centre[k] = a[k] + (uu * vw[k] + vv * wu[k] + ww * uv[k]) / det;
  }
  return std::isfinite(centre[0]) && std::isfinite(centre[1]) && std::isfinite(centre[2]);
}

// Quality holds each tet's smallest dihedral angle (degrees).
class RefinementMesh : public EditableTets
{
public:
  RefinementMesh(std::vector<Vec3>& points, std::vector<Tet>& tets, std::vector<TetOrigin>& origins,
    std::vector<TetNeighbours>* adjacency)
    : EditableTets(points, tets, origins, MinDihedralAngle, 180.0, adjacency)
    , Points(points)
  {
  }

  // One point for tet `bad`; false when none gives a better cavity.
  bool Refine(Id bad)
  {
    const Tet t = this->T[bad];
    std::vector<Vec3> tries;
    Vec3 centre;
    if (Circumcentre(P[t[0]], P[t[1]], P[t[2]], P[t[3]], centre))
    {
      tries.push_back(centre);
    }
    Vec3 centroid, normal{ 0, 0, 0 };
    double edge = 0.0, largest = -1.0;
    for (int k = 0; k < 3; ++k)
    {
      centroid[k] = (P[t[0]][k] + P[t[1]][k] + P[t[2]][k] + P[t[3]][k]) / 4.0;
    }
    tries.push_back(centroid);
    for (int i = 0; i < 4; ++i)
    {
      const Tri f = OutwardFace(t, i);
      const Vec3 u = Sub(P[f[1]], P[f[0]]);
      const Vec3 n = Cross(u, Sub(P[f[2]], P[f[0]]));
      const double area = Norm(n);
      if (area > largest)
      {
        largest = area;
        normal = { n[0] / area, n[1] / area, n[2] / area };
      }
      edge += Norm(u) / 4.0;
    }
    if (largest > 0.0)
    {
      for (double factor : { 0.2, -0.2, 0.4, -0.4 })
      {
        Vec3 p;
        for (int k = 0; k < 3; ++k)
        {
          p[k] = centroid[k] + factor * edge * normal[k];
        }
        tries.push_back(p);
      }
    }
    Cone best;
    best.quality = -1.0;
    for (const Vec3& p : tries)
    {
      std::vector<Id> cavity;
      std::vector<Tri> faces;
      // The Delaunay cavity, else (too large: near-cospherical points) the smallest one p sees.
      bool delaunay = true;
      if (!this->CavityOf(bad, p, cavity, true))
      {
        delaunay = false;
        if (!this->CavityOf(bad, p, cavity, false))
        {
          continue;
        }
      }
      if (!this->CavityFaces(cavity, faces))
      {
        continue;
      }
      double worstBefore = 180.0;
      for (Id c : cavity)
      {
        worstBefore = std::min(worstBefore, this->Quality[c]);
      }
      const double q = this->ConeAngle(faces, p);
      // Better than the worst it replaces, or not below the floor: Delaunay refinement needs the
      // freedom to make a tet worse on the way (a cone that only ever improves its cavity stalls
      // on land-m at 5.2°, with 17 tets under 10°), the floor keeps what it makes acceptable.
      // The smallest seen cavity must be better than both: taken as freely, it made ico-l's
      // tets under 10° 24 277 instead of 20 444.
      const double needed =
        delaunay ? std::min(worstBefore, this->Floor) : std::max(worstBefore, this->Floor);
      if (q > needed && q > best.quality)
      {
        best = { cavity, faces, p, q };
      }
    }
    if (best.cavity.empty())
    {
      return false;
    }
    this->ApplyCone(this->Points, best, TetOrigin::Quality);
    return true;
  }

  // The tets next to those made since tet `first`: their neighbourhood changed.
  std::vector<Id> NextToNew(Id first) const
  {
    std::vector<Id> next;
    for (Id t = first; t < static_cast<Id>(this->T.size()); ++t)
    {
      for (Id n : this->Neighbours[t])
      {
        if (n >= 0 && n < first)
        {
          next.push_back(n);
        }
      }
    }
    return next;
  }

  double Floor = 0.0; // the smallest dihedral angle a cone may make where it replaces better

private:
  // Whether p is inside tet t's circumsphere (floating point, with a margin). The spheres are
  // kept once computed: every candidate point of every bad tet asks for the same neighbours.
  bool InCircumsphere(Id t, const Vec3& p)
  {
    if (this->Spheres.size() < this->T.size())
    {
      this->Spheres.resize(this->T.size(), Sphere());
    }
    Sphere& s = this->Spheres[t];
    if (!s.known)
    {
      const Tet& k = this->T[t];
      s.known = true;
      s.valid = Circumcentre(P[k[0]], P[k[1]], P[k[2]], P[k[3]], s.centre);
      const Vec3 r = Sub(P[k[0]], s.centre);
      s.squaredRadius = Dot(r, r);
    }
    if (!s.valid)
    {
      return false;
    }
    const Vec3 q = Sub(p, s.centre);
    return Dot(q, q) < s.squaredRadius * (1.0 - 1e-12);
  }

  // The Bowyer-Watson cavity of p from tet `bad` (with `delaunay`; floating point: it only
  // proposes the cavity), then the tets behind the faces p does not see (exact), never across the
  // boundary; false when it would cross it or pass MaximumCavity.
  bool CavityOf(Id bad, const Vec3& p, std::vector<Id>& cavity, bool delaunay)
  {
    cavity = { bad }; // sorted
    std::vector<Id> open{ bad };
    while (delaunay && !open.empty())
    {
      const Id c = open.back();
      open.pop_back();
      for (int i = 0; i < 4; ++i)
      {
        const Id n = this->Neighbours[c][i];
        if (n < 0 || std::binary_search(cavity.begin(), cavity.end(), n))
        {
          continue;
        }
        if (this->InCircumsphere(n, p))
        {
          cavity.insert(std::lower_bound(cavity.begin(), cavity.end(), n), n);
          if (cavity.size() > MaximumCavity)
          {
            return false;
          }
          open.push_back(n);
        }
      }
    }
    return this->GrowUntilSeen(p, cavity, MaximumCavity);
  }

  // The smallest dihedral angle of the cone from p over the faces, -1 when a tet is not positive.
  double ConeAngle(const std::vector<Tri>& faces, const Vec3& p) const
  {
    double worst = 180.0;
    for (const Tri& f : faces)
    {
      const Vec3 &a = P[f[0]], &b = P[f[1]], &c = P[f[2]];
      if (exact::Orient3D(a, b, c, p) <= 0)
      {
        return -1.0;
      }
      worst = std::min(worst, MinDihedralAngle(a, b, c, p));
    }
    return worst;
  }

  // Near-cospherical points (the icosphere shells) make large Bowyer-Watson cavities: ico-4
  // needs 256 (64 refused every one of its 5112 bad tets).
  static constexpr std::size_t MaximumCavity = 256;
  std::vector<Vec3>& Points;
  struct Sphere
  {
    bool known = false, valid = false;
    Vec3 centre{ 0, 0, 0 };
    double squaredRadius = 0.0;
  };
  std::vector<Sphere> Spheres; // by tet, filled as asked for
};
}

QualityRefinementStats RefineBadTets(std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, double targetAngle, std::size_t maximumPoints, int maximumPasses,
  std::vector<TetNeighbours>* adjacency)
{
  QualityRefinementStats stats;
  RefinementMesh mesh(points, tets, origins, adjacency);
  stats.minimumDihedralBefore = mesh.Worst();
  // Half the target, but never below the worst tet there was: the mesh's worst never gets worse.
  mesh.Floor = std::max(0.5 * targetAngle, stats.minimumDihedralBefore);
  // A tet no point helped is tried again only once its neighbourhood has changed (trying every
  // refused tet in every pass was most of the time on the benchmark's land-l; never trying
  // again ended bumpy-2 at 13.5° instead of 16.2°).
  std::vector<char> refused(mesh.Alive.size(), 0);
  for (int pass = 0; pass < maximumPasses; ++pass)
  {
    std::vector<std::pair<double, Id>> order;
    refused.resize(mesh.Alive.size(), 0);
    for (Id t = 0; t < static_cast<Id>(mesh.Alive.size()); ++t)
    {
      if (mesh.Alive[t] && !refused[t] && mesh.Quality[t] < targetAngle)
      {
        order.emplace_back(mesh.Quality[t], t);
      }
    }
    std::sort(order.begin(), order.end());
    ++stats.passes;
    Id inserted = 0;
    for (const auto& entry : order)
    {
      if (static_cast<std::size_t>(stats.inserted) >= maximumPoints)
      {
        break;
      }
      if (!mesh.Alive[entry.second])
      {
        continue; // gone in an earlier one's cavity
      }
      const Id first = static_cast<Id>(mesh.Alive.size());
      if (mesh.Refine(entry.second))
      {
        ++stats.inserted;
        ++inserted;
        refused.resize(mesh.Alive.size(), 0);
        for (Id n : mesh.NextToNew(first))
        {
          refused[n] = 0;
        }
      }
      else
      {
        refused[entry.second] = 1;
      }
    }
    if (inserted == 0)
    {
      break;
    }
  }
  stats.minimumDihedralAfter = mesh.Worst();
  mesh.Compact(adjacency);
  return stats;
}
}

#include "SliverRemoval.h"

#include "Frontier.h"
#include "Kernel.h"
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
class SliverMesh : public EditableTets
{
public:
  SliverMesh(std::vector<Vec3>& points, std::vector<Tet>& tets, std::vector<TetOrigin>& origins,
    std::vector<TetNeighbours>* adjacency)
    : EditableTets(points, tets, origins, RadiusRatio, 1.0, adjacency)
    , Points(points)
  {
  }

  bool Remove(Id sliver, int maximumLayers)
  {
    std::vector<Id> cavity{ sliver };
    for (int layer = 0; layer < maximumLayers; ++layer)
    {
      // One more layer: every tet across an interior face of the cavity.
      std::vector<Id> grown = cavity;
      for (Id c : cavity)
      {
        for (Id n : this->Neighbours[c])
        {
          if (n >= 0)
          {
            grown.push_back(n);
          }
        }
      }
      std::sort(grown.begin(), grown.end());
      grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
      if (grown.size() == cavity.size())
      {
        return false;
      }
      cavity.swap(grown);
      if (this->KernelCone(cavity))
      {
        return true;
      }
    }
    return this->ConeFromNearbyPoint(sliver);
  }

private:
  // With the point seeing every face (ConeQuality > 0), the cone covers the cavity exactly once
  // (the faces' solid angles add up to a whole sphere at most once, the cavity being a union of
  // tets).
  double ConeQuality(const std::vector<Tri>& faces, const Vec3& point) const
  {
    return myomesh::ConeQuality(this->P, faces, point);
  }

  double WorstOf(const std::vector<Id>& cavity) const
  {
    double worst = 1.0;
    for (Id c : cavity)
    {
      worst = std::min(worst, this->Quality[c]);
    }
    return worst;
  }

  // Fills the (sorted) cavity from the centre of its kernel, if that is better than what is there.
  bool KernelCone(const std::vector<Id>& cavity)
  {
    std::vector<Tri> faces;
    Vec3 point;
    if (!this->CavityFaces(cavity, faces) || !KernelCentre(this->P, faces, point) ||
      !(this->ConeQuality(faces, point) > this->WorstOf(cavity)))
    {
      return false;
    }
    this->ApplyCone(this->Points, { cavity, faces, point, 0.0 }, TetOrigin::Sliver);
    return true;
  }

  // Where the kernel of every layered cavity is empty (the shared land-l's apex: needle
  // triangles around the pole, slivers in planes through the axis), the point comes first: a few
  // points off the sliver's plane, each with the smallest cavity around the sliver that it sees
  // whole (the tets behind any face it does not see join, never across the boundary); the best
  // cone wins.
  bool ConeFromNearbyPoint(Id sliver)
  {
    const Tet& t = this->T[sliver];
    Vec3 centre{ 0, 0, 0 }, normal{ 0, 0, 0 };
    double edge = 0.0, largest = -1.0;
    for (int k = 0; k < 3; ++k)
    {
      centre[k] = (P[t[0]][k] + P[t[1]][k] + P[t[2]][k] + P[t[3]][k]) / 4.0;
    }
    for (int i = 0; i < 4; ++i)
    {
      const Tri f = OutwardFace(t, i);
      const Vec3 &a = P[f[0]], &b = P[f[1]], &c = P[f[2]];
      const Vec3 u = Sub(b, a);
      const Vec3 n = Cross(u, Sub(c, a));
      const double area = Norm(n);
      if (area > largest)
      {
        largest = area;
        normal = { n[0] / area, n[1] / area, n[2] / area };
      }
      edge += Norm(u) / 4.0;
    }
    if (!(largest > 0.0))
    {
      return false;
    }
    Cone best;
    best.quality = this->Quality[sliver]; // the cavity's worst cannot exceed it
    // A tet flat to rounding between two skinny surface triangles (a trapezoid across a
    // staggered LV's wall, radius ratio 1e-18) lies in a thin wedge of the shell: the surface
    // faces beside it are steep enough that 0.15 of an edge off its plane is beyond them. Points
    // nearer the plane are tried for such tets only; for the others they added sliver points on
    // many meshes for little gain.
    std::vector<double> factors{ 0.15, -0.15, 0.3, -0.3, 0.5, -0.5 };
    if (this->Quality[sliver] < NearPlaneBelow)
    {
      factors.insert(factors.end(), { 0.05, -0.05, 0.02, -0.02 });
    }
    for (double factor : factors)
    {
      Vec3 p;
      for (int k = 0; k < 3; ++k)
      {
        p[k] = centre[k] + factor * edge * normal[k];
      }
      std::vector<Id> cavity;
      std::vector<Tri> faces;
      if (!this->SeenCavity(sliver, p, cavity) || !this->CavityFaces(cavity, faces))
      {
        continue;
      }
      const double q = this->ConeQuality(faces, p);
      if (q > best.quality)
      {
        best = { cavity, faces, p, q };
      }
    }
    if (best.cavity.empty())
    {
      return false;
    }
    this->ApplyCone(this->Points, best, TetOrigin::Sliver);
    return true;
  }

  // The sliver and the tets around it that point p needs to see every face of the cavity from
  // inside; false when that would cross the boundary or grow past MaximumCavity.
  bool SeenCavity(Id sliver, const Vec3& p, std::vector<Id>& cavity) const
  {
    cavity = { sliver };
    return this->GrowUntilSeen(p, cavity, MaximumCavity);
  }

  static constexpr std::size_t MaximumCavity = 200;
  static constexpr double NearPlaneBelow = 1e-6; // the mesher's flatRadiusRatio by default

  std::vector<Vec3>& Points; // the base class reads them, the new points go here
};
}

SliverRemovalStats RemoveSlivers(std::vector<Vec3>& points, std::vector<Tet>& tets,
  std::vector<TetOrigin>& origins, double threshold, int maximumLayers,
  std::vector<TetNeighbours>* adjacency)
{
  SliverRemovalStats stats;
  SliverMesh mesh(points, tets, origins, adjacency);
  stats.minimumRadiusRatioBefore = mesh.Worst();
  std::vector<std::pair<double, Id>> order;
  for (Id t = 0; t < static_cast<Id>(tets.size()); ++t)
  {
    if (mesh.Quality[t] < threshold)
    {
      order.emplace_back(mesh.Quality[t], t);
    }
  }
  std::sort(order.begin(), order.end());
  stats.slivers = static_cast<Id>(order.size());
  for (const auto& entry : order)
  {
    // A sliver may have gone in an earlier one's cavity.
    if (mesh.Alive[entry.second] && mesh.Remove(entry.second, maximumLayers))
    {
      ++stats.removed;
    }
  }
  stats.minimumRadiusRatioAfter = mesh.Worst();
  mesh.Compact(adjacency);
  return stats;
}
}

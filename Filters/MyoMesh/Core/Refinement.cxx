// Adaptive subdivision by longest-edge bisection with conforming closure.
//
// Why this scheme (rather than red/green refinement):
//  - The unit operation is the bisection of one edge: every tetrahedron around the edge is cut in
//    two through the edge's midpoint and its opposite edge, and every boundary face on the edge in
//    two. All the tetrahedra sharing the edge are split together, so the mesh is conforming after
//    every single step (no hanging nodes ever exist, no closure templates are needed, and no
//    "green" tetrahedra have to be undone before refining again, as red/green refinement
//    requires). Both halves keep the parent's orientation exactly in the sense that they are the
//    parent with one vertex moved to the midpoint of an edge from it.
//  - The edge bisected is always the longest edge of every tetrahedron around it (Rivara's
//    longest-edge propagation path, LEPP): before cutting the longest edge of a chosen
//    tetrahedron, a neighbour around that edge whose own longest edge is longer is refined
//    first, recursively. The path terminates because edge lengths strictly increase along it
//    (ties broken by point ids, a total order). Cutting every tetrahedron across its longest edge
//    is what keeps the shapes from degenerating under repeated bisection (the quality argument of
//    Rivara's algorithms); plain edge splitting of arbitrary edges would produce ever flatter
//    slivers in the neighbours. The price is that refinement spreads along the path, which is
//    short in practice (a few tetrahedra), so the mesh still grows only around the chosen ones.
//  - RefinementSplit::LargestError gives up the shape argument on purpose: it cuts the edge whose
//    midpoint the field misses most, with the same single-edge bisection (so still no hanging
//    nodes) and no propagation path. Where the field bends mostly in one direction (across a wall
//    thinner than the image's blur), halving the error needs cuts in that direction only, about
//    twice the tetrahedra instead of eight times; measured on the phantom
//    (scripts/perfusion_benchmark.py): 1.07-1.53 times fewer tetrahedra than the longest edge for the
//    same L2 error on the blurred image, 1.08-1.79 on the ideal one. The tetrahedra get flatter
//    (smallest radius ratio 2.4e-4 against 1.2e-3 at threshold 0.6, blurred), so it is a choice,
//    not the default. A cut that would leave a tetrahedron not positive falls back to Rivara's.
//  - Midpoints of boundary edges are computed from the input (shell) triangle's own vertices with
//    dyadic weights (a boundary point's weights are exact in binary), so the new point is the
//    correctly rounded point of the input triangle, whatever the history of the edge, and the same
//    point whichever of the two faces on the edge is looked at.
#include "Refinement.h"

#include "Predicates.h"
#include "Quality.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_map>

namespace myomesh
{
double VertexVariance(double a, double b, double c, double d)
{
  const double mean = 0.25 * (a + b + c + d);
  return 0.25 * ((a - mean) * (a - mean) + (b - mean) * (b - mean) + (c - mean) * (c - mean) +
                  (d - mean) * (d - mean));
}

double MidpointSurplus(double fa, double fb, double fMidpoint)
{
  return std::abs(fMidpoint - 0.5 * (fa + fb));
}

namespace
{
void RemoveValue(std::vector<Id>& v, Id value)
{
  const auto it = std::find(v.begin(), v.end(), value);
  if (it != v.end())
  {
    *it = v.back();
    v.pop_back();
  }
}

// A boundary point as a combination of shell points (ascending ids, weights summing to 1).
using Weights = std::vector<std::pair<Id, double>>;

class Refiner
{
public:
  Refiner(RefinableMesh& mesh, const RefinementOptions& options, const FieldSampler& sample)
    : Mesh(mesh)
    , Options(options)
    , Sample(sample)
  {
    const std::size_t n = mesh.tets.size();
    if (mesh.tetLevels.size() != n)
    {
      mesh.tetLevels.assign(n, 0);
    }
    this->Stamps.assign(n, 0);
    for (Id t = 0; t < static_cast<Id>(n); ++t)
    {
      this->AddTetEdges(t);
    }
    for (Id f = 0; f < static_cast<Id>(mesh.boundaryFaces.size()); ++f)
    {
      this->AddFaceEdges(f);
    }
    this->BoundaryWeights.resize(mesh.points.size());
    for (const Tet& t : mesh.tets)
    {
      this->MeanVolume +=
        SignedVolume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    }
    this->MeanVolume = n > 0 && this->MeanVolume > 0.0 ? this->MeanVolume / n : 1.0;
    for (Id p = 0; p < mesh.numberOfShellPoints; ++p)
    {
      this->BoundaryWeights[p] = { { p, 1.0 } };
    }
  }

  RefinementStats Run()
  {
    RefinementStats& stats = this->Stats;
    stats.tetsBefore = static_cast<Id>(this->Mesh.tets.size());
    const double minimum2 = 4.0 * this->Options.minimumEdgeLength * this->Options.minimumEdgeLength;
    while (!stats.stoppedBySize)
    {
      std::vector<std::pair<Id, std::uint32_t>> chosen;
      for (Id t = 0; t < static_cast<Id>(this->Mesh.tets.size()); ++t)
      {
        if (this->Mesh.tetLevels[t] >= this->Options.maximumLevel)
        {
          continue;
        }
        if (!this->Inhomogeneous(t))
        {
          continue;
        }
        if (std::get<0>(this->LongestEdge(t)) < minimum2)
        {
          continue;
        }
        chosen.emplace_back(t, this->Stamps[t]);
      }
      if (chosen.empty())
      {
        break;
      }
      ++stats.passes;
      for (const auto& c : chosen)
      {
        if (this->Stamps[c.first] != c.second)
        {
          continue; // already cut by the closure of another one; looked at again next pass
        }
        if (static_cast<Id>(this->Mesh.tets.size()) >= this->Options.maximumNumberOfTets)
        {
          stats.stoppedBySize = true;
          break;
        }
        ++stats.chosenTets;
        this->RefineTet(c.first);
      }
    }
    stats.tetsAfter = static_cast<Id>(this->Mesh.tets.size());
    return stats;
  }

private:
  bool Inhomogeneous(Id t)
  {
    const Tet& tet = this->Mesh.tets[t];
    const auto& v = this->Mesh.values;
    if (this->Options.varianceThreshold < 0.0 ||
      this->Options.criterion == RefinementCriterion::VertexVariance)
    {
      return VertexVariance(v[tet[0]], v[tet[1]], v[tet[2]], v[tet[3]]) >
        this->Options.varianceThreshold;
    }
    // Weighted by sqrt(volume / mean volume): a tetrahedron's share of the squared L2 error is
    // about surplus^2 * volume, so this equidistributes the L2 error rather than its maximum
    // (measured on the phantom, scripts/perfusion_benchmark.py with and without the weight: 1.0
    // to 1.25 times fewer tetrahedra for the same L2 error on the blurred image, 1.1 to 1.35 on
    // the ideal one, more the finer the target). It also ends refinement at a discontinuity,
    // where the surplus itself never falls.
    const auto& p = this->Mesh.points;
    const double weight =
      std::sqrt(std::max(0.0, SignedVolume(p[tet[0]], p[tet[1]], p[tet[2]], p[tet[3]])) /
        this->MeanVolume);
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        if (weight * this->EdgeSurplus(tet[i], tet[j]) > this->Options.interpolationErrorThreshold)
        {
          return true;
        }
      }
    }
    return false;
  }

  // Cached per edge: a tetrahedron's edges are looked at again every pass until it is cut, and
  // an edge is shared by several tetrahedra. An edge, once cut, never comes back, so entries
  // need no invalidation.
  double EdgeSurplus(Id a, Id b)
  {
    const auto inserted = this->Surplus.emplace(MakeEdgeKey(a, b), 0.0);
    if (inserted.second)
    {
      const Vec3& p = this->Mesh.points[a];
      const Vec3& q = this->Mesh.points[b];
      const Vec3 m{ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) };
      inserted.first->second =
        MidpointSurplus(this->Mesh.values[a], this->Mesh.values[b], this->Sample(m));
    }
    return inserted.first->second;
  }

  // (squared length, smaller id, larger id): a total order on edges.
  using EdgeOrder = std::tuple<double, Id, Id>;

  // The edge (tet[i], tet[j]) in the edge order.
  EdgeOrder Edge(const Tet& tet, int i, int j) const
  {
    const Vec3& p = this->Mesh.points[tet[i]];
    const Vec3& q = this->Mesh.points[tet[j]];
    const double l2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
      (p[2] - q[2]) * (p[2] - q[2]);
    return EdgeOrder{ l2, std::min(tet[i], tet[j]), std::max(tet[i], tet[j]) };
  }

  EdgeOrder LongestEdge(Id t) const
  {
    const Tet& tet = this->Mesh.tets[t];
    EdgeOrder best{ -1.0, 0, 0 };
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        const EdgeOrder e = this->Edge(tet, i, j);
        if (e > best)
        {
          best = e;
        }
      }
    }
    return best;
  }

  // The edge of t whose midpoint the mesh misses most, of those at least twice minimumEdgeLength
  // long (t was chosen with its longest edge so, so there is one); ties by the edge order.
  EdgeOrder LargestErrorEdge(Id t)
  {
    const Tet& tet = this->Mesh.tets[t];
    const double minimum2 = 4.0 * this->Options.minimumEdgeLength * this->Options.minimumEdgeLength;
    EdgeOrder best{ -1.0, 0, 0 };
    double largest = -1.0;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        const EdgeOrder e = this->Edge(tet, i, j);
        if (std::get<0>(e) < minimum2)
        {
          continue;
        }
        const double surplus = this->EdgeSurplus(tet[i], tet[j]);
        if (surplus > largest || (surplus == largest && e > best))
        {
          largest = surplus;
          best = e;
        }
      }
    }
    return best;
  }

  // Rivara: bisect the longest edge of t once it is the longest edge of every tetrahedron around
  // it; or (RefinementSplit::LargestError) the edge it misses most, at once.
  void RefineTet(Id t)
  {
    if (this->Options.split == RefinementSplit::LargestError &&
      this->Options.criterion == RefinementCriterion::InterpolationError &&
      this->Options.varianceThreshold >= 0.0)
    {
      // A cut that would flatten a tet to nothing (exactly) falls back to the longest edge.
      const EdgeOrder e = this->LargestErrorEdge(t);
      if (std::get<0>(e) >= 0.0 && this->SplitKeepsOrientation(std::get<1>(e), std::get<2>(e)))
      {
        this->SplitEdge(std::get<1>(e), std::get<2>(e));
        return;
      }
    }
    std::vector<Id> path{ t };
    while (!path.empty())
    {
      const EdgeOrder e = this->LongestEdge(path.back());
      const Id a = std::get<1>(e), b = std::get<2>(e);
      Id blocker = -1;
      for (Id u : this->EdgeTets[MakeEdgeKey(a, b)])
      {
        if (this->LongestEdge(u) != e)
        {
          blocker = u;
          break;
        }
      }
      if (blocker >= 0 && path.size() < 10000)
      {
        path.push_back(blocker);
        continue;
      }
      if (path.size() > 1)
      {
        ++this->Stats.closureSplits;
      }
      this->SplitEdge(a, b);
      path.pop_back();
    }
  }

  // The point that bisects edge (a, b), with its label and, on the boundary (`faces`: the
  // boundary faces on the edge), its weights over the shell's points.
  void NewPoint(Id a, Id b, const std::vector<Id>& faces, Vec3& position, PointLabel& label,
    Weights& weights)
  {
    const RefinableMesh& mesh = this->Mesh;
    if (!faces.empty())
    {
      // Merge the two endpoints' weights (both on the faces' input triangles) and halve them:
      // dyadic weights stay exact. Evaluate in ascending id order, the same for every face.
      const Weights& wa = this->BoundaryWeights[a];
      const Weights& wb = this->BoundaryWeights[b];
      std::size_t i = 0, j = 0;
      while (i < wa.size() || j < wb.size())
      {
        if (j == wb.size() || (i < wa.size() && wa[i].first < wb[j].first))
        {
          weights.emplace_back(wa[i].first, 0.5 * wa[i].second);
          ++i;
        }
        else if (i == wa.size() || wb[j].first < wa[i].first)
        {
          weights.emplace_back(wb[j].first, 0.5 * wb[j].second);
          ++j;
        }
        else
        {
          weights.emplace_back(wa[i].first, 0.5 * (wa[i].second + wb[j].second));
          ++i;
          ++j;
        }
      }
      position = { 0.0, 0.0, 0.0 };
      for (const auto& w : weights)
      {
        const Vec3& p = mesh.points[w.first];
        for (int d = 0; d < 3; ++d)
        {
          position[d] += w.second * p[d];
        }
      }
      // The point's label from the walls of the faces around the edge: one wall, that wall;
      // otherwise (base ring involved) the base ring.
      const FaceLabel first = mesh.parentLabels[mesh.boundaryParents[faces[0]]];
      bool same = true;
      for (Id f : faces)
      {
        same = same && mesh.parentLabels[mesh.boundaryParents[f]] == first;
      }
      label = PointLabel::BaseRing;
      if (same && first == FaceLabel::Endocardium)
      {
        label = PointLabel::Endocardium;
      }
      else if (same && first == FaceLabel::Epicardium)
      {
        label = PointLabel::Epicardium;
      }
    }
    else
    {
      const Vec3& p = mesh.points[a];
      const Vec3& q = mesh.points[b];
      position = { 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) };
    }
  }

  // The boundary faces on an edge (none for an interior edge).
  std::vector<Id> FacesOn(EdgeKey key) const
  {
    const auto found = this->EdgeFaces.find(key);
    return found == this->EdgeFaces.end() ? std::vector<Id>() : found->second;
  }

  // Whether every tet around edge (a, b) stays positive (exact test) with the edge cut at the
  // point SplitEdge would make.
  bool SplitKeepsOrientation(Id a, Id b)
  {
    const EdgeKey key = MakeEdgeKey(a, b);
    const std::vector<Id> faces = this->FacesOn(key);
    Vec3 m;
    PointLabel label = PointLabel::Interior;
    Weights weights;
    this->NewPoint(a, b, faces, m, label, weights);
    const auto& p = this->Mesh.points;
    for (Id t : this->EdgeTets[key])
    {
      for (Id moved : { a, b })
      {
        std::array<const Vec3*, 4> v;
        const Tet& tet = this->Mesh.tets[t];
        for (int k = 0; k < 4; ++k)
        {
          v[k] = tet[k] == moved ? &m : &p[tet[k]];
        }
        if (exact::Orient3D(*v[0], *v[1], *v[2], *v[3]) <= 0)
        {
          return false;
        }
      }
    }
    return true;
  }

  void SplitEdge(Id a, Id b)
  {
    RefinableMesh& mesh = this->Mesh;
    const EdgeKey key = MakeEdgeKey(a, b);
    const std::vector<Id> star = this->EdgeTets[key];
    const std::vector<Id> faces = this->FacesOn(key);

    const Id m = static_cast<Id>(mesh.points.size());
    Vec3 position;
    PointLabel label = PointLabel::Interior;
    Weights weights;
    this->NewPoint(a, b, faces, position, label, weights);
    if (!faces.empty())
    {
      ++this->Stats.boundarySplits;
    }
    mesh.points.push_back(position);
    mesh.pointLabels.push_back(label);
    mesh.values.push_back(this->Sample(position));
    this->BoundaryWeights.push_back(std::move(weights));
    ++this->Stats.splitEdges;

    for (Id t : star)
    {
      const Tet old = mesh.tets[t];
      this->RemoveTetEdges(t);
      Tet first = old, second = old;
      for (int k = 0; k < 4; ++k)
      {
        if (old[k] == b)
        {
          first[k] = m;
        }
        if (old[k] == a)
        {
          second[k] = m;
        }
      }
      const int level = mesh.tetLevels[t] + 1;
      mesh.tets[t] = first;
      mesh.tetOrigins[t] = TetOrigin::Refined;
      mesh.tetLevels[t] = level;
      ++this->Stamps[t];
      const Id u = static_cast<Id>(mesh.tets.size());
      mesh.tets.push_back(second);
      mesh.tetOrigins.push_back(TetOrigin::Refined);
      mesh.tetLevels.push_back(level);
      this->Stamps.push_back(0);
      this->AddTetEdges(t);
      this->AddTetEdges(u);
    }
    for (Id f : faces)
    {
      const Tri old = mesh.boundaryFaces[f];
      this->RemoveFaceEdges(f);
      Tri first = old, second = old;
      for (int k = 0; k < 3; ++k)
      {
        if (old[k] == b)
        {
          first[k] = m;
        }
        if (old[k] == a)
        {
          second[k] = m;
        }
      }
      mesh.boundaryFaces[f] = first;
      const Id g = static_cast<Id>(mesh.boundaryFaces.size());
      mesh.boundaryFaces.push_back(second);
      mesh.boundaryParents.push_back(mesh.boundaryParents[f]);
      this->AddFaceEdges(f);
      this->AddFaceEdges(g);
    }
    this->EdgeTets.erase(key);
    this->EdgeFaces.erase(key);
  }

  void AddTetEdges(Id t)
  {
    const Tet& tet = this->Mesh.tets[t];
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        this->EdgeTets[MakeEdgeKey(tet[i], tet[j])].push_back(t);
      }
    }
  }
  void RemoveTetEdges(Id t)
  {
    const Tet& tet = this->Mesh.tets[t];
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        RemoveValue(this->EdgeTets[MakeEdgeKey(tet[i], tet[j])], t);
      }
    }
  }
  void AddFaceEdges(Id f)
  {
    const Tri& tri = this->Mesh.boundaryFaces[f];
    for (int i = 0; i < 3; ++i)
    {
      this->EdgeFaces[MakeEdgeKey(tri[i], tri[(i + 1) % 3])].push_back(f);
    }
  }
  void RemoveFaceEdges(Id f)
  {
    const Tri& tri = this->Mesh.boundaryFaces[f];
    for (int i = 0; i < 3; ++i)
    {
      RemoveValue(this->EdgeFaces[MakeEdgeKey(tri[i], tri[(i + 1) % 3])], f);
    }
  }

  RefinableMesh& Mesh;
  const RefinementOptions& Options;
  const FieldSampler& Sample;
  RefinementStats Stats;
  std::unordered_map<EdgeKey, std::vector<Id>> EdgeTets;
  std::unordered_map<EdgeKey, std::vector<Id>> EdgeFaces;
  std::unordered_map<EdgeKey, double> Surplus; // see EdgeSurplus
  double MeanVolume = 0.0;                      // of the tetrahedra before refinement
  std::vector<Weights> BoundaryWeights;
  std::vector<std::uint32_t> Stamps; // bumped whenever a tetrahedron slot is rewritten
};
}

RefinementStats RefineInhomogeneous(
  RefinableMesh& mesh, const RefinementOptions& options, const FieldSampler& sample)
{
  Refiner refiner(mesh, options, sample);
  return refiner.Run();
}
}

// Closing what the fronts leave: connected cavities of frontier faces (Schönhardt prisms and
// other regions no skirt node can fill). Each is tried, in order of preference:
//   1. directly, from its own vertices (best radius ratio first);
//   2. after a flip: when two adjacent cavity faces are coplanar, the tets behind them are
//      absorbed and the larger cavity re-meshed from its vertices — no new point;
//   3. with one Steiner point in the cavity's kernel (found by a small exact LP), coned to all faces;
//   4. otherwise the cavity absorbs all its neighbouring tets and the above is tried again,
//      a bounded number of times, before the run fails naming the cavity.
#include "FrontMesher.h"

#include "Predicates.h"
#include "Quality.h"

#include <CGAL/Gmpzf.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace myomesh
{
class CavityCloser
{
public:
  explicit CavityCloser(FrontMesher& mesher)
    : M(mesher)
  {
  }

  bool CloseAll(std::string& error);

private:
  enum class Outcome
  {
    Direct,
    Flip,
    Steiner,
    Failed
  };
  Outcome Close(std::vector<Id> region, std::string& error);

  std::vector<Id> Component(Id seed) const;
  std::vector<Id> Vertices(const std::vector<Id>& faces) const;
  // Fills from the cavity's own vertices while possible; the region list follows the frontier.
  void FillFromVertices(std::vector<Id>& region, TetOrigin origin);
  // Both return the vertices of the absorbed tets (empty when there were none).
  std::vector<Id> AbsorbCoplanarNeighbours(const std::vector<Id>& region);
  bool ConeFromKernel(const std::vector<Id>& faces);
  bool KernelPoint(const std::vector<Id>& faces, Vec3& point) const;
  // A new point in front of one face (the face's ideal apex, pulled closer while it collides).
  bool CarveWithPoint(const std::vector<Id>& faces);
  Id AddSteinerPoint(const Vec3& p);
  void DropLastPoint();
  std::vector<Id> AbsorbAllNeighbours(const std::vector<Id>& region);
  std::vector<Id> Absorb(const std::set<Id>& owners);
  // The grown cavity: the component of a surviving region face or of a face around the absorbed tets.
  std::vector<Id> Regrown(const std::vector<Id>& region, const std::vector<Id>& absorbed) const;
  std::vector<Id> Alive(const std::vector<Id>& region) const;
  std::string Describe(const std::vector<Id>& region) const;

  FrontMesher& M;
};

std::vector<Id> CavityCloser::Component(Id seed) const
{
  // Faces connected through shared edges.
  std::vector<Id> out{ seed };
  std::set<Id> seen{ seed };
  for (std::size_t k = 0; k < out.size(); ++k)
  {
    const Tri& f = M.Front->Face(out[k]).tri;
    for (int e = 0; e < 3; ++e)
    {
      const Id u = f[e], v = f[(e + 1) % 3];
      for (Id other : M.Front->Incident(u))
      {
        const Tri& g = M.Front->Face(other).tri;
        if ((g[0] == v || g[1] == v || g[2] == v) && seen.insert(other).second)
        {
          out.push_back(other);
        }
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Id> CavityCloser::Vertices(const std::vector<Id>& faces) const
{
  std::vector<Id> out;
  for (Id s : faces)
  {
    for (Id v : M.Front->Face(s).tri)
    {
      out.push_back(v);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<Id> CavityCloser::Alive(const std::vector<Id>& region) const
{
  std::vector<Id> out;
  for (Id s : region)
  {
    if (M.Front->Face(s).alive)
    {
      out.push_back(s);
    }
  }
  return out;
}

void CavityCloser::FillFromVertices(std::vector<Id>& region, TetOrigin origin)
{
  // Inside a cavity any vertex may do; closing tets (ears) go first so the cavity shrinks
  // instead of being split into slivers.
  CandidateRules rules;
  rules.surfaceRule = false;
  rules.clippingPlanes = false;
  rules.closingBonus = 0.3;
  for (;;)
  {
    region = this->Alive(region);
    if (region.empty() || M.Aborted())
    {
      return;
    }
    const std::vector<Id> candidates = this->Vertices(region);
    Id bestSlot = -1, bestD = -1;
    double bestValue = 0.0;
    for (Id slot : region)
    {
      double value = 0.0;
      const Id d =
        M.BestCandidate(slot, candidates, rules, Objective::InverseRadiusRatio, &value);
      if (d >= 0 && (bestSlot < 0 || value < bestValue))
      {
        bestSlot = slot;
        bestD = d;
        bestValue = value;
      }
    }
    if (bestSlot < 0)
    {
      return;
    }
    M.BuildTet(bestSlot, bestD, origin);
    region.insert(region.end(), M.NewSlots.begin(), M.NewSlots.end());
  }
}

std::vector<Id> CavityCloser::AbsorbCoplanarNeighbours(const std::vector<Id>& region)
{
  // Two cavity faces sharing an edge in one plane: the diagonal between them is what blocks the
  // prism. Re-meshing it together with the tets behind them amounts to flipping that diagonal.
  std::set<Id> owners;
  for (Id s : region)
  {
    const FrontFace& f = M.Front->Face(s);
    for (Id t : region)
    {
      if (t <= s)
      {
        continue;
      }
      const FrontFace& g = M.Front->Face(t);
      int shared = 0;
      Id other = -1;
      for (Id v : g.tri)
      {
        if (v == f.tri[0] || v == f.tri[1] || v == f.tri[2])
        {
          ++shared;
        }
        else
        {
          other = v;
        }
      }
      if (shared != 2 ||
        exact::Orient3D(M.Points[f.tri[0]], M.Points[f.tri[1]], M.Points[f.tri[2]],
          M.Points[other]) != 0)
      {
        continue;
      }
      if (f.owner >= 0)
      {
        owners.insert(f.owner);
      }
      if (g.owner >= 0)
      {
        owners.insert(g.owner);
      }
    }
  }
  return this->Absorb(owners);
}

std::vector<Id> CavityCloser::Absorb(const std::set<Id>& owners)
{
  std::vector<Id> verts;
  for (Id t : owners)
  {
    const Tet& tet = M.Tets.Vertices(t);
    verts.insert(verts.end(), tet.begin(), tet.end());
    M.RemoveTet(t);
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  return verts;
}

std::vector<Id> CavityCloser::Regrown(
  const std::vector<Id>& region, const std::vector<Id>& absorbed) const
{
  const std::vector<Id> alive = this->Alive(region);
  if (!alive.empty())
  {
    return this->Component(alive[0]);
  }
  for (Id v : absorbed)
  {
    const auto& incident = M.Front->Incident(v);
    if (!incident.empty())
    {
      return this->Component(*std::min_element(incident.begin(), incident.end()));
    }
  }
  return {};
}

bool CavityCloser::KernelPoint(const std::vector<Id>& faces, Vec3& point) const
{
  // Chebyshev centre of the kernel: maximise t with n_i . x - t >= n_i . p_i, |n_i| = 1, in a
  // frame centred and scaled on the cavity so the LP is well posed at any offset or scale.
  const std::vector<Id> verts = this->Vertices(faces);
  Vec3 centre{ 0, 0, 0 };
  for (Id v : verts)
  {
    for (int k = 0; k < 3; ++k)
    {
      centre[k] += M.Points[v][k] / static_cast<double>(verts.size());
    }
  }
  double scale = 0.0;
  for (Id v : verts)
  {
    for (int k = 0; k < 3; ++k)
    {
      scale = std::max(scale, std::abs(M.Points[v][k] - centre[k]));
    }
  }
  if (!(scale > 0.0))
  {
    return false;
  }
  auto local = [&](Id v) {
    Vec3 q;
    for (int k = 0; k < 3; ++k)
    {
      q[k] = (M.Points[v][k] - centre[k]) / scale;
    }
    return q;
  };
  using Program = CGAL::Quadratic_program<double>;
  Program lp(CGAL::LARGER, false, 0, false, 0);
  int row = 0;
  for (Id s : faces)
  {
    const Tri& f = M.Front->Face(s).tri;
    const Vec3 a = local(f[0]), b = local(f[1]), c = local(f[2]);
    const Vec3 u{ b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const Vec3 w{ c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    Vec3 n{ u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0.0))
    {
      return false;
    }
    for (int k = 0; k < 3; ++k)
    {
      n[k] /= len;
      lp.set_a(k, row, n[k]);
    }
    lp.set_a(3, row, -1.0);
    lp.set_b(row, n[0] * a[0] + n[1] * a[1] + n[2] * a[2]);
    ++row;
  }
  lp.set_l(3, true, 0.0);
  lp.set_u(3, true, 1.0);
  lp.set_c(3, -1.0);
  const auto solution = CGAL::solve_linear_program(lp, CGAL::Gmpzf());
  if (!solution.is_optimal())
  {
    return false;
  }
  double x[4];
  int k = 0;
  for (auto it = solution.variable_values_begin(); it != solution.variable_values_end() && k < 4;
       ++it, ++k)
  {
    x[k] = CGAL::to_double(*it);
  }
  if (k < 4 || !(x[3] > 0.0))
  {
    return false;
  }
  for (int d = 0; d < 3; ++d)
  {
    point[d] = centre[d] + scale * x[d];
  }
  // The LP ran in floating point: only the exact test decides.
  for (Id s : faces)
  {
    const Tri& f = M.Front->Face(s).tri;
    if (exact::Orient3D(M.Points[f[0]], M.Points[f[1]], M.Points[f[2]], point) <= 0)
    {
      return false;
    }
  }
  return true;
}

Id CavityCloser::AddSteinerPoint(const Vec3& p)
{
  M.Points.push_back(p);
  M.PointSurface.push_back(0);
  M.Labels.push_back(PointLabel::Interior);
  M.Skirt.emplace_back();
  return static_cast<Id>(M.Points.size()) - 1;
}

void CavityCloser::DropLastPoint()
{
  M.Points.pop_back();
  M.PointSurface.pop_back();
  M.Labels.pop_back();
  M.Skirt.pop_back();
}

bool CavityCloser::CarveWithPoint(const std::vector<Id>& faces)
{
  // Largest faces first: they leave the most room for a well-shaped tet.
  std::vector<std::pair<double, Id>> order;
  for (Id slot : faces)
  {
    const Tri& f = M.Front->Face(slot).tri;
    const Vec3 &a = M.Points[f[0]], &b = M.Points[f[1]], &c = M.Points[f[2]];
    const Vec3 u{ b[0] - a[0], b[1] - a[1], b[2] - a[2] }, w{ c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const Vec3 n{ u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    order.emplace_back(-std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), slot);
  }
  std::sort(order.begin(), order.end());
  for (const auto& entry : order)
  {
    const Id slot = entry.second;
    const Tri f = M.Front->Face(slot).tri;
    const Vec3 &a = M.Points[f[0]], &b = M.Points[f[1]], &c = M.Points[f[2]];
    const Vec3 u{ b[0] - a[0], b[1] - a[1], b[2] - a[2] }, w{ c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    Vec3 n{ u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 0.0))
    {
      continue;
    }
    auto dist = [](const Vec3& p, const Vec3& q) {
      return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
        (p[2] - q[2]) * (p[2] - q[2]));
    };
    const double edge = (dist(a, b) + dist(b, c) + dist(c, a)) / 3.0;
    const Vec3 centre{ (a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0,
      (a[2] + b[2] + c[2]) / 3.0 };
    // sqrt(2/3) * edge is the height of the regular tetrahedron on an equilateral face.
    for (double factor : { 0.8165, 0.55, 0.35, 0.2, 0.1 })
    {
      Vec3 p;
      for (int k = 0; k < 3; ++k)
      {
        p[k] = centre[k] + factor * edge * n[k] / len;
      }
      if (exact::Orient3D(a, b, c, p) <= 0)
      {
        continue;
      }
      const Id s = this->AddSteinerPoint(p);
      if (!M.Intersects(Tet{ f[0], f[1], f[2], s }, { true, true, true, false }))
      {
        M.BuildTet(slot, s, TetOrigin::Steiner);
        return true;
      }
      this->DropLastPoint();
    }
  }
  return false;
}

bool CavityCloser::ConeFromKernel(const std::vector<Id>& faces)
{
  Vec3 point;
  if (!this->KernelPoint(faces, point))
  {
    return false;
  }
  const Id s = this->AddSteinerPoint(point);
  // The point sees every face, so the cone fills the cavity; the frontier test still guards
  // against anything else of the frontier reaching into it.
  for (Id slot : faces)
  {
    const Tri& f = M.Front->Face(slot).tri;
    std::array<bool, 4> newFace{ true, true, true, false };
    if (M.Intersects(Tet{ f[0], f[1], f[2], s }, newFace))
    {
      this->DropLastPoint();
      return false;
    }
  }
  for (Id slot : faces)
  {
    if (M.Front->Face(slot).alive)
    {
      M.BuildTet(slot, s, TetOrigin::Steiner);
    }
  }
  return true;
}

std::vector<Id> CavityCloser::AbsorbAllNeighbours(const std::vector<Id>& region)
{
  std::set<Id> owners;
  for (Id s : region)
  {
    if (M.Front->Face(s).owner >= 0)
    {
      owners.insert(M.Front->Face(s).owner);
    }
  }
  return this->Absorb(owners);
}

std::string CavityCloser::Describe(const std::vector<Id>& region) const
{
  std::ostringstream os;
  os.precision(17);
  const std::vector<Id> verts = this->Vertices(region);
  os << "a cavity of " << region.size() << " faces and " << verts.size() << " points could not be closed (points";
  for (std::size_t i = 0; i < verts.size() && i < 8; ++i)
  {
    const Vec3& p = M.Points[verts[i]];
    os << " " << verts[i] << " (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  }
  if (verts.size() > 8)
  {
    os << " ...";
  }
  os << ")";
  return os.str();
}

bool CavityCloser::CloseAll(std::string& error)
{
  Id seed = 0;
  while (M.Front->Count() > 0)
  {
    while (!M.Front->Face(seed).alive)
    {
      ++seed;
    }
    ++M.Stats.cavities;
    const Outcome outcome = this->Close(this->Component(seed), error);
    switch (outcome)
    {
      case Outcome::Direct:
        ++M.Stats.cavitiesClosedDirectly;
        break;
      case Outcome::Flip:
        ++M.Stats.cavitiesClosedByFlip;
        break;
      case Outcome::Steiner:
        ++M.Stats.cavitiesClosedBySteiner;
        break;
      case Outcome::Failed:
        return false;
    }
    seed = 0;
  }
  return true;
}

CavityCloser::Outcome CavityCloser::Close(std::vector<Id> region, std::string& error)
{
  bool steiner = false;
  bool flipped = false;
  int growth = 0;
  Id carvings = 0;
  const Id carvingLimit = 16 + static_cast<Id>(region.size()) / 2;
  for (;;)
  {
    if (M.Aborted())
    {
      error = "aborted";
      return Outcome::Failed;
    }
    this->FillFromVertices(region, flipped || growth > 0 ? TetOrigin::Flip : TetOrigin::Cavity);
    if (region.empty())
    {
      break;
    }
    if (!flipped && growth == 0)
    {
      const std::vector<Id> absorbed = this->AbsorbCoplanarNeighbours(region);
      if (!absorbed.empty())
      {
        flipped = true;
        region = this->Regrown(region, absorbed);
        continue;
      }
    }
    // What is left may be several pieces; a star-shaped one takes a single point in its kernel.
    bool coned = false;
    for (std::vector<Id> rest = region; !(rest = this->Alive(rest)).empty();)
    {
      const std::vector<Id> piece = this->Component(rest[0]);
      if (!this->ConeFromKernel(piece))
      {
        break;
      }
      coned = true;
      steiner = true;
    }
    region = this->Alive(region);
    if (region.empty())
    {
      break;
    }
    if (coned)
    {
      continue;
    }
    // Growing first: cracks where two parts of the front met become ordinary cavities once the
    // tets on both sides are taken out.
    if (growth < M.Options.maximumCavityGrowth)
    {
      ++growth;
      ++M.Stats.cavityGrowths;
      const std::vector<Id> absorbed = this->AbsorbAllNeighbours(region);
      region = this->Regrown(region, absorbed);
      continue;
    }
    // Last resort: a new point in front of a face, then filling again from the vertices.
    if (carvings < carvingLimit && this->CarveWithPoint(this->Component(region[0])))
    {
      ++carvings;
      steiner = true;
      region = this->Regrown(region, { static_cast<Id>(M.Points.size()) - 1 });
      continue;
    }
    error = this->Describe(region);
    return Outcome::Failed;
  }
  if (steiner)
  {
    return Outcome::Steiner;
  }
  return flipped || growth > 0 ? Outcome::Flip : Outcome::Direct;
}

bool FrontMesher::CloseCavities(std::string& error)
{
  CavityCloser closer(*this);
  return closer.CloseAll(error);
}
}

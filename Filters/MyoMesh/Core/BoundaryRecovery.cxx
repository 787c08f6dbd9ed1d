// Recovering the shell in the Delaunay tetrahedralization of its points by edge removals, and
// with interior points where those do not suffice (the surfaces never get a point).
//
// A surface triangulation is rarely Delaunay. Where two input triangles (a,c,b) and (c,a,d) form
// a quad whose other diagonal b-d has the emptier circumsphere, the Delaunay tetrahedralization
// holds b-d instead of a-c, and both triangles are missing. On the shared cases every missing
// face is of that kind (land-l: 16170 of 19000 faces, all beside a missing edge whose quad's
// other diagonal is present), so a local step recovers them. The tets around b-d form a ring
// through a and c:
//   1. the whole ring is replaced by a triangulation of its polygon that has the diagonal a-c,
//      joined to b and to d (the quality pass's edge removal with one diagonal imposed);
//   2. else only the ring's part on one side of a-c, closed by the quad's sliver (b, d, a, c),
//      which keeps b-d: the part is re-triangulated from b and d; where that does not fit and the
//      part lies inside the shell (the sliver outside), it is filled from its own vertices by a
//      small exact search, alone and then with one or two layers of the tets next to it (never
//      across a shell face): a twisted part often needs its neighbours to be tetrahedralizable;
//      where the part lies outside the shell (the sliver inside), it may stay empty, since the
//      cells there are discarded anyway;
//   3. where no part of the ring can be filled from its own vertices, interior points: the
//      centre of the part's kernel coned to its faces, else the search with one point (then
//      two) among the part's vertices; the kernels of the part as it is and grown once are
//      tried before the search of the part grown twice, which costs the most;
//   4. where b-d's ring does not hold a and c (or none of the above fits), every tet that meets
//      the two shell faces goes: the part inside the shell is filled as in 2 and 3 (growing by
//      up to two layers), the part outside stays empty;
//   5. where the steps above leave a connected patch of shell faces missing (on segmentation
//      surfaces, strips of three or four nearly coplanar triangles whose edges all cross the
//      cells' edges, so that no ring holds a quad and the planar flips, which need exact
//      coplanarity, do not apply), every tet that meets the patch goes, as in 4 for the whole
//      patch at once; then the steps above run again around what it changed.
// Measured on the shared cases: land-l needs 5 points for its 8085 missing edges, land-xl 100
// for its 47100 (with the search taking up to 40 faces it missed 1: the part there has 42 once
// grown past two near-degenerate faces of three consecutive ring points); ico-l none.
// Nothing else on the way is destroyed but edges inside a filled part, which a later pass sees
// missing again; passes repeat while they recover something, a bounded number of times. What is
// not recovered is left to the caller: the Delaunay start then keeps the cells its rules allow
// and the front meshes the rest.
//
// Eight corners of a box around the points are added to the Delaunay input, so every edge
// between shell points is interior (closed ring) and no cell of interest is infinite; so are up
// to seven points outside the shell near its middle (OutsidePoints), which spare CGAL the tie
// of a cospherical blood pool (the shared ico-xl in a driver of CGAL alone: 705 148 cells in
// 0.97 s; with one point at the centre 492 782 in 0.60 s, with ten 409 958 in 0.49 s). No
// result keeps any of them.
#include "BoundaryRecovery.h"

#include "DelaunayTypes.h"

#include "Frontier.h"
#include "Kernel.h"
#include "MeshValidation.h"
#include "OutsidePoints.h"
#include "Predicates.h"
#include "Quality.h"
#include "ShellRows.h"
#include "VectorMath.h"
#include "TetComplex.h"
#include "TetReplacement.h"


#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <set>
#include <unordered_set>

namespace myomesh
{
namespace
{
using Kernel = delaunay::Kernel;
using Delaunay = delaunay::Triangulation;

// Labels the triangles by connected part, joined across shared edges that are not in `cuts`;
// parts numbered in the order of their first triangle. Returns how many there are.
int ConnectedParts(const std::vector<Tri>& triangles, const std::set<EdgeKey>& cuts, std::vector<int>& part)
{
  std::map<EdgeKey, std::vector<std::size_t>> byEdge;
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      byEdge[MakeEdgeKey(triangles[f][k], triangles[f][(k + 1) % 3])].push_back(f);
    }
  }
  part.assign(triangles.size(), -1);
  int count = 0;
  for (std::size_t seed = 0; seed < triangles.size(); ++seed)
  {
    if (part[seed] >= 0)
    {
      continue;
    }
    std::vector<std::size_t> stack{ seed };
    part[seed] = count;
    while (!stack.empty())
    {
      const std::size_t f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const EdgeKey e = MakeEdgeKey(triangles[f][k], triangles[f][(k + 1) % 3]);
        if (cuts.count(e))
        {
          continue;
        }
        for (std::size_t g : byEdge[e])
        {
          if (part[g] < 0)
          {
            part[g] = count;
            stack.push_back(g);
          }
        }
      }
    }
    ++count;
  }
  return count;
}

// Tets with face adjacency, the tets of each vertex, and the edits recovery needs.
class RecoveryMesh
{
public:
  // Holds a reference: `points` may still grow (the box corners) until Build.
  explicit RecoveryMesh(const std::vector<Vec3>& points)
    : P(points)
  {
  }

  // `axes`: CGAL gets the coordinates in another order and with other signs (see
  // RecoveredTriangulation); the cells are oriented by the exact test on the points themselves
  // below, so a mirror image is as good as a rotation.
  bool Build(int axes)
  {
    std::vector<std::pair<Kernel::Point_3, Id>> input;
    input.reserve(this->P.size());
    static const int order[6][3] = { { 0, 1, 2 }, { 1, 2, 0 }, { 2, 0, 1 }, { 0, 2, 1 },
      { 2, 1, 0 }, { 1, 0, 2 } };
    const int t = ((axes % 48) + 48) % 48;
    const int* o = order[t % 6];
    const double sx = (t / 6) & 1 ? -1.0 : 1.0, sy = (t / 6) & 2 ? -1.0 : 1.0,
                 sz = (t / 6) & 4 ? -1.0 : 1.0;
    for (Id i = 0; i < static_cast<Id>(this->P.size()); ++i)
    {
      const Vec3& p = this->P[i];
      input.emplace_back(Kernel::Point_3(sx * p[o[0]], sy * p[o[1]], sz * p[o[2]]), i);
    }
    // Spatial sorting inside insert() makes the result depend only on the point set and on
    // `axes`, not on the points' order. The triangulation lives only until its cells are copied:
    // with the vertices' lists of tets built after it is gone, the Delaunay start's peak memory
    // is lower by those lists (a sixth of the peak heap on the shared ico-l).
    {
      Delaunay dt(input.begin(), input.end());
      std::vector<std::pair<Kernel::Point_3, Id>>().swap(input);
      if (dt.dimension() < 3 || dt.number_of_vertices() != this->P.size())
      {
        return false; // duplicate or coplanar points: not this method's case
      }
      for (auto c = dt.all_cells_begin(); c != dt.all_cells_end(); ++c)
      {
        c->info() = -1;
      }
      // Sized once: growing these cell by cell, and each vertex's list of tets tet by tet, was
      // about a twelfth of the shared ico-xl's run; with room for the tets the recovery adds.
      const std::size_t cells = dt.number_of_finite_cells();
      this->T.reserve(cells + cells / 4);
      for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
      {
        c->info() = static_cast<Id>(this->T.size());
        this->T.push_back(
          { c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info() });
      }
      this->N.reserve(this->T.capacity());
      this->N.assign(this->T.size(), { -1, -1, -1, -1 });
      for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c)
      {
        const Id t = c->info();
        for (int i = 0; i < 4; ++i)
        {
          this->N[t][i] = c->neighbor(i)->info(); // CGAL: neighbour i is opposite vertex i, too
        }
      }
    }
    this->Alive.reserve(this->T.capacity());
    this->Alive.assign(this->T.size(), 1);
    std::vector<std::uint32_t> degree(this->P.size(), 0);
    for (const Tet& t : this->T)
    {
      for (Id v : t)
      {
        ++degree[v];
      }
    }
    for (std::size_t v = 0; v < this->P.size(); ++v)
    {
      this->Incident[v].reserve(degree[v] + degree[v] / 2);
    }
    for (Id t = 0; t < static_cast<Id>(this->T.size()); ++t)
    {
      if (exact::Orient3D(P[T[t][0]], P[T[t][1]], P[T[t][2]], P[T[t][3]]) < 0)
      {
        std::swap(this->T[t][0], this->T[t][1]);
        std::swap(this->N[t][0], this->N[t][1]);
      }
      for (Id v : this->T[t])
      {
        this->Incident[v].push_back(t);
      }
    }
    return true;
  }

  static bool Has(const Tet& t, Id v) { return t[0] == v || t[1] == v || t[2] == v || t[3] == v; }

  // A live tet with vertices u and v (and w, when w >= 0), or -1. The tets of each vertex are
  // listed, not walked: where a recovery leaves a hole outside the shell, a vertex's star can
  // fall apart into pieces no walk connects. Dead entries are dropped as they are met.
  Id Find(Id u, Id v, Id w = -1)
  {
    std::vector<Id>& list = this->Incident[u];
    Id found = -1;
    std::size_t kept = 0;
    for (std::size_t k = 0; k < list.size(); ++k)
    {
      const Id t = list[k];
      if (!this->Alive[t])
      {
        continue;
      }
      list[kept++] = t;
      if (found < 0 && Has(this->T[t], v) && (w < 0 || Has(this->T[t], w)))
      {
        found = t;
      }
    }
    list.resize(kept);
    return found;
  }

  // The tets around edge b-d (from t, which has it) and the ring of their other vertices, ordered
  // so that every (b, d, ring[i], ring[i+1]) is tets[i] and positive. Closed, the ring has as many
  // vertices as tets (tets.back() joins its last vertex to the first); open (ending on both sides
  // at a hole a recovery left), one more. Nothing when it is longer than a ring can usefully be.
  enum class RingShape
  {
    None,
    Closed,
    Open
  };
  RingShape Ring(Id t, Id b, Id d, std::vector<Id>& tets, std::vector<Id>& ring) const
  {
    tets.clear();
    ring.clear();
    Id x = -1, y = -1;
    for (Id v : this->T[t])
    {
      if (v != b && v != d)
      {
        (x < 0 ? x : y) = v;
      }
    }
    if (exact::Orient3D(P[b], P[d], P[x], P[y]) < 0)
    {
      std::swap(x, y);
    }
    // The vertex of tet u (with b and d) that is neither b, d nor w.
    auto other = [&](Id u, Id w) {
      Id z = -1;
      for (Id v : this->T[u])
      {
        if (v != b && v != d && v != w)
        {
          z = v;
        }
      }
      return z;
    };
    auto across = [&](Id u, Id opposite) {
      const Tet& ut = this->T[u];
      return this->N[u][std::find(ut.begin(), ut.end(), opposite) - ut.begin()];
    };
    const Id x0 = x, y0 = y;
    ring.push_back(x);
    for (Id current = t;;)
    {
      tets.push_back(current);
      ring.push_back(y);
      const Id next = across(current, x); // across the face (b, d, y)
      if (tets.size() > MaximumRing)
      {
        return RingShape::None;
      }
      if (next == t)
      {
        ring.pop_back(); // y is ring[0] again
        return ring.size() == tets.size() ? RingShape::Closed : RingShape::None;
      }
      if (next < 0)
      {
        break;
      }
      const Id z = other(next, y);
      x = y;
      y = z;
      current = next;
    }
    // Open: the rest lies behind t, up to the hole on that side.
    std::vector<Id> backTets, backRing;
    x = x0;
    y = y0;
    for (Id current = t;;)
    {
      const Id previous = across(current, y); // across the face (b, d, x)
      if (previous < 0)
      {
        break;
      }
      if (tets.size() + backTets.size() > MaximumRing)
      {
        return RingShape::None;
      }
      const Id w = other(previous, x);
      backTets.push_back(previous);
      backRing.push_back(w);
      y = x;
      x = w;
      current = previous;
    }
    tets.insert(tets.begin(), backTets.rbegin(), backTets.rend());
    ring.insert(ring.begin(), backRing.rbegin(), backRing.rend());
    return RingShape::Open;
  }

  static constexpr std::size_t MaximumRing = 64;

  // The removed tets' outer faces are exactly the added tets' faces that no two added tets
  // share, except where a recovery leaves a hole (only ever outside the shell, see Recover).
  void Replace(const std::vector<Id>& removed, const std::vector<Tet>& added)
  {
    const std::vector<OuterFace> outer = OuterFaces(this->T, this->N, removed);
    for (Id r : removed)
    {
      this->Alive[r] = 0;
    }
    const Id first = static_cast<Id>(this->T.size());
    for (const Tet& tet : added)
    {
      this->T.push_back(tet);
      this->N.push_back({ -1, -1, -1, -1 });
      this->Alive.push_back(1);
      for (Id v : tet)
      {
        this->Incident[v].push_back(static_cast<Id>(this->T.size()) - 1);
      }
    }
    LinkNewTets(this->T, this->N, outer, first);
    // A new tet can border a hole an earlier recovery left, across which a kept tet has the same
    // face: they are neighbours too.
    for (Id t = first; t < static_cast<Id>(this->T.size()); ++t)
    {
      for (int i = 0; i < 4; ++i)
      {
        if (this->N[t][i] >= 0)
        {
          continue;
        }
        const Tri f = OutwardFace(this->T[t], i);
        for (Id u : this->Incident[f[0]])
        {
          if (u != t && this->Alive[u] && Has(this->T[u], f[1]) && Has(this->T[u], f[2]))
          {
            const int j = FaceIndexOf(this->T[u], FaceKey(f));
            if (this->N[u][j] < 0)
            {
              this->N[u][j] = t;
              this->N[t][i] = u;
            }
            break;
          }
        }
      }
    }
  }

  const std::vector<Vec3>& P;
  std::vector<Tet> T;
  std::vector<TetNeighbours> N; // across the face opposite vertex i; -1 beyond the hull or a hole
  std::vector<char> Alive;
  std::vector<std::vector<Id>> Incident; // the tets of each vertex (dead ones dropped lazily)
};

// The best triangulation (largest smallest radius ratio) of the ring polygon between positions
// `from` and `to` (cyclic, in ring order) closed by the chord to-from, each triangle (x,y,z) in
// ring order making the tets (x,y,z,d) and (y,x,z,b), which must be positive. Appends its tets
// and returns its worst radius ratio, or -1 when none is valid.
class RingTriangulation
{
public:
  RingTriangulation(const std::vector<Vec3>& points, const std::vector<Id>& ring, Id b, Id d)
    : P(points)
    , R(ring)
    , B(b)
    , D(d)
  {
  }

  double Best(std::size_t from, std::size_t to, std::vector<Tet>& out)
  {
    const std::size_t n = this->R.size();
    std::vector<Id> chain;
    for (std::size_t k = from;; k = (k + 1) % n)
    {
      chain.push_back(this->R[k]);
      if (k == to)
      {
        break;
      }
    }
    const std::size_t m = chain.size();
    if (m < 3)
    {
      return -1.0;
    }
    // Q[i][j]: best worst ratio of the sub-polygon chain[i..j]; K: its apex.
    std::vector<std::vector<double>> Q(m, std::vector<double>(m, 2.0));
    std::vector<std::vector<std::size_t>> K(m, std::vector<std::size_t>(m, 0));
    for (std::size_t len = 2; len < m; ++len)
    {
      for (std::size_t i = 0; i + len < m; ++i)
      {
        const std::size_t j = i + len;
        Q[i][j] = -1.0;
        for (std::size_t k = i + 1; k < j; ++k)
        {
          const double q =
            std::min({ this->Triangle(chain[i], chain[k], chain[j]), Q[i][k], Q[k][j] });
          if (q > Q[i][j])
          {
            Q[i][j] = q;
            K[i][j] = k;
          }
        }
      }
    }
    if (Q[0][m - 1] <= 0.0)
    {
      return -1.0;
    }
    std::vector<std::pair<std::size_t, std::size_t>> stack{ { 0, m - 1 } };
    while (!stack.empty())
    {
      const auto [i, j] = stack.back();
      stack.pop_back();
      if (j - i < 2)
      {
        continue;
      }
      const std::size_t k = K[i][j];
      const Id x = chain[i], y = chain[k], z = chain[j];
      out.push_back({ x, y, z, this->D });
      out.push_back({ y, x, z, this->B });
      stack.push_back({ i, k });
      stack.push_back({ k, j });
    }
    return Q[0][m - 1];
  }

  // The whole ring with the triangle (R[i], R[j], R[k]) among its triangles (i, j, k in ring
  // order): that triangle and the best triangulation of each chain between two of its corners.
  // Its worst radius ratio, or -1 (and nothing added) when some tet is not positive.
  double BestWith(std::size_t i, std::size_t j, std::size_t k, std::vector<Tet>& out)
  {
    double worst = this->Triangle(this->R[i], this->R[j], this->R[k]);
    if (worst <= 0.0)
    {
      return -1.0;
    }
    std::vector<Tet> added{ { this->R[i], this->R[j], this->R[k], this->D },
      { this->R[j], this->R[i], this->R[k], this->B } };
    const std::size_t n = this->R.size();
    for (const auto& [from, to] : { std::make_pair(i, j), std::make_pair(j, k), std::make_pair(k, i) })
    {
      if ((to + n - from) % n < 2)
      {
        continue; // the two corners are neighbours on the ring: nothing between them
      }
      const double q = this->Best(from, to, added);
      if (q <= 0.0)
      {
        return -1.0;
      }
      worst = std::min(worst, q);
    }
    out.insert(out.end(), added.begin(), added.end());
    return worst;
  }

private:
  double Triangle(Id x, Id y, Id z) const
  {
    if (exact::Orient3D(P[x], P[y], P[z], P[D]) <= 0 || exact::Orient3D(P[y], P[x], P[z], P[B]) <= 0)
    {
      return -1.0;
    }
    return std::min(RadiusRatio(P[x], P[y], P[z], P[D]), RadiusRatio(P[y], P[x], P[z], P[B]));
  }

  const std::vector<Vec3>& P;
  const std::vector<Id>& R;
  Id B, D;
};

// A polyhedron (`faces` facing in, a closed oriented surface: every edge in two faces, once each
// way) that is star-shaped from one of its own vertices v, every face without v strictly facing
// v, is filled by the cone from v: positive tets whose count at any point is the surface's
// winding number there (1 inside, 0 outside), so they cover it once, and meet face to face,
// since a face's neighbour across an edge faces v too or has v. Of such vertices, the one whose
// cone's worst radius ratio is highest (the lower id on a tie), if that is at least `flattest`.
// One orientation per face and vertex: much cheaper than the search, which it spares where it
// succeeds. False when no vertex will do.
bool FillAsStar(const std::vector<Vec3>& points, const std::vector<Tri>& faces, double flattest,
  std::vector<Tet>& out)
{
  // Closed and oriented: every directed edge once, and its reverse once. (Only counting each
  // edge twice lets a part with a face turned the wrong way through, and its cone overlaps:
  // found by a review's fuzzing, with the sliver taken on the wrong side.)
  std::vector<std::pair<Id, Id>> edges;
  std::vector<Id> vertices;
  for (const Tri& f : faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.emplace_back(f[k], f[(k + 1) % 3]);
      vertices.push_back(f[k]);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t k = 0; k < edges.size(); ++k)
  {
    const std::pair<Id, Id> reverse{ edges[k].second, edges[k].first };
    if ((k + 1 < edges.size() && edges[k + 1] == edges[k]) ||
      !std::binary_search(edges.begin(), edges.end(), reverse))
    {
      return false;
    }
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  Id best = -1;
  double bestWorst = 0.0;
  for (Id v : vertices)
  {
    const double worst = ConeQuality(points, faces, points[v], v);
    if (worst > bestWorst)
    {
      best = v;
      bestWorst = worst;
    }
  }
  if (best < 0 || bestWorst < flattest)
  {
    return false;
  }
  out.clear();
  for (const Tri& f : faces)
  {
    if (f[0] != best && f[1] != best && f[2] != best)
    {
      out.push_back(Tet{ f[0], f[1], f[2], best });
    }
  }
  return true;
}

// Any tetrahedralization of a small polyhedron (a few dozen faces) from its own vertices, by
// depth-first search: the face with the fewest valid apexes first, each valid apex in turn, a
// bounded number of steps. A tet is valid when it is positive on its face, crosses no face left
// and holds no vertex; the faces face into the unfilled part.
class PolyhedronFiller
{
public:
  // The shared land-xl needs 42 (a part grown past near-degenerate faces); 40 left it refused.
  static constexpr std::size_t MaximumFaces = 64;

  // `extra` are more vertices to use, points inside the polyhedron. The search runs on local
  // ids, the vertices' ranks in id order (the same order, so the same choices), which index a
  // small copy of their points.
  PolyhedronFiller(
    const std::vector<Vec3>& points, std::vector<Tri> faces, const std::vector<Id>& extra = {})
    : Faces(std::move(faces))
    , Global(extra)
  {
    for (const Tri& f : this->Faces)
    {
      for (Id v : f)
      {
        if (std::find(this->Global.begin(), this->Global.end(), v) == this->Global.end())
        {
          this->Global.push_back(v);
        }
      }
    }
    std::sort(this->Global.begin(), this->Global.end());
    this->Global.erase(std::unique(this->Global.begin(), this->Global.end()), this->Global.end());
    for (std::size_t k = 0; k < this->Global.size(); ++k)
    {
      this->P.push_back(points[this->Global[k]]);
    }
    for (Tri& f : this->Faces)
    {
      for (Id& v : f)
      {
        v = this->Local(v);
      }
    }
    for (Id e : extra)
    {
      this->Extra.push_back(static_cast<std::size_t>(this->Local(e)));
    }
  }

  // Its planes refer to its own points and vertices.
  PolyhedronFiller(const PolyhedronFiller&) = delete;
  PolyhedronFiller& operator=(const PolyhedronFiller&) = delete;

  // `dead`, when given, gets a bit per face (in the order given) that no apex fits before the
  // first tet. The faces of `probe` are looked at first: where one of them is dead, `dead` has
  // every dead one of them; else the first dead face after them, if any (the search stops
  // there). A face dead for two vertex sets is dead for their union: of an apex's tests only
  // "no vertex inside" reads the vertex set, and a vertex more can only fail it; the conflicts
  // are with faces. So on a face of `ownDead` (dead for the faces' own vertices) only the extra
  // points are tried as apexes before it counts as dead.
  bool Fill(std::vector<Tet>& out, std::uint64_t* dead = nullptr, std::uint64_t probe = 0,
    std::uint64_t ownDead = 0)
  {
    static_assert(MaximumFaces <= 64, "a face's bit in `dead`");
    out.clear();
    if (dead)
    {
      *dead = 0;
    }
    if (this->Faces.size() > MaximumFaces)
    {
      return false;
    }
    const bool filled = this->SearchAll(out, dead, probe, ownDead);
    for (Tet& t : out)
    {
      for (Id& v : t)
      {
        v = this->Global[static_cast<std::size_t>(v)];
      }
    }
    return filled;
  }

private:
  Id Local(Id global) const
  {
    return static_cast<Id>(
      std::lower_bound(this->Global.begin(), this->Global.end(), global) - this->Global.begin());
  }

  bool SearchAll(
    std::vector<Tet>& out, std::uint64_t* dead, std::uint64_t probe, std::uint64_t ownDead)
  {
    std::vector<FaceKey> keys;
    for (const Tri& face : this->Faces)
    {
      keys.emplace_back(face);
    }
    const std::size_t V = this->P.size();
    Sides sides(this->Faces.size() * V);
    for (std::size_t f = 0; f < this->Faces.size(); ++f)
    {
      this->SideRow(this->Faces[f], &sides[f * V]);
    }
    // A face without an apex ends the search at its first step (most calls: the part cannot be
    // filled from its own vertices), so the rows after it are not needed, and of the others only
    // as much as shows that they have one (see Count). The side rows above are all needed
    // first: every conflict test reads those of all faces.
    Table table(this->Faces.size() * V, Untested);
    // The faces of `probe` first: where one is dead the others of it are checked, and no more.
    bool open = true;
    for (int round = 0; round < 2 && open; ++round)
    {
      for (std::size_t f = 0; f < this->Faces.size(); ++f)
      {
        const std::uint64_t bit = std::uint64_t{ 1 } << f;
        const bool probed = (probe & bit) != 0;
        if ((round == 0) != probed)
        {
          continue; // a face not probed is looked at only once every probed one is open
        }
        Id* row = &table[f * V];
        bool extraFits = !(ownDead & bit);
        for (std::size_t i = 0; i < this->Extra.size() && !extraFits; ++i)
        {
          Id& entry = row[this->Extra[i]];
          entry = this->Test(this->Faces, keys, sides, f, this->Extra[i]);
          extraFits = entry == Fits;
        }
        if (!extraFits || this->Count(this->Faces, keys, sides, f, row, 1) == 0)
        {
          open = false;
          if (dead)
          {
            *dead |= bit;
          }
          if (!dead || !probed)
          {
            return false;
          }
        }
      }
    }
    return open && this->Search(this->Faces, keys, sides, table, out);
  }

  // What is known of the tet on face f with apex k at one step of the search: it fits, it never
  // can (apex behind the face or a vertex inside: fixed by the face and the apex), or it
  // conflicts with face g of that step. A child step has its parent's faces minus those the new
  // tet closed, plus the new tet's other faces: a fit only needs testing against the new faces
  // (losing faces removes constraints), and a conflict holds while face g is there. Testing
  // every pair at every step afresh was nearly all of the recovery's time on the shared land-l.
  static constexpr Id Fits = -2;
  static constexpr Id Never = -1;
  // Not tested at this step. The search's choices depend only on which entries fit, and most
  // rows need not be complete for them: a row only has to show one fit, or as many as the fewest
  // so far, to be ruled out as the face to fill next. On the shared land-xl, where the search of
  // parts grown once took a quarter of the run, this leaves 2.35 of its 3.13 million conflict
  // scans, and a tenth of the user time (4.64 -> 4.15 s).
  static constexpr Id Untested = -3;
  using Table = std::vector<Id>; // a row of P.size() entries (one per vertex) per face
  // Per face, a row of P.size() signs: the side of the face's plane each vertex is on, 0 for the
  // face's own. A step's faces keep theirs from the step that made them.
  using Sides = std::vector<signed char>;

  void SideRow(const Tri& face, signed char* side) const
  {
    for (std::size_t k = 0; k < this->P.size(); ++k)
    {
      const Id w = static_cast<Id>(k);
      side[k] = (w == face[0] || w == face[1] || w == face[2])
        ? 0
        : static_cast<signed char>(exact::Orient3D(P[face[0]], P[face[1]], P[face[2]], P[w]));
    }
  }

  // The tet on face f with apex `apex`. Face f's row of `sides` is the first of the four tests
  // of a vertex's being inside the tet, the same for every apex.
  Id Test(const std::vector<Tri>& faces, const std::vector<FaceKey>& keys, const Sides& sides,
    std::size_t f, std::size_t apex) const
  {
    const signed char* base = &sides[f * this->P.size()];
    if (base[apex] <= 0) // behind the face, or in its plane
    {
      return Never;
    }
    this->Planes.Start(faces[f], static_cast<Id>(apex), base);
    for (std::size_t k = 0; k < this->P.size(); ++k)
    {
      if (k != apex && base[k] > 0 && this->Planes.Sign(1, k) > 0 && this->Planes.Sign(2, k) > 0 &&
        this->Planes.Sign(3, k) > 0)
      {
        return Never; // strictly inside the tet
      }
    }
    return this->Conflict(faces, keys, sides, f, static_cast<Id>(apex), 0, true);
  }

  // Face f's fits, counted (its untested entries tested) until there are `enough`; with fewer,
  // the row is complete.
  std::size_t Count(const std::vector<Tri>& faces, const std::vector<FaceKey>& keys,
    const Sides& sides, std::size_t f, Id* row, std::size_t enough) const
  {
    std::size_t count = 0;
    for (std::size_t k = 0; k < this->P.size() && count < enough; ++k)
    {
      if (row[k] == Untested)
      {
        row[k] = this->Test(faces, keys, sides, f, k);
      }
      count += row[k] == Fits ? 1 : 0;
    }
    return count;
  }

  // A face of faces[first..] the tet on face f with apex v conflicts with, or Fits. Which face
  // is named does not matter to the search (a conflict only stands while its face is there), only
  // whether there is one. With `planesReady` the tet's planes are already this tet's (`Test`
  // started them): the many faces a first row tests are mostly strictly beyond one of the tet's
  // planes, or have the tet strictly on one side of theirs, which the vertices' signs, each
  // computed once, show without a triangle test.
  Id Conflict(const std::vector<Tri>& faces, const std::vector<FaceKey>& keys, const Sides& sides,
    std::size_t f, Id v, std::size_t first, bool planesReady = false) const
  {
    const std::size_t V = this->P.size();
    const Tet tet{ faces[f][0], faces[f][1], faces[f][2], v };
    if (!planesReady)
    {
      this->Planes.Start(faces[f], v, &sides[f * V]);
    }
    const Tri side[3] = { OutwardFace(tet, 0), OutwardFace(tet, 1), OutwardFace(tet, 2) };
    const FaceKey sideKey[3] = { FaceKey(side[0]), FaceKey(side[1]), FaceKey(side[2]) };
    for (std::size_t g = first; g < faces.size(); ++g)
    {
      const Tri& face = faces[g];
      if (g == f)
      {
        continue;
      }
      // Only a face with the apex can be one of the tet's sides (all three have it).
      if (face[0] == v || face[1] == v || face[2] == v)
      {
        int same = -1;
        for (int i = 0; i < 3 && same < 0; ++i)
        {
          same = keys[g] == sideKey[i] ? i : -1;
        }
        if (same >= 0)
        {
          if (SameOrientation(face, side[same]))
          {
            return static_cast<Id>(g); // would cover that face from the wrong side
          }
          // It closes that face; the tet's fourth vertex is strictly off it (the tet is not
          // flat), so the other sides meet it only in their shared edges.
          continue;
        }
      }
      // The tet strictly on one side of the face's plane: lookups in its row of sides (in most
      // tests the face is across the part, with the whole tet on its inner side).
      const signed char* faceSides = &sides[g * V];
      if (exact::TetBesideTriangle(tet, face, [faceSides](Id w) { return int(faceSides[w]); }) ||
        this->Planes.Apart(face))
      {
        continue;
      }
      for (const Tri& t : side)
      {
        if (exact::TrianglesConflict(P, t, face))
        {
          return static_cast<Id>(g);
        }
      }
    }
    return Fits;
  }

  // The signs of the polyhedron's vertices against the four planes of one tet (a, b, c, d),
  // positive on the tet's side, each computed when first asked. Plane 0 is the base (a, b, c),
  // 1 (a, d, b), 2 (b, d, c), 3 (a, c, d).
  class TetPlanes
  {
  public:
    explicit TetPlanes(const std::vector<Vec3>& points)
      : P(points)
    {
    }

    void Start(const Tri& face, Id apex, const signed char* base)
    {
      this->T = { face[0], face[1], face[2], apex };
      this->Base = base;
      this->Signs.assign(4 * this->P.size(), Unknown);
    }

    int Sign(int plane, std::size_t k)
    {
      if (plane == 0 && this->Base)
      {
        return this->Base[k];
      }
      signed char& s = this->Signs[4 * k + static_cast<std::size_t>(plane)];
      if (s == Unknown)
      {
        static constexpr int corners[4][3] = { { 0, 1, 2 }, { 0, 3, 1 }, { 1, 3, 2 }, { 0, 2, 3 } };
        const int* c = corners[plane];
        s = static_cast<signed char>(exact::Orient3D(
          P[this->T[c[0]]], P[this->T[c[1]]], P[this->T[c[2]]], P[k]));
      }
      return s;
    }

    // exact::TriangleApartFromTet with these planes' signs (a local id indexes P).
    bool Apart(const Tri& g)
    {
      static constexpr int opposite[4] = { 3, 2, 0, 1 }; // the corner of T not in each plane
      return exact::TriangleApartFromTet(this->T, g, opposite,
        [this](int plane, Id w) { return this->Sign(plane, static_cast<std::size_t>(w)) < 0; });
    }

  private:
    static constexpr signed char Unknown = 2;
    const std::vector<Vec3>& P;
    Tet T{};
    const signed char* Base = nullptr;
    std::vector<signed char> Signs;
  };

  bool Search(const std::vector<Tri>& faces, const std::vector<FaceKey>& keys, const Sides& sides,
    Table& table, std::vector<Tet>& out)
  {
    if (faces.empty())
    {
      return true;
    }
    const std::size_t V = this->P.size();
    if (++this->Steps > MaximumSteps)
    {
      return false;
    }
    // The face with the fewest apexes first (the earliest of them on a tie, so a row that has as
    // many as the fewest so far is not counted on); none for one: fail. The chosen face's row
    // was counted to its end.
    std::size_t best = 0, fewest = 0;
    for (std::size_t f = 0; f < faces.size(); ++f)
    {
      const std::size_t count =
        this->Count(faces, keys, sides, f, &table[f * V], f == 0 ? V + 1 : fewest);
      if (count == 0)
      {
        return false;
      }
      if (f == 0 || count < fewest)
      {
        best = f;
        fewest = count;
      }
    }
    for (std::size_t a = 0; a < this->P.size(); ++a)
    {
      if (table[best * V + a] != Fits)
      {
        continue;
      }
      const Tet tet{ faces[best][0], faces[best][1], faces[best][2], static_cast<Id>(a) };
      const std::array<FaceKey, 3> sideKeys{ FaceKey(OutwardFace(tet, 0)),
        FaceKey(OutwardFace(tet, 1)), FaceKey(OutwardFace(tet, 2)) };
      std::vector<Tri> next;
      std::vector<FaceKey> nextKeys;
      std::vector<Id> moved(faces.size(), -1); // a parent face's index in the child, -1 closed
      std::array<char, 3> closed{ 0, 0, 0 };
      for (std::size_t g = 0; g < faces.size(); ++g)
      {
        bool keep = g != best;
        for (int i = 0; i < 3 && keep; ++i)
        {
          if (keys[g] == sideKeys[i])
          {
            keep = false;
            closed[i] = 1;
          }
        }
        if (keep)
        {
          moved[g] = static_cast<Id>(next.size());
          next.push_back(faces[g]);
          nextKeys.push_back(keys[g]);
        }
      }
      const std::size_t firstNew = next.size();
      for (int i = 0; i < 3; ++i)
      {
        if (!closed[i])
        {
          next.push_back(OutwardFace(tet, i)); // away from the tet: into the part still unfilled
          nextKeys.push_back(sideKeys[i]);
        }
      }
      Sides nextSides(next.size() * V);
      for (std::size_t g = 0; g < faces.size(); ++g)
      {
        if (moved[g] >= 0)
        {
          std::copy_n(&sides[g * V], V, &nextSides[static_cast<std::size_t>(moved[g]) * V]);
        }
      }
      for (std::size_t c = firstNew; c < next.size(); ++c)
      {
        this->SideRow(next[c], &nextSides[c * V]);
      }
      // The new faces first: one without an apex fails the child at its first step.
      Table nextTable(next.size() * V, Untested);
      bool open = true;
      for (std::size_t c = firstNew; c < next.size() && open; ++c)
      {
        open = this->Count(next, nextKeys, nextSides, c, &nextTable[c * V], 1) > 0;
      }
      if (!open)
      {
        if (++this->Steps > MaximumSteps)
        {
          return false;
        }
        continue;
      }
      for (std::size_t g = 0; g < faces.size(); ++g)
      {
        if (moved[g] < 0)
        {
          continue;
        }
        const std::size_t c = static_cast<std::size_t>(moved[g]);
        Id* row = &nextTable[c * V];
        std::copy_n(&table[g * V], V, row);
        for (std::size_t k = 0; k < V; ++k)
        {
          if (row[k] == Fits)
          {
            row[k] = this->Conflict(next, nextKeys, nextSides, c, static_cast<Id>(k), firstNew);
          }
          else if (row[k] >= 0)
          {
            const Id blamed = moved[row[k]];
            row[k] = blamed >= 0 ? blamed : Untested; // tested again when counted
          }
        }
      }
      out.push_back(tet);
      if (this->Search(next, nextKeys, nextSides, nextTable, out))
      {
        return true;
      }
      out.pop_back();
      if (this->Steps > MaximumSteps)
      {
        return false;
      }
    }
    return false;
  }

  static constexpr int MaximumSteps = 100;
  std::vector<Vec3> P; // by local id
  std::vector<Tri> Faces;
  std::vector<Id> Global; // local id -> id in the caller's points
  std::vector<std::size_t> Extra; // the local ids of the extra points
  int Steps = 0;
  mutable TetPlanes Planes{ P };
};
}

class RecoveredTriangulation::Impl
{
public:
  Impl(const std::vector<Vec3>& points, const std::vector<Tri>& faces,
    const std::function<bool()>& abort, int axes, bool withOutsidePoints)
    : All(points)
    , Faces(faces)
    , ShellPoints(static_cast<Id>(points.size()))
    , Mesh(this->All)
  {
    if (points.size() < 4 || faces.empty())
    {
      return;
    }
    Vec3 lo = points[0], hi = points[0];
    for (const Vec3& p : points)
    {
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
    double size = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      size = std::max(size, hi[k] - lo[k]);
    }
    for (int corner = 0; corner < BoxCorners; ++corner)
    {
      Vec3 p;
      for (int k = 0; k < 3; ++k)
      {
        p[k] = (corner >> k & 1) ? hi[k] + size : lo[k] - size;
      }
      this->All.push_back(p);
    }
    if (withOutsidePoints)
    {
      for (const Vec3& p : OutsidePoints(points, faces))
      {
        this->All.push_back(p);
      }
    }
    this->Extras = static_cast<Id>(this->All.size()) - this->ShellPoints;
    this->Mesh.Incident.assign(this->All.size(), {});
    this->Ok = this->Mesh.Build(axes) && this->Recover(abort);
  }

  bool Usable(Id t) const
  {
    if (t < 0 || !this->Mesh.Alive[t])
    {
      return false;
    }
    for (Id v : this->Mesh.T[t])
    {
      if (this->Corner(v))
      {
        return false;
      }
    }
    return true;
  }

  std::array<Id, 2> CellsOf(const Tri& outside)
  {
    std::array<Id, 2> found{ -1, -1 };
    const Tri f{ this->Inward(outside[0]), this->Inward(outside[1]), this->Inward(outside[2]) };
    const Id t = this->Mesh.Find(f[0], f[1], f[2]);
    if (t < 0)
    {
      return found;
    }
    Id a = t, b = this->Mesh.N[t][FaceIndexOf(this->Mesh.T[t], FaceKey(f))];
    a = this->Usable(a) ? a : -1;
    b = this->Usable(b) ? b : -1;
    if (a < 0 || (b >= 0 && b < a))
    {
      std::swap(a, b);
    }
    found = { a, b };
    return found;
  }

  bool Inside(std::vector<Tet>& tets, bool aroundMissing, std::vector<TetNeighbours>* neighbours);

  // A box corner or one of the points outside the shell (OutsidePoints): never in the result.
  bool Corner(Id v) const { return v >= this->ShellPoints && v < this->ShellPoints + this->Extras; }
  // Cells' ids outside: a corner is -1, the new points follow the shell's; and back.
  Id Outside(Id v) const
  {
    return v < this->ShellPoints ? v : (this->Corner(v) ? -1 : v - this->Extras);
  }
  Id Inward(Id v) const { return v < this->ShellPoints ? v : v + this->Extras; }

  // The shell's points, the box corners, the points outside the shell, then the new points.
  std::vector<Vec3> All;
  const std::vector<Tri>& Faces;
  const Id ShellPoints;
  static constexpr Id BoxCorners = 8;
  Id Extras = BoxCorners; // the box corners and the points outside
  bool WithOutsidePoints() const { return this->Extras > BoxCorners; }
  RecoveryMesh Mesh;
  RecoveryStats Stats;
  // Sorted, searched only where an edge or face is missing: hash sets of them were a twentieth
  // of the Delaunay start on land-xl, nearly all of it in filling them.
  std::vector<FaceKey> ShellFaces;
  // Made at the first call (few recoveries need them): the exact inside test (ShellRows, on a
  // copy of the shell's points, whose box is the grid's: All has the box corners too), and the
  // shell faces' ids in the order of their keys (ShellFaceTurnedOver).
  std::vector<Vec3> ShellPointsCopy;
  std::unique_ptr<ShellRows> Rows;
  std::vector<Id> ShellFaceIds;
  // +1 inside the shell, -1 outside, 0 on a shell face.
  int SideOfShell(const Vec3& p)
  {
    if (!this->Rows)
    {
      this->ShellPointsCopy.assign(this->All.begin(), this->All.begin() + this->ShellPoints);
      // Cells about a face's size: the grid finds a row's faces; ShellRows caps their number.
      double edges = 0.0;
      for (const Tri& f : this->Faces)
      {
        edges += Norm(Sub(this->All[f[1]], this->All[f[0]]));
      }
      this->Rows = std::make_unique<ShellRows>(this->ShellPointsCopy, this->Faces,
        edges / static_cast<double>(std::max<std::size_t>(this->Faces.size(), 1)));
    }
    return this->Rows->Side(p);
  }
  const std::vector<Id>& FaceIdsByKey()
  {
    if (this->ShellFaceIds.empty())
    {
      this->ShellFaceIds.resize(this->Faces.size());
      for (std::size_t f = 0; f < this->Faces.size(); ++f)
      {
        this->ShellFaceIds[f] = static_cast<Id>(f);
      }
      std::sort(this->ShellFaceIds.begin(), this->ShellFaceIds.end(),
        [this](Id f, Id g) { return FaceKey(this->Faces[f]) < FaceKey(this->Faces[g]); });
    }
    return this->ShellFaceIds;
  }
  std::vector<EdgeKey> ShellEdges;
  bool IsShellFace(const FaceKey& key) const
  {
    return std::binary_search(this->ShellFaces.begin(), this->ShellFaces.end(), key);
  }
  bool IsShellEdge(EdgeKey key) const
  {
    return std::binary_search(this->ShellEdges.begin(), this->ShellEdges.end(), key);
  }
  // Segments p-q and u-v, of four coplanar points, cross at a point inside both.
  bool CrossInPlane(Id p, Id q, Id u, Id v) const
  {
    const Vec3 &a = this->All[p], &b = this->All[q], &c = this->All[u], &d = this->All[v];
    return exact::CoplanarOrientation(a, b, c, d) < 0 && exact::CoplanarOrientation(c, d, a, b) < 0;
  }
  bool Ok = false;
  static constexpr int GrowthLevels = 2;
  static constexpr double FlatCone = 1e-6;
  static constexpr std::size_t MaximumCavity = 64;
  static constexpr std::size_t MaximumPatchCavity = 256;
  static constexpr std::size_t MaximumPatchFaces = 16;
  static constexpr int MaximumPatchRounds = 4;
  static constexpr int MaximumPinchRounds = 4;
  static constexpr std::size_t MaximumStarTries = 16;
  static constexpr std::size_t MaximumStarGrowth = 256;
  static constexpr std::size_t MaximumPairTries = 12;
  static constexpr int MaximumPasses = 4;

private:
  bool Recover(const std::function<bool()>& abort);
  // The shell edge a-c when it is missing (false when it is there) and the apexes b, d of its two
  // faces: the quad a-b-c-d whose other diagonal the Delaunay cells may hold.
  bool MissingQuad(EdgeKey edge, Id face0, Id face1, Id& a, Id& b, Id& c, Id& d);
  // Removes edge p-q, whose closed ring (`tets`, `ring`) holds a at ia and c at ic, so that a-c
  // becomes an edge: the whole ring re-triangulated with a-c imposed, else only its part on the
  // side of the sliver (p, q, a, c), closed by the sliver, re-triangulated from p and q or filled
  // beyond the sliver (left empty when `beyondMayStayEmpty`: it is outside the shell). False,
  // with nothing changed, when none of that works.
  bool RemoveRingEdge(Id p, Id q, Id a, Id c, const std::vector<Id>& tets,
    const std::vector<Id>& ring, std::size_t ia, std::size_t ic, bool beyondMayStayEmpty);
  // Puts back the shell edge (both of its faces given); false when it is there or cannot be.
  bool RecoverEdge(EdgeKey edge, Id face0, Id face1);
  // Where the cells hold another triangulation of the plane the missing shell edge a-c lies in
  // (a planar cap on cocircular points, as a capped cylinder has: every triangulation of it is
  // Delaunay and CGAL's tie-break picks one, seldom the input's fan): the cells' edges that
  // cross a-c in that plane are flipped as in the plane (Sloan's edge insertion), each by the
  // removal of the edge with its planar quad's other diagonal imposed on its ring (a 4-4 flip
  // when four tets share it), until a-c is an edge. Nothing but the flipped edges goes, and
  // none of them is a shell edge (it crosses one), so no face recovered before is lost. False
  // when a-c is not missing, does not lie in such a plane, or the flips do not reach it.
  bool RecoverInPlane(Id a, Id c, Id face0);
  // The cells' edges crossing a-c in its plane, in order from a, walking through the
  // triangles of that plane; false where the walk leaves the plane or meets a vertex on a-c.
  bool CrossingInPlane(Id a, Id c, std::vector<std::array<Id, 2>>& crossing);
  // Where p-q's ring is not re-triangulated by cones over p and q: the part of its ring from
  // ring[from] to ring[to] (one side of the plane) filled with the planar quad's other diagonal
  // x-y in place, from its own vertices by the exact search, else (`withPoint`) with one new
  // point: the centre of its kernel coned to its faces, else the search with one point (the
  // kernel's centre at any depth, a centroid of the side's tets). The point is appended to
  // `points`, numbered on from All's end; the caller adds it.
  bool FillPlanarSide(Id p, Id q, Id x, Id y, const std::vector<Id>& ring, std::size_t from,
    std::size_t to, std::vector<Tet>& out, std::vector<Vec3>& points, bool withPoint = true);
  // The two vertices of edge p-q's ring in the plane of p, q and `inPlane` (a vertex of that
  // ring), and the ring (`open`: it ends at a hole an earlier recovery left outside the shell,
  // between its last vertex and its first); false when there is no ring or not exactly two.
  bool PlanarApexes(Id p, Id q, Id inPlane, std::vector<Id>& tets, std::vector<Id>& ring,
    std::size_t& ix, std::size_t& iy, bool& open);
  // Where neither the quad's other diagonal nor the cavity step puts a-c back: the removal of an
  // edge p-q of the common link of a and c (tets (a,p,q,*) and (c,p,q,*)) whose ring holds a
  // and c, by RemoveRingEdge. On skewed surfaces (staggered rings with the long diagonal, rings
  // closer than half the triangles' width) the edge crossing a-c is not the quad's b-d, and the
  // quad's sides are missing too, so neither step applies.
  bool RecoverByLinkEdge(EdgeKey edge, Id face0, Id face1);
  // A shell face whose three edges are there but not the face itself: an edge p-q of the cells
  // pierces it. Where p-q is in the link of one of the face's edges and its ring of tets holds
  // the face's three corners, p-q goes and its ring is re-triangulated with the face in it (a
  // 3-2 flip when three tets share p-q). Only p-q is removed, and it is no shell edge (it
  // crosses a shell face), so nothing recovered before is lost.
  bool RecoverFace(Id face);
  // Where the quad's other diagonal b-d has, over its two faces with a and with c, kept tets on
  // one side and a hole (left outside the shell by an earlier recovery) on the side of the
  // quad's sliver: the sliver goes into the hole, and the tets around b-d beyond it (outside,
  // across the two shell faces) go. On skewed staggered surfaces this is what the last missing
  // edge of a wall needs after its neighbours' recoveries left the hole.
  bool RecoverIntoHole(EdgeKey edge, Id face0, Id face1);
  // Where no edge removal does: every tet that meets the edge's two faces goes, the part of them
  // inside the shell is filled (from its own vertices, else from one new point), the part outside
  // is left empty.
  bool RecoverByCavity(Id face0, Id face1);
  // Where the steps above leave a connected patch of missing shell faces (a strip of nearly
  // coplanar triangles whose edges all cross the cells' edges): every tet that meets one of
  // them goes, and the part of those inside the shell is filled as in RecoverByCavity.
  bool RecoverPatch(const std::vector<Id>& patch);
  // RecoverPatch on each connected patch of the faces among `candidates` still missing; true
  // when one was recovered.
  bool RecoverPatches(const std::vector<Id>& candidates, const std::function<bool()>& abort);
  // The tets `removed` (sorted), cut by the shell faces `patch` along their edges and `outline`:
  // where the cut splits their faces cleanly into a side inside the shell and one outside, the
  // inside side closed by the patch is filled (from its own vertices, else from new points,
  // growing by up to two layers) and replaces them; the outside side stays empty. A face of
  // patch vertices only is on the side `patchOnlySide`, or where 0, on its centre's.
  bool ReplaceInsideOfCut(const std::vector<Tri>& patch, std::vector<Id> removed,
    std::set<EdgeKey> outline, int patchOnlySide);
  // Where the cut does not split the patch's cavity cleanly (on the staggered 8 x 31 LV its
  // tets met kept ones along an edge, and the sides by their vertices' planes did not agree):
  // its faces sorted by the exact inside test (ShellRows), the tets around an edge where the
  // cavity is pinched added to it (a few rounds), and the inside side filled as above.
  bool ReplaceInsideBySides(const std::vector<Tri>& patch, std::vector<Id> removed);
  // The closed surface `inside` (the patch's side in the shell, facing in) filled from its own
  // vertices, else from new points, growing by up to two layers, and put in place of `removed`.
  // `removed` sorted. GrowToStar is the last resort on a quad's cavity too, before the edge
  // removals that come after the cavity step: left to the patch step alone, the staggered
  // 8 x 31's plain recovery kept 4 faces missing and its mesh took 13 runs instead of 2.
  bool FillInside(const std::vector<Tri>& patch, std::vector<Tri>& inside, std::vector<Id>& removed);
  // Whether g (a shell face) is one of the shell's faces turned over.
  bool ShellFaceTurnedOver(const Tri& g);
  // The closed surface `inside` (facing in) coned from one new point inside the shell, once the
  // kept tets beyond each face it does not see have joined the part (never across a shell face,
  // at most MaximumStarGrowth of them); it and they replace `removed` (sorted). The cone covers
  // the part once: every face faces the point, and the part is a union of tets.
  bool GrowToStar(const std::vector<Tri>& inside, const std::vector<Id>& removed);
  // The live tets, not in `region` (sorted), around an edge that `surface` (the region's, facing
  // in) does not use once each way: where the region is pinched, or would be.
  std::vector<Id> AroundPinches(const std::vector<Tri>& surface, const std::vector<Id>& region);
  // The live tet with face f that is not in `region` (sorted), or -1.
  Id Beyond(const Tri& f, const std::vector<Id>& region);
  // The live tets whose interior meets one of `faces` (sorted); false when there are more than
  // `limit`.
  bool Meeting(const std::vector<Tri>& faces, std::size_t limit, std::vector<Id>& found);
  // Adds the tets beyond `faces` (a part to fill, facing in, made of `removed` and `grown`) to
  // `grown` and updates the faces; false when there are none.
  bool GrowPart(std::vector<Tri>& faces, const std::vector<Id>& removed, std::vector<Id>& grown);

  // The part of the removed tets beyond the sliver (inside the shell), filled from its own
  // vertices when the fans from b and d do not fit it, else from one new point in its kernel;
  // `removed` grows with what that took.
  bool FillBeyondSliver(
    std::vector<Id>& removed, const std::vector<Id>& ring, const Tet& sliver, std::vector<Tet>& out)
  {
    // The part may be untetrahedralizable as it is (a twisted prism): with the tets next to it
    // (not across a shell face, not the ring's) it often is not.
    std::vector<std::vector<Id>> levels{ removed };
    for (int level = 0; level < GrowthLevels; ++level)
    {
      std::vector<Id> grown = levels.back();
      const std::size_t before = grown.size();
      for (std::size_t k = 0; k < before; ++k)
      {
        const Id r = grown[k];
        for (int i = 0; i < 4; ++i)
        {
          const Id n = this->Mesh.N[r][i];
          if (this->Usable(n) && std::find(grown.begin(), grown.end(), n) == grown.end() &&
            std::find(ring.begin(), ring.end(), n) == ring.end() &&
            !this->IsShellFace(FaceKey(OutwardFace(this->Mesh.T[r], i))))
          {
            grown.push_back(n);
          }
        }
      }
      if (grown.size() == before)
      {
        break;
      }
      levels.push_back(grown);
    }
    std::vector<std::vector<Tri>> partFaces;
    for (const std::vector<Id>& part : levels)
    {
      partFaces.push_back(this->PartFaces(part, sliver));
    }
    // The faces each level's own search left without an apex: where a point is tried, those first.
    std::vector<std::uint64_t> dead(levels.size(), 0);
    // Levels [0, kernelsTried) have had the cone from their kernel's centre tried.
    std::size_t kernelsTried = 0;
    auto coneFromKernel = [&](std::size_t upTo) {
      for (; kernelsTried < upTo; ++kernelsTried)
      {
        if (this->ConeFromKernel(partFaces[kernelsTried], out))
        {
          removed = levels[kernelsTried];
          return true;
        }
      }
      return false;
    };
    // A star first: on the shared land-xl 274 of the 9 125 parts are one as they are, 3 612 with
    // a level grown, and there the search took most of the recovery's time.
    for (std::size_t level = 0; level < levels.size(); ++level)
    {
      // The smaller parts' kernel cones before the search of the part grown twice, the
      // costliest: on the shared land-xl it took 1.5 s of the run's 8.5 for 839 parts. With
      // the kernel's point first that run takes 7.0 s of user time instead of 8.4, and ends with
      // 15 fewer Steiner points (the sliver pass needs fewer) and a mean radius ratio of 0.1307
      // instead of 0.1296. Icospheres get a few points the search spared: the shared ico-xl 26
      // and ico-l 14 (mean and 1st percentile within 1 %), the benchmark's ico-4 4 (its worst
      // radius ratio 0.20 -> 0.11).
      if (level >= 2 && coneFromKernel(level))
      {
        return true;
      }
      if (FillAsStar(this->All, partFaces[level], FlatCone, out) ||
        PolyhedronFiller(this->All, partFaces[level]).Fill(out, &dead[level]))
      {
        removed = levels[level];
        return true;
      }
    }
    // Measured on the shared land-l (before the search took 64 faces, and before the smaller
    // parts' kernels came ahead of the last search): 7 of its 8085 missing edges ended here,
    // every one with a part of 4 to 6 tets that no growth made tetrahedralizable from its own
    // vertices.
    if (coneFromKernel(levels.size()))
    {
      return true;
    }
    // No kernel (measured on the shared land-xl: all 40 parts left at that point): one new
    // vertex among the part's own for the search, inside the part next to the quad.
    for (std::size_t level = 0; level < levels.size(); ++level)
    {
      if (this->FillWithPoint(levels[level], partFaces[level], dead[level], sliver, out))
      {
        removed = levels[level];
        return true;
      }
    }
    return false;
  }

  // Tries points off the quad (b, d, a, c: the sliver's vertices) into the part (its `faces`), at
  // a fraction of the quad's size, as the extra vertex of the search; a point the found filling
  // does not use is not kept.
  bool FillWithPoint(const std::vector<Id>& part, const std::vector<Tri>& faces,
    std::uint64_t deadWithoutPoint, const Tet& sliver,
    std::vector<Tet>& out)
  {
    const Vec3 &b = this->All[sliver[0]], &d = this->All[sliver[1]];
    const Vec3 &a = this->All[sliver[2]], &c = this->All[sliver[3]];
    Vec3 centre, normal;
    double size = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      centre[k] = (a[k] + b[k] + c[k] + d[k]) / 4.0;
    }
    // Off the quad's mean plane on both sides: only points in the part are used.
    const Vec3 u = Sub(c, a), w = Sub(d, b);
    normal = Cross(u, w);
    const double len = Norm(normal);
    if (!(len > 0.0))
    {
      return false;
    }
    for (int k = 0; k < 3; ++k)
    {
      normal[k] /= len;
      size = std::max({ size, std::abs(u[k]), std::abs(w[k]) });
    }
    std::vector<Vec3> tries;
    for (double factor : { 0.3, -0.3, 0.15, -0.15 })
    {
      Vec3 p;
      for (int k = 0; k < 3; ++k)
      {
        p[k] = centre[k] + factor * size * normal[k];
      }
      tries.push_back(p);
    }
    // The centroids of the part's tets, which lie in it wherever it is too thin for the above.
    this->AddCentroids(part, tries);
    auto inPart = [&](const Vec3& p) {
      bool beyondSliver = false;
      for (int i = 0; i < 4; ++i)
      {
        const Tri f = OutwardFace(sliver, i);
        beyondSliver = beyondSliver ||
          exact::Orient3D(this->All[f[0]], this->All[f[1]], this->All[f[2]], p) > 0;
      }
      return beyondSliver && this->InsideOneOf(part, p);
    };
    return this->FillWithPoints(faces, deadWithoutPoint, tries, inPart, out);
  }

  Vec3 Centroid(Id r) const
  {
    const Tet& t = this->Mesh.T[r];
    Vec3 p;
    for (int k = 0; k < 3; ++k)
    {
      p[k] = (this->All[t[0]][k] + this->All[t[1]][k] + this->All[t[2]][k] + this->All[t[3]][k]) / 4.0;
    }
    return p;
  }

  void AddCentroids(const std::vector<Id>& tets, std::vector<Vec3>& tries) const
  {
    for (Id r : tets)
    {
      tries.push_back(this->Centroid(r));
    }
  }

  bool InsideOneOf(const std::vector<Id>& tets, const Vec3& p) const
  {
    for (Id r : tets)
    {
      const Tet& t = this->Mesh.T[r];
      if (exact::StrictlyInsideTet(this->All[t[0]], this->All[t[1]], this->All[t[2]], this->All[t[3]], p))
      {
        return true;
      }
    }
    return false;
  }

  // The faces (facing in) filled from their own vertices and one of the points tried that lie
  // inside them, else two of them (the first MaximumPairTries, in pairs); points the filling
  // found does not use are not kept.
  bool FillWithPoints(const std::vector<Tri>& faces, std::uint64_t deadWithoutPoints,
    std::vector<Vec3> tries, const std::function<bool(const Vec3&)>& inside,
    std::vector<Tet>& out)
  {
    tries.erase(std::remove_if(tries.begin(), tries.end(), [&](const Vec3& p) { return !inside(p); }),
      tries.end());
    // A search fails at its first step where a face has no apex, and the faces that have none
    // for two vertex sets have none for their union. So a pair of points that both left one face
    // without an apex is not tried (on the 145 regression pairs 263 000 pairs were tried and 8
    // filled; on seg/u2 369 of 86 000 pairs are left), and each search checks first the faces
    // the searches before it (the one without points included) found without one.
    const std::size_t n = std::min(tries.size(), MaximumPairTries);
    std::vector<std::uint64_t> dead(tries.size(), 0);
    std::uint64_t seen = deadWithoutPoints;
    for (std::size_t i = 0; i < tries.size(); ++i)
    {
      if (this->FillWith(faces, { tries[i] }, out, &dead[i], seen, deadWithoutPoints))
      {
        return true;
      }
      seen |= dead[i];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t j = i + 1; j < n; ++j)
      {
        if (!(dead[i] & dead[j]) && this->FillWith(faces, { tries[i], tries[j] }, out, nullptr,
                                       deadWithoutPoints, deadWithoutPoints))
        {
          return true;
        }
      }
    }
    out.clear();
    return false;
  }

  bool FillWith(const std::vector<Tri>& faces, const std::vector<Vec3>& points,
    std::vector<Tet>& out, std::uint64_t* dead = nullptr, std::uint64_t probe = 0,
    std::uint64_t ownDead = 0)
  {
    const Id first = static_cast<Id>(this->All.size());
    std::vector<Id> extra;
    for (const Vec3& p : points)
    {
      extra.push_back(static_cast<Id>(this->All.size()));
      this->All.push_back(p);
    }
    const bool filled = PolyhedronFiller(this->All, faces, extra).Fill(out, dead, probe, ownDead);
    // Keep the points used, numbered on in order.
    std::vector<Id> number(points.size(), -1);
    std::vector<Vec3> kept;
    if (filled)
    {
      for (const Tet& t : out)
      {
        for (Id v : t)
        {
          if (v >= first)
          {
            number[v - first] = 0;
          }
        }
      }
      for (std::size_t k = 0; k < points.size(); ++k)
      {
        if (number[k] == 0)
        {
          number[k] = first + static_cast<Id>(kept.size());
          kept.push_back(points[k]);
        }
      }
      for (Tet& t : out)
      {
        for (Id& v : t)
        {
          v = v >= first ? number[v - first] : v;
        }
      }
    }
    this->All.resize(static_cast<std::size_t>(first));
    for (const Vec3& p : kept)
    {
      this->All.push_back(p);
      this->Mesh.Incident.emplace_back();
      ++this->Stats.steinerPoints;
    }
    return filled;
  }

  // The faces of the union of `removed` minus the sliver, facing into it.
  std::vector<Tri> PartFaces(const std::vector<Id>& removed, const Tet& sliver) const
  {
    std::vector<FaceKey> sliverFaces;
    for (int i = 0; i < 4; ++i)
    {
      sliverFaces.push_back(FaceKey(OutwardFace(sliver, i)));
    }
    std::vector<Tri> faces;
    std::vector<FaceKey> unionFaces;
    for (Id r : removed)
    {
      for (int i = 0; i < 4; ++i)
      {
        const Id n = this->Mesh.N[r][i];
        if (std::find(removed.begin(), removed.end(), n) != removed.end())
        {
          continue;
        }
        const Tri f = OutwardFace(this->Mesh.T[r], i);
        unionFaces.push_back(FaceKey(f));
        // The two faces the sliver shares with the tets kept are not the part's.
        if (std::find(sliverFaces.begin(), sliverFaces.end(), FaceKey(f)) == sliverFaces.end())
        {
          faces.push_back({ f[0], f[2], f[1] });
        }
      }
    }
    for (int i = 0; i < 4; ++i)
    {
      const Tri f = OutwardFace(sliver, i);
      if (std::find(unionFaces.begin(), unionFaces.end(), FaceKey(f)) == unionFaces.end())
      {
        faces.push_back(f); // the two shell faces, seen from beyond the sliver
      }
    }
    return faces;
  }

  // The cone from the centre of the faces' kernel (an interior Steiner point), when there is one
  // and its flattest tet is not flatter than FlatCone.
  bool ConeFromKernel(const std::vector<Tri>& faces, std::vector<Tet>& out)
  {
    Vec3 centre;
    return KernelCentre(this->All, faces, centre) && this->ConeFrom(faces, centre, out);
  }

  // The cone from the new point `apex` over `faces` (facing in), when every tet of it is positive
  // and at least FlatCone; the point is added.
  bool ConeFrom(const std::vector<Tri>& faces, const Vec3& apex, std::vector<Tet>& out)
  {
    out.clear();
    if (ConeQuality(this->All, faces, apex) < FlatCone)
    {
      return false;
    }
    const Id s = static_cast<Id>(this->All.size());
    for (const Tri& f : faces)
    {
      out.push_back(Tet{ f[0], f[1], f[2], s });
    }
    this->All.push_back(apex);
    this->Mesh.Incident.emplace_back();
    ++this->Stats.steinerPoints;
    return true;
  }
};

bool RecoveredTriangulation::Impl::Recover(const std::function<bool()>& abort)
{
  // Each shell edge with its two faces, in key order (the order of recovery, so the result does
  // not depend on the faces' order).
  std::vector<std::pair<EdgeKey, Id>> edgeUses; // (edge, face), sorted
  edgeUses.reserve(3 * this->Faces.size());
  this->ShellFaces.reserve(this->Faces.size());
  for (Id i = 0; i < static_cast<Id>(this->Faces.size()); ++i)
  {
    const Tri& f = this->Faces[i];
    for (int k = 0; k < 3; ++k)
    {
      edgeUses.emplace_back(MakeEdgeKey(f[k], f[(k + 1) % 3]), i);
    }
    this->ShellFaces.push_back(FaceKey(f));
  }
  std::sort(edgeUses.begin(), edgeUses.end());
  std::sort(this->ShellFaces.begin(), this->ShellFaces.end());
  struct EdgeFaces
  {
    EdgeKey edge;
    std::size_t first, count; // its faces in edgeUses
  };
  std::vector<EdgeFaces> edgeFaces;
  for (std::size_t k = 0; k < edgeUses.size();)
  {
    std::size_t end = k;
    while (end < edgeUses.size() && edgeUses[end].first == edgeUses[k].first)
    {
      ++end;
    }
    edgeFaces.push_back({ edgeUses[k].first, k, end - k });
    this->ShellEdges.push_back(edgeUses[k].first);
    k = end;
  }
  auto missing = [&]() {
    Id count = 0;
    for (const EdgeFaces& entry : edgeFaces)
    {
      count += this->Mesh.Find(static_cast<Id>(entry.edge >> 32),
                 static_cast<Id>(entry.edge & 0xffffffffu)) < 0;
    }
    return count;
  };
  this->Stats.missingEdges = missing();
  // The faces the cells miss now are the only ones the face and patch steps below can meet: no
  // step removes a shell face the cells have (each keeps the faces on its outline, refuses a
  // cavity with a shell face inside, and grows a part only by tets that bring no shell face
  // inside it), so those are not looked up again in every pass.
  std::vector<Id> unseen;
  for (Id i = 0; i < static_cast<Id>(this->Faces.size()); ++i)
  {
    const Tri& f = this->Faces[i];
    if (this->Mesh.Find(f[0], f[1], f[2]) < 0)
    {
      unseen.push_back(i);
    }
  }
  // Passes while one recovers something: a recovery changes the rings of the edges near it.
  bool progress = true;
  int patchRounds = 0;
  for (int pass = 0; progress && pass < MaximumPasses; ++pass)
  {
    progress = false;
    for (const EdgeFaces& entry : edgeFaces)
    {
      if (abort && abort())
      {
        return false;
      }
      if (entry.count != 2)
      {
        continue;
      }
      const Id face0 = edgeUses[entry.first].second, face1 = edgeUses[entry.first + 1].second;
      if (this->RecoverEdge(entry.edge, face0, face1) || this->RecoverByLinkEdge(entry.edge, face0, face1) ||
        this->RecoverIntoHole(entry.edge, face0, face1))
      {
        progress = true;
      }
    }
    // Faces are there once their edges are, but not always: on LVs whose points were moved at
    // random, 1-15 faces with all three edges present stayed missing, each pierced by one edge
    // of the cells, and the front could not close the gap left around them.
    for (const Id i : unseen)
    {
      if (abort && abort())
      {
        return false;
      }
      if (this->RecoverFace(i))
      {
        progress = true;
      }
    }
    // Only when the steps above are done (or have had their passes): a patch step removes more
    // than any of them.
    if ((!progress || pass + 1 == MaximumPasses) && patchRounds < MaximumPatchRounds)
    {
      ++patchRounds;
      progress = this->RecoverPatches(unseen, abort);
      pass = progress ? -1 : pass; // the steps above again, around what the patches changed
    }
  }
  this->Stats.recoveredEdges = this->Stats.missingEdges - missing();
  for (const Tri& f : this->Faces)
  {
    this->Stats.missingFaces += this->Mesh.Find(f[0], f[1], f[2]) < 0;
  }
  return true;
}

bool RecoveredTriangulation::Impl::RecoverPatches(
  const std::vector<Id>& candidates, const std::function<bool()>& abort)
{
  // The missing faces among `candidates`, joined where they share an edge, in face order.
  std::vector<Id> missing;
  for (const Id i : candidates)
  {
    const Tri& f = this->Faces[i];
    if (this->Mesh.Find(f[0], f[1], f[2]) < 0)
    {
      missing.push_back(i);
    }
  }
  std::vector<Tri> faces;
  for (const Id i : missing)
  {
    faces.push_back(this->Faces[i]);
  }
  std::vector<int> part;
  std::vector<std::vector<Id>> patches(static_cast<std::size_t>(ConnectedParts(faces, {}, part)));
  for (std::size_t k = 0; k < missing.size(); ++k)
  {
    patches[static_cast<std::size_t>(part[k])].push_back(missing[k]);
  }
  bool progress = false;
  for (const std::vector<Id>& patch : patches)
  {
    if (abort && abort())
    {
      return progress;
    }
    // An earlier patch's cavity may have put some of this one's faces back: the patch waits for
    // the next round, regrouped.
    bool stillMissing = true;
    for (Id i : patch)
    {
      const Tri& f = this->Faces[i];
      stillMissing = stillMissing && this->Mesh.Find(f[0], f[1], f[2]) < 0;
    }
    if (stillMissing && patch.size() <= MaximumPatchFaces && this->RecoverPatch(patch))
    {
      ++this->Stats.recoveredPatches;
      progress = true;
    }
  }
  return progress;
}

bool RecoveredTriangulation::Impl::MissingQuad(
  EdgeKey edge, Id face0, Id face1, Id& a, Id& b, Id& c, Id& d)
{
  a = static_cast<Id>(edge >> 32);
  c = static_cast<Id>(edge & 0xffffffffu);
  if (this->Mesh.Find(a, c) >= 0)
  {
    return false;
  }
  auto apex = [&](const Tri& f) {
    return f[0] != a && f[0] != c ? f[0] : (f[1] != a && f[1] != c ? f[1] : f[2]);
  };
  b = apex(this->Faces[face0]);
  d = apex(this->Faces[face1]);
  return true;
}

bool RecoveredTriangulation::Impl::RecoverEdge(EdgeKey edge, Id face0, Id face1)
{
  Id a, b, c, d;
  if (!this->MissingQuad(edge, face0, face1, a, b, c, d))
  {
    return false;
  }
  const Tri& face = this->Faces[face0];
  const Id t = this->IsShellEdge(MakeEdgeKey(b, d)) ? -1 : this->Mesh.Find(b, d); // a shell edge stays
  std::vector<Id> tets, ring;
  const RecoveryMesh::RingShape shape =
    t < 0 ? RecoveryMesh::RingShape::None : this->Mesh.Ring(t, b, d, tets, ring);
  const auto ia = static_cast<std::size_t>(std::find(ring.begin(), ring.end(), a) - ring.begin());
  const auto ic = static_cast<std::size_t>(std::find(ring.begin(), ring.end(), c) - ring.begin());
  if (shape == RecoveryMesh::RingShape::None || ia == ring.size() || ic == ring.size())
  {
    return this->RecoverInPlane(a, c, face0) || this->RecoverByCavity(face0, face1);
  }
  // The part of the ring that goes reaches from b-d through the sliver and across the two shell
  // faces. When the sliver lies inside the shell, what lies beyond them is outside and may stay
  // empty: the cells there are discarded anyway.
  const bool sliverInside =
    exact::Orient3D(this->All[face[0]], this->All[face[1]], this->All[face[2]], this->All[d]) < 0;
  if (shape == RecoveryMesh::RingShape::Closed)
  {
    return this->RemoveRingEdge(b, d, a, c, tets, ring, ia, ic, sliverInside) ||
      this->RecoverInPlane(a, c, face0) || this->RecoverByCavity(face0, face1);
  }
  // Open, next to a hole an earlier recovery left (outside the shell): what lies between a and c
  // through the hole goes, when the sliver is inside and the part kept, from c to a the other
  // way, does not pass the hole (from < to: the part to go does not reach it).
  const int o = exact::Orient3D(this->All[b], this->All[d], this->All[a], this->All[c]);
  const std::size_t from = o > 0 ? ia : ic, to = o > 0 ? ic : ia;
  if (o == 0 || !sliverInside || from < to)
  {
    return this->RecoverInPlane(a, c, face0) || this->RecoverByCavity(face0, face1);
  }
  std::vector<Id> removed;
  for (std::size_t k = 0; k < tets.size(); ++k)
  {
    if (k >= from || k < to)
    {
      removed.push_back(tets[k]);
    }
  }
  this->Mesh.Replace(removed, { o > 0 ? Tet{ b, d, a, c } : Tet{ b, d, c, a } });
  return true;
}

bool RecoveredTriangulation::Impl::PlanarApexes(Id p, Id q, Id inPlane, std::vector<Id>& tets,
  std::vector<Id>& ring, std::size_t& ix, std::size_t& iy, bool& open)
{
  const Id t = this->Mesh.Find(p, q);
  const RecoveryMesh::RingShape shape =
    t < 0 ? RecoveryMesh::RingShape::None : this->Mesh.Ring(t, p, q, tets, ring);
  if (shape == RecoveryMesh::RingShape::None)
  {
    return false;
  }
  open = shape == RecoveryMesh::RingShape::Open;
  ix = iy = ring.size();
  for (std::size_t k = 0; k < ring.size(); ++k)
  {
    if (exact::Orient3D(this->All[p], this->All[q], this->All[inPlane], this->All[ring[k]]) == 0)
    {
      if (ix == ring.size())
      {
        ix = k;
      }
      else if (iy == ring.size())
      {
        iy = k;
      }
      else
      {
        return false;
      }
    }
  }
  return iy != ring.size();
}

bool RecoveredTriangulation::Impl::CrossingInPlane(
  Id a, Id c, std::vector<std::array<Id, 2>>& crossing)
{
  crossing.clear();
  const Vec3 &pa = this->All[a], &pc = this->All[c];
  // The first: the edge opposite a of a triangle at a in the plane, which a-c passes through.
  Id p = -1, q = -1;
  const std::vector<Id> around = this->Mesh.Incident[a];
  for (std::size_t k = 0; k < around.size() && p < 0; ++k)
  {
    const Id t = around[k];
    if (!this->Mesh.Alive[t])
    {
      continue;
    }
    const Tet& tet = this->Mesh.T[t];
    for (int i = 0; i < 4 && p < 0; ++i)
    {
      for (int j = i + 1; j < 4 && p < 0; ++j)
      {
        const Id u = tet[i], v = tet[j];
        if (u != a && v != a && exact::Orient3D(pa, pc, this->All[u], this->All[v]) == 0 &&
          this->CrossInPlane(a, c, u, v))
        {
          p = u;
          q = v;
        }
      }
    }
  }
  if (p < 0)
  {
    return false;
  }
  Id previous = a;
  std::vector<Id> tets, ring;
  while (crossing.size() < RecoveryMesh::MaximumRing)
  {
    crossing.push_back({ p, q });
    std::size_t ix, iy;
    bool open;
    if (!this->PlanarApexes(p, q, previous, tets, ring, ix, iy, open))
    {
      return false;
    }
    const Id x = ring[ix] == previous ? ring[iy] : ring[ix];
    if (x == c)
    {
      return true;
    }
    // a-c leaves the triangle (p, q, x) through the side whose ends it separates.
    const int side = exact::CoplanarOrientation(pa, pc, this->All[x], this->All[p]);
    if (side == 0 || exact::CoplanarOrientation(pa, pc, this->All[x], this->All[q]) == 0)
    {
      return false; // a vertex on a-c
    }
    previous = side < 0 ? q : p;
    (side < 0 ? q : p) = x;
  }
  return false;
}

bool RecoveredTriangulation::Impl::FillPlanarSide(Id p, Id q, Id x, Id y,
  const std::vector<Id>& ring, std::size_t from, std::size_t to, std::vector<Tet>& out,
  std::vector<Vec3>& points, bool withPoint)
{
  const std::size_t n = ring.size();
  // Facing into the side: the vertex opposite the face lies on its positive side.
  auto facing = [&](Tri f, Id inside) {
    if (exact::Orient3D(this->All[f[0]], this->All[f[1]], this->All[f[2]], this->All[inside]) < 0)
    {
      std::swap(f[0], f[1]);
    }
    return f;
  };
  std::vector<Tri> faces;
  for (std::size_t k = from; k != to; k = (k + 1) % n)
  {
    const Id u = ring[k], w = ring[(k + 1) % n];
    faces.push_back(facing(Tri{ p, u, w }, q));
    faces.push_back(facing(Tri{ q, u, w }, p));
  }
  const Id inner = ring[(from + 1) % n];
  faces.push_back(facing(Tri{ x, y, p }, inner));
  faces.push_back(facing(Tri{ x, y, q }, inner));
  if (PolyhedronFiller(this->All, faces).Fill(out))
  {
    return true;
  }
  if (!withPoint)
  {
    return false;
  }
  const Id point = static_cast<Id>(this->All.size() + points.size());
  // Copies: the search below appends to All.
  const Vec3 pp = this->All[p], pq = this->All[q];
  auto cone = [&](const Vec3& apex) {
    out.clear();
    for (const Tri& f : faces)
    {
      out.push_back(Tet{ f[0], f[1], f[2], point });
    }
    points.push_back(apex);
    return true;
  };
  // A side is often a Schönhardt prism: on a capped cylinder every two vertical edges are
  // coplanar, and the diagonals of the prism's three quads turn the same way. Its kernel then
  // takes one point (the paper's own remedy for such a prism), coned to every face.
  Vec3 centre;
  if (KernelCentre(this->All, faces, centre))
  {
    bool flat = false;
    for (const Tri& f : faces)
    {
      flat = flat || RadiusRatio(this->All[f[0]], this->All[f[1]], this->All[f[2]], centre) < FlatCone;
    }
    if (!flat)
    {
      return cone(centre);
    }
  }
  // Where the kernel is thinner than that (an LV capped flat by vtkFillHolesFilter: the wedge
  // between the two caps' rims, 1e-3 of its size deep) the search with one point among the
  // side's vertices: the kernel's centre at any depth, else a centroid of the side's tets.
  std::vector<Vec3> tries;
  if (KernelCentre(this->All, faces, centre, 0.0))
  {
    tries.push_back(centre);
  }
  for (std::size_t k = from; k != to; k = (k + 1) % n)
  {
    const Vec3 u = this->All[ring[k]], w = this->All[ring[(k + 1) % n]];
    Vec3 c;
    for (int i = 0; i < 3; ++i)
    {
      c[i] = (pp[i] + pq[i] + u[i] + w[i]) / 4.0;
    }
    tries.push_back(c);
  }
  // The search reads the point from All: it goes there for the search only, under the id the
  // caller will give it (when no other point of this flip is pending).
  for (std::size_t k = 0; k < tries.size() && points.empty(); ++k)
  {
    this->All.push_back(tries[k]);
    const bool filled = PolyhedronFiller(this->All, faces, { point }).Fill(out);
    this->All.pop_back();
    if (filled)
    {
      points.push_back(tries[k]);
      return true;
    }
  }
  out.clear();
  return false;
}

bool RecoveredTriangulation::Impl::RecoverInPlane(Id a, Id c, Id face0)
{
  std::vector<std::array<Id, 2>> crossing;
  if (this->Mesh.Find(a, c) >= 0 || !this->CrossingInPlane(a, c, crossing))
  {
    return false;
  }
  const Vec3 &pa = this->All[a], &pc = this->All[c];
  // Whether the shell face lies in the plane, and so tells which side is outside the shell.
  const Tri& face = this->Faces[face0];
  const Vec3& p0 = this->All[crossing[0][0]];
  const bool faceInPlane = exact::Orient3D(pa, pc, p0, this->All[face[0]]) == 0 &&
    exact::Orient3D(pa, pc, p0, this->All[face[1]]) == 0 &&
    exact::Orient3D(pa, pc, p0, this->All[face[2]]) == 0;
  // Sloan's queue: an edge whose quad is not convex waits at the back until its neighbours'
  // flips make it so; a flip whose new edge still crosses a-c puts that one at the back.
  // A whole round of the queue without a flip changes nothing: the next would be the same.
  std::deque<std::array<Id, 2>> queue(crossing.begin(), crossing.end());
  const std::size_t limit = 4 * crossing.size() * crossing.size() + 16;
  std::vector<Id> tets, ring;
  std::size_t idle = 0;
  for (std::size_t step = 0; !queue.empty() && step < limit && idle <= queue.size(); ++step)
  {
    const auto [p, q] = queue.front();
    queue.pop_front();
    std::size_t ix, iy;
    bool open;
    if (!this->PlanarApexes(p, q, a, tets, ring, ix, iy, open))
    {
      return false;
    }
    const Id x = ring[ix], y = ring[iy];
    std::vector<Tet> added;
    if (this->CrossInPlane(x, y, p, q))
    {
      RingTriangulation triangulation(this->All, ring, p, q);
      if (open || !(triangulation.Best(ix, iy, added) > 0.0 && triangulation.Best(iy, ix, added) > 0.0))
      {
        // Not both sides by cones over p and q: each side on its own. The side the plane's
        // shell faces face away from is outside the shell, and what fills it is discarded:
        // it keeps a filling from its own vertices, else it is left empty (a hole outside the
        // shell, as the cavity step leaves). Without such a face both sides are filled.
        added.clear();
        const std::size_t n = ring.size();
        const bool firstOutside = faceInPlane &&
          exact::Orient3D(this->All[face[0]], this->All[face[1]], this->All[face[2]],
            this->All[ring[(ix + 1) % n]]) > 0;
        const std::size_t inFrom = firstOutside ? iy : ix, inTo = firstOutside ? ix : iy;
        // An open ring's gap lies between its last vertex and its first: on the outside.
        const bool gapInside = open && (!faceInPlane || inFrom > inTo);
        std::vector<Tet> inside, other;
        std::vector<Vec3> points;
        auto fill = [&](std::size_t from, std::size_t to, std::vector<Tet>& out) {
          return triangulation.Best(from, to, out) > 0.0 ||
            (out.clear(), this->FillPlanarSide(p, q, x, y, ring, from, to, out, points));
        };
        bool done = !gapInside && fill(inFrom, inTo, inside);
        if (done && faceInPlane)
        {
          if (!open && !(triangulation.Best(inTo, inFrom, other) > 0.0))
          {
            other.clear();
            if (!this->FillPlanarSide(p, q, x, y, ring, inTo, inFrom, other, points, false))
            {
              other.clear();
            }
          }
        }
        else if (done)
        {
          done = fill(inTo, inFrom, other);
        }
        if (done)
        {
          added = inside;
          added.insert(added.end(), other.begin(), other.end());
          for (const Vec3& point : points)
          {
            this->All.push_back(point);
            this->Mesh.Incident.emplace_back();
            ++this->Stats.steinerPoints;
          }
        }
      }
    }
    if (added.empty())
    {
      queue.push_back({ p, q });
      ++idle;
      continue;
    }
    idle = 0;
    this->Mesh.Replace(tets, added);
    if (x != a && x != c && y != a && y != c && this->CrossInPlane(a, c, x, y))
    {
      queue.push_back({ x, y });
    }
  }
  return this->Mesh.Find(a, c) >= 0;
}

bool RecoveredTriangulation::Impl::RemoveRingEdge(Id p, Id q, Id a, Id c,
  const std::vector<Id>& tets, const std::vector<Id>& ring, std::size_t ia, std::size_t ic,
  bool beyondMayStayEmpty)
{
  RingTriangulation triangulation(this->All, ring, p, q);
  std::vector<Tet> added;
  if (triangulation.Best(ia, ic, added) > 0.0 && triangulation.Best(ic, ia, added) > 0.0)
  {
    this->Mesh.Replace(tets, added);
    return true;
  }
  // Not the whole ring: only its part on one side of a-c (from a to c in ring order, or from c
  // to a), closed by the tet (p, q, a, c) that keeps p-q. That tet is the sliver of the four
  // points, on the side of a-c the removed part is not on (on the shared ico-l the whole ring
  // recovers none of the 1568 missing edges, this step 1348: the ring reaches across the blood
  // pool there).
  const int o = exact::Orient3D(this->All[p], this->All[q], this->All[a], this->All[c]);
  if (o == 0)
  {
    return false;
  }
  const Tet sliver = o > 0 ? Tet{ p, q, a, c } : Tet{ p, q, c, a };
  const std::size_t from = o > 0 ? ia : ic, to = o > 0 ? ic : ia;
  std::vector<Id> removed;
  for (std::size_t k = from; k != to; k = (k + 1) % ring.size())
  {
    removed.push_back(tets[k]);
  }
  added.clear();
  if (triangulation.Best(from, to, added) <= 0.0)
  {
    added.clear();
    if (!beyondMayStayEmpty && !this->FillBeyondSliver(removed, tets, sliver, added))
    {
      return false;
    }
  }
  added.push_back(sliver);
  this->Mesh.Replace(removed, added);
  return true;
}

bool RecoveredTriangulation::Impl::RecoverIntoHole(EdgeKey edge, Id face0, Id face1)
{
  Id a, b, c, d;
  if (!this->MissingQuad(edge, face0, face1, a, b, c, d))
  {
    return false;
  }
  const Tri& face = this->Faces[face0];
  if (this->IsShellEdge(MakeEdgeKey(b, d)) || this->Mesh.Find(b, d) < 0)
  {
    return false;
  }
  const int o = exact::Orient3D(this->All[b], this->All[d], this->All[a], this->All[c]);
  const bool sliverInside =
    exact::Orient3D(this->All[face[0]], this->All[face[1]], this->All[face[2]], this->All[d]) < 0;
  if (o == 0 || !sliverInside)
  {
    return false;
  }
  // Both faces of the sliver over b-d: faces of a kept tet across them from the sliver, with a
  // hole on the sliver's side.
  for (Id x : { a, c })
  {
    const Id t = this->Mesh.Find(b, d, x);
    if (t < 0)
    {
      return false;
    }
    const Tet& k = this->Mesh.T[t];
    const auto opposite = static_cast<std::size_t>(std::find_if(k.begin(), k.end(), [&](Id v) {
      return v != b && v != d && v != x;
    }) - k.begin());
    // The sliver's fourth vertex over (b, d, a) is c, on side o; over (b, d, c) it is a, on -o.
    const int across = x == a ? -o : o;
    if (this->Mesh.N[t][opposite] >= 0 ||
      exact::Orient3D(this->All[b], this->All[d], this->All[x], this->All[k[opposite]]) != across)
    {
      return false;
    }
  }
  // The other tets around b-d must lie between those two faces on the sliver's side (every ring
  // vertex strictly inside the sliver's wedge at b-d), reaching across the two shell faces:
  // outside the shell, where a hole may stay. They go.
  std::vector<Id> removed;
  std::set<Id> seen;
  const std::vector<Id> around = this->Mesh.Incident[b];
  for (Id t : around)
  {
    if (!this->Mesh.Alive[t] || !RecoveryMesh::Has(this->Mesh.T[t], d) || seen.count(t))
    {
      continue;
    }
    std::vector<Id> tets, ring;
    if (this->Mesh.Ring(t, b, d, tets, ring) != RecoveryMesh::RingShape::Open)
    {
      return false;
    }
    seen.insert(tets.begin(), tets.end());
    if (std::find(ring.begin(), ring.end(), a) != ring.end() ||
      std::find(ring.begin(), ring.end(), c) != ring.end())
    {
      continue; // the kept side
    }
    for (Id r : ring)
    {
      if (exact::Orient3D(this->All[b], this->All[d], this->All[a], this->All[r]) != o ||
        exact::Orient3D(this->All[b], this->All[d], this->All[c], this->All[r]) != -o)
      {
        return false;
      }
    }
    removed.insert(removed.end(), tets.begin(), tets.end());
  }
  this->Mesh.Replace(removed, { o > 0 ? Tet{ b, d, a, c } : Tet{ b, d, c, a } });
  return true;
}

bool RecoveredTriangulation::Impl::RecoverFace(Id face)
{
  const Tri f = this->Faces[face];
  if (this->Mesh.Find(f[0], f[1], f[2]) >= 0)
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    if (this->Mesh.Find(f[k], f[(k + 1) % 3]) < 0)
    {
      return false; // an edge missing: the edge steps' business
    }
  }
  // An edge of the cells with no end at a corner meets the face's edges (edges of the cells)
  // nowhere, so where it meets the face at all it pierces its inside: the closed test does.
  auto pierces = [&](Id p, Id q) {
    return exact::SegmentTriangleIntersect(
      this->All[p], this->All[q], this->All[f[0]], this->All[f[1]], this->All[f[2]]);
  };
  std::vector<Id> tets, ring, pqTets, pqRing;
  for (int k = 0; k < 3; ++k)
  {
    const Id u = f[k], v = f[(k + 1) % 3];
    if (this->Mesh.Ring(this->Mesh.Find(u, v), u, v, tets, ring) == RecoveryMesh::RingShape::None)
    {
      continue;
    }
    // tets[m] is (u, v, ring[m], ring[m + 1]): its edge ring[m]-ring[m + 1] is in u-v's link.
    for (std::size_t m = 0; m < tets.size(); ++m)
    {
      const Id p = ring[m], q = ring[(m + 1) % ring.size()];
      if (p == f[0] || p == f[1] || p == f[2] || q == f[0] || q == f[1] || q == f[2] || !pierces(p, q))
      {
        continue;
      }
      if (this->Mesh.Ring(this->Mesh.Find(p, q), p, q, pqTets, pqRing) != RecoveryMesh::RingShape::Closed)
      {
        continue;
      }
      std::array<std::size_t, 3> at{};
      bool all = true;
      for (int corner = 0; corner < 3 && all; ++corner)
      {
        at[corner] = static_cast<std::size_t>(std::find(pqRing.begin(), pqRing.end(), f[corner]) - pqRing.begin());
        all = at[corner] < pqRing.size();
      }
      if (!all)
      {
        continue;
      }
      std::sort(at.begin(), at.end());
      RingTriangulation triangulation(this->All, pqRing, p, q);
      std::vector<Tet> added;
      if (triangulation.BestWith(at[0], at[1], at[2], added) > 0.0)
      {
        this->Mesh.Replace(pqTets, added);
        return true;
      }
    }
  }
  return false;
}

bool RecoveredTriangulation::Impl::RecoverByLinkEdge(EdgeKey edge, Id face0, Id face1)
{
  Id a, b, c, d;
  if (!this->MissingQuad(edge, face0, face1, a, b, c, d))
  {
    return false;
  }
  std::set<EdgeKey> candidates; // in key order: the result does not depend on the lists' order
  const std::vector<Id> around = this->Mesh.Incident[a]; // Find dropped the dead entries
  for (Id t : around)
  {
    const Tet& k = this->Mesh.T[t];
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        const Id p = k[i], q = k[j];
        if (p != a && q != a && p != c && q != c && !this->IsShellEdge(MakeEdgeKey(p, q)) &&
          this->Mesh.Find(c, p, q) >= 0)
        {
          candidates.insert(MakeEdgeKey(p, q));
        }
      }
    }
  }
  for (const EdgeKey e : candidates)
  {
    const Id p = static_cast<Id>(e >> 32), q = static_cast<Id>(e & 0xffffffffu);
    const Id t = this->Mesh.Find(p, q);
    std::vector<Id> tets, ring;
    if (t < 0 || this->Mesh.Ring(t, p, q, tets, ring) != RecoveryMesh::RingShape::Closed)
    {
      continue;
    }
    const auto ia = static_cast<std::size_t>(std::find(ring.begin(), ring.end(), a) - ring.begin());
    const auto ic = static_cast<std::size_t>(std::find(ring.begin(), ring.end(), c) - ring.begin());
    // Which side of the shell the part beyond the sliver lies on is not known here (p and q are
    // not the faces' apexes): it is always filled.
    if (ia != ring.size() && ic != ring.size() &&
      this->RemoveRingEdge(p, q, a, c, tets, ring, ia, ic, false))
    {
      return true;
    }
  }
  return false;
}

namespace
{
// The vertex of `f` not in `g`.
Id Apex(const Tri& f, const Tri& g)
{
  for (Id v : f)
  {
    if (std::find(g.begin(), g.end(), v) == g.end())
    {
      return v;
    }
  }
  return -1;
}
}

bool RecoveredTriangulation::Impl::Meeting(
  const std::vector<Tri>& faces, std::size_t limit, std::vector<Id>& found)
{
  // A tet strictly on one side of q's plane has no face that meets q, unless q is one of them:
  // up to four orientations instead of up to twelve in the face tests. On seg/u2 that settles
  // half of the tet-face pairs asked (314 000 of 600 000).
  auto meets = [&](Id t) {
    const Tet& tet = this->Mesh.T[t];
    for (const Tri& q : faces)
    {
      const auto onQ = std::count_if(tet.begin(), tet.end(),
        [&q](Id v) { return v == q[0] || v == q[1] || v == q[2]; });
      if (onQ == 3)
      {
        return true; // q is a face of the tet
      }
      const Vec3 &a = this->All[q[0]], &b = this->All[q[1]], &c = this->All[q[2]];
      if (exact::TetBesideTriangle(
            tet, q, [&](Id w) { return exact::Orient3D(a, b, c, this->All[w]); }))
      {
        continue;
      }
      for (int i = 0; i < 4; ++i)
      {
        if (exact::TrianglesConflict(this->All, OutwardFace(tet, i), q))
        {
          return true;
        }
      }
    }
    return false;
  };
  // From the tets at the faces' vertices through the faces of the tets found.
  found.clear();
  std::deque<Id> queue;
  auto visit = [&](Id t) {
    if (t >= 0 && this->Mesh.Alive[t] && std::find(found.begin(), found.end(), t) == found.end() &&
      meets(t))
    {
      found.push_back(t);
      queue.push_back(t);
    }
  };
  for (const Tri& q : faces)
  {
    for (Id v : q)
    {
      this->Mesh.Find(v, v); // drops the dead entries
      for (Id t : this->Mesh.Incident[v])
      {
        visit(t);
      }
    }
  }
  while (!queue.empty() && found.size() <= limit)
  {
    const Id t = queue.front();
    queue.pop_front();
    for (Id n : this->Mesh.N[t])
    {
      visit(n);
    }
  }
  std::sort(found.begin(), found.end());
  return found.size() <= limit;
}

bool RecoveredTriangulation::Impl::RecoverByCavity(Id face0, Id face1)
{
  const Tri quad[2] = { this->Faces[face0], this->Faces[face1] };
  std::vector<Id> removed;
  if (!this->Meeting({ quad[0], quad[1] }, MaximumCavity, removed) || removed.empty())
  {
    return false;
  }
  // Which side of the two faces a vertex is on: -1 inside the shell, +1 outside, 0 not clear.
  // The quad's own vertices are on neither; a face of only those (over the other diagonal b-d)
  // is on the side of the sliver.
  const Id b = Apex(quad[0], quad[1]), d = Apex(quad[1], quad[0]);
  const int sliverSide =
    exact::Orient3D(this->All[quad[0][0]], this->All[quad[0][1]], this->All[quad[0][2]], this->All[d]);
  if (sliverSide == 0)
  {
    return false;
  }
  auto onQuad = [&](Id v) {
    return std::find(quad[0].begin(), quad[0].end(), v) != quad[0].end() || v == d;
  };
  auto side = [&](Id v) {
    const int o0 = exact::Orient3D(this->All[quad[0][0]], this->All[quad[0][1]], this->All[quad[0][2]], this->All[v]);
    const int o1 = exact::Orient3D(this->All[quad[1][0]], this->All[quad[1][1]], this->All[quad[1][2]], this->All[v]);
    return o0 + o1 < 0 && o0 <= 0 && o1 <= 0 ? -1 : (o0 + o1 > 0 && o0 >= 0 && o1 >= 0 ? 1 : 0);
  };
  // All of it outside, the sliver inside: the sliver alone replaces it (what else it held
  // outside stays empty, as in RecoverEdge), when each of its two faces over b-d is a face of a
  // tet that stays: otherwise what lay below the sliver would become a hole inside the shell.
  if (sliverSide < 0)
  {
    bool outside = true;
    for (Id r : removed)
    {
      for (Id v : this->Mesh.T[r])
      {
        outside = outside && (onQuad(v) || side(v) > 0);
      }
    }
    Id ends[2], n = 0; // the edge's ends: quad[0] but b
    for (Id v : quad[0])
    {
      if (v != b)
      {
        ends[n++] = v;
      }
    }
    const Id a = ends[0], c = ends[1];
    for (Id apex : { a, c })
    {
      bool kept = false;
      this->Mesh.Find(b, b); // drops the dead entries
      for (Id t : this->Mesh.Incident[b])
      {
        kept = kept ||
          (RecoveryMesh::Has(this->Mesh.T[t], d) && RecoveryMesh::Has(this->Mesh.T[t], apex) &&
            !std::binary_search(removed.begin(), removed.end(), t));
      }
      outside = outside && kept;
    }
    if (outside)
    {
      const int o = exact::Orient3D(this->All[b], this->All[d], this->All[a], this->All[c]);
      this->Mesh.Replace(removed, { o > 0 ? Tet{ b, d, a, c } : Tet{ b, d, c, a } });
      return true;
    }
  }
  return this->ReplaceInsideOfCut({ quad[0], quad[1] }, removed, { MakeEdgeKey(b, d) }, sliverSide);
}

bool RecoveredTriangulation::Impl::RecoverPatch(const std::vector<Id>& patch)
{
  std::vector<Tri> faces;
  for (Id i : patch)
  {
    faces.push_back(this->Faces[i]);
  }
  std::vector<Id> removed;
  if (!this->Meeting(faces, MaximumPatchCavity, removed) || removed.empty())
  {
    return false;
  }
  return this->ReplaceInsideOfCut(faces, removed, {}, 0) || this->ReplaceInsideBySides(faces, removed);
}

bool RecoveredTriangulation::Impl::ReplaceInsideOfCut(
  const std::vector<Tri>& patch, std::vector<Id> removed, std::set<EdgeKey> outline, int patchOnlySide)
{
  auto onPatch = [&](Id v) {
    for (const Tri& q : patch)
    {
      if (std::find(q.begin(), q.end(), v) != q.end())
      {
        return true;
      }
    }
    return false;
  };
  // -1 inside the shell, +1 outside, 0 not clear: on the same side of every patch face's plane
  // (or in it) and not in all of them.
  auto sideOf = [&](const Vec3& p) {
    bool below = false, above = false;
    for (const Tri& q : patch)
    {
      const int o = exact::Orient3D(this->All[q[0]], this->All[q[1]], this->All[q[2]], p);
      below = below || o < 0;
      above = above || o > 0;
    }
    return below == above ? 0 : (below ? -1 : 1);
  };
  // The cavity's faces (facing in), split into the two sides where they meet along the patch's
  // edges; a shell face inside the cavity would be lost.
  std::vector<Tri> faces;
  std::vector<FaceKey> patchKeys;
  for (const Tri& q : patch)
  {
    patchKeys.push_back(FaceKey(q));
    for (int k = 0; k < 3; ++k)
    {
      outline.insert(MakeEdgeKey(q[k], q[(k + 1) % 3]));
    }
  }
  for (Id r : removed)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Tri f = OutwardFace(this->Mesh.T[r], i);
      if (!std::binary_search(removed.begin(), removed.end(), this->Mesh.N[r][i]))
      {
        faces.push_back({ f[0], f[2], f[1] });
      }
      else if (this->IsShellFace(FaceKey(f)) &&
        std::find(patchKeys.begin(), patchKeys.end(), FaceKey(f)) == patchKeys.end())
      {
        return false;
      }
    }
  }
  std::vector<int> component;
  std::vector<int> vote(static_cast<std::size_t>(ConnectedParts(faces, outline, component)), 0);
  auto cast = [&](int c, int sd) {
    if (sd == 0)
    {
      return true;
    }
    if (vote[c] != 0 && vote[c] != sd)
    {
      return false; // a side of both kinds: not a clean cut
    }
    vote[c] = sd;
    return true;
  };
  std::vector<char> cut(vote.size(), 0); // the side reaches the patch's outline
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    const Tri& g = faces[f];
    for (int k = 0; k < 3; ++k)
    {
      cut[component[f]] = cut[component[f]] || outline.count(MakeEdgeKey(g[k], g[(k + 1) % 3]));
    }
    if (onPatch(g[0]) && onPatch(g[1]) && onPatch(g[2]))
    {
      // A face of the patch's vertices only (over an edge crossing it): the side of its centre,
      // unless the caller knows it (the quad's sliver).
      int side = patchOnlySide;
      if (side == 0)
      {
        Vec3 centre;
        for (int k = 0; k < 3; ++k)
        {
          centre[k] = (this->All[g[0]][k] + this->All[g[1]][k] + this->All[g[2]][k]) / 3.0;
        }
        side = sideOf(centre);
      }
      if (!cast(component[f], side))
      {
        return false;
      }
    }
    for (Id v : g)
    {
      if (!onPatch(v) && !cast(component[f], sideOf(this->All[v])))
      {
        return false;
      }
    }
  }
  // The inside part: its faces and the patch seen from it. A side that does not reach the
  // outline is an island of kept tets the cavity surrounds, which only the quad's cut has been
  // measured to vote right; for a patch it is refused.
  std::vector<Tri> inside;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    if (vote[component[f]] == 0 || (patchOnlySide == 0 && !cut[component[f]]))
    {
      return false;
    }
    if (vote[component[f]] < 0)
    {
      inside.push_back(faces[f]);
      for (Id v : faces[f])
      {
        if (this->Corner(v))
        {
          return false;
        }
      }
    }
  }
  for (const Tri& q : patch)
  {
    inside.push_back({ q[0], q[2], q[1] });
  }
  if (!ClosedSurface(inside))
  {
    return false;
  }
  return this->FillInside(patch, inside, removed);
}

bool RecoveredTriangulation::Impl::FillInside(
  const std::vector<Tri>& patch, std::vector<Tri>& inside, std::vector<Id>& removed)
{
  const std::vector<Tri> start = inside;
  // Filled as it is, else with the tets next to it inside (one layer, then two), as in
  // FillBeyondSliver.
  std::vector<Id> grown;
  for (int level = 0; level <= GrowthLevels; ++level)
  {
    if (level > 0 && !this->GrowPart(inside, removed, grown))
    {
      break;
    }
    std::vector<Tet> added;
    std::uint64_t dead = 0;
    bool filled = PolyhedronFiller(this->All, inside).Fill(added, &dead) ||
      this->ConeFromKernel(inside, added);
    if (!filled && inside.size() <= PolyhedronFiller::MaximumFaces) // else no search takes it
    {
      std::vector<Vec3> tries;
      this->AddCentroids(grown, tries);
      this->AddCentroids(removed, tries);
      auto inPart = [&](const Vec3& p) {
        if (this->InsideOneOf(grown, p))
        {
          return true;
        }
        for (const Tri& q : patch)
        {
          if (exact::Orient3D(this->All[q[0]], this->All[q[1]], this->All[q[2]], p) >= 0)
          {
            return false;
          }
        }
        return this->InsideOneOf(removed, p);
      };
      filled = this->FillWithPoints(inside, dead, tries, inPart, added);
    }
    if (filled)
    {
      removed.insert(removed.end(), grown.begin(), grown.end());
      this->Mesh.Replace(removed, added);
      return true;
    }
  }
  // None of that: one new point, and the kept tets (inside the shell) beyond every face it does
  // not see join the part until it sees them all.
  return this->GrowToStar(start, removed);
}

bool RecoveredTriangulation::Impl::ReplaceInsideBySides(
  const std::vector<Tri>& patch, std::vector<Id> removed)
{
  std::vector<FaceKey> patchKeys;
  for (const Tri& q : patch)
  {
    patchKeys.push_back(FaceKey(q));
  }
  for (int round = 0; round <= MaximumPinchRounds; ++round)
  {
    // The cavity's faces, facing in, each on one side of the shell (-1 inside): a face of a kept
    // tet lies wholly on one side unless a kept tet there meets a shell face still missing
    // elsewhere (no kept tet meets the patch's), so three points of it must agree; a face at a hole is
    // outside; a shell face is inside when it faces the cavity against its own orientation (out
    // of the shell). A side wrong all the same leaves a hole or an overlap that the check of
    // the recovered cells (Inside) refuses.
    std::vector<Tri> inside;
    for (Id r : removed)
    {
      for (int i = 0; i < 4; ++i)
      {
        const Tri f = OutwardFace(this->Mesh.T[r], i);
        const Id n = this->Mesh.N[r][i];
        const FaceKey key(f);
        const bool shell = this->IsShellFace(key);
        if (std::binary_search(removed.begin(), removed.end(), n))
        {
          if (shell && std::find(patchKeys.begin(), patchKeys.end(), key) == patchKeys.end())
          {
            return false;
          }
          continue;
        }
        const Tri g{ f[0], f[2], f[1] };
        int side = 0;
        if (shell)
        {
          side = this->ShellFaceTurnedOver(g) ? -1 : 1;
        }
        else if (n < 0)
        {
          side = 1;
        }
        else
        {
          for (const Vec3& w : { Vec3{ 1.0 / 3, 1.0 / 3, 1.0 / 3 }, Vec3{ 0.6, 0.3, 0.1 }, Vec3{ 0.1, 0.6, 0.3 } })
          {
            Vec3 p;
            for (int k = 0; k < 3; ++k)
            {
              p[k] = w[0] * this->All[g[0]][k] + w[1] * this->All[g[1]][k] + w[2] * this->All[g[2]][k];
            }
            const int s = -this->SideOfShell(p); // -1 inside, as for the faces above
            if (s == 0 || (side != 0 && s != side))
            {
              return false;
            }
            side = s;
          }
        }
        if (side < 0)
        {
          for (Id v : g)
          {
            if (this->Corner(v))
            {
              return false;
            }
          }
          inside.push_back(g);
        }
      }
    }
    for (const Tri& q : patch)
    {
      inside.push_back({ q[0], q[2], q[1] });
    }
    // Where the removed tets meet the kept ones only along an edge (the cavity pinched there),
    // that edge has two pairs of faces: the tets around it join the cavity.
    const std::vector<Id> more = this->AroundPinches(inside, removed);
    if (more.empty())
    {
      return ClosedSurface(inside) && this->FillInside(patch, inside, removed);
    }
    removed.insert(removed.end(), more.begin(), more.end());
    std::sort(removed.begin(), removed.end());
    removed.erase(std::unique(removed.begin(), removed.end()), removed.end());
    if (removed.size() > MaximumPatchCavity)
    {
      return false;
    }
  }
  return false;
}

bool RecoveredTriangulation::Impl::GrowToStar(const std::vector<Tri>& inside, const std::vector<Id>& removed)
{
  auto fixed = [this](const Tri& f) { return this->IsShellFace(FaceKey(f)); };
  auto sees = [this](const Tri& f, const Vec3& p) {
    return exact::Orient3D(this->All[f[0]], this->All[f[1]], this->All[f[2]], p) > 0;
  };
  // Points to try: the removed tets' centroids and those of the tets beyond the part's faces,
  // each inside the shell and seeing every shell face of the part (those cannot move).
  std::vector<Id> from = removed;
  for (const Tri& f : inside)
  {
    if (!fixed(f))
    {
      const Id t = this->Beyond(f, removed);
      if (t >= 0)
      {
        from.push_back(t);
      }
    }
  }
  std::vector<Vec3> tries;
  for (Id t : from)
  {
    const Vec3 p = this->Centroid(t);
    bool ok = true;
    for (const Tri& f : inside)
    {
      ok = ok && (!fixed(f) || sees(f, p));
    }
    if (ok && this->SideOfShell(p) > 0)
    {
      tries.push_back(p);
    }
    if (tries.size() == MaximumStarTries)
    {
      break;
    }
  }
  for (const Vec3& p : tries)
  {
    std::vector<Tri> surface = inside;
    std::vector<Id> region = removed;
    std::vector<Id> added; // the tets that joined, in order
    bool failed = false;
    for (;;)
    {
      // A shell face p does not see stays: the kernel of the grown part may still be there.
      const auto blind = std::find_if(
        surface.begin(), surface.end(), [&](const Tri& f) { return !fixed(f) && !sees(f, p); });
      std::vector<Id> join;
      if (blind == surface.end())
      {
        // Seen all round; where the part is pinched at an edge, its tets there join too (they
        // may bring faces p does not see).
        join = this->AroundPinches(surface, region);
        if (join.empty())
        {
          break;
        }
      }
      else
      {
        join.push_back(this->Beyond(*blind, region));
      }
      for (Id t : join)
      {
        // Only tets inside the shell: one at a pinch may lie beyond it, touching along the edge.
        if (t < 0 || added.size() == MaximumStarGrowth || !this->Usable(t) ||
          this->SideOfShell(this->Centroid(t)) <= 0)
        {
          failed = true;
          break;
        }
        // t's faces facing into t: one the part has (facing out of t) closes, the others open.
        for (int i = 0; i < 4 && !failed; ++i)
        {
          const Tri out = OutwardFace(this->Mesh.T[t], i);
          const Tri in{ out[0], out[2], out[1] };
          const auto there = std::find_if(surface.begin(), surface.end(),
            [&](const Tri& g) { return FaceKey(g) == FaceKey(out); });
          if (there != surface.end())
          {
            // A shell face of the part would end up inside it (GrowPart refuses that too).
            failed = failed || fixed(*there);
            surface.erase(there);
          }
          else
          {
            failed = this->Corner(in[0]) || this->Corner(in[1]) || this->Corner(in[2]) ||
              (this->IsShellFace(FaceKey(in)) && !this->ShellFaceTurnedOver(in));
            surface.push_back(in);
          }
        }
        region.insert(std::lower_bound(region.begin(), region.end(), t), t);
        added.push_back(t);
      }
      if (failed)
      {
        break;
      }
    }
    if (failed || !ClosedSurface(surface))
    {
      continue;
    }
    std::vector<Tet> cone;
    const bool seen =
      std::all_of(surface.begin(), surface.end(), [&](const Tri& f) { return sees(f, p); });
    if (seen ? this->ConeFrom(surface, p, cone) : this->ConeFromKernel(surface, cone))
    {
      this->Mesh.Replace(region, cone);
      return true;
    }
  }
  return false;
}

Id RecoveredTriangulation::Impl::Beyond(const Tri& f, const std::vector<Id>& region)
{
  const Id t = this->Mesh.Find(f[0], f[1], f[2]);
  if (t < 0)
  {
    return -1;
  }
  const Id n = this->Mesh.N[t][FaceIndexOf(this->Mesh.T[t], FaceKey(f))];
  for (Id u : { t, n })
  {
    if (u >= 0 && !std::binary_search(region.begin(), region.end(), u))
    {
      return u;
    }
  }
  return -1;
}

std::vector<Id> RecoveredTriangulation::Impl::AroundPinches(
  const std::vector<Tri>& surface, const std::vector<Id>& region)
{
  std::map<std::pair<Id, Id>, int> uses;
  for (const Tri& g : surface)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++uses[{ g[k], g[(k + 1) % 3] }];
    }
  }
  std::vector<Id> more;
  for (const auto& use : uses)
  {
    const auto back = uses.find({ use.first.second, use.first.first });
    if (use.second == 1 && back != uses.end() && back->second == 1)
    {
      continue;
    }
    if (use.first.first > use.first.second && back != uses.end())
    {
      continue; // the pair is seen once, from its lower end
    }
    const Id u = use.first.first, v = use.first.second;
    this->Mesh.Find(u, u); // drops the dead entries
    for (Id t : this->Mesh.Incident[u])
    {
      if (RecoveryMesh::Has(this->Mesh.T[t], v) && !std::binary_search(region.begin(), region.end(), t) &&
        std::find(more.begin(), more.end(), t) == more.end())
      {
        more.push_back(t);
      }
    }
  }
  return more;
}

bool RecoveredTriangulation::Impl::ShellFaceTurnedOver(const Tri& g)
{
  const std::vector<Id>& ids = this->FaceIdsByKey();
  const auto at = std::lower_bound(ids.begin(), ids.end(), FaceKey(g),
    [this](Id f, const FaceKey& key) { return FaceKey(this->Faces[f]) < key; });
  const Tri& s = this->Faces[*at];
  // The same cyclic order is the same orientation.
  return !((s[0] == g[0] && s[1] == g[1]) || (s[0] == g[1] && s[1] == g[2]) || (s[0] == g[2] && s[1] == g[0]));
}

bool RecoveredTriangulation::Impl::GrowPart(
  std::vector<Tri>& faces, const std::vector<Id>& removed, std::vector<Id>& grown)
{
  // The tets beyond the part's faces (not across a shell face) join it: each face it shares
  // with the part goes, its other faces come in.
  std::vector<Id> layer;
  for (const Tri& f : faces)
  {
    if (this->IsShellFace(FaceKey(f)))
    {
      continue;
    }
    const Id t = this->Mesh.Find(f[0], f[1], f[2]);
    Id beyond = -1;
    if (t >= 0)
    {
      const Id n = this->Mesh.N[t][FaceIndexOf(this->Mesh.T[t], FaceKey(f))];
      // The part is on f's positive side: the tet beyond has its fourth vertex on the other.
      for (Id u : { t, n })
      {
        if (u >= 0 && std::find(removed.begin(), removed.end(), u) == removed.end())
        {
          const Tet& k = this->Mesh.T[u];
          const Id apex = k[0] + k[1] + k[2] + k[3] - f[0] - f[1] - f[2];
          if (exact::Orient3D(this->All[f[0]], this->All[f[1]], this->All[f[2]], this->All[apex]) < 0)
          {
            beyond = u;
          }
        }
      }
    }
    if (this->Usable(beyond) && std::find(grown.begin(), grown.end(), beyond) == grown.end() &&
      std::find(layer.begin(), layer.end(), beyond) == layer.end())
    {
      layer.push_back(beyond);
    }
  }
  // A tet that shares a shell face with the part would take that face inside it.
  layer.erase(std::remove_if(layer.begin(), layer.end(),
                [&](Id g) {
                  for (int i = 0; i < 4; ++i)
                  {
                    const FaceKey key(OutwardFace(this->Mesh.T[g], i));
                    if (this->IsShellFace(key) &&
                      std::any_of(faces.begin(), faces.end(), [&key](const Tri& h) { return FaceKey(h) == key; }))
                    {
                      return true;
                    }
                  }
                  return false;
                }),
    layer.end());
  // Nor may two tets of the layer share one: the later would take it inside.
  std::vector<FaceKey> claimed;
  std::vector<Id> kept;
  for (Id g : layer)
  {
    std::vector<FaceKey> own;
    bool shares = false;
    for (int i = 0; i < 4; ++i)
    {
      const FaceKey key(OutwardFace(this->Mesh.T[g], i));
      if (this->IsShellFace(key))
      {
        shares = shares || std::find(claimed.begin(), claimed.end(), key) != claimed.end();
        own.push_back(key);
      }
    }
    if (!shares)
    {
      claimed.insert(claimed.end(), own.begin(), own.end());
      kept.push_back(g);
    }
  }
  layer = kept;
  if (layer.empty())
  {
    return false;
  }
  for (Id g : layer)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Tri f = OutwardFace(this->Mesh.T[g], i);
      const auto shared = std::find_if(
        faces.begin(), faces.end(), [&f](const Tri& h) { return FaceKey(h) == FaceKey(f); });
      if (shared != faces.end())
      {
        faces.erase(shared);
      }
      else
      {
        faces.push_back({ f[0], f[2], f[1] });
      }
    }
    grown.push_back(g);
  }
  return true;
}

bool RecoveredTriangulation::Impl::Inside(
  std::vector<Tet>& tets, bool aroundMissing, std::vector<TetNeighbours>* neighbours)
{
  // The cells on the inner side of the shell faces and what they reach without crossing one.
  // Reaching the outer side of a shell face or a box corner means the faces do not bound the
  // cells cleanly.
  tets.clear();
  if (!this->Ok || (this->Stats.missingFaces > 0 && !aroundMissing))
  {
    return false;
  }
  std::vector<char> label(this->Mesh.T.size(), 0); // 1 inside, 2 outside next to a shell face
  // Around a missing face the walls have a gap: every cell that meets one is left out (labelled
  // 3), so nothing reaches through it and what is left out is the gap the front closes.
  // The vertices of the missing faces: a hole (no cell) next to one is the gap's too.
  std::vector<char> nearGap(aroundMissing ? this->All.size() : 0, 0);
  if (aroundMissing)
  {
    for (const Tri& f : this->Faces)
    {
      if (this->Mesh.Find(f[0], f[1], f[2]) < 0)
      {
        for (Id v : f)
        {
          nearGap[v] = 1;
        }
        std::vector<Id> meeting;
        this->Meeting({ f }, this->Mesh.T.size(), meeting);
        for (Id t : meeting)
        {
          label[t] = 3;
        }
      }
    }
  }
  std::deque<Id> queue;
  // Which faces of each cell are shell faces (bit i: the face opposite vertex i), found here once:
  // a hash lookup per face of every inside cell was a twentieth of the Delaunay start on land-xl.
  std::vector<unsigned char> shellFace(this->Mesh.T.size(), 0);
  for (const Tri& f : this->Faces)
  {
    const Id t = this->Mesh.Find(f[0], f[1], f[2]);
    if (t < 0)
    {
      continue; // missing (aroundMissing)
    }
    const int i = FaceIndexOf(this->Mesh.T[t], FaceKey(f));
    const Id other = this->Mesh.N[t][i];
    shellFace[t] |= static_cast<unsigned char>(1 << i);
    const int j = other >= 0 ? FaceIndexOf(this->Mesh.T[other], FaceKey(f)) : -1;
    if (j >= 0)
    {
      shellFace[other] |= static_cast<unsigned char>(1 << j);
    }
    const bool inner =
      exact::Orient3D(this->All[f[0]], this->All[f[1]], this->All[f[2]], this->All[this->Mesh.T[t][i]]) < 0;
    const Id in = inner ? t : other, out = inner ? other : t;
    if ((in >= 0 && label[in] == 2) || (out >= 0 && label[out] == 1))
    {
      return false;
    }
    if (out >= 0 && label[out] != 3)
    {
      label[out] = 2;
    }
    if (in < 0)
    {
      // A hole on the inner side: the gap's (below) where the face touches a missing one.
      if (aroundMissing && (nearGap[f[0]] || nearGap[f[1]] || nearGap[f[2]]))
      {
        continue;
      }
      return false;
    }
    if (label[in] == 0)
    {
      label[in] = 1;
      queue.push_back(in);
    }
  }
  std::vector<Id> inside;
  while (!queue.empty())
  {
    const Id t = queue.front();
    queue.pop_front();
    if (!this->Usable(t))
    {
      return false;
    }
    inside.push_back(t);
    for (int i = 0; i < 4; ++i)
    {
      if (shellFace[t] & (1 << i))
      {
        continue;
      }
      const Id n = this->Mesh.N[t][i];
      // A hole an earlier recovery left outside the shell has no cells; where a face stayed
      // missing it can reach in through the gap (on r02 and r06 of scripts/
      // segmentation_cases.py: one cell across the face, the rest of its neighbourhood
      // emptied): next to a missing face's vertex it is the gap's, like the cells that meet
      // the face. Anywhere else it is a hole inside the shell, and the cells are refused.
      if (n < 0 && aroundMissing)
      {
        const Tri f = OutwardFace(this->Mesh.T[t], i);
        if (nearGap[f[0]] || nearGap[f[1]] || nearGap[f[2]])
        {
          continue;
        }
      }
      if (n < 0 || label[n] == 2)
      {
        return false;
      }
      if (label[n] == 0)
      {
        label[n] = 1;
        queue.push_back(n);
      }
    }
  }
  std::sort(inside.begin(), inside.end());
  tets.reserve(tets.size() + inside.size());
  for (Id t : inside)
  {
    tets.push_back(this->Mesh.T[t]);
  }
  // The cells were edited in place; before they are the mesh, the independent checker decides
  // (orientation, faces shared by at most two tets on opposite sides, the boundary exactly the
  // shell's faces, the volume). Around missing faces the boundary is not the shell's yet: what
  // must hold there is the rest (positive, no face overused or folded, no shell face taken from
  // outside) and a volume short of the shell's; the front closes the gap and checks what it adds.
  const ValidationReport report = ValidateMesh(this->All, tets, this->Faces);
  const bool sound = aroundMissing
    ? report.nonPositiveTets == 0 && report.overusedFaces == 0 && report.foldedFaces == 0 &&
      report.misorientedBoundaryFaces == 0 && report.meshVolume < report.shellVolume
    : report.valid;
  if (!sound)
  {
    tets.clear();
    return false;
  }
  if (neighbours)
  {
    std::vector<Id> index(this->Mesh.T.size(), -1);
    for (std::size_t k = 0; k < inside.size(); ++k)
    {
      index[inside[k]] = static_cast<Id>(k);
    }
    neighbours->assign(inside.size(), { -1, -1, -1, -1 });
    for (std::size_t k = 0; k < inside.size(); ++k)
    {
      for (int i = 0; i < 4; ++i)
      {
        const Id n = this->Mesh.N[inside[k]][i];
        (*neighbours)[k][i] = n >= 0 ? index[n] : -1;
      }
    }
  }
  for (Tet& t : tets)
  {
    for (Id& v : t)
    {
      v = this->Outside(v);
    }
  }
  return true;
}

RecoveredTriangulation::RecoveredTriangulation(const std::vector<Vec3>& points,
  const std::vector<Tri>& faces, const std::function<bool()>& abort, int axes, bool outsidePoints)
  : P(std::make_unique<Impl>(points, faces, abort, axes, outsidePoints))
{
  // The points outside change the cells wherever their circumspheres reach that far (flat cells
  // on cocircular points), and on symmetric shells they can leave faces missing that the plain
  // cells give (capped cylinders with 40 points per ring): there the plain start is taken, as it
  // comes (the retry variants after it were measured on it), not compared with the one it
  // replaces. The old one goes first, so the peak holds one of them.
  if (this->P->WithOutsidePoints() && (!this->P->Ok || this->P->Stats.missingFaces > 0) &&
    !(abort && abort()))
  {
    this->P.reset();
    this->P = std::make_unique<Impl>(points, faces, abort, axes, false);
  }
}

RecoveredTriangulation::~RecoveredTriangulation() = default;

bool RecoveredTriangulation::Valid() const
{
  return this->P->Ok;
}

bool RecoveredTriangulation::WithOutsidePoints() const
{
  return this->P->WithOutsidePoints();
}

const RecoveryStats& RecoveredTriangulation::Stats() const
{
  return this->P->Stats;
}

Id RecoveredTriangulation::CellSlots() const
{
  return static_cast<Id>(this->P->Mesh.T.size());
}

Tet RecoveredTriangulation::Cell(Id cell) const
{
  Tet t = this->P->Mesh.T[cell];
  for (Id& v : t)
  {
    v = this->P->Outside(v);
  }
  return t;
}

std::vector<Vec3> RecoveredTriangulation::NewPoints() const
{
  const auto first = static_cast<std::size_t>(this->P->ShellPoints + this->P->Extras);
  if (this->P->All.size() <= first)
  {
    return {};
  }
  return std::vector<Vec3>(this->P->All.begin() + static_cast<std::ptrdiff_t>(first), this->P->All.end());
}

std::array<Id, 2> RecoveredTriangulation::CellsOf(const Tri& f)
{
  return this->P->CellsOf(f);
}

bool RecoveredTriangulation::Inside(std::vector<Tet>& tets, std::vector<TetNeighbours>& neighbours)
{
  return this->P->Inside(tets, false, &neighbours);
}

bool RecoveredTriangulation::InsideAroundMissing(
  std::vector<Tet>& tets, std::vector<TetNeighbours>& neighbours)
{
  return this->P->Inside(tets, true, &neighbours);
}
}

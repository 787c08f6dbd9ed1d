// Filling a large cavity from the Delaunay tetrahedralization of its own vertices.
//
// Where two parts of the front meet, or a wall is several triangles thick, the front leaves
// regions that no local rule closes. The Delaunay tetrahedralization of the region's vertices
// usually contains most of the region's faces; its cells that lie inside the region are kept, and
// what is left around faces the Delaunay tetrahedralization does not contain is a set of small
// cavities, which the ordinary cavity closing handles.
//
// "Inside" needs no point-in-polyhedron test: a cell that meets no frontier face and contains no
// frontier vertex lies wholly on one side of the frontier, and the kept cells are exactly those
// reached from the region's faces through cells of that kind, each built through a frontier face
// that opens into it.
//
// The Delaunay start (the whole shell, nothing built yet) first puts back the shell edges the
// cells miss (BoundaryRecovery.h): surface triangulations are seldom Delaunay, and every missing
// edge leaves two missing faces with a gap beside them for the front (the shared land-l: 16170
// of its 19000 faces). When every face comes back the cells inside are the mesh, with no front
// at all; otherwise the same rules as above pick the cells, and the front fills the gaps left.
#include "FrontMesher.h"

#include "BoundaryRecovery.h"
#include "DelaunayTypes.h"

#include "Predicates.h"
#include "Quality.h"


#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <memory>

namespace myomesh
{
namespace
{
using Kernel = delaunay::Kernel;
// A cell's info is its index among the kept cells, -1 for flat and infinite ones.
using Delaunay = delaunay::Triangulation;
}

bool FrontMesher::RecoverShell()
{
  this->Recovery = std::make_unique<RecoveredTriangulation>(this->Points, this->Input.faces,
    [this]() { return this->Aborted(); }, this->Options.delaunayAxes,
    this->Options.delaunayOutsidePoints);
  this->OutsidePointsUsed = this->Recovery->WithOutsidePoints();
  if (!this->Recovery->Valid())
  {
    this->Recovery.reset();
    return false;
  }
  this->Stats.recoveredEdges = this->Recovery->Stats().recoveredEdges;
  this->Stats.unrecoveredEdges =
    this->Recovery->Stats().missingEdges - this->Recovery->Stats().recoveredEdges;
  // The recovery's interior points; one no tet ends up using is dropped with the others when
  // the run compacts its result.
  for (const Vec3& p : this->Recovery->NewPoints())
  {
    this->AddPoint(p);
  }
  std::vector<Tet> inside;
  std::vector<TetNeighbours> shared;
  if (!this->Recovery->Inside(inside, shared))
  {
    return false;
  }
  this->Stats.delaunayTets += static_cast<Id>(inside.size());
  this->Recovered = std::move(inside);
  this->RecoveredNeighbours = std::move(shared);
  this->FilledVolume = this->ShellVolume;
  this->Recovery.reset();
  return true;
}

Id FrontMesher::FillByDelaunay(
  const std::vector<Id>& region, double minimumRadiusRatio, double foldCosine)
{
  std::vector<Id> verts;
  for (Id s : region)
  {
    if (this->Front->Face(s).alive)
    {
      for (Id v : this->Front->Face(s).tri)
      {
        verts.push_back(v);
      }
    }
  }
  std::sort(verts.begin(), verts.end());
  verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  if (verts.size() < 4)
  {
    return 0;
  }
  // Cells as positively oriented vertex quadruples, and which cells have a given face.
  struct Cell
  {
    Tet tet;
    bool decided = false;
  };
  std::vector<Cell> cells;
  std::function<std::array<Id, 2>(const Tri&)> cellsOf;
  // On the empty mesh (the Delaunay start) the cells are those of all the shell's points, with the
  // shell edges they miss recovered.
  const bool start = this->Tets.Size() == 0 && static_cast<Id>(region.size()) == this->Front->Count();
  const bool recover = start && this->Options.recoverBoundary;
  std::unique_ptr<RecoveredTriangulation> recovered;
  std::unique_ptr<Delaunay> dt;
  std::vector<Delaunay::Vertex_handle> handle;
  if (recover)
  {
    // Made by RecoverShell (StartFromDelaunay), which found it incomplete; null when it failed.
    if (!this->Recovery)
    {
      return 0;
    }
    recovered = std::move(this->Recovery);
    // With a few faces missing (the shared land-xl, before the recovery's search took parts of
    // 64 faces: 2 of 159000), the cells inside all but those at the gap they leave, which the
    // front closes: the rules below refuse many cells a complete recovery keeps, and the front
    // spent its whole budget on what they left there.
    std::vector<Tet> inside;
    std::vector<TetNeighbours> shared;
    if (recovered->InsideAroundMissing(inside, shared))
    {
      this->InsertTets(inside, shared, TetOrigin::Delaunay);
      this->Stats.delaunayTets += static_cast<Id>(inside.size());
      return static_cast<Id>(inside.size());
    }
    cells.resize(static_cast<std::size_t>(recovered->CellSlots()));
    for (Id c = 0; c < recovered->CellSlots(); ++c)
    {
      cells[c].tet = recovered->Cell(c);
    }
    cellsOf = [&recovered](const Tri& f) { return recovered->CellsOf(f); };
    // The recovered cells are one triangulation: a flat one refused leaves a crack only flat
    // tets fill (the shared land-l: endo- and epicardial rings at the same angles put four points
    // in one plane up to rounding, and the front fails on a 470-face cavity there). They are
    // taken as they come, as when the recovery is complete, and the slivers are replaced after
    // meshing (SliverRemoval.h). Not 0: a radius ratio that rounds to 0 is still refused.
    minimumRadiusRatio = std::min(minimumRadiusRatio, std::numeric_limits<double>::min());
  }
  else
  {
    std::vector<std::pair<Kernel::Point_3, Id>> input;
    input.reserve(verts.size());
    for (Id v : verts)
    {
      const Vec3& p = this->Points[v];
      input.emplace_back(Kernel::Point_3(p[0], p[1], p[2]), v);
    }
    // Spatial sorting inside insert() makes the result depend only on the point set.
    dt = std::make_unique<Delaunay>(input.begin(), input.end());
    if (dt->dimension() < 3)
    {
      return 0;
    }
    // Which cells share a face is asked of the triangulation itself (a hash of every cell's faces
    // was the largest allocation of the start on big shells).
    for (auto c = dt->all_cells_begin(); c != dt->all_cells_end(); ++c)
    {
      c->info() = -1;
    }
    for (auto c = dt->finite_cells_begin(); c != dt->finite_cells_end(); ++c)
    {
      Tet t{ c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(),
        c->vertex(3)->info() };
      const int o = exact::Orient3D(
        this->Points[t[0]], this->Points[t[1]], this->Points[t[2]], this->Points[t[3]]);
      if (o == 0)
      {
        continue;
      }
      if (o < 0)
      {
        std::swap(t[0], t[1]);
      }
      c->info() = static_cast<Id>(cells.size());
      cells.push_back({ t, false });
    }
    handle.resize(this->Points.size());
    for (auto v = dt->finite_vertices_begin(); v != dt->finite_vertices_end(); ++v)
    {
      handle[v->info()] = v;
    }
    // The kept cells with face f, in index order (-1 where there is none).
    cellsOf = [&dt, &handle](const Tri& f) {
      std::array<Id, 2> found{ -1, -1 };
      Delaunay::Cell_handle c;
      int i, j, k;
      if (handle[f[0]] == Delaunay::Vertex_handle() || handle[f[1]] == Delaunay::Vertex_handle() ||
        handle[f[2]] == Delaunay::Vertex_handle() ||
        !dt->is_facet(handle[f[0]], handle[f[1]], handle[f[2]], c, i, j, k))
      {
        return found;
      }
      Id a = c->info(), b = c->neighbor(6 - i - j - k)->info();
      if (a < 0 || (b >= 0 && b < a))
      {
        std::swap(a, b);
      }
      found = { a, b };
      return found;
    };
  }

  // The front's rule (b) and a fold test hold here: Delaunay cells readily take the other
  // diagonal of a (rounded) planar quad of an input surface. No clipping planes: the cells do not
  // overlap, whatever their shape.
  CandidateRules rules;
  rules.clippingPlanes = false;
  rules.minimumGapCosine = foldCosine;

  // On an empty mesh (the Delaunay start) the frontier is the input faces and, as cells are
  // built, faces of Delaunay cells. Faces of one triangulation meet only in the vertices and
  // edges they share, and no input point lies inside a cell, so the only frontier faces a cell
  // can conflict with are the input faces that are not faces of the triangulation. They stay on
  // the frontier throughout (no cell is built on them) and are few: testing against them alone
  // gives the same answers as testing against the whole frontier, without visiting the many
  // input faces a long cell's box holds.
  std::unique_ptr<Frontier> obstacles;
  if (start)
  {
    obstacles = std::make_unique<Frontier>(this->Points, 1.5 * this->MeanEdge);
    for (Id s : region)
    {
      const FrontFace& face = this->Front->Face(s);
      if (face.alive && cellsOf(face.tri)[0] < 0)
      {
        obstacles->Add(face);
      }
    }
  }

  std::deque<Id> queue;
  auto offer = [&](const Tri& frontierFace) {
    for (Id c : cellsOf(frontierFace))
    {
      if (c < 0 || cells[c].decided)
      {
        continue;
      }
      // The cell must lie in front of the face: its fourth vertex on the open side.
      const Tet& t = cells[c].tet;
      Id apex = -1;
      for (Id v : t)
      {
        if (v != frontierFace[0] && v != frontierFace[1] && v != frontierFace[2])
        {
          apex = v;
        }
      }
      if (exact::Orient3D(this->Points[frontierFace[0]], this->Points[frontierFace[1]],
            this->Points[frontierFace[2]], this->Points[apex]) > 0)
      {
        queue.push_back(c);
      }
    }
  };
  for (Id s : region)
  {
    if (this->Front->Face(s).alive)
    {
      offer(this->Front->Face(s).tri);
    }
  }
  Id built = 0;
  while (!queue.empty())
  {
    if (this->Aborted())
    {
      break;
    }
    const Id c = queue.front();
    queue.pop_front();
    if (cells[c].decided)
    {
      continue;
    }
    cells[c].decided = true;
    // Built on one of its frontier faces (which opens into it: it was offered that way), under
    // the front's own local rules and intersection test; the faces it opens are offered next.
    const Tet& t = cells[c].tet;
    Id slot = -1, apex = -1;
    for (int i = 0; i < 4 && slot < 0; ++i)
    {
      const Id match = this->Front->Find(OutwardFace(t, i));
      if (match >= 0)
      {
        slot = match;
        apex = t[i];
      }
    }
    if (slot < 0 ||
      RadiusRatio(this->Points[t[0]], this->Points[t[1]], this->Points[t[2]], this->Points[t[3]]) <
        minimumRadiusRatio)
    {
      continue;
    }
    std::array<bool, 4> newFace;
    const Tri& base = this->Front->Face(slot).tri;
    const Tet tet{ base[0], base[1], base[2], apex };
    bool passes = this->PassesLocalRules(slot, apex, rules, newFace);
    if (!passes && recovered && this->SurfaceSliver(t))
    {
      // A recovery leaves the sliver of a surface quad (both of its input triangles, and the
      // other diagonal, which cells beyond it hold): rule (b) does not apply to its two faces
      // on that diagonal, they are faces of the triangulation, not gaps against the surface.
      CandidateRules relaxed = rules;
      relaxed.surfaceRule = false;
      passes = this->PassesLocalRules(slot, apex, relaxed, newFace);
    }
    if (!passes ||
      (obstacles ? this->IntersectsAny(*obstacles, tet, newFace)
                 : this->Intersects(tet, newFace)))
    {
      continue;
    }
    this->BuildTet(slot, apex, TetOrigin::Delaunay);
    ++built;
    ++this->Stats.delaunayTets;
    for (Id s : this->NewSlots)
    {
      offer(this->Front->Face(s).tri);
    }
  }
  return built;
}

bool FrontMesher::SurfaceSliver(const Tet& t) const
{
  const int surface = this->PointSurface[t[0]];
  if (surface == 0)
  {
    return false;
  }
  int inputFaces = 0;
  for (int i = 0; i < 4; ++i)
  {
    if (this->PointSurface[t[i]] != surface)
    {
      return false;
    }
    const Id match = this->Front->Find(OutwardFace(t, i));
    if (match >= 0 && this->Front->Face(match).boundaryFace >= 0)
    {
      ++inputFaces;
    }
  }
  return inputFaces >= 2;
}
}

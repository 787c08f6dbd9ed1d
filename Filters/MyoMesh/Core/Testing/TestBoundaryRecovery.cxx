// The Delaunay start's recovery of the shell edges the Delaunay cells miss (BoundaryRecovery).
// Ellipsoid pairs whose rings are twisted and whose quads are split along the long diagonal are
// far from Delaunay: edges are missing, and on three such shells every one is put back by edge
// removals and the inside cells are a valid mesh without a new point, which the mesher then takes
// as it is; on a fourth one edge needs an interior point, which the mesh then has. On a fifth one
// edge stays missing: the triangulation stays consistent (positive cells, a face lookup that
// agrees with them) and the front meshes around what is left. Three staggered LVs with long,
// skewed triangles need edges of the links removed, or a sliver put into a hole. Two pairs of
// capped cylinders need flips in the planes of their caps. Two LVs whose points were moved at
// random keep faces missing whose edges are all there, until the edge piercing each is removed.
// Our own phantom's surfaces miss nothing, and their cells inside are a valid mesh at once.
#include "BoundaryRecovery.h"
#include "CoreTestUtilities.h"
#include "MeshValidation.h"
#include "Mesher.h"
#include "Predicates.h"
#include "Quality.h"
#include "ShellPreparation.h"
#include "TestShells.h"
#include "TetComplex.h"
#include "TetReplacement.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>

using namespace myomesh;

namespace
{
// Poles on the z axis and `rings` rings of `around` points, ring k turned by k * twist steps;
// each quad between rings split along its longer diagonal. Normals outwards.
TriangleSurface TwistedEllipsoid(const Vec3& radii, int around, int rings, double twist)
{
  const double pi = std::acos(-1.0);
  TriangleSurface s;
  s.points.push_back({ 0.0, 0.0, radii[2] });
  for (int k = 1; k <= rings; ++k)
  {
    const double theta = pi * k / (rings + 1);
    for (int j = 0; j < around; ++j)
    {
      const double phi = 2.0 * pi * (j + twist * k) / around;
      s.points.push_back({ radii[0] * std::sin(theta) * std::cos(phi),
        radii[1] * std::sin(theta) * std::sin(phi), radii[2] * std::cos(theta) });
    }
  }
  s.points.push_back({ 0.0, 0.0, -radii[2] });
  const Id south = static_cast<Id>(s.points.size()) - 1;
  auto at = [&](int k, int j) { return static_cast<Id>(1 + (k - 1) * around + (j % around)); };
  auto distance = [&](Id a, Id b) {
    double d = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      d += (s.points[a][i] - s.points[b][i]) * (s.points[a][i] - s.points[b][i]);
    }
    return d;
  };
  for (int j = 0; j < around; ++j)
  {
    s.triangles.push_back({ 0, at(1, j), at(1, j + 1) });
    s.triangles.push_back({ south, at(rings, j + 1), at(rings, j) });
    for (int k = 1; k < rings; ++k)
    {
      const Id a = at(k, j), b = at(k, j + 1), c = at(k + 1, j + 1), d = at(k + 1, j);
      if (distance(a, c) >= distance(b, d))
      {
        s.triangles.push_back({ a, d, c });
        s.triangles.push_back({ a, c, b });
      }
      else
      {
        s.triangles.push_back({ a, d, b });
        s.triangles.push_back({ b, d, c });
      }
    }
  }
  return s;
}

// Every live cell positive, and every face of it found again by CellsOf with this cell.
void CheckTriangulation(const Shell& shell, RecoveredTriangulation& recovered)
{
  std::vector<Vec3> all = shell.points;
  const std::vector<Vec3> added = recovered.NewPoints();
  all.insert(all.end(), added.begin(), added.end());
  Id checked = 0, bad = 0, withNewPoint = 0;
  for (Id c = 0; c < recovered.CellSlots(); ++c)
  {
    const Tet& t = recovered.Cell(c);
    // Cells with a box corner (-1) are not cells of the result; those with a new point are,
    // looked up by the ids that follow the shell's.
    bool known = true;
    for (Id v : t)
    {
      known = known && v >= 0 && v < static_cast<Id>(all.size());
    }
    if (!known)
    {
      continue;
    }
    const std::array<Id, 2> mine = recovered.CellsOf(OutwardFace(t, 0));
    if (mine[0] != c && mine[1] != c)
    {
      continue; // removed by a recovery
    }
    ++checked;
    const Vec3 &a = all[t[0]], &b = all[t[1]], &p = all[t[2]], &q = all[t[3]];
    withNewPoint += std::any_of(t.begin(), t.end(), [&shell](Id v) { return v >= static_cast<Id>(shell.points.size()); });
    if (exact::Orient3D(a, b, p, q) <= 0)
    {
      ++bad;
      std::cerr << "cell " << c << " is not positive\n";
    }
    for (int i = 1; i < 4; ++i)
    {
      const std::array<Id, 2> cells = recovered.CellsOf(OutwardFace(t, i));
      if (cells[0] != c && cells[1] != c)
      {
        ++bad;
        std::cerr << "cell " << c << " face " << i << " found in " << cells[0] << ", " << cells[1] << "\n";
      }
    }
  }
  MYOMESH_CHECK(checked > 0);
  MYOMESH_CHECK(bad == 0);
  // Every new point in some cell that the lookup finds (a later recovery may have taken one's
  // cells: then none).
  MYOMESH_CHECK(added.empty() || withNewPoint > 0);
}

Shell TwistedShell(double twist, int endoAround, int endoRings, int epiAround, int epiRings)
{
  Shell shell;
  std::string error;
  MYOMESH_CHECK(PrepareShell(TwistedEllipsoid({ 15.0, 15.0, 30.0 }, endoAround, endoRings, twist),
    TwistedEllipsoid({ 25.0, 25.0, 40.0 }, epiAround, epiRings, twist), shell, error));
  return shell;
}

// A shell the Delaunay cells do not hold (edges missing) whose every missing edge and face the
// recovery puts back: the inside cells are a valid mesh over the shell's and the new points.
// Returns those cells; `all` gets the points.
std::vector<Tet> CheckRecovered(const Shell& shell, RecoveredTriangulation& recovered,
  const std::string& label, std::vector<Vec3>& all)
{
  MYOMESH_CHECK(recovered.Valid());
  const RecoveryStats& stats = recovered.Stats();
  std::vector<Tet> tets;
  std::vector<TetNeighbours> neighbours;
  const bool complete = recovered.Inside(tets, neighbours);
  MYOMESH_CHECK(!complete || neighbours == FaceNeighbours(tets)); // the recovery's own adjacency
  std::cout << label << ": " << stats.missingEdges
            << " shell edges missing from the Delaunay cells, " << stats.recoveredEdges
            << " recovered, " << stats.missingFaces << " faces missing, " << tets.size()
            << " tets inside, " << recovered.NewPoints().size() << " new points, "
            << stats.recoveredPatches << " patches\n";
  MYOMESH_CHECK(stats.missingEdges > 0);
  MYOMESH_CHECK(stats.recoveredEdges == stats.missingEdges);
  MYOMESH_CHECK(stats.missingFaces == 0);
  MYOMESH_CHECK(complete);
  MYOMESH_CHECK(stats.steinerPoints == static_cast<Id>(recovered.NewPoints().size()));
  all = shell.points;
  const std::vector<Vec3> added = recovered.NewPoints();
  all.insert(all.end(), added.begin(), added.end());
  const ValidationReport report = ValidateMesh(all, tets, shell.faces);
  MYOMESH_CHECK(report.valid);
  if (!report.valid)
  {
    std::cerr << report.message << "\n";
  }
  CheckTriangulation(shell, recovered);
  return tets;
}

// Shells whose every missing edge is recovered, with `points` new interior points.
void CheckComplete(
  double twist, int endoAround, int endoRings, int epiAround, int epiRings, std::size_t points)
{
  const Shell shell = TwistedShell(twist, endoAround, endoRings, epiAround, epiRings);
  std::string error;
  RecoveredTriangulation recovered(shell.points, shell.faces, {}, 0, false);
  std::vector<Vec3> all;
  const std::vector<Tet> tets = CheckRecovered(shell, recovered,
    "twisted ellipsoids (" + std::to_string(twist) + ") " + std::to_string(endoAround) + "x" +
      std::to_string(endoRings) + " / " + std::to_string(epiAround) + "x" + std::to_string(epiRings),
    all);
  const RecoveryStats& stats = recovered.Stats();
  // `points` of the new points in tets (a later recovery may have replaced all tets of one).
  std::vector<char> used(all.size(), 0);
  for (const Tet& t : tets)
  {
    for (Id v : t)
    {
      MYOMESH_CHECK(v < static_cast<Id>(all.size()));
      used[v] = 1;
    }
  }
  MYOMESH_CHECK(std::count(used.begin() + static_cast<std::ptrdiff_t>(shell.points.size()),
                  used.end(), 1) == static_cast<std::ptrdiff_t>(points));

  // The mesher's Delaunay start takes these cells as they are: no front, no cavity, no point
  // but the recovery's.
  MesherOptions options;
  options.method = Method::DelaunayThenFront;
  options.delaunayOutsidePoints = false;
  options.improveQuality = false;
  MeshResult mesh;
  MYOMESH_CHECK(MeshShell(shell, options, mesh, error));
  MYOMESH_CHECK(mesh.complete);
  MYOMESH_CHECK(mesh.tets.size() == tets.size());
  MYOMESH_CHECK(mesh.stats.steinerPoints == static_cast<Id>(points));
  MYOMESH_CHECK(mesh.points.size() == shell.points.size() + points);
  MYOMESH_CHECK(ValidateMesh(mesh.points, mesh.tets, shell.faces).valid);
  MYOMESH_CHECK(mesh.stats.recoveredEdges == stats.recoveredEdges);
  MYOMESH_CHECK(mesh.stats.unrecoveredEdges == 0);
}

// The surface's points moved in 3D by up to `fraction` of their mean edge, pseudo-randomly from
// `seed` (splitmix64: the same on every machine).
TriangleSurface Moved(TriangleSurface s, double fraction, std::uint64_t seed)
{
  std::vector<double> sum(s.points.size(), 0.0), count(s.points.size(), 0.0);
  for (const Tri& t : s.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 &p = s.points[t[k]], &q = s.points[t[(k + 1) % 3]];
      sum[t[k]] += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
      count[t[k]] += 1.0;
    }
  }
  for (std::size_t i = 0; i < s.points.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      std::uint64_t z = (seed += 0x9e3779b97f4a7c15ull);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      z ^= z >> 31;
      const double uniform = 2.0 * static_cast<double>(z >> 11) / 9007199254740992.0 - 1.0;
      s.points[i][k] += fraction * sum[i] / count[i] * uniform;
    }
  }
  return s;
}

// A shell where some edges are not recovered: the triangulation stays consistent and the
// mesher's front fills around them. (Twisted ellipsoids served here until the recovery put back
// every edge of them, 6x4 / 16x10 at the fourteenth stop and 6x4 / 20x12 at the fifteenth; the
// same LV moved from seeds 2 and 3 until the eighteenth, which put back all its edges.)
void CheckPartial()
{
  Shell shell;
  std::string error;
  MYOMESH_CHECK(PrepareShell(Moved(myomesh_test::StaggeredTruncatedEllipsoid(7, 17, 5, 8, 25), 0.015, 5),
    Moved(myomesh_test::StaggeredTruncatedEllipsoid(10, 20, 5, 8, 27), 0.015, 6), shell, error));
  RecoveredTriangulation recovered(shell.points, shell.faces, {}, 0, false);
  MYOMESH_CHECK(recovered.Valid());
  const RecoveryStats& stats = recovered.Stats();
  std::cout << "staggered LV 8x25 / 8x27 moved by 1.5 %: " << stats.missingEdges << " missing, "
            << stats.recoveredEdges << " recovered, " << stats.missingFaces << " faces missing\n";
  MYOMESH_CHECK(stats.recoveredEdges > 0 && stats.recoveredEdges < stats.missingEdges);
  std::vector<Tet> tets;
  std::vector<TetNeighbours> none;
  MYOMESH_CHECK(!recovered.Inside(tets, none) && tets.empty());
  // The cells inside but those at the gap: positive, and fewer than a complete mesh would have
  // (the volume they fill is below the shell's).
  std::vector<Tet> around;
  std::vector<TetNeighbours> shared;
  MYOMESH_CHECK(recovered.InsideAroundMissing(around, shared));
  // Their adjacency is the recovery's own; it must be what matching their faces gives.
  MYOMESH_CHECK(shared == FaceNeighbours(around));
  std::vector<Vec3> all = shell.points;
  const std::vector<Vec3> added = recovered.NewPoints();
  all.insert(all.end(), added.begin(), added.end());
  double filled = 0.0;
  for (const Tet& t : around)
  {
    MYOMESH_CHECK(exact::Orient3D(all[t[0]], all[t[1]], all[t[2]], all[t[3]]) > 0);
    filled += SignedVolume(all[t[0]], all[t[1]], all[t[2]], all[t[3]]);
  }
  const ValidationReport full = ValidateMesh(all, around, shell.faces);
  std::cout << "  inside around the missing faces: " << around.size() << " tets, "
            << filled / full.shellVolume << " of the volume\n";
  MYOMESH_CHECK(!around.empty() && filled < full.shellVolume && filled > 0.9 * full.shellVolume);
  CheckTriangulation(shell, recovered);
  MesherOptions options;
  options.method = Method::DelaunayThenFront;
  options.delaunayOutsidePoints = false;
  MeshResult mesh;
  MYOMESH_CHECK(MeshShell(shell, options, mesh, error));
  MYOMESH_CHECK(mesh.complete);
  MYOMESH_CHECK(ValidateMesh(mesh.points, mesh.tets, shell.faces).valid);
  MYOMESH_CHECK(mesh.stats.recoveredEdges == stats.recoveredEdges);
  MYOMESH_CHECK(mesh.stats.unrecoveredEdges == stats.missingEdges - stats.recoveredEdges);
}

// Staggered LV pairs with long, skewed triangles whose rings are closer than half a triangle's
// width on the epicardium: the Delaunay cells join every other ring and miss the ring edges
// between as well as the diagonals, and the edge crossing a missing one is not its quad's other
// diagonal but a chord of the link of its ends. Until 2026-12-18 204 of 12x14 / 12x16's 386
// missing edges stayed missing and no variant of the mesher meshed it (TetGen -pY does, with no
// new point); removing such a link edge recovers them all. With 8 points per ring and 19 rings
// the last missing edge's quad borders a hole that its neighbours' recoveries left outside the
// shell: its sliver goes into the hole (until then no variant meshed that shell either).
// The staggered LV of `around` points per ring, `rings` rings on the endocardium (two more on the
// epicardium).
Shell StaggeredShell(int around, int rings)
{
  Shell shell;
  std::string error;
  MYOMESH_CHECK(PrepareShell(myomesh_test::StaggeredTruncatedEllipsoid(7, 17, 5, around, rings),
    myomesh_test::StaggeredTruncatedEllipsoid(10, 20, 5, around, rings + 2), shell, error));
  return shell;
}

void CheckStaggered(int around, int rings)
{
  const Shell shell = StaggeredShell(around, rings);
  std::string error;
  RecoveredTriangulation recovered(shell.points, shell.faces);
  std::vector<Vec3> all;
  CheckRecovered(shell, recovered,
    "staggered LV " + std::to_string(around) + "x" + std::to_string(rings) + " / " +
      std::to_string(around) + "x" + std::to_string(rings + 2),
    all);
  // And the mesher, with its defaults (the front first), meshes it.
  MeshResult mesh;
  MYOMESH_CHECK(MeshShell(shell, MesherOptions(), mesh, error));
  MYOMESH_CHECK(mesh.complete);
  MYOMESH_CHECK(ValidateMesh(mesh.points, mesh.tets, shell.faces).valid);
}

// A staggered LV with 8 points per ring and 24 rings: on the plain input (no points outside) the
// recovered Delaunay start leaves 2 shell edges missing and fails, and so did every variant of
// the mesher's first sequence. On the coordinates in another order (an exact symmetry: the same
// geometry, other ties broken where points are cospherical) the recovery puts every edge back,
// and the mesher's last variants use that: it meshes, valid. The points outside break the ties
// otherwise, and recover it all at once.
void CheckTurnedAxes()
{
  const Shell shell = StaggeredShell(8, 24);
  std::string error;
  RecoveredTriangulation plain(shell.points, shell.faces, {}, 0, false);
  RecoveredTriangulation turned(shell.points, shell.faces, {}, 1, false);
  RecoveredTriangulation outside(shell.points, shell.faces);
  const RecoveryStats& p = plain.Stats();
  const RecoveryStats& q = turned.Stats();
  const RecoveryStats& o = outside.Stats();
  std::cout << "staggered LV 8x24 / 8x26: " << p.missingEdges - p.recoveredEdges
            << " shell edges left missing, " << q.missingEdges - q.recoveredEdges
            << " on the turned coordinates, " << o.missingEdges - o.recoveredEdges
            << " with the points outside\n";
  MYOMESH_CHECK(plain.Valid() && turned.Valid() && outside.Valid());
  MYOMESH_CHECK(p.missingEdges > p.recoveredEdges && q.missingEdges == q.recoveredEdges);
  // The points outside change the cells' ties too (OutsidePoints.h): every edge is recovered.
  MYOMESH_CHECK(o.missingEdges == o.recoveredEdges && o.missingFaces == 0);
  MesherOptions one;
  one.method = Method::DelaunayThenFront;
  one.retryFailedRuns = false;
  one.delaunayOutsidePoints = false;
  MeshResult mesh;
  MYOMESH_CHECK(!MeshShell(shell, one, mesh, error));
  one.delaunayAxes = 1;
  MYOMESH_CHECK(MeshShell(shell, one, mesh, error));
  MYOMESH_CHECK(mesh.complete && ValidateMesh(mesh.points, mesh.tets, shell.faces).valid);
  MeshResult byDefault;
  MYOMESH_CHECK(MeshShell(shell, MesherOptions(), byDefault, error));
  MYOMESH_CHECK(byDefault.complete && ValidateMesh(byDefault.points, byDefault.tets, shell.faces).valid);
  std::cout << "  meshed by default after " << byDefault.stats.attempts << " runs, "
            << byDefault.tets.size() << " tets\n";
}

// A closed cylinder of `around` points on each of two rings, the caps fanned from one point,
// each side rectangle split along one diagonal (what vtkCylinderSource and vtkTriangleFilter
// give), the coordinates rounded to float as a VTK file holds them. Normals outwards.
TriangleSurface CappedCylinder(double radius, double halfHeight, int around)
{
  const double pi = std::acos(-1.0);
  // Through a volatile float: GCC 12 at -O2 dropped the plain round trip here.
  auto rounded = [](double v) {
    volatile float f = static_cast<float>(v);
    return static_cast<double>(f);
  };
  TriangleSurface s;
  for (double z : { -halfHeight, halfHeight })
  {
    for (int j = 0; j < around; ++j)
    {
      s.points.push_back({ rounded(radius * std::cos(2.0 * pi * j / around)),
        rounded(radius * std::sin(2.0 * pi * j / around)), z });
    }
  }
  auto bottom = [&](int j) { return static_cast<Id>(j % around); };
  auto top = [&](int j) { return static_cast<Id>(around + j % around); };
  for (int j = 0; j < around; ++j)
  {
    s.triangles.push_back({ bottom(j), bottom(j + 1), top(j + 1) });
    s.triangles.push_back({ bottom(j), top(j + 1), top(j) });
  }
  for (int j = 1; j + 1 < around; ++j)
  {
    s.triangles.push_back({ top(0), top(j), top(j + 1) });
    s.triangles.push_back({ bottom(0), bottom(j + 1), bottom(j) });
  }
  return s;
}

// Two capped cylinders with their points at the same angles: every cap's points are cocircular
// and every two vertical edges coplanar, so the Delaunay cells hold some triangulation of each
// cap, rarely its fan, and CGAL's tie-break decides which. The caps come back by flips in their
// plane (before, 82 of the 180 missing edges of the 40-point pair stayed missing, and the
// defaults meshed it only in their fourth run; with vtkCylinderSource's own caps 130 stayed
// missing and no run meshed it); a flip whose side is a Schönhardt prism takes a point.
// (In unrounded doubles the 40-point pair still leaves 36 edges missing: its Delaunay cells hold
// slivers flat to the last bit, beside which no side of a flip can be filled.)
void CheckCappedCylinders(int around)
{
  Shell shell;
  std::string error;
  MYOMESH_CHECK(PrepareShell(CappedCylinder(8, 8, around), CappedCylinder(12, 10, around), shell, error));
  RecoveredTriangulation recovered(shell.points, shell.faces);
  std::vector<Vec3> all;
  CheckRecovered(shell, recovered, "capped cylinders, " + std::to_string(around) + " points per ring", all);
  MesherOptions one;
  one.method = Method::DelaunayThenFront;
  one.retryFailedRuns = false;
  MeshResult mesh;
  MYOMESH_CHECK(MeshShell(shell, one, mesh, error));
  MYOMESH_CHECK(mesh.complete && mesh.stats.unrecoveredEdges == 0);
  MYOMESH_CHECK(ValidateMesh(mesh.points, mesh.tets, shell.faces).valid);
  std::cout << "  the Delaunay start meshes it: " << mesh.tets.size() << " tets, "
            << mesh.stats.steinerPoints << " interior points\n";
}

// Our own phantom's surfaces (rings turned by half a step) miss nothing: the recovery has nothing
// to do and the Delaunay cells inside are already a valid mesh.
void CheckPhantom()
{
  Shell shell;
  MYOMESH_CHECK(myomesh_test::SmallLeftVentricleShell(shell));
  RecoveredTriangulation recovered(shell.points, shell.faces);
  MYOMESH_CHECK(recovered.Valid());
  const RecoveryStats& stats = recovered.Stats();
  std::cout << "phantom: " << stats.missingEdges << " shell edges missing, "
            << stats.recoveredEdges << " recovered, " << stats.missingFaces << " faces missing\n";
  MYOMESH_CHECK(stats.missingEdges == 0 && stats.missingFaces == 0);
  CheckTriangulation(shell, recovered);
  std::vector<Tet> tets;
  std::vector<TetNeighbours> neighbours;
  MYOMESH_CHECK(recovered.Inside(tets, neighbours) && neighbours == FaceNeighbours(tets));
  MYOMESH_CHECK(ValidateMesh(shell.points, tets, shell.faces).valid);
}
}


// LVs whose points were moved at random: every edge recovered, and then shell faces whose three
// edges are there but not the face, each pierced by one edge of the cells (12 x 40 moved by
// 4.5 %: 6 such faces until 2026-12-21, and the front then failed in the gap around them). The
// face steps remove the piercing edge with the face imposed on its ring: nothing is left.
void CheckMovedPoints(
  int around, int rings, double fraction, std::uint64_t seed, bool needsPatches = false)
{
  Shell shell;
  std::string error;
  MYOMESH_CHECK(PrepareShell(
    Moved(myomesh_test::TruncatedEllipsoid(7, 17, 5, around, rings, false), fraction, 2 * seed),
    Moved(myomesh_test::TruncatedEllipsoid(10, 20, 5, around, rings + 2, false), fraction, 2 * seed + 1),
    shell, error));
  RecoveredTriangulation recovered(shell.points, shell.faces);
  std::vector<Vec3> all;
  CheckRecovered(shell, recovered,
    "LV " + std::to_string(around) + "x" + std::to_string(rings) + " moved by " +
      std::to_string(fraction) + " of the edge",
    all);
  // The case is there for the patch step: without one it no longer covers it.
  MYOMESH_CHECK(!needsPatches || recovered.Stats().recoveredPatches > 0);
  MesherOptions options;
  options.method = Method::DelaunayThenFront;
  MeshResult mesh;
  MYOMESH_CHECK(MeshShell(shell, options, mesh, error));
  MYOMESH_CHECK(mesh.complete && mesh.stats.attempts == 1);
  MYOMESH_CHECK(ValidateMesh(mesh.points, mesh.tets, shell.faces).valid);
}

// Staggered LVs with 8 points per ring and 31 or 40 rings, refused by every variant of the mesher
// until 2026-12-21 (TetGen -pY meshes them). Near the apex of the plain input's cells (8 x 31:
// its 3 last missing edges) the patch step's cavity met the kept tets along an edge, and the
// side of a face by the patch faces' planes did not agree where the patch is curved: its sides
// are now also found by the exact inside test (ShellRows.h), the tets at a pinch joined, and a
// part no search fills coned from one point, once the tets beyond the faces it does not see
// have joined.
void CheckPinchedPatches()
{
  const Shell shell = StaggeredShell(8, 31);
  std::string error;
  RecoveredTriangulation recovered(shell.points, shell.faces, {}, 0, false);
  std::vector<Vec3> all;
  CheckRecovered(shell, recovered, "staggered LV 8x31 / 8x33, plain input", all);
  MYOMESH_CHECK(recovered.Stats().recoveredPatches > 0);
  for (int rings : { 31, 40 })
  {
    const Shell lv = StaggeredShell(8, rings);
    MeshResult mesh;
    MYOMESH_CHECK(MeshShell(lv, MesherOptions(), mesh, error));
    MYOMESH_CHECK(mesh.complete && ValidateMesh(mesh.points, mesh.tets, lv.faces).valid);
    std::cout << "staggered LV 8x" << rings << ": " << mesh.tets.size() << " tets in "
              << mesh.stats.attempts << " runs\n";
    // The front's run, then the Delaunay start's. The 8 x 40's first finished meshes held a tet
    // flat to rounding (a trapezoid across the wall, radius ratio 1e-18) that the sliver pass
    // could not mend until it tried points nearer the sliver's plane: 13 runs before.
    MYOMESH_CHECK(mesh.stats.attempts <= 2);
  }
}

int main()
{
  CheckComplete(0.1, 8, 3, 16, 10, 0);
  CheckComplete(0.2, 6, 4, 12, 6, 0);
  // Here re-triangulating rings from their edge's ends left 22 missing edges (measured at
  // a8e4115, before the rest existed): they need the part beyond a quad's sliver filled from its
  // own vertices (with the tets next to it) or, next to a hole left outside, removed.
  CheckComplete(1.0 / 3.0, 10, 7, 20, 14, 0);
  // Partial until 2026-12-14: one part beyond a sliver that no growth makes tetrahedralizable
  // from its own vertices; one point inside it does. Since the eighteenth stop a part grown
  // twice gets its kernel's point before the search (the search there is the recovery's
  // costliest), and one more part here takes it.
  CheckComplete(0.2, 10, 4, 12, 6, 2);
  CheckPartial();
  CheckStaggered(12, 14);
  CheckStaggered(16, 18);
  CheckStaggered(8, 19);
  CheckTurnedAxes();
  CheckCappedCylinders(16);
  CheckCappedCylinders(40);
  CheckMovedPoints(8, 25, 0.03, 1);
  CheckMovedPoints(12, 40, 0.045, 1);
  // Here the edge and face steps left 4 faces missing (measured at 2b055f1): strips whose edges
  // all cross the cells' edges, which only the patch step puts back.
  CheckMovedPoints(8, 35, 0.03, 2, true);
  CheckMovedPoints(8, 40, 0.03, 2, true);
  CheckPinchedPatches();
  CheckPhantom();
  return myomesh_test::Failures() == 0 ? 0 : 1;
}

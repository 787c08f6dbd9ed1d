// The quality mode's lattice points through the wall (WallPoints.h), on an LV whose wall (7 mm)
// is several of its triangles (about 1.5 mm) thick: every point, needle points included, is
// strictly inside a mesh of the shell (found without one) and keeps the clearance from every shell triangle, no
// two lattice points are closer than the lattice's nearest-neighbour distance, the staggered
// rings' needle triangles add points off the lattice, the same input gives the same points, and
// the bound on their number holds. Then the quality mode: it uses them (WallPoints), the mesh passes the
// checker against the input triangles, its new points are all interior, and its worst tets are
// better than those of the mesh of the surface points alone.
#include "CoreTestUtilities.h"
#include "MeshValidation.h"
#include "Mesher.h"
#include "Predicates.h"
#include "Quality.h"
#include "TestShells.h"
#include "VectorMath.h"
#include "WallPoints.h"

#include <algorithm>
#include <iostream>

using namespace myomesh;

namespace
{
double Worst(const MeshResult& mesh, std::size_t& under10)
{
  double worst = 180.0;
  under10 = 0;
  for (const Tet& t : mesh.tets)
  {
    const double d = MinDihedralAngle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    worst = std::min(worst, d);
    under10 += d < 10.0;
  }
  return worst;
}
}

int main()
{
  Shell shell;
  std::string error;
  MYOMESH_CHECK(PrepareShell(myomesh_test::StaggeredTruncatedEllipsoid(5, 15, 5, 40, 30),
    myomesh_test::StaggeredTruncatedEllipsoid(12, 22, 5, 40, 36), shell, error));
  MesherOptions plain;
  plain.method = Method::DelaunayThenFront;
  MeshResult coarse;
  MYOMESH_CHECK(MeshShell(shell, plain, coarse, error));

  // The lattice alone (no needle points), then with them (the default).
  WallPointOptions options;
  options.needleRatio = 0.0;
  const std::vector<Vec3> wall = WallPoints(shell, options);
  const std::vector<Vec3> withNeedles = WallPoints(shell);
  std::size_t needles = 0;
  for (const Vec3& p : withNeedles)
  {
    needles += std::find(wall.begin(), wall.end(), p) == wall.end();
  }
  std::cout << wall.size() << " lattice points in " << coarse.tets.size() << " tets; with the "
            << "needle points " << withNeedles.size() << ", " << needles << " of them off the lattice\n";
  MYOMESH_CHECK(wall.size() > 100 && needles > 0);
  MYOMESH_CHECK(wall == WallPoints(shell, options)); // deterministic
  MYOMESH_CHECK(withNeedles == WallPoints(shell));

  std::vector<double> edges;
  for (const Tri& f : shell.faces)
  {
    edges.push_back((Norm(Sub(shell.points[f[0]], shell.points[f[1]])) +
                      Norm(Sub(shell.points[f[1]], shell.points[f[2]])) +
                      Norm(Sub(shell.points[f[2]], shell.points[f[0]]))) / 3.0);
  }
  std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
  const double cube = options.spacing * edges[edges.size() / 2];
  std::size_t outside = 0, tooClose = 0, crowded = 0;
  for (std::size_t i = 0; i < withNeedles.size(); ++i)
  {
    const Vec3& p = withNeedles[i];
    outside += std::none_of(coarse.tets.begin(), coarse.tets.end(), [&](const Tet& t) {
      const auto& q = coarse.points;
      return exact::StrictlyInsideTet(q[t[0]], q[t[1]], q[t[2]], q[t[3]], p);
    });
    for (const Tri& f : shell.faces)
    {
      const Vec3 &a = shell.points[f[0]], &b = shell.points[f[1]], &c = shell.points[f[2]];
      const double shortest = std::min({ Norm(Sub(a, b)), Norm(Sub(b, c)), Norm(Sub(c, a)) });
      const double clearance = options.clearance * shortest;
      tooClose += SquaredDistanceToTriangle(p, a, b, c) < clearance * clearance;
    }
  }
  for (std::size_t i = 0; i < wall.size(); ++i)
  {
    for (std::size_t j = i + 1; j < wall.size(); ++j)
    {
      // The body-centred lattice's nearest neighbours are sqrt(3)/2 of a cube edge apart.
      crowded += Norm(Sub(wall[i], wall[j])) < 0.866 * cube;
    }
  }
  std::cout << outside << " outside, " << tooClose << " too close to a triangle, " << crowded
            << " pairs closer than the lattice\n";
  MYOMESH_CHECK(outside == 0 && tooClose == 0 && crowded == 0);

  WallPointOptions bounded = options;
  bounded.maximumPoints = wall.size() / 4; // the estimate from the volume is larger than the count
  MYOMESH_CHECK(WallPoints(shell, bounded).empty());
  bounded.needleRatio = 3.0;
  MYOMESH_CHECK(WallPoints(shell, bounded).empty());

  // The quality mode with them, against the quality refinement of the surface points' mesh: the
  // refinement alone (the same target) cannot reach across the wall.
  MesherOptions quality = plain;
  quality.targetDihedralAngle = 18.0;
  MeshResult fine;
  MYOMESH_CHECK(MeshShell(shell, quality, fine, error));
  const ValidationReport report = ValidateMesh(fine.points, fine.tets, shell.faces);
  std::cout << report.message;
  MYOMESH_CHECK(report.valid);
  MYOMESH_CHECK(fine.stats.wallPoints > 100);
  MYOMESH_CHECK(fine.stats.steinerPoints == static_cast<Id>(fine.points.size() - shell.points.size()));
  MYOMESH_CHECK(fine.stats.wallPoints + fine.stats.qualityPoints <= fine.stats.steinerPoints);
  for (std::size_t v = shell.points.size(); v < fine.points.size(); ++v)
  {
    MYOMESH_CHECK(fine.pointLabels[v] == PointLabel::Interior);
  }
  std::size_t coarseUnder10 = 0, fineUnder10 = 0;
  const double before = Worst(coarse, coarseUnder10), after = Worst(fine, fineUnder10);
  std::cout << "surface points only: " << coarse.tets.size() << " tets, smallest dihedral " << before
            << ", " << coarseUnder10 << " under 10; quality mode: " << fine.tets.size() << " tets, "
            << fine.stats.wallPoints << " wall points, " << fine.stats.qualityPoints
            << " quality points, smallest dihedral " << after << ", " << fineUnder10 << " under 10\n";
  MYOMESH_CHECK(after > before && fineUnder10 < coarseUnder10);
  return MYOMESH_TEST_RESULT();
}

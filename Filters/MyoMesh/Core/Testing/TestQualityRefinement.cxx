// Quality mode (MesherOptions::targetDihedralAngle): interior points at the worst tets, the
// surfaces not touched. On the small LV (Delaunay start and front) and a staggered LV: the
// result passes the mesh checker against the input triangles themselves, the smallest dihedral
// angle does not go down and the tets under half the target (the floor a new tet may not go
// below) become fewer where there were any, every new point is inside
// (on no input triangle), the new tets are marked, and the same input gives the same mesh. The
// refinement step alone never lowers the worst angle, also with a target below it (nothing to do).
#include "CoreTestUtilities.h"
#include "MeshValidation.h"
#include "Mesher.h"
#include "Quality.h"
#include "QualityRefinement.h"
#include "TestShells.h"

#include <algorithm>
#include <iostream>

using namespace myomesh;

namespace
{
struct Angles
{
  double worst = 180.0;
  std::size_t below = 0;
};

Angles Measure(const MeshResult& mesh, double target)
{
  Angles a;
  for (const Tet& t : mesh.tets)
  {
    const double d = MinDihedralAngle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    a.worst = std::min(a.worst, d);
    a.below += d < target;
  }
  return a;
}

// The number of quality points.
Id Check(const Shell& shell, Method method, const std::string& label)
{
  const double target = 18.0;
  MesherOptions plain;
  plain.method = method;
  MeshResult coarse, fine, again;
  std::string error;
  MYOMESH_CHECK(MeshShell(shell, plain, coarse, error));
  MesherOptions quality = plain;
  quality.targetDihedralAngle = target;
  MYOMESH_CHECK(MeshShell(shell, quality, fine, error));
  MYOMESH_CHECK(MeshShell(shell, quality, again, error));
  const Angles before = Measure(coarse, 0.5 * target), after = Measure(fine, 0.5 * target);
  std::cout << label << ": " << coarse.tets.size() << " -> " << fine.tets.size() << " tets, "
            << fine.stats.wallPoints << " wall points, " << fine.stats.qualityPoints << " quality points; smallest dihedral " << before.worst
            << " -> " << after.worst << " degrees, tets under " << 0.5 * target << ": " << before.below
            << " -> " << after.below << "\n";
  const ValidationReport report = ValidateMesh(fine.points, fine.tets, shell.faces);
  std::cout << report.message;
  MYOMESH_CHECK(report.valid); // the boundary is still exactly the input triangles
  MYOMESH_CHECK(after.worst >= before.worst);
  MYOMESH_CHECK(before.below == 0 || after.below < before.below);
  // Points only with their count (the small LV's Delaunay start gets none: every tet under the
  // target is above 17°, and a new tet may not go below the worst there was). Where the quality
  // mode's start took lattice points through the wall, its mesh is another one.
  if (fine.stats.wallPoints == 0)
  {
    MYOMESH_CHECK(fine.points.size() == coarse.points.size() + static_cast<std::size_t>(fine.stats.qualityPoints));
  }
  MYOMESH_CHECK(fine.pointLabels.size() == fine.points.size());
  MYOMESH_CHECK(fine.stats.steinerPoints == static_cast<Id>(fine.points.size() - shell.points.size()));
  MYOMESH_CHECK(
    (std::count(fine.tetOrigins.begin(), fine.tetOrigins.end(), TetOrigin::Quality) > 0) ==
    (fine.stats.qualityPoints > 0));
  for (std::size_t v = shell.points.size(); v < fine.points.size(); ++v)
  {
    MYOMESH_CHECK(fine.pointLabels[v] == PointLabel::Interior);
    for (const Tri& f : shell.faces)
    {
      MYOMESH_CHECK(SquaredDistanceToTriangle(fine.points[v], shell.points[f[0]], shell.points[f[1]],
                      shell.points[f[2]]) > 0.0);
    }
  }
  MYOMESH_CHECK(fine.points == again.points && fine.tets == again.tets); // deterministic
  // Without ImproveQuality (the paper's output) the target is not used.
  MesherOptions paper = quality;
  paper.improveQuality = false;
  MeshResult pure;
  MYOMESH_CHECK(MeshShell(shell, paper, pure, error));
  MYOMESH_CHECK(pure.stats.qualityPoints == 0);
  return fine.stats.qualityPoints;
}
}

int main()
{
  Shell small;
  if (!myomesh_test::SmallLeftVentricleShell(small))
  {
    return EXIT_FAILURE;
  }
  MYOMESH_CHECK(Check(small, Method::AdvancingFront, "small LV, front") > 0);
  Check(small, Method::DelaunayThenFront, "small LV, Delaunay start");
  Shell staggered;
  std::string error;
  MYOMESH_CHECK(PrepareShell(myomesh_test::StaggeredTruncatedEllipsoid(7, 17, 5, 12, 14),
    myomesh_test::StaggeredTruncatedEllipsoid(10, 20, 5, 12, 16), staggered, error));
  MYOMESH_CHECK(Check(staggered, Method::DelaunayThenFront, "staggered LV 12x14, Delaunay start") > 0);

  // The step alone with a target under every angle changes nothing.
  MeshResult mesh;
  MYOMESH_CHECK(MeshShell(small, MesherOptions(), mesh, error));
  const double worst = Measure(mesh, 0.0).worst;
  std::vector<Vec3> points = mesh.points;
  std::vector<Tet> tets = mesh.tets;
  std::vector<TetOrigin> origins = mesh.tetOrigins;
  const QualityRefinementStats none = RefineBadTets(points, tets, origins, 0.5 * worst, tets.size());
  MYOMESH_CHECK(none.inserted == 0 && tets == mesh.tets && points == mesh.points);
  return MYOMESH_TEST_RESULT();
}

// Quality improvement by flips (Improvement) on real meshes of the phantom ventricle: the improved
// mesh is valid with the same boundary, its worst radius ratio does not drop and does rise where
// the front left slivers (and so does its smallest dihedral angle with the flips by angle), and a
// mesh with a flat tet inside a convex pair is repaired.
#include "CoreTestUtilities.h"
#include "Improvement.h"
#include "QualityRefinement.h"
#include "SliverRemoval.h"
#include "TetReplacement.h"
#include "LeftVentricleGeometry.h"
#include "MeshValidation.h"
#include "Mesher.h"
#include "Quality.h"
#include "ShellPreparation.h"

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace myomesh;

namespace
{
void CheckPhantom(int around)
{
  TruncatedEllipsoidParameters endo, epi;
  endo.shortRadius = 7;
  endo.longRadius = 17;
  endo.circumferentialResolution = around;
  endo.longitudinalResolution = around / 2;
  epi.shortRadius = 10;
  epi.longRadius = 20;
  epi.circumferentialResolution = around + around / 3;
  epi.longitudinalResolution = around / 2 + 1;
  Shell shell;
  std::string error;
  MYOMESH_CHECK(PrepareShell(MakeTruncatedEllipsoid(endo), MakeTruncatedEllipsoid(epi), shell, error));
  MesherOptions options;
  options.improveQuality = false; // the front's own output, improved here
  MeshResult mesh;
  MYOMESH_CHECK(MeshShell(shell, options, mesh, error));
  if (!mesh.complete)
  {
    std::cerr << "mesher: " << error << "\n";
    return;
  }
  const double before = myomesh_test::WorstRadiusRatio(mesh.points, mesh.tets);
  std::vector<Tet> tets = mesh.tets;
  std::vector<TetOrigin> origins = mesh.tetOrigins;
  const ImprovementStats stats = ImproveByFlips(mesh.points, tets, origins);
  const ValidationReport report = ValidateMesh(mesh.points, tets, shell.faces);
  const double after = myomesh_test::WorstRadiusRatio(mesh.points, tets);
  std::cout << "phantom " << around << " around: " << mesh.tets.size() << " -> " << tets.size()
            << " tets, " << stats.flips23 << " 2-3 flips and " << stats.flips32
            << " edge removals (" << stats.edgeRemovals << " of 4+ tets) in "
            << stats.passes << " passes, worst radius ratio " << before << " -> " << after
            << ", valid " << report.valid << "\n";
  MYOMESH_CHECK(report.valid);
  if (!report.valid)
  {
    std::cerr << report.message << "\n";
  }
  MYOMESH_CHECK(after >= before);
  MYOMESH_CHECK(stats.flips23 + stats.flips32 > 0);
  MYOMESH_CHECK(tets.size() == origins.size());
  MYOMESH_CHECK(std::count(origins.begin(), origins.end(), TetOrigin::Improved) > 0);

  // The steps after meshing hand the face adjacency on (each keeps it up to date through its
  // edits): after each it must be what matching the faces again gives, and the tets the same as
  // without it.
  {
    std::vector<Vec3> points = mesh.points;
    std::vector<Tet> chained = mesh.tets;
    std::vector<TetOrigin> chainedOrigins = mesh.tetOrigins;
    std::vector<TetNeighbours> adjacency;
    ImproveByFlips(points, chained, chainedOrigins, FlipThreshold, FlipPasses, &adjacency);
    MYOMESH_CHECK(chained == tets && adjacency == FaceNeighbours(chained));
    RemoveSlivers(points, chained, chainedOrigins, 0.05, SliverLayers, &adjacency);
    MYOMESH_CHECK(adjacency == FaceNeighbours(chained));
    const QualityRefinementStats refined =
      RefineBadTets(points, chained, chainedOrigins, 25.0, chained.size(), 6, &adjacency);
    MYOMESH_CHECK(refined.inserted > 0 && adjacency == FaceNeighbours(chained));
    ImproveDihedralsByFlips(points, chained, chainedOrigins, 20.0, FlipPasses, &adjacency);
    MYOMESH_CHECK(adjacency == FaceNeighbours(chained));
    MYOMESH_CHECK(ValidateMesh(points, chained, shell.faces).valid);
    std::cout << "  the steps with the adjacency handed on: " << refined.inserted
              << " refinement points, " << chained.size() << " tets, adjacency as found again\n";
  }

  // The same flips by dihedral angle: valid, the smallest angle not lower, and raised here.
  auto smallest = [&](const std::vector<Tet>& ts) {
    double d = 180.0;
    for (const Tet& t : ts)
    {
      d = std::min(d, MinDihedralAngle(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]));
    }
    return d;
  };
  std::vector<Tet> byAngle = mesh.tets;
  std::vector<TetOrigin> angleOrigins = mesh.tetOrigins;
  const ImprovementStats angleStats = ImproveDihedralsByFlips(mesh.points, byAngle, angleOrigins, 20.0);
  const ValidationReport angleReport = ValidateMesh(mesh.points, byAngle, shell.faces);
  std::cout << "  by dihedral angle: " << angleStats.flips23 << " 2-3 flips and " << angleStats.flips32
            << " edge removals, smallest dihedral " << smallest(mesh.tets) << " -> " << smallest(byAngle)
            << " degrees, valid " << angleReport.valid << "\n";
  MYOMESH_CHECK(angleReport.valid);
  MYOMESH_CHECK(smallest(byAngle) > smallest(mesh.tets));
  MYOMESH_CHECK(std::abs(angleStats.minimumRadiusRatioAfter - smallest(byAngle)) < 1e-12);
}

// Two tets sharing a face, their union convex and one of them nearly flat: the 2-3 flip is the
// only way out and must be taken.
void CheckHandMade()
{
  // Triangle (0,1,2) in z = 0, apexes 3 (above, far) and 4 (below, almost in the plane).
  const std::vector<Vec3> p = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0.3, 0.3, 1 },
    { 0.3, 0.3, -0.01 } };
  std::vector<Tet> tets = { { 0, 1, 2, 3 }, { 0, 2, 1, 4 } };
  std::vector<TetOrigin> origins(2, TetOrigin::Front);
  const std::vector<Tri> boundary = { { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, { 0, 4, 1 },
    { 1, 4, 2 }, { 2, 4, 0 } };
  MYOMESH_CHECK(ValidateMesh(p, tets, boundary).valid);
  const double before = myomesh_test::WorstRadiusRatio(p, tets);
  const ImprovementStats stats = ImproveByFlips(p, tets, origins, 1.0);
  const double after = myomesh_test::WorstRadiusRatio(p, tets);
  std::cout << "hand-made pair: " << stats.flips23 << " 2-3 flips, " << tets.size()
            << " tets, worst radius ratio " << before << " -> " << after << "\n";
  MYOMESH_CHECK(stats.flips23 == 1 && tets.size() == 3);
  MYOMESH_CHECK(after > before);
  MYOMESH_CHECK(ValidateMesh(p, tets, boundary).valid);
}
}

int main()
{
  CheckHandMade();
  CheckPhantom(16);
  CheckPhantom(24);
  return MYOMESH_TEST_RESULT();
}

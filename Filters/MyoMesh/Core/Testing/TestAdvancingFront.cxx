// The mesher on hand-built shells (no shell preparation involved), each result validated.
#include "CoreTestUtilities.h"
#include "MeshValidation.h"
#include "Mesher.h"
#include "ShellPreparation.h"
#include "TestShells.h"
#include "WallThickness.h"

#include <chrono>
#include <cmath>
#include <map>

using namespace myomesh;
using myomesh_test::Icosphere;
using myomesh_test::Scaled;

namespace
{
// Both surfaces closed and outward: the shell is the endocardium reversed plus the epicardium.
Shell HandShell(const TriangleSurface& endo, const TriangleSurface& epi)
{
  Shell shell;
  shell.points = endo.points;
  shell.points.insert(shell.points.end(), epi.points.begin(), epi.points.end());
  shell.numberOfEndocardialPoints = static_cast<Id>(endo.points.size());
  shell.pointLabels.assign(endo.points.size(), PointLabel::Endocardium);
  shell.pointLabels.resize(shell.points.size(), PointLabel::Epicardium);
  for (std::size_t i = 0; i < endo.triangles.size(); ++i)
  {
    const Tri& t = endo.triangles[i];
    shell.faces.push_back({ t[0], t[2], t[1] });
    shell.faceLabels.push_back(FaceLabel::Endocardium);
    shell.faceInputIds.push_back(static_cast<Id>(i));
  }
  const Id off = shell.numberOfEndocardialPoints;
  for (std::size_t i = 0; i < epi.triangles.size(); ++i)
  {
    const Tri& t = epi.triangles[i];
    shell.faces.push_back({ t[0] + off, t[1] + off, t[2] + off });
    shell.faceLabels.push_back(FaceLabel::Epicardium);
    shell.faceInputIds.push_back(static_cast<Id>(i));
  }
  return shell;
}

void Check(const char* name, const Shell& shell,
  Objective objective = Objective::DistanceOverRadiusRatioSquared)
{
  MeshResult result;
  std::string error;
  const auto t0 = std::chrono::steady_clock::now();
  MesherOptions options;
  options.objective = objective;
  const bool ok = MeshShell(shell, options, result, error);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  MYOMESH_CHECK(ok);
  if (!ok)
  {
    std::cerr << name << ": " << error << "\n";
    return;
  }
  const ValidationReport report = ValidateMesh(result.points, result.tets, shell.faces);
  std::cout << name << ": " << result.tets.size() << " tets, " << result.stats.steinerPoints
            << " Steiner, " << result.stats.auxiliaryFrontFaces << " aux faces, "
            << result.stats.cavities << " cavities (" << result.stats.cavitiesClosedDirectly << " direct, "
            << result.stats.cavitiesClosedByFlip << " flip, " << result.stats.cavitiesClosedBySteiner
            << " Steiner), " << seconds << " s, valid " << report.valid << "\n";
  if (!report.valid)
  {
    std::cerr << name << ": " << report.message << "\n";
  }
  MYOMESH_CHECK(report.valid);
  MYOMESH_CHECK(result.complete);
}
}

int main(int argc, char* argv[])
{
  const int maxLevel = argc > 1 ? std::atoi(argv[1]) : 3;
  for (int level = 1; level <= maxLevel; ++level)
  {
    const TriangleSurface epi = Scaled(Icosphere(level), { 25, 25, 40 });
    const TriangleSurface endo = Scaled(Icosphere(level), { 16, 16, 31 });
    Check(("icosphere shell level " + std::to_string(level)).c_str(), HandShell(endo, epi));
    if (level <= 2) // level 3 takes minutes with this objective (see the issue notes)
    {
      Check(("icosphere shell level " + std::to_string(level) + ", scale-invariant objective").c_str(),
        HandShell(endo, epi), Objective::InverseRadiusRatio);
    }
  }
  {
    const TriangleSurface epi = Scaled(Icosphere(3), { 25, 25, 40 });
    const TriangleSurface endo = Scaled(Icosphere(2), { 15, 15, 30 }, { 2, -1, 3 });
    Check("off-centre, coarser endocardium", HandShell(endo, epi));
  }
  {
    const TriangleSurface epi = Scaled(Icosphere(3), { 25, 25, 40 });
    const TriangleSurface endo = Scaled(Icosphere(3), { 24, 24, 39 });
    Check("thin shell", HandShell(endo, epi));
  }
  {
    const TriangleSurface epi = Scaled(Icosphere(2), { 25e-5, 25e-5, 40e-5 }, { 1e5, 1e5, 1e5 });
    const TriangleSurface endo = Scaled(Icosphere(2), { 16e-5, 16e-5, 31e-5 }, { 1e5, 1e5, 1e5 });
    Check("tiny and far", HandShell(endo, epi));
  }
  {
    // The work budget: a run that cannot finish within it fails with an error saying so (after
    // every retry variant), instead of running on; the same shell meshes with the default budget.
    // The recovered Delaunay start makes no candidate test at all where it holds every face (it
    // does here: it meshes this shell within a budget of 1), so it is off for this check.
    const Shell shell = HandShell(Scaled(Icosphere(2), { 16, 16, 31 }), Scaled(Icosphere(2), { 25, 25, 40 }));
    MesherOptions options;
    options.maximumTestsPerFace = 1;
    MeshResult result;
    std::string error;
    MYOMESH_CHECK(MeshShell(shell, options, result, error));
    MYOMESH_CHECK(result.stats.method == Method::DelaunayThenFront && result.stats.steinerPoints == 0);
    options.recoverBoundary = false;
    const bool ok = MeshShell(shell, options, result, error);
    std::cout << "budget of 1 test per face: " << (ok ? "meshed" : error) << "\n";
    MYOMESH_CHECK(!ok);
    MYOMESH_CHECK(error.find("work limit") != std::string::npos);
    MYOMESH_CHECK(error.find("more runs") != std::string::npos);
    options.maximumTestsPerFace = MesherOptions().maximumTestsPerFace;
    MYOMESH_CHECK(MeshShell(shell, options, result, error));
    MYOMESH_CHECK(result.stats.candidateTests < options.maximumTestsPerFace * 250);
  }
  {
    // A front that stops filling the shell fails long before its budget is spent. This staggered
    // LV (1216 faces) is one: measured, the front alone reaches 67.8 % of the volume and then
    // gains less than 0.25 % per thirty-second of the budget; the rule ends it there instead of
    // letting it run through all 2.4 million tests (until 2026-12-20, with an eighth of the
    // budget as the window, at 74.5 % after 0.17 s). (The Delaunay start meshes it, see
    // TestBoundaryRecovery.)
    Shell shell;
    std::string error;
    MYOMESH_CHECK(PrepareShell(myomesh_test::StaggeredTruncatedEllipsoid(7, 17, 5, 16, 18),
      myomesh_test::StaggeredTruncatedEllipsoid(10, 20, 5, 16, 20), shell, error));
    MesherOptions options;
    options.retryFailedRuns = false;
    options.method = Method::AdvancingFront;
    MeshResult result;
    const bool ok = MeshShell(shell, options, result, error);
    std::cout << "staggered LV, front only: " << (ok ? "meshed" : error) << "\n";
    MYOMESH_CHECK(!ok);
    MYOMESH_CHECK(error.find("the run stalled: its last ") == 0);
    MYOMESH_CHECK(error.find("filled less than 0.25 % of the volume") != std::string::npos);
    // It stopped below 90 % filled, as the rule says.
    const std::size_t at = error.find(" % of the volume, and");
    MYOMESH_CHECK(at != std::string::npos && std::stod(error.substr(error.rfind(' ', at - 1))) < 90.0);
  }
  {
    // A wall many triangles thick goes to the Delaunay start at once: concentric icospheres, so
    // every epicardial point's nearest endocardial point is the one on its own ray, at the wall's
    // thickness.
    const TriangleSurface inner = Scaled(Icosphere(3), { 10, 10, 10 });
    std::vector<double> edges;
    for (const Tri& t : inner.triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Vec3 &p = inner.points[t[k]], &q = inner.points[t[(k + 1) % 3]];
        edges.push_back(std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])));
      }
    }
    std::nth_element(edges.begin(), edges.begin() + edges.size() / 2, edges.end());
    const double edge = edges[edges.size() / 2];
    for (const double wall : { 1.0, 20.0 })
    {
      const Shell shell = HandShell(inner, Scaled(Icosphere(3), { 10 + wall, 10 + wall, 10 + wall }));
      const double measured = WallThicknessInEdges(shell);
      std::cout << "wall " << wall << " mm: " << measured << " edges of " << edge << " mm\n";
      MYOMESH_CHECK(std::abs(measured - wall / edge) < 1e-9 * measured);
    }
    const Shell thick = HandShell(inner, Scaled(Icosphere(3), { 30, 30, 30 }));
    MesherOptions options;
    MeshResult result;
    std::string error;
    MYOMESH_CHECK(MeshShell(thick, options, result, error));
    std::cout << "thick wall: " << result.stats.attempts << " runs, method " << int(result.stats.method) << "\n";
    MYOMESH_CHECK(result.stats.attempts == 1 && result.stats.method == Method::DelaunayThenFront);
    MYOMESH_CHECK(std::abs(result.stats.wallThickness - 20.0 / edge) < 1e-9 * result.stats.wallThickness);
    const std::vector<Tet> skipped = result.tets;
    // Without the limit the front runs first; where it fails, the Delaunay start that follows
    // makes the same mesh.
    options.maximumFrontWallThickness = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    MYOMESH_CHECK(MeshShell(thick, options, result, error));
    std::cout << "thick wall, front first: " << result.stats.attempts << " runs, method "
              << int(result.stats.method) << ", "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
    MYOMESH_CHECK(result.stats.attempts > 1 || result.stats.method == Method::AdvancingFront);
    MYOMESH_CHECK(result.stats.method == Method::AdvancingFront || result.tets == skipped);
  }
  return MYOMESH_TEST_RESULT();
}

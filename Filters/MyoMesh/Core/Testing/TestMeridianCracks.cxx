// Two truncated ellipsoids whose rings sit at the same angles, each ring turned by half a step
// from the one before (the staggered lattice of many generated LV surfaces): the points of every
// other ring of both walls lie on the same meridian planes in exact arithmetic and off them by
// rounding. Where two parts of the front meet there they leave cracks flatter than any tet the
// cavity stage normally accepts (MesherOptions::flatRadiusRatio). This checks that a run that
// accepts any positive tet meshes such a shell validly, which is what the last retry variants of
// MeshShell do, and that the default run indeed cannot (else the test would prove nothing).
#include "CoreTestUtilities.h"
#include "MeshValidation.h"
#include "Mesher.h"
#include "ShellPreparation.h"
#include "TestShells.h"

#include <chrono>
#include <cmath>
#include <limits>

using namespace myomesh;

int main()
{
  // The Land et al. LV (endo rs 7, rl 17; epi rs 10, rl 20; base z = 5), 40 points per ring.
  Shell shell;
  std::string error;
  if (!PrepareShell(myomesh_test::StaggeredTruncatedEllipsoid(7, 17, 5, 40, 18),
        myomesh_test::StaggeredTruncatedEllipsoid(10, 20, 5, 40, 20), shell, error))
  {
    std::cerr << "PrepareShell: " << error << "\n";
    return EXIT_FAILURE;
  }
  std::cout << shell.points.size() << " points, " << shell.faces.size() << " faces\n";

  MesherOptions one;
  one.retryFailedRuns = false;
  one.method = Method::DelaunayThenFront;
  one.frontPointRadiusRatio = 0.0;
  // The plain Delaunay start, as in the retry variants that accept any positive tet. With the
  // shell edges recovered (measured at 50cd968) even the default run meshes this shell: the
  // crack this test is about is not left then.
  one.recoverBoundary = false;

  const auto start = std::chrono::steady_clock::now();
  MeshResult refused;
  std::string why;
  const bool defaultMeshed = MeshShell(shell, one, refused, why);
  std::cout << "flatRadiusRatio " << one.flatRadiusRatio << ": "
            << (defaultMeshed ? "meshed" : "failed: " + why.substr(0, 160)) << "\n";
  MYOMESH_CHECK(!defaultMeshed);

  MesherOptions anyPositive = one;
  anyPositive.flatRadiusRatio = std::numeric_limits<double>::min();
  MeshResult mesh;
  const bool meshed = MeshShell(shell, anyPositive, mesh, error);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "any positive tet: " << (meshed ? "meshed" : "failed: " + error.substr(0, 160))
            << ", " << mesh.tets.size() << " tets, worst radius ratio "
            << (meshed ? myomesh_test::WorstRadiusRatio(mesh.points, mesh.tets) : 0.0) << " ("
            << seconds << " s for both runs)\n";
  MYOMESH_CHECK(meshed);
  if (meshed)
  {
    const ValidationReport report = ValidateMesh(mesh.points, mesh.tets, shell.faces);
    std::cout << report.message;
    MYOMESH_CHECK(report.valid);
    MYOMESH_CHECK(mesh.complete);
    // The quality pass removes the flat tets the crack needed (measured on the shared land-m:
    // worst radius ratio 1e-3).
    MYOMESH_CHECK(myomesh_test::WorstRadiusRatio(mesh.points, mesh.tets) > 1e-5);
  }
  return MYOMESH_TEST_RESULT();
}

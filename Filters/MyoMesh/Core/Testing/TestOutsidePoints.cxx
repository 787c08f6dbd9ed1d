// OutsidePoints, the points the Delaunay start adds near the shell's middle: each must lie
// outside the shell (in the blood pool, or beyond the epicardium), never in the wall, and the
// meshes made with them must not keep them.
#include "CoreTestUtilities.h"
#include "MeshValidation.h"
#include "Mesher.h"
#include "OutsidePoints.h"
#include "ShellPreparation.h"
#include "TestShells.h"
#include "VectorMath.h"

#include <cmath>
#include <iostream>

using namespace myomesh;
using myomesh_test::Icosphere;
using myomesh_test::Scaled;

namespace
{
Shell Prepared(const TriangleSurface& endo, const TriangleSurface& epi)
{
  Shell shell;
  std::string error;
  MYOMESH_CHECK(PrepareShell(endo, epi, shell, error));
  return shell;
}

// The default mesh of the shell is valid and has no point but the shell's and its Steiner
// points (the outside points are dropped with the box corners).
void CheckMesh(const char* what, const Shell& shell)
{
  MeshResult mesh;
  std::string error;
  MYOMESH_CHECK(MeshShell(shell, MesherOptions(), mesh, error));
  MYOMESH_CHECK(ValidateMesh(mesh.points, mesh.tets, shell.faces).valid);
  MYOMESH_CHECK(mesh.points.size() == shell.points.size() + mesh.stats.steinerPoints);
  std::cout << what << ": " << mesh.tets.size() << " tets, " << mesh.stats.steinerPoints
            << " Steiner points\n";
}

// Concentric spheres, radii 10 and 20: the candidates on the axis are at 0, 4.6, 9.1 and 13.7
// from the centre (the spread is 9.1). 9.1 is too near the endocardium; 13.7 is in the wall,
// where the segment along +x crosses the epicardium once, and must be refused.
void CheckConcentric()
{
  const Shell shell =
    Prepared(Scaled(Icosphere(3), { 10, 10, 10 }), Scaled(Icosphere(3), { 20, 20, 20 }));
  const std::vector<Vec3> points = OutsidePoints(shell.points, shell.faces);
  std::cout << "concentric spheres: " << points.size() << " outside points\n";
  MYOMESH_CHECK(points.size() == 3);
  for (const Vec3& p : points)
  {
    std::cout << "  at " << Norm(p) << " from the centre\n";
    MYOMESH_CHECK(Norm(p) < 9.5); // inside the endocardium's inscribed sphere
  }
  CheckMesh("concentric spheres", shell);
}

// The endocardium far off centre: the points' mean and the principal axis through it lie in the
// wall, so every point returned must be in the endocardium or beyond the epicardium.
void CheckOffCentre()
{
  const Vec3 centre{ 12, 0, 0 };
  const Shell shell =
    Prepared(Scaled(Icosphere(2), { 3, 3, 3 }, centre), Scaled(Icosphere(3), { 20, 20, 20 }));
  const std::vector<Vec3> points = OutsidePoints(shell.points, shell.faces);
  std::cout << "off-centre endocardium: " << points.size() << " outside points\n";
  for (const Vec3& p : points)
  {
    const double fromEndo = Norm(Sub(p, centre));
    std::cout << "  at " << fromEndo << " from the endocardium's centre, " << Norm(p)
              << " from the epicardium's\n";
    MYOMESH_CHECK(fromEndo < 2.9 || Norm(p) > 20.1);
  }
  CheckMesh("off-centre endocardium", shell);
}

// An open LV (the base ring closes it): the points on its long axis inside the blood pool.
void CheckLeftVentricle()
{
  Shell shell;
  MYOMESH_CHECK(myomesh_test::SmallLeftVentricleShell(shell));
  const std::vector<Vec3> points = OutsidePoints(shell.points, shell.faces);
  std::cout << "small LV: " << points.size() << " outside points\n";
  MYOMESH_CHECK(!points.empty());
  for (const Vec3& p : points)
  {
    // Inside the endocardium (r_s 7, r_l 17, base at z = 5), with a margin for its facets.
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1]);
    const double e = (r / 7) * (r / 7) + (p[2] / 17) * (p[2] / 17);
    std::cout << "  at (" << p[0] << ", " << p[1] << ", " << p[2] << ")\n";
    MYOMESH_CHECK(e < 0.9 && p[2] < 5);
  }
  CheckMesh("small LV", shell);
}
}

int main()
{
  CheckConcentric();
  CheckOffCentre();
  CheckLeftVentricle();
  return MYOMESH_TEST_RESULT();
}

// Smoothing of interior points (Smoothing): a point pushed towards a corner of a cube moves back
// inside, raising the worst tet of its star, without moving an input point or inverting a tet; a
// point already at the best place of its star stays; by the smallest dihedral angle as well. (Every mesh of the Cases test is smoothed and
// validated there.)
#include "CoreTestUtilities.h"
#include "MeshValidation.h"
#include "Predicates.h"
#include "Quality.h"
#include "Smoothing.h"

#include <algorithm>
#include <iostream>

using namespace myomesh;

namespace
{
bool AllPositive(const std::vector<Vec3>& p, const std::vector<Tet>& tets)
{
  for (const Tet& t : tets)
  {
    if (exact::Orient3D(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) <= 0)
    {
      return false;
    }
  }
  return true;
}

// The unit cube's 12 boundary triangles coned to point 8 at `inner`.
void Cube(const Vec3& inner, std::vector<Vec3>& points, std::vector<Tet>& tets)
{
  points.clear();
  for (int i = 0; i < 8; ++i)
  {
    points.push_back({ double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1) });
  }
  points.push_back(inner);
  const int quads[6][4] = { { 0, 1, 3, 2 }, { 4, 6, 7, 5 }, { 0, 4, 5, 1 }, { 2, 3, 7, 6 },
    { 0, 2, 6, 4 }, { 1, 5, 7, 3 } };
  tets.clear();
  for (const auto& q : quads)
  {
    for (const Tri& f : { Tri{ q[0], q[1], q[2] }, Tri{ q[0], q[2], q[3] } })
    {
      Tet t{ f[0], f[1], f[2], 8 };
      if (exact::Orient3D(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) < 0)
      {
        std::swap(t[0], t[1]);
      }
      tets.push_back(t);
    }
  }
}
}

int main()
{
  std::vector<Vec3> points;
  std::vector<Tet> tets;
  Cube({ 0.9, 0.85, 0.8 }, points, tets);
  MYOMESH_CHECK(AllPositive(points, tets));
  const std::vector<Vec3> before = points;
  const double worstBefore = myomesh_test::WorstRadiusRatio(points, tets);
  const SmoothingStats stats = SmoothInteriorPoints(points, tets, 8);
  const double worstAfter = myomesh_test::WorstRadiusRatio(points, tets);
  std::cout << "cube: worst radius ratio " << worstBefore << " -> " << worstAfter << ", " << stats.moved
            << " moves in " << stats.passes << " passes, point at (" << points[8][0] << ", "
            << points[8][1] << ", " << points[8][2] << ")\n";
  MYOMESH_CHECK(stats.moved > 0);
  MYOMESH_CHECK(worstAfter > 1.5 * worstBefore);
  MYOMESH_CHECK(AllPositive(points, tets));
  MYOMESH_CHECK(std::equal(before.begin(), before.begin() + 8, points.begin()));

  // The same by the smallest dihedral angle (the quality mode's last smoothing).
  Cube({ 0.9, 0.85, 0.8 }, points, tets);
  auto worstAngle = [&]() {
    double worst = 180.0;
    for (const Tet& t : tets)
    {
      worst = std::min(worst, MinDihedralAngle(points[t[0]], points[t[1]], points[t[2]], points[t[3]]));
    }
    return worst;
  };
  const double angleBefore = worstAngle();
  const SmoothingStats byAngle = SmoothInteriorPoints(points, tets, 8, 4, MinDihedralAngle);
  const double angleAfter = worstAngle();
  std::cout << "cube by dihedral angle: " << angleBefore << " -> " << angleAfter << " degrees, "
            << byAngle.moved << " moves\n";
  MYOMESH_CHECK(byAngle.moved > 0 && angleAfter > angleBefore + 5.0);
  MYOMESH_CHECK(AllPositive(points, tets));
  MYOMESH_CHECK(std::equal(before.begin(), before.begin() + 8, points.begin()));

  // At the centre of the cube no try raises the star's worst tet: nothing moves.
  Cube({ 0.5, 0.5, 0.5 }, points, tets);
  const SmoothingStats still = SmoothInteriorPoints(points, tets, 8);
  MYOMESH_CHECK(still.moved == 0);
  MYOMESH_CHECK(points[8] == (Vec3{ 0.5, 0.5, 0.5 }));

  // Nothing movable: input points only.
  Cube({ 0.9, 0.85, 0.8 }, points, tets);
  MYOMESH_CHECK(SmoothInteriorPoints(points, tets, 9).moved == 0);
  return MYOMESH_TEST_RESULT();
}

// ShellParity, the exact inside/outside test by the parity of an axis ray's crossings: on a
// shell of two concentric icospheres, points in the wall are inside, points in the blood pool
// and beyond the epicardium outside, a shell point undecided; a ray through an edge or a
// vertex leaves the answer to another ray.
#include "CoreTestUtilities.h"
#include "ShellParity.h"
#include "ShellPreparation.h"
#include "TestShells.h"
#include "VectorMath.h"

#include <cstdint>
#include <iostream>

using namespace myomesh;
using myomesh_test::Icosphere;
using myomesh_test::Scaled;

int main()
{
  Shell shell;
  std::string error;
  MYOMESH_CHECK(PrepareShell(
    Scaled(Icosphere(2), { 10, 10, 10 }), Scaled(Icosphere(2), { 20, 20, 20 }), shell, error));
  const ShellParity parity(shell.points, shell.points.size(), shell.faces);
  // The icospheres' inscribed and circumscribed radii are about 0.95 and 1 times their radius.
  for (double r : { 2.0, 5.0, 9.0 })
  {
    MYOMESH_CHECK(parity.Side({ r * 0.6, r * 0.64, r * 0.48 }) == 1); // blood pool
  }
  for (double r : { 12.0, 15.0, 18.5 })
  {
    MYOMESH_CHECK(parity.Side({ r * 0.6, r * 0.64, r * 0.48 }) == -1); // wall
    MYOMESH_CHECK(parity.Side({ -r, 0.01, 0.02 }) == -1);
  }
  MYOMESH_CHECK(parity.Side({ 25.0, 1.0, 2.0 }) == 1); // beyond the epicardium
  MYOMESH_CHECK(parity.Side({ 0.0, -40.0, 0.0 }) == 1);
  // A shell point: in the plane of its faces, so no ray decides.
  MYOMESH_CHECK(parity.Side(shell.points[shell.faces[7][1]]) == 0);
  // The +x ray from a wall point straight behind the epicardium's vertex of largest x passes
  // through that vertex, and another ray decides.
  Id vertex = 0;
  for (Id v = 0; v < static_cast<Id>(shell.points.size()); ++v)
  {
    if (shell.points[v][0] > shell.points[vertex][0])
    {
      vertex = v;
    }
  }
  const Vec3& top = shell.points[vertex];
  const Vec3 behind{ top[0] - 3.0, top[1], top[2] }; // in the wall, 3 inside the outer vertex
  std::cout << "+x ray through vertex " << vertex << ": " << parity.RaySide(behind, 0, 1)
            << ", Side " << parity.Side(behind) << "\n";
  MYOMESH_CHECK(parity.RaySide(behind, 0, 1) == 0);
  MYOMESH_CHECK(parity.Side(behind) == -1);
  // Every direction agrees on a point in the wall away from edges.
  const Vec3 wall{ 9.0, 8.5, 6.5 };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int sign : { 1, -1 })
    {
      const int side = parity.RaySide(wall, axis, sign);
      MYOMESH_CHECK(side == -1 || side == 0);
    }
  }
  // Rays that decide agree: the +x ray (through the grid) and the five others (every face), on
  // points spread over the box; almost all are decided by the first.
  std::uint64_t state = 20261221;
  auto next = [&state]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  int decided = 0, points = 0;
  for (int k = 0; k < 3000; ++k, ++points)
  {
    const Vec3 p{ -24.0 + 48.0 * next(), -24.0 + 48.0 * next(), -24.0 + 48.0 * next() };
    int side = 0;
    bool agree = true;
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int sign : { 1, -1 })
      {
        const int s = parity.RaySide(p, axis, sign);
        agree = agree && (s == 0 || side == 0 || s == side);
        side = side == 0 ? s : side;
      }
    }
    MYOMESH_CHECK(agree);
    decided += parity.RaySide(p, 0, 1) != 0;
    // The truth for these spheres, away from the faces' band of radii.
    const double r = Norm(p);
    if (side != 0 && (r < 9.0 || (r > 10.5 && r < 18.5) || r > 20.5))
    {
      MYOMESH_CHECK(side == (r > 10.5 && r < 18.5 ? -1 : 1));
    }
  }
  std::cout << decided << " of " << points << " random points decided by the +x ray\n";
  MYOMESH_CHECK(decided > points * 0.99);
  return MYOMESH_TEST_RESULT();
}

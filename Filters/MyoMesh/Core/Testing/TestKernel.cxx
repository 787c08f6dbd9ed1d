// DualDepthBound, the doubles' bound KernelCentre trusts to skip its exact LP: it must never be
// below the true depth (a kernel would be missed), and it should be close to it (or it skips
// nothing).
#include "CoreTestUtilities.h"
#include "Kernel.h"

#include <cmath>
#include <iostream>

using namespace myomesh;

namespace
{
void CheckBound(const char* what, const std::vector<Vec3>& normals,
  const std::vector<double>& offsets, double depth)
{
  const double bound = DualDepthBound(normals, offsets);
  std::cout << what << ": depth " << depth << ", bound " << bound << "\n";
  MYOMESH_CHECK(bound >= depth - 1e-12);
  MYOMESH_CHECK(bound <= depth + 1e-9);
}

Vec3 Unit(double x, double y, double z)
{
  const double n = std::sqrt(x * x + y * y + z * z);
  return { x / n, y / n, z / n };
}
}

int main()
{
  // n . x - t >= b: the half-space n . x >= b + t; with b = -r around the origin the depth is r.
  // A cube of half side 0.4: the largest ball inside has radius 0.4.
  std::vector<Vec3> cube;
  for (int k = 0; k < 3; ++k)
  {
    Vec3 n{ 0, 0, 0 };
    n[k] = 1;
    cube.push_back(n);
    n[k] = -1;
    cube.push_back(n);
  }
  CheckBound("cube", cube, std::vector<double>(6, -0.4), 0.4);
  // A regular tetrahedron with inradius 0.3 (inward normals towards the origin).
  const std::vector<Vec3> tet{ Unit(1, 1, 1), Unit(1, -1, -1), Unit(-1, 1, -1),
    Unit(-1, -1, 1) };
  CheckBound("tetrahedron", tet, std::vector<double>(4, -0.3), 0.3);
  // The cap t <= 1 binds in a large box.
  CheckBound("large box", cube, std::vector<double>(6, -5.0), 1.0);
  // The same tetrahedron moved off the origin by (0.2, -0.1, 0.05): b_i = n_i . c - r.
  std::vector<double> moved;
  for (const auto& n : tet)
  {
    moved.push_back(n[0] * 0.2 - n[1] * 0.1 + n[2] * 0.05 - 0.3);
  }
  CheckBound("moved tetrahedron", tet, moved, 0.3);
  // No kernel: the slab x >= 0.25 and x <= -0.25 inside the cube; the best t is -0.25.
  std::vector<Vec3> slab = cube;
  std::vector<double> offsets(6, -0.4);
  slab.push_back({ 1, 0, 0 });
  offsets.push_back(0.25);
  slab.push_back({ -1, 0, 0 });
  offsets.push_back(0.25);
  CheckBound("empty", slab, offsets, -0.25);
  // A thin wedge: two planes 1e-4 apart in y, so the depth is 5e-5, below any useful limit.
  std::vector<Vec3> thin = cube;
  std::vector<double> thinOffsets(6, -0.4);
  thin.push_back({ 0, 1, 0 });
  thinOffsets.push_back(-5e-5);
  thin.push_back({ 0, -1, 0 });
  thinOffsets.push_back(-5e-5);
  CheckBound("thin", thin, thinOffsets, 5e-5);
  return myomesh_test::Failures() == 0 ? 0 : 1;
}

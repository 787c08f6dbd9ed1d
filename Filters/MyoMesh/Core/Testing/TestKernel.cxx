// DualDepthBound, the doubles' bound KernelCentre trusts to skip its exact LP: it must never be
// below the true depth (a kernel would be missed), and it should be close to it (or it skips
// nothing). Its primal, the centre KernelCentre tries before the exact LP, must be an optimum:
// as deep as the true depth, and where the centre is unique, there. KernelCentre's point is
// moved from that optimum towards the vertices' centroid while it keeps 90 % of the depth.
#include "CoreTestUtilities.h"
#include "Kernel.h"
#include "Predicates.h"

#include <cmath>
#include <iostream>

using namespace myomesh;

namespace
{
void CheckBound(const char* what, const std::vector<Vec3>& normals,
  const std::vector<double>& offsets, double depth, const Vec3* centre = nullptr)
{
  double primal[4] = { 0, 0, 0, 0 };
  const double bound = DualDepthBound(normals, offsets, primal);
  std::cout << what << ": depth " << depth << ", bound " << bound << ", primal (" << primal[0]
            << ", " << primal[1] << ", " << primal[2] << ") t " << primal[3] << "\n";
  MYOMESH_CHECK(bound >= depth - 1e-12);
  MYOMESH_CHECK(bound <= depth + 1e-9);
  MYOMESH_CHECK(std::abs(primal[3] - depth) <= 1e-9);
  // The primal is feasible: every plane at least t away (to rounding).
  for (std::size_t i = 0; i < normals.size(); ++i)
  {
    const double slack = normals[i][0] * primal[0] + normals[i][1] * primal[1] +
      normals[i][2] * primal[2] - primal[3] - offsets[i];
    MYOMESH_CHECK(slack >= -1e-9);
  }
  if (centre)
  {
    for (int k = 0; k < 3; ++k)
    {
      MYOMESH_CHECK(std::abs(primal[k] - (*centre)[k]) <= 1e-9);
    }
  }
}

// A box of half sides h around c, 12 triangles each with the box on its positive side.
void Box(const Vec3& c, const Vec3& h, std::vector<Vec3>& points, std::vector<Tri>& faces)
{
  points.clear();
  faces.clear();
  for (int i = 0; i < 8; ++i)
  {
    points.push_back({ c[0] + ((i & 1) ? h[0] : -h[0]), c[1] + ((i & 2) ? h[1] : -h[1]),
      c[2] + ((i & 4) ? h[2] : -h[2]) });
  }
  const int quads[6][4] = { { 0, 1, 3, 2 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 },
    { 0, 2, 6, 4 }, { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    for (const Tri& t : { Tri{ q[0], q[1], q[2] }, Tri{ q[0], q[2], q[3] } })
    {
      faces.push_back(exact::Orient3D(points[t[0]], points[t[1]], points[t[2]], c) > 0
          ? t
          : Tri{ t[1], t[0], t[2] });
    }
  }
}

Vec3 Unit(double x, double y, double z)
{
  const double n = std::sqrt(x * x + y * y + z * z);
  return { x / n, y / n, z / n };
}
}

int main()
{
  // ClosedSurface, which decides whether the kernel's fast bound applies: closed and consistently
  // oriented, every directed edge once and reversed once.
  {
    const std::vector<Tri> tet{ { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } };
    MYOMESH_CHECK(ClosedSurface(tet));
    MYOMESH_CHECK(ClosedSurface({}));
    std::vector<Tri> turned = tet;
    std::swap(turned[2][0], turned[2][1]); // one face turned over
    MYOMESH_CHECK(!ClosedSurface(turned));
    MYOMESH_CHECK(!ClosedSurface({ tet[0], tet[1], tet[2] })); // a hole
    std::vector<Tri> twice = tet;
    twice.push_back(tet[0]); // a face twice
    MYOMESH_CHECK(!ClosedSurface(twice));
    // Two tets sharing only the edge 0-1: every edge has its reverse, but 0-1 goes both ways twice.
    std::vector<Tri> pinched = tet;
    for (const Tri& f : tet)
    {
      Tri g = f;
      for (Id& v : g)
      {
        v = v == 2 ? 4 : (v == 3 ? 5 : v);
      }
      pinched.push_back(g);
    }
    MYOMESH_CHECK(!ClosedSurface(pinched));
    // Two separate tets are closed.
    std::vector<Tri> two = tet;
    for (const Tri& f : tet)
    {
      two.push_back({ f[0] + 10, f[1] + 10, f[2] + 10 });
    }
    MYOMESH_CHECK(ClosedSurface(two));
  }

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
  const Vec3 origin{ 0, 0, 0 };
  CheckBound("cube", cube, std::vector<double>(6, -0.4), 0.4, &origin);
  // A regular tetrahedron with inradius 0.3 (inward normals towards the origin).
  const std::vector<Vec3> tet{ Unit(1, 1, 1), Unit(1, -1, -1), Unit(-1, 1, -1),
    Unit(-1, -1, 1) };
  CheckBound("tetrahedron", tet, std::vector<double>(4, -0.3), 0.3, &origin);
  // The cap t <= 1 binds in a large box.
  CheckBound("large box", cube, std::vector<double>(6, -5.0), 1.0);
  // The same tetrahedron moved off the origin by (0.2, -0.1, 0.05): b_i = n_i . c - r.
  std::vector<double> moved;
  for (const auto& n : tet)
  {
    moved.push_back(n[0] * 0.2 - n[1] * 0.1 + n[2] * 0.05 - 0.3);
  }
  const Vec3 shift{ 0.2, -0.1, 0.05 };
  CheckBound("moved tetrahedron", tet, moved, 0.3, &shift);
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

  // KernelCentre on a flat box far from the origin: every point of the mid-plane's square
  // [-0.9, 0.9]^2 (in units of the half side) is as deep as any, and the LP ends at a corner of
  // it, a tenth of the box's height from two side faces; the centre returned is the box's own.
  std::vector<Vec3> points;
  std::vector<Tri> faces;
  const Vec3 c{ 1000.25, -2000.5, 3000.75 };
  Box(c, { 1.0, 1.0, 0.1 }, points, faces);
  Vec3 centre{ 0, 0, 0 };
  MYOMESH_CHECK(KernelCentre(points, faces, centre, 0.0));
  std::cout << "flat box: centre (" << centre[0] - c[0] << ", " << centre[1] - c[1] << ", "
            << centre[2] - c[2] << ") from the box's\n";
  for (int k = 0; k < 3; ++k)
  {
    MYOMESH_CHECK(std::abs(centre[k] - c[k]) <= 1e-9);
  }
  // The corner tetrahedron (0, e1, e2, e3): its incentre r (1, 1, 1), r = 1 / (3 + sqrt 3), is the
  // only optimum, and the vertices' centroid (1, 1, 1) / 4 is shallower (nearer the slanted face),
  // so the centre stops on the way, where the depth is 0.9 r: s (1, 1, 1) with
  // (1 - 3 s) / sqrt 3 = 0.9 r.
  points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  faces.clear();
  for (const Tri& t : { Tri{ 0, 1, 2 }, Tri{ 0, 1, 3 }, Tri{ 0, 2, 3 }, Tri{ 1, 2, 3 } })
  {
    faces.push_back(exact::Orient3D(points[t[0]], points[t[1]], points[t[2]], { 0.2, 0.2, 0.2 }) > 0
        ? t
        : Tri{ t[1], t[0], t[2] });
  }
  MYOMESH_CHECK(KernelCentre(points, faces, centre, 0.0));
  const double r = 1.0 / (3.0 + std::sqrt(3.0));
  const double s = (1.0 - 0.9 * r * std::sqrt(3.0)) / 3.0;
  std::cout << "corner tetrahedron: centre (" << centre[0] << ", " << centre[1] << ", "
            << centre[2] << "), expected " << s << " each (incentre " << r << ")\n";
  for (int k = 0; k < 3; ++k)
  {
    MYOMESH_CHECK(std::abs(centre[k] - s) <= 1e-9);
  }
  // Too thin for the default minimum depth (1e-3 of the half extent): no centre.
  Box(c, { 1.0, 1.0, 1e-4 }, points, faces);
  MYOMESH_CHECK(!KernelCentre(points, faces, centre));
  return myomesh_test::Failures() == 0 ? 0 : 1;
}

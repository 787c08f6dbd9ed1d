#include "CoreTestUtilities.h"
#include "Predicates.h"
#include "TetComplex.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <cstdint>
#include <iostream>

using namespace myomesh;

int main()
{
  const Vec3 o{ 0, 0, 0 }, x{ 1, 0, 0 }, y{ 0, 1, 0 }, z{ 0, 0, 1 };
  // The VTK_TETRA convention: (o,x,y,z) is positive.
  MYOMESH_CHECK(exact::Orient3D(o, x, y, z) == 1);
  MYOMESH_CHECK(exact::Orient3D(o, y, x, z) == -1);
  MYOMESH_CHECK(exact::Orient3D(o, x, y, Vec3{ 0.3, 0.3, 0 }) == 0);
  // Exactness far from the origin, where a naive determinant loses every digit.
  const double big = 1e5;
  const Vec3 a{ big, big, big }, b{ big + 1e-5, big, big }, c{ big, big + 1e-5, big };
  MYOMESH_CHECK(exact::Orient3D(a, b, c, Vec3{ big, big, big + 1e-5 }) == 1);
  MYOMESH_CHECK(exact::Orient3D(a, b, c, Vec3{ big + 3e-6, big + 3e-6, big }) == 0);

  // Nearly coplanar points, where the filter gives up and the exact sum of the differences (or
  // CGAL) decides: the sign must be CGAL's exact one. The fourth point is a dyadic combination of
  // the first three, so exactly coplanar, then one of its coordinates moved by an ulp, or not; the points have
  // full 53-bit significands. Near 1 their differences are exact; around the origin, with mixed
  // signs, mostly not; scaled by 2^200 or 2^-200 the sums stay exact, by 2^300 they go to CGAL,
  // and by 2^-340 and 2^-370 the products underflow.
  {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel;
    std::uint64_t state = 987654321;
    auto unit = [&state]() {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return double(state >> 11) * 0x1p-53;
    };
    auto ulp = [](double v, int k) { return k == 0 ? v : std::nextafter(v, k > 0 ? HUGE_VAL : -HUGE_VAL); };
    const double scales[] = { 1.0, 0x1p200, 0x1p-200, 0x1p300, 0x1p-340, 0x1p-370 };
    int cases = 0, zeros = 0, naiveWrong = 0, wrong = 0;
    for (int trial = 0; trial < 40000; ++trial)
    {
      const bool nearOne = trial % 2 == 0, grid = trial % 3 == 0;
      Vec3 p[3];
      for (Vec3& v : p)
      {
        for (double& c : v)
        {
          const double u = grid ? std::floor(unit() * 0x1p20) * 0x1p-20 : unit();
          c = nearOne ? 1.0 + 0x1p-8 * u : u - 0.5;
        }
      }
      const double s = std::ldexp(std::floor(unit() * 64), -6), t = std::ldexp(std::floor(unit() * 64), -7);
      Vec3 q;
      for (int k = 0; k < 3; ++k)
      {
        // Exact on the grid (then q is on the plane unless moved); elsewhere the sum rounds.
        q[k] = p[0][k] + s * (p[1][k] - p[0][k]) + t * (p[2][k] - p[0][k]);
      }
      // One coordinate one ulp up or down, or none.
      const int move = int(unit() * 3) - 1, axis = int(unit() * 3);
      q[axis] = ulp(q[axis], move);
      const double scale = scales[(trial / 2) % 6];
      for (Vec3* v : { &p[0], &p[1], &p[2], &q })
      {
        for (double& c : *v)
        {
          c *= scale;
        }
      }
      const CGAL::Orientation expected = CGAL::orientation(K::Point_3(p[0][0], p[0][1], p[0][2]),
        K::Point_3(p[1][0], p[1][1], p[1][2]), K::Point_3(p[2][0], p[2][1], p[2][2]),
        K::Point_3(q[0], q[1], q[2]));
      const int sign = expected == CGAL::POSITIVE ? 1 : (expected == CGAL::NEGATIVE ? -1 : 0);
      ++cases;
      zeros += sign == 0;
      // The determinant in doubles, to show that these cases are beyond its precision.
      const double ax = p[0][0] - q[0], ay = p[0][1] - q[1], az = p[0][2] - q[2];
      const double bx = p[1][0] - q[0], by = p[1][1] - q[1], bz = p[1][2] - q[2];
      const double cx = p[2][0] - q[0], cy = p[2][1] - q[1], cz = p[2][2] - q[2];
      const double naive = -(az * (bx * cy - cx * by) + bz * (cx * ay - ax * cy) + cz * (ax * by - bx * ay));
      naiveWrong += (naive > 0 ? 1 : (naive < 0 ? -1 : 0)) != sign;
      // Every order of the four points: the permutation's parity flips the sign.
      wrong += exact::Orient3D(p[0], p[1], p[2], q) != sign;
      wrong += exact::Orient3D(p[1], p[0], p[2], q) != -sign;
      wrong += exact::Orient3D(q, p[0], p[1], p[2]) != -sign;
      wrong += exact::Orient3D(p[2], q, p[0], p[1]) != sign;
    }
    std::cout << "Nearly coplanar: " << cases << " cases, " << zeros << " exactly coplanar, "
              << naiveWrong << " with the wrong sign in doubles, " << wrong
              << " wrong signs here\n";
    MYOMESH_CHECK(wrong == 0);
    MYOMESH_CHECK(zeros > cases / 50 && zeros < cases / 2); // both kinds are tested
    MYOMESH_CHECK(naiveWrong > cases / 10);
  }

  // Underflow: products of differences near 2^-374 are subnormal, off by absolute amounts the
  // filter's relative bound does not cover; a review found these exactly coplanar points called
  // negative (d = b + c, a at the origin).
  {
    const double s = 0x1p-374;
    const Vec3 a0{ 0, 0, 0 }, b0{ 90297 * s, 279114 * s, 220049 * s },
      c0{ 526713 * s, 768487 * s, 513918 * s };
    const Vec3 d0{ b0[0] + c0[0], b0[1] + c0[1], b0[2] + c0[2] };
    MYOMESH_CHECK(exact::Orient3D(a0, b0, c0, d0) == 0);
    MYOMESH_CHECK(exact::Orient3D(b0, c0, d0, a0) == 0);
  }

  MYOMESH_CHECK(exact::Collinear(o, x, Vec3{ 2, 0, 0 }));
  MYOMESH_CHECK(!exact::Collinear(o, x, y));

  // Triangle conflicts by shared ids.
  std::vector<Vec3> P{ o, x, y, z, Vec3{ 0.2, 0.2, 0 }, Vec3{ 1, 1, 0 }, Vec3{ 0.2, 0.2, -1 },
    Vec3{ 0.5, 0.5, 1 }, Vec3{ 0.1, 0.1, 1 } };
  // Shared edge, not coplanar: fine.
  MYOMESH_CHECK(!exact::TrianglesConflict(P, Tri{ 0, 1, 2 }, Tri{ 0, 1, 3 }));
  // Shared edge, coplanar, same side: overlap.
  MYOMESH_CHECK(exact::TrianglesConflict(P, Tri{ 0, 1, 2 }, Tri{ 0, 1, 4 }));
  // Shared edge, coplanar, opposite sides: fine.
  MYOMESH_CHECK(!exact::TrianglesConflict(P, Tri{ 1, 2, 0 }, Tri{ 1, 2, 5 }));
  // Shared vertex, the other triangle pierces through.
  MYOMESH_CHECK(exact::TrianglesConflict(P, Tri{ 0, 1, 2 }, Tri{ 0, 6, 7 }));
  // Shared vertex, apart.
  MYOMESH_CHECK(!exact::TrianglesConflict(P, Tri{ 0, 1, 2 }, Tri{ 0, 3, 8 }));
  // No shared vertex, touching at a point counts.
  MYOMESH_CHECK(exact::TrianglesConflict(P, Tri{ 0, 1, 2 }, Tri{ 4, 7, 8 }));
  MYOMESH_CHECK(!exact::TrianglesConflict(P, Tri{ 0, 1, 2 }, Tri{ 0, 1, 2 }));

  MYOMESH_CHECK(exact::StrictlyInsideTet(o, x, y, z, Vec3{ 0.1, 0.1, 0.1 }));
  MYOMESH_CHECK(!exact::StrictlyInsideTet(o, x, y, z, Vec3{ 0.5, 0.5, 0 }));

  // TetSeparation: where it says apart, the triangle conflicts with no face of the tet and has no
  // vertex strictly inside it, on a 4 x 4 x 4 lattice where coplanar and shared vertices are
  // common; and it says so often enough to be worth asking. TetBesideTriangle (the tet on one
  // side of the triangle's plane) the same way; it never says so of a face of the tet.
  {
    std::vector<Vec3> L;
    for (int i = 0; i < 64; ++i)
    {
      L.push_back({ double(i % 4), double((i / 4) % 4), double(i / 16) });
    }
    std::uint64_t state = 12345;
    auto next = [&state]() {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<Id>((state >> 33) % 64);
    };
    exact::TetSeparation::Cache cache;
    int tets = 0, apart = 0, asked = 0, beside = 0, faces = 0;
    while (tets < 300)
    {
      Tet t{ next(), next(), next(), next() };
      if (exact::Orient3D(L[t[0]], L[t[1]], L[t[2]], L[t[3]]) <= 0)
      {
        continue; // positive tets only, as the mesher builds them
      }
      ++tets;
      const exact::TetSeparation plain(L, t), cached(L, t, &cache);
      for (int k = 0; k < 40; ++k)
      {
        // Triangles that share 0-3 vertices with the tet.
        Tri g{ next(), next(), next() };
        for (int j = 0; j < 3; ++j)
        {
          if (next() % 3 == 0)
          {
            g[j] = t[next() % 4];
          }
        }
        if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2] ||
          exact::Collinear(L[g[0]], L[g[1]], L[g[2]]))
        {
          continue;
        }
        ++asked;
        const auto shared = std::count_if(t.begin(), t.end(),
          [&g](Id v) { return v == g[0] || v == g[1] || v == g[2]; });
        const bool besideIt = exact::TetBesideTriangle(
          t, g, [&](Id w) { return exact::Orient3D(L[g[0]], L[g[1]], L[g[2]], L[w]); });
        faces += shared == 3 ? 1 : 0;
        MYOMESH_CHECK(!(besideIt && shared == 3));
        if (besideIt)
        {
          ++beside;
          for (int i = 0; i < 4; ++i)
          {
            MYOMESH_CHECK(!exact::TrianglesConflict(L, OutwardFace(t, i), g));
          }
        }
        const bool says = plain.Apart(g);
        MYOMESH_CHECK(says == cached.Apart(g));
        if (!says)
        {
          continue;
        }
        ++apart;
        for (int i = 0; i < 4; ++i)
        {
          MYOMESH_CHECK(!exact::TrianglesConflict(L, OutwardFace(t, i), g));
        }
        for (Id v : g)
        {
          MYOMESH_CHECK(!exact::StrictlyInsideTet(L[t[0]], L[t[1]], L[t[2]], L[t[3]], L[v]));
        }
      }
    }
    std::cout << "TetSeparation: " << apart << " of " << asked << " triangles apart; "
              << beside << " with the tet beside their plane; " << faces << " faces of the tet\n";
    MYOMESH_CHECK(apart > asked / 4);
    MYOMESH_CHECK(beside > asked / 4);
    MYOMESH_CHECK(faces > 0); // the face case is asked about
  }
  return MYOMESH_TEST_RESULT();
}

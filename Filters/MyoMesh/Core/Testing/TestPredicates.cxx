#include "CoreTestUtilities.h"
#include "Predicates.h"
#include "TetComplex.h"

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
  // common; and it says so often enough to be worth asking.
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
    int tets = 0, apart = 0, asked = 0;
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
    std::cout << "TetSeparation: " << apart << " of " << asked << " triangles apart\n";
    MYOMESH_CHECK(apart > asked / 4);
  }
  return MYOMESH_TEST_RESULT();
}

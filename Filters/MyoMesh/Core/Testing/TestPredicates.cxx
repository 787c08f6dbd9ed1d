#include "CoreTestUtilities.h"
#include "Predicates.h"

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
  return MYOMESH_TEST_RESULT();
}

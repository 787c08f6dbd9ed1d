// Slivers the flips leave get a point of their own (SliverRemoval). A bipyramid over a square
// lifted at one corner by `lift`: the square is the sliver (its two diagonals both edges), with
// two tets above it and two below. (A 3-2 flip would remove this one too; the mesher flips
// first, here the point step is tested alone.) One point near the centre replaces the five
// tets by eight good ones, and the eight faces outside stay as they are. A sliver with nothing
// around it (all its faces on the boundary) is left alone.
#include "CoreTestUtilities.h"
#include "Frontier.h"
#include "MeshValidation.h"
#include "Predicates.h"
#include "SliverRemoval.h"
#include "TetComplex.h"

#include <iostream>

using namespace myomesh;

namespace
{
Tet Positive(const std::vector<Vec3>& p, Tet t)
{
  if (exact::Orient3D(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) < 0)
  {
    std::swap(t[0], t[1]);
  }
  return t;
}

// The faces of exactly one tet, outwards.
std::vector<Tri> Boundary(const std::vector<Tet>& tets)
{
  std::vector<Tri> faces;
  for (const Tet& t : tets)
  {
    for (int i = 0; i < 4; ++i)
    {
      const Tri f = OutwardFace(t, i);
      int uses = 0;
      for (const Tet& u : tets)
      {
        for (int j = 0; j < 4; ++j)
        {
          uses += FaceKey(OutwardFace(u, j)) == FaceKey(f);
        }
      }
      if (uses == 1)
      {
        faces.push_back(f);
      }
    }
  }
  return faces;
}

void CheckBipyramid(double lift)
{
  // a b c d the square (d lifted), e above, f below.
  std::vector<Vec3> p{ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, lift }, { 0.5, 0.5, 0.8 },
    { 0.5, 0.5, -0.8 } };
  const Id a = 0, b = 1, c = 2, d = 3, e = 4, f = 5;
  std::vector<Tet> tets{ Positive(p, { a, b, c, d }) };
  // Each face of the sliver gets the apex on its outer side.
  for (int i = 0; i < 4; ++i)
  {
    const Tri face = OutwardFace(tets[0], i);
    const Id apex = exact::Orient3D(p[face[0]], p[face[1]], p[face[2]], p[e]) > 0 ? e : f;
    tets.push_back(Positive(p, { face[0], face[1], face[2], apex }));
  }
  std::vector<TetOrigin> origins(tets.size(), TetOrigin::Delaunay);
  const std::vector<Tri> boundary = Boundary(tets);
  MYOMESH_CHECK(boundary.size() == 8);
  MYOMESH_CHECK(ValidateMesh(p, tets, boundary).valid);
  const double before = myomesh_test::WorstRadiusRatio(p, tets);

  const SliverRemovalStats stats = RemoveSlivers(p, tets, origins, 1e-3);
  const double after = myomesh_test::WorstRadiusRatio(p, tets);
  std::cout << "bipyramid, lift " << lift << ": radius ratio " << before << " -> " << after
            << ", " << stats.removed << " of " << stats.slivers << " slivers removed, "
            << tets.size() << " tets\n";
  MYOMESH_CHECK(before < 1e-3);
  MYOMESH_CHECK(stats.slivers == 1 && stats.removed == 1);
  MYOMESH_CHECK(p.size() == 7);
  MYOMESH_CHECK(tets.size() == 8 && origins.size() == 8);
  for (TetOrigin o : origins)
  {
    MYOMESH_CHECK(o == TetOrigin::Sliver);
  }
  MYOMESH_CHECK(after > 0.3);
  MYOMESH_CHECK(stats.minimumRadiusRatioAfter == after);
  MYOMESH_CHECK(ValidateMesh(p, tets, boundary).valid); // the same boundary faces
}

void CheckAlone()
{
  std::vector<Vec3> p{ { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 1e-9 } };
  std::vector<Tet> tets{ Positive(p, { 0, 1, 2, 3 }) };
  std::vector<TetOrigin> origins{ TetOrigin::Front };
  const std::vector<Tet> original = tets;
  const SliverRemovalStats stats = RemoveSlivers(p, tets, origins, 1e-3);
  MYOMESH_CHECK(stats.slivers == 1 && stats.removed == 0);
  MYOMESH_CHECK(tets == original && p.size() == 4 && origins.size() == 1);
}
}

int main()
{
  CheckBipyramid(1e-4);
  CheckBipyramid(1e-12);
  CheckAlone();
  return myomesh_test::Failures() == 0 ? 0 : 1;
}

// Quality mode (MesherOptions::maximumEdgeLength): interior edges are bisected, the surfaces are
// not touched. On a mesh of the phantom LV: the result passes the mesh checker against the input
// triangles themselves, interior edges longer than the target go from nearly all to under half,
// the splitting makes no tet worse than min(the worst before, radius ratio 0.2), and the same
// input gives the same mesh, and a target far too fine is refused before any work.
#include "CoreTestUtilities.h"
#include "EdgeSplitting.h"
#include "MeshValidation.h"
#include "Mesher.h"
#include "TestShells.h"

#include <cmath>
#include <map>
#include <set>

using namespace myomesh;

namespace
{
// Interior edges (on no boundary face) longer than h, and the number of interior edges.
std::pair<std::size_t, std::size_t> LongInteriorEdges(const MeshResult& mesh, const Shell& shell, double h)
{
  std::set<std::pair<Id, Id>> boundary, interior;
  for (const Tri& f : shell.faces)
    for (int i = 0; i < 3; ++i)
      boundary.insert(std::minmax(f[i], f[(i + 1) % 3]));
  for (const Tet& t : mesh.tets)
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (!boundary.count(std::minmax(t[i], t[j])))
          interior.insert(std::minmax(t[i], t[j]));
  std::size_t longer = 0;
  for (const auto& e : interior)
  {
    const Vec3 &p = mesh.points[e.first], &q = mesh.points[e.second];
    longer += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                (p[2] - q[2]) * (p[2] - q[2])) > h;
  }
  return { longer, interior.size() };
}
}

int main()
{
  Shell shell;
  std::string error;
  if (!myomesh_test::SmallLeftVentricleShell(shell))
  {
    return EXIT_FAILURE;
  }
  MesherOptions plain;
  MeshResult coarse;
  MYOMESH_CHECK(MeshShell(shell, plain, coarse, error));
  const double h = 2.0;
  const auto before = LongInteriorEdges(coarse, shell, h);

  MesherOptions quality = plain;
  quality.maximumEdgeLength = h;
  MeshResult fine, again;
  MYOMESH_CHECK(MeshShell(shell, quality, fine, error));
  MYOMESH_CHECK(MeshShell(shell, quality, again, error));
  const auto after = LongInteriorEdges(fine, shell, h);
  const double worstBefore = myomesh_test::WorstRadiusRatio(coarse.points, coarse.tets);
  const double worstAfter = myomesh_test::WorstRadiusRatio(fine.points, fine.tets);
  std::cout << "h " << h << ": " << coarse.tets.size() << " -> " << fine.tets.size() << " tets, "
            << fine.stats.interiorEdgeSplits << " edges split; interior edges longer than h "
            << before.first << " of " << before.second << " -> " << after.first << " of "
            << after.second << "; worst radius ratio " << worstBefore << " -> " << worstAfter << "\n";

  const ValidationReport report = ValidateMesh(fine.points, fine.tets, shell.faces);
  std::cout << report.message;
  MYOMESH_CHECK(report.valid); // the boundary is still exactly the input triangles
  MYOMESH_CHECK(fine.stats.interiorEdgeSplits > 0);
  MYOMESH_CHECK(fine.points.size() == coarse.points.size() + fine.stats.interiorEdgeSplits);
  MYOMESH_CHECK(fine.pointLabels.size() == fine.points.size());
  MYOMESH_CHECK(fine.tetOrigins.size() == fine.tets.size());
  MYOMESH_CHECK(fine.stats.steinerPoints == static_cast<Id>(fine.points.size() - shell.points.size()));
  // Long interior edges go from nearly all to under a third of the interior edges; the ones left
  // are in tets with a longer edge, as a rule a surface edge, which may not be cut (cutting the
  // short one anyway makes slivers, see EdgeSplitting.cxx).
  MYOMESH_CHECK(before.first * 10 > before.second * 9);
  MYOMESH_CHECK(after.first * 2 < after.second);
  // The stopping rule, on the splitting alone (the flips and smoothing after it make new edges):
  // an interior edge left longer than h has, in a tet around it, an edge longer than it / 0.75,
  // or was refused because a child would not have been positive or good enough (at most
  // `refused` of them).
  {
    std::vector<Vec3> points = coarse.points;
    std::vector<Tet> tets = coarse.tets;
    std::vector<TetOrigin> origins = coarse.tetOrigins;
    const EdgeSplittingStats split = SplitLongInteriorEdges(points, tets, origins, shell.faces, h, 1000000);
    MYOMESH_CHECK(ValidateMesh(points, tets, shell.faces).valid);
    std::map<std::pair<Id, Id>, double> longestAround; // per edge: longest edge of its tets
    auto length = [&](Id a, Id b) {
      const Vec3 &p = points[a], &q = points[b];
      return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
        (p[2] - q[2]) * (p[2] - q[2]));
    };
    for (const Tet& t : tets)
    {
      double longest = 0;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
          longest = std::max(longest, length(t[i], t[j]));
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
        {
          double& l = longestAround[std::minmax(t[i], t[j])];
          l = std::max(l, longest);
        }
    }
    std::set<std::pair<Id, Id>> boundary;
    for (const Tri& f : shell.faces)
      for (int i = 0; i < 3; ++i)
        boundary.insert(std::minmax(f[i], f[(i + 1) % 3]));
    std::size_t unexplained = 0;
    for (const auto& e : longestAround)
    {
      const double l = length(e.first.first, e.first.second);
      unexplained += !boundary.count(e.first) && l > h && l * (1.0 + 1e-12) >= 0.75 * e.second;
    }
    std::cout << "splitting alone: " << split.splitEdges << " splits, " << split.notLongest
              << " passed over for a longer edge, " << split.refused
              << " refused by the guard; long interior edges the rule should have split: "
              << unexplained << "\n";
    MYOMESH_CHECK(unexplained <= static_cast<std::size_t>(split.refused));
    MYOMESH_CHECK(myomesh_test::WorstRadiusRatio(points, tets) >=
      std::min(0.2, myomesh_test::WorstRadiusRatio(coarse.points, coarse.tets)));
  }
  MYOMESH_CHECK(worstAfter >= worstBefore);
  MYOMESH_CHECK(again.points == fine.points && again.tets == fine.tets);

  // The function alone: 0 does nothing, a target above every edge does nothing.
  {
    std::vector<Vec3> points = coarse.points;
    std::vector<Tet> tets = coarse.tets;
    std::vector<TetOrigin> origins = coarse.tetOrigins;
    MYOMESH_CHECK(SplitLongInteriorEdges(points, tets, origins, shell.faces, 0.0, 1000000).splitEdges == 0);
    MYOMESH_CHECK(SplitLongInteriorEdges(points, tets, origins, shell.faces, 1e6, 1000000).splitEdges == 0);
    MYOMESH_CHECK(tets == coarse.tets);
    // A target whose estimate passes the bound is refused before any work.
    const EdgeSplittingStats refused =
      SplitLongInteriorEdges(points, tets, origins, shell.faces, 0.5, coarse.tets.size() + 100);
    std::cout << "H 0.5 with a bound of " << coarse.tets.size() + 100 << " tets: estimated "
              << refused.estimatedTets << "\n";
    MYOMESH_CHECK(refused.stoppedBySize && refused.splitEdges == 0);
    MYOMESH_CHECK(refused.estimatedTets > coarse.tets.size() + 100);
    MYOMESH_CHECK(tets == coarse.tets && points == coarse.points);
  }
  return MYOMESH_TEST_RESULT();
}

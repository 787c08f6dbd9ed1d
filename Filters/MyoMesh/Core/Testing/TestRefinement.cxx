// Adaptive subdivision (Refinement) of a real mesh of the phantom ventricle under a step field:
// the refined mesh passes the refined-mesh validity check (exact orientation, conformity,
// boundary a refinement of the input triangles), refinement stays at the step, and tetrahedra
// whose variance was low and that are away from the step are left as they were.
#include "CoreTestUtilities.h"
#include "MeshValidation.h"
#include "Mesher.h"
#include "PerfusionQuantification.h"
#include "Quality.h"
#include "Refinement.h"
#include "Relocation.h"
#include "TestShells.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

using namespace myomesh;

namespace
{
bool MakeMesh(Shell& shell, MeshResult& mesh)
{
  if (!myomesh_test::SmallLeftVentricleShell(shell))
  {
    return false;
  }
  std::string error;
  if (!MeshShell(shell, MesherOptions(), mesh, error))
  {
    std::cerr << "MeshShell: " << error << "\n";
    return false;
  }
  return true;
}

RefinableMesh ToRefinable(const Shell& shell, const MeshResult& mesh, const FieldSampler& field)
{
  RefinableMesh r;
  r.points = mesh.points;
  r.pointLabels = mesh.pointLabels;
  r.tets = mesh.tets;
  r.tetOrigins = mesh.tetOrigins;
  for (const Vec3& p : r.points)
    r.values.push_back(field(p));
  r.boundaryFaces = shell.faces;
  for (Id f = 0; f < static_cast<Id>(shell.faces.size()); ++f)
    r.boundaryParents.push_back(f);
  r.parentLabels = shell.faceLabels;
  r.numberOfShellPoints = static_cast<Id>(shell.points.size());
  return r;
}

double LongestEdge(const std::vector<Vec3>& p, const Tet& t)
{
  double l = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
    {
      const Vec3 &a = p[t[i]], &b = p[t[j]];
      l = std::max(l, std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                        (a[2] - b[2]) * (a[2] - b[2])));
    }
  return l;
}
}

int main()
{
  Shell shell;
  MeshResult mesh;
  if (!MakeMesh(shell, mesh))
    return EXIT_FAILURE;
  // The mesher's mesh starts valid under both checks.
  {
    const RefinedValidationReport r =
      ValidateRefinedMesh(mesh.points, mesh.tets, shell.points, shell.faces);
    std::cout << "unrefined: " << r.tets << " tets, valid " << r.valid << "\n" << r.message;
    MYOMESH_CHECK(r.valid);
  }

  // A step on the plane x = 2: 100 on one side, 40 on the other (percent of reference).
  const double stepX = 2.0;
  const FieldSampler step = [stepX](const Vec3& p) { return p[0] < stepX ? 40.0 : 100.0; };
  RefinableMesh refined = ToRefinable(shell, mesh, step);
  // The typical size: the mean longest edge of the mesher's tetrahedra.
  double longestInitialEdge = 0, meanLongestEdge = 0;
  for (const Tet& t : mesh.tets)
  {
    longestInitialEdge = std::max(longestInitialEdge, LongestEdge(mesh.points, t));
    meanLongestEdge += LongestEdge(mesh.points, t) / mesh.tets.size();
  }
  std::cout << "initial longest edge: mean " << meanLongestEdge << ", maximum "
            << longestInitialEdge << "\n";

  RefinementOptions options;
  options.varianceThreshold = 100.0;
  options.maximumLevel = 6;
  options.minimumEdgeLength = 0.0;
  const RefinementStats stats = RefineInhomogeneous(refined, options, step);
  std::cout << "step refinement: " << stats.tetsBefore << " -> " << stats.tetsAfter << " tets in "
            << stats.passes << " passes, " << stats.splitEdges << " edges split ("
            << stats.boundarySplits << " on the boundary, " << stats.closureSplits
            << " by the closure), " << stats.chosenTets << " chosen\n";
  MYOMESH_CHECK(stats.tetsAfter > stats.tetsBefore);
  MYOMESH_CHECK(refined.tets.size() == refined.tetOrigins.size());
  MYOMESH_CHECK(refined.points.size() == refined.values.size());
  MYOMESH_CHECK(stats.boundarySplits > 0);

  const RefinedValidationReport r =
    ValidateRefinedMesh(refined.points, refined.tets, shell.points, shell.faces);
  std::cout << "refined: valid " << r.valid << ", " << r.boundaryFaces
            << " boundary faces, largest relative distance of a boundary point from its input "
               "triangle "
            << r.maximumPointDistance << ", area error " << r.maximumRelativeAreaError
            << ", volume error " << r.relativeVolumeError << "\n"
            << r.message;
  MYOMESH_CHECK(r.valid);
  MYOMESH_CHECK(r.maximumPointDistance < 1e-13);
  // The original mesh's ValidateMesh must now see the new boundary faces as unexpected.
  MYOMESH_CHECK(!ValidateMesh(refined.points, refined.tets, shell.faces).valid);

  // Refinement concentrates at the step. Tetrahedra are put in bands by their distance from the
  // plane: straddling it (distance 0), near (up to one typical edge), far (beyond). The number of
  // tetrahedra must grow many times in the first band and hardly in the far one (only the
  // longest-edge closure reaches there), and almost every far tetrahedron of the mesher, whose
  // variance was 0, must still be there unchanged.
  auto band = [&](const std::vector<Vec3>& p, const Tet& t) {
    double lo = 1e300, hi = -1e300;
    for (Id v : t)
    {
      lo = std::min(lo, p[v][0]);
      hi = std::max(hi, p[v][0]);
    }
    const double distance = std::max({ 0.0, lo - stepX, stepX - hi });
    return distance == 0.0 ? 0 : (distance <= meanLongestEdge ? 1 : 2);
  };
  Id before[3] = { 0, 0, 0 }, after[3] = { 0, 0, 0 };
  std::set<Tet> output(refined.tets.begin(), refined.tets.end());
  Id farKept = 0;
  for (const Tet& t : mesh.tets)
  {
    const int b = band(mesh.points, t);
    ++before[b];
    if (b == 2)
    {
      MYOMESH_CHECK(VertexVariance(step(mesh.points[t[0]]), step(mesh.points[t[1]]),
                      step(mesh.points[t[2]]), step(mesh.points[t[3]])) == 0.0);
      farKept += output.count(t);
    }
  }
  for (const Tet& t : refined.tets)
    ++after[band(refined.points, t)];
  std::cout << "tets straddling the step " << before[0] << " -> " << after[0] << ", near "
            << before[1] << " -> " << after[1] << ", far " << before[2] << " -> " << after[2]
            << "; far tets kept unchanged: " << farKept << "\n";
  MYOMESH_CHECK(after[0] > 8 * before[0]);
  MYOMESH_CHECK(before[2] > 100 && after[2] < 1.3 * before[2]);
  MYOMESH_CHECK(farKept > 0.9 * before[2]);

  // The refined-mesh checker catches what refinement could get wrong.
  {
    // A new boundary point moved off its input triangle (1e-6 of the size along the normal-ish
    // direction: radially outwards).
    RefinableMesh broken = refined;
    Id moved = -1;
    for (std::size_t f = 0; f < broken.boundaryFaces.size() && moved < 0; ++f)
      for (Id v : broken.boundaryFaces[f])
        if (v >= broken.numberOfShellPoints)
        {
          moved = v;
          break;
        }
    MYOMESH_CHECK(moved >= 0);
    if (moved >= 0)
    {
      Vec3& p = broken.points[moved];
      const double r = std::sqrt(p[0] * p[0] + p[1] * p[1]);
      p[0] += 1e-6 * p[0] / r;
      p[1] += 1e-6 * p[1] / r;
      const RefinedValidationReport b =
        ValidateRefinedMesh(broken.points, broken.tets, shell.points, shell.faces);
      std::cout << "boundary point moved off: valid " << b.valid << ", faces off input "
                << b.boundaryFacesOffInput << "\n";
      MYOMESH_CHECK(!b.valid && b.boundaryFacesOffInput > 0);
    }
    // A hanging node: one tet around an interior edge split, its neighbours not.
    broken = refined;
    std::map<std::pair<Id, Id>, int> boundaryEdges;
    for (const Tri& f : broken.boundaryFaces)
      for (int k = 0; k < 3; ++k)
        ++boundaryEdges[{ std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3]) }];
    for (std::size_t t = 0; t < broken.tets.size(); ++t)
    {
      const Tet tet = broken.tets[t];
      const std::pair<Id, Id> e{ std::min(tet[0], tet[1]), std::max(tet[0], tet[1]) };
      if (boundaryEdges.count(e))
        continue;
      const Vec3 &a = broken.points[tet[0]], &b = broken.points[tet[1]];
      const Id m = static_cast<Id>(broken.points.size());
      broken.points.push_back({ 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) });
      broken.tets[t] = { m, tet[1], tet[2], tet[3] };
      broken.tets.push_back({ tet[0], m, tet[2], tet[3] });
      break;
    }
    const RefinedValidationReport h =
      ValidateRefinedMesh(broken.points, broken.tets, shell.points, shell.faces);
    std::cout << "hanging node: valid " << h.valid << ", faces off input "
              << h.boundaryFacesOffInput << "\n";
    MYOMESH_CHECK(!h.valid && h.boundaryFacesOffInput > 0);
    // A tet removed: a hole (faces inside with one tet) and an input triangle not covered or
    // the volume short.
    broken = refined;
    broken.tets.erase(broken.tets.begin() + broken.tets.size() / 2);
    const RefinedValidationReport g =
      ValidateRefinedMesh(broken.points, broken.tets, shell.points, shell.faces);
    MYOMESH_CHECK(!g.valid && g.relativeVolumeError > 1e-9);
    // An inverted tet.
    broken = refined;
    std::swap(broken.tets[0][0], broken.tets[0][1]);
    MYOMESH_CHECK(ValidateRefinedMesh(broken.points, broken.tets, shell.points, shell.faces)
                    .nonPositiveTets == 1);
  }

  // The levels bound the refinement: no chosen tetrahedron beyond the maximum level, variance
  // left above the threshold only in tetrahedra at the maximum level.
  Id highLeft = 0;
  for (std::size_t t = 0; t < refined.tets.size(); ++t)
  {
    const Tet& tet = refined.tets[t];
    const auto& v = refined.values;
    if (VertexVariance(v[tet[0]], v[tet[1]], v[tet[2]], v[tet[3]]) > options.varianceThreshold)
    {
      ++highLeft;
      MYOMESH_CHECK(refined.tetLevels[t] >= options.maximumLevel);
    }
  }
  std::cout << highLeft << " tets still above the variance threshold (all at the maximum level)\n";

  // The volume below 70 % stays at the exact volume of the mesh on the side x < 2 (the linear
  // field x - 2, interpolated exactly, gives it in closed form): within 0.1 % of the myocardium
  // before and after refinement. It does not converge monotonically (measured: coarse 1915.6,
  // refined 1916.3, exact 1913.5): the interpolated step crosses 70 between the vertices either
  // side of the plane, not on it.
  const DefectQuantification coarse =
    QuantifyDefect(mesh.points, mesh.tets, ToRefinable(shell, mesh, step).values, 70.0);
  const DefectQuantification fine = QuantifyDefect(refined.points, refined.tets, refined.values, 70.0);
  std::vector<double> side;
  for (const Vec3& p : mesh.points)
  {
    side.push_back(p[0] - 2.0);
  }
  const double exact = QuantifyDefect(mesh.points, mesh.tets, side, 0.0).defectVolume;
  std::cout << "defect volume below 70: coarse " << coarse.defectVolume << ", refined "
            << fine.defectVolume << ", exact (x < 2) " << exact << " of " << fine.myocardialVolume
            << "\n";
  MYOMESH_CHECK(std::abs(fine.myocardialVolume - coarse.myocardialVolume) <
    1e-9 * coarse.myocardialVolume);
  MYOMESH_CHECK(std::abs(coarse.defectVolume - exact) < 1e-3 * coarse.myocardialVolume);
  MYOMESH_CHECK(std::abs(fine.defectVolume - exact) < 1e-3 * fine.myocardialVolume);

  // Uniform refinement (negative threshold) of two levels also stays valid, and a minimum edge
  // length larger than every edge refines nothing.
  {
    RefinableMesh uniform = ToRefinable(shell, mesh, step);
    RefinementOptions all;
    all.varianceThreshold = -1.0;
    all.maximumLevel = 2;
    const RefinementStats s = RefineInhomogeneous(uniform, all, step);
    const RefinedValidationReport u =
      ValidateRefinedMesh(uniform.points, uniform.tets, shell.points, shell.faces);
    std::cout << "uniform 2 levels: " << s.tetsBefore << " -> " << s.tetsAfter << " tets, valid "
              << u.valid << "\n" << u.message;
    MYOMESH_CHECK(u.valid);
    MYOMESH_CHECK(s.tetsAfter >= 4 * s.tetsBefore);

    RefinableMesh none = ToRefinable(shell, mesh, step);
    RefinementOptions tooShort = options;
    tooShort.minimumEdgeLength = longestInitialEdge;
    const RefinementStats n = RefineInhomogeneous(none, tooShort, step);
    MYOMESH_CHECK(n.tetsAfter == n.tetsBefore);
  }

  // The interpolation-error criterion looks at what the mesh misses, not at how steep the field
  // is. A steep linear field (20 % per mm) is interpolated exactly: the variance criterion
  // refines it, this one leaves it alone. A field that bends (a ridge across the ventricle) is
  // refined until every tetrahedron meets the threshold or is at the maximum level, and the
  // refined mesh is valid.
  {
    const FieldSampler linear = [](const Vec3& p) { return 60.0 + 20.0 * p[0]; };
    RefinementOptions byError;
    byError.criterion = RefinementCriterion::InterpolationError;
    byError.interpolationErrorThreshold = 1.0;
    byError.maximumLevel = 4;
    RefinableMesh flat = ToRefinable(shell, mesh, linear);
    const RefinementStats e = RefineInhomogeneous(flat, byError, linear);
    RefinableMesh flatByVariance = ToRefinable(shell, mesh, linear);
    const RefinementStats v = RefineInhomogeneous(flatByVariance, options, linear);
    std::cout << "linear field: interpolation error " << e.tetsBefore << " -> " << e.tetsAfter
              << " tets, variance " << v.tetsBefore << " -> " << v.tetsAfter << "\n";
    MYOMESH_CHECK(e.tetsAfter == e.tetsBefore);
    MYOMESH_CHECK(v.tetsAfter > 2 * v.tetsBefore);

    const FieldSampler ridge = [](const Vec3& p) { return 100.0 - p[0] * p[0]; };
    double meanVolume = 0;
    for (const Tet& t : mesh.tets)
      meanVolume += SignedVolume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]],
                      mesh.points[t[3]]) / mesh.tets.size();
    // The criterion's measure, recomputed here from its definition: the largest midpoint surplus
    // of the tetrahedron's edges times sqrt(volume / mean volume before refinement).
    auto indicator = [&](const RefinableMesh& m, const Tet& t) {
      double worst = 0;
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
        {
          const Vec3 &a = m.points[t[i]], &b = m.points[t[j]];
          const Vec3 mid{ 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
          worst = std::max(worst, MidpointSurplus(ridge(a), ridge(b), ridge(mid)));
        }
      return worst *
        std::sqrt(SignedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) /
          meanVolume);
    };
    RefinableMesh bent = ToRefinable(shell, mesh, ridge);
    Id above = 0;
    for (const Tet& t : bent.tets)
      above += indicator(bent, t) > byError.interpolationErrorThreshold;
    const RefinementStats b = RefineInhomogeneous(bent, byError, ridge);
    const RefinedValidationReport br =
      ValidateRefinedMesh(bent.points, bent.tets, shell.points, shell.faces);
    Id left = 0;
    for (std::size_t t = 0; t < bent.tets.size(); ++t)
    {
      if (indicator(bent, bent.tets[t]) > byError.interpolationErrorThreshold)
      {
        ++left;
        MYOMESH_CHECK(bent.tetLevels[t] >= byError.maximumLevel);
      }
    }
    std::cout << "ridge field: " << b.tetsBefore << " -> " << b.tetsAfter << " tets; above the "
              << "threshold " << above << " before, " << left << " after (at the maximum level); valid "
              << br.valid << "\n" << br.message;
    MYOMESH_CHECK(above > 0);
    MYOMESH_CHECK(br.valid);
    MYOMESH_CHECK(b.tetsAfter > 2 * b.tetsBefore);
    MYOMESH_CHECK(left < above);
    for (std::size_t q = 0; q < bent.points.size(); ++q)
      MYOMESH_CHECK(bent.values[q] == ridge(bent.points[q])); // new points sampled, not interpolated

    // Cutting the edge each tet misses most (the one most along x, where the ridge bends): valid,
    // conforming, every tet below the threshold or at the maximum level, with fewer tets than the
    // longest-edge bisection.
    RefinementOptions alongError = byError;
    alongError.split = RefinementSplit::LargestError;
    RefinableMesh cut = ToRefinable(shell, mesh, ridge);
    const RefinementStats c = RefineInhomogeneous(cut, alongError, ridge);
    const RefinedValidationReport cr = ValidateRefinedMesh(cut.points, cut.tets, shell.points, shell.faces);
    Id cutLeft = 0;
    for (std::size_t t = 0; t < cut.tets.size(); ++t)
    {
      if (indicator(cut, cut.tets[t]) > alongError.interpolationErrorThreshold)
      {
        ++cutLeft;
        MYOMESH_CHECK(cut.tetLevels[t] >= alongError.maximumLevel);
      }
    }
    std::cout << "ridge field, largest-error edge: " << c.tetsBefore << " -> " << c.tetsAfter
              << " tets (longest edge: " << b.tetsAfter << "), " << cutLeft
              << " above the threshold at the maximum level; valid " << cr.valid << "\n" << cr.message;
    MYOMESH_CHECK(cr.valid);
    MYOMESH_CHECK(c.tetsAfter > c.tetsBefore && c.tetsAfter < b.tetsAfter);
    MYOMESH_CHECK(c.closureSplits == 0);
    MYOMESH_CHECK(MidpointSurplus(10.0, 20.0, 17.0) == 2.0);

    // Relocating the interior points of the refined mesh (longest-edge bisection) lowers the L2 error of the interpolant,
    // measured here exactly (the ridge is quadratic: the interpolant misses it by the sum of
    // the edge surpluses times the edge bubbles, whose products integrate in closed form), and
    // leaves the connectivity, the surfaces and the validity as they were.
    auto exactError = [&](const RefinableMesh& m) {
      double total = 0;
      for (const Tet& t : m.tets)
      {
        double s[4][4] = {};
        for (int i = 0; i < 4; ++i)
          for (int j = i + 1; j < 4; ++j)
          {
            const Vec3 &a = m.points[t[i]], &b = m.points[t[j]];
            const Vec3 mid{ 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
            s[i][j] = s[j][i] = ridge(mid) - 0.5 * (ridge(a) + ridge(b));
          }
        // 16 V sum over edge pairs of s s' times: 1/210 the same edge or two sharing a vertex
        // (counted once per ordered pair: 1/420 each way), 1/420 opposite edges (1/840 each way).
        double q = 0;
        for (int i = 0; i < 4; ++i)
          for (int j = i + 1; j < 4; ++j)
            for (int k = 0; k < 4; ++k)
              for (int l = k + 1; l < 4; ++l)
              {
                const int common = (i == k) + (i == l) + (j == k) + (j == l);
                q += s[i][j] * s[k][l] * (common == 2 ? 1.0 / 210 : common == 1 ? 1.0 / 420 : 1.0 / 840);
              }
        total += 16.0 *
          SignedVolume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) * q;
      }
      return total;
    };
    auto smallestRadiusRatio = [](const RefinableMesh& m) {
      double r = 1.0;
      for (const Tet& t : m.tets)
        r = std::min(r, RadiusRatio(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]));
      return r;
    };
    RefinableMesh moved = bent;
    const RelocationOptions relocation;
    const RelocationStats rs = RelocateInteriorPoints(moved, relocation, ridge);
    const RefinedValidationReport mr =
      ValidateRefinedMesh(moved.points, moved.tets, shell.points, shell.faces);
    const double before = exactError(bent), after = exactError(moved);
    std::cout << "relocation: " << rs.moved << " of " << rs.candidates << " interior points moved ("
              << rs.evaluations << " trials); exact squared L2 error " << before << " -> " << after
              << "; smallest radius ratio " << smallestRadiusRatio(bent) << " -> "
              << smallestRadiusRatio(moved) << "; valid " << mr.valid << "\n" << mr.message;
    MYOMESH_CHECK(rs.candidates > 0 && rs.moved > 0);
    MYOMESH_CHECK(after < 0.95 * before); // measured: 10.5 % lower on this constant-curvature field
    MYOMESH_CHECK(mr.valid);
    MYOMESH_CHECK(moved.tets == bent.tets);
    Id worse = 0; // tetrahedra that end below min(floor, their radius ratio before)
    for (std::size_t t = 0; t < moved.tets.size(); ++t)
    {
      const Tet& k = moved.tets[t];
      const double was = RadiusRatio(bent.points[k[0]], bent.points[k[1]], bent.points[k[2]], bent.points[k[3]]);
      const double is = RadiusRatio(moved.points[k[0]], moved.points[k[1]], moved.points[k[2]], moved.points[k[3]]);
      worse += is < std::min(relocation.qualityFloor, was);
    }
    MYOMESH_CHECK(worse == 0);
    Id movedPoints = 0;
    for (std::size_t q = 0; q < moved.points.size(); ++q)
    {
      const bool interior = static_cast<Id>(q) >= moved.numberOfShellPoints &&
        moved.pointLabels[q] == PointLabel::Interior;
      if (moved.points[q] != bent.points[q])
      {
        ++movedPoints;
        MYOMESH_CHECK(interior); // never a point of a surface or the base ring
      }
      MYOMESH_CHECK(moved.values[q] == ridge(moved.points[q])); // sampled where it now is
    }
    MYOMESH_CHECK(movedPoints == rs.moved);

    // The same input gives the same points, bit for bit; no sweep moves nothing.
    RefinableMesh again = bent;
    RelocateInteriorPoints(again, relocation, ridge);
    MYOMESH_CHECK(again.points == moved.points);
    RefinableMesh still = bent;
    RelocationOptions none;
    none.sweeps = 0;
    MYOMESH_CHECK(RelocateInteriorPoints(still, none, ridge).moved == 0 && still.points == bent.points);
    // Without a floor only positivity binds: still valid, a lower error (measured: 716 against
    // 844 with the floor of 0.3), and tetrahedra down to a radius ratio of 3e-10, which is what
    // the floor is for.
    RefinableMesh loose = bent;
    RelocationOptions anyShape;
    anyShape.qualityFloor = 0.0;
    const RelocationStats ls = RelocateInteriorPoints(loose, anyShape, ridge);
    const RefinedValidationReport lr =
      ValidateRefinedMesh(loose.points, loose.tets, shell.points, shell.faces);
    std::cout << "relocation without a floor: " << ls.moved << " moved, exact squared L2 error "
              << exactError(loose) << ", smallest radius ratio " << smallestRadiusRatio(loose)
              << "; valid " << lr.valid << "\n" << lr.message;
    MYOMESH_CHECK(lr.valid);
    MYOMESH_CHECK(exactError(loose) < after);
  }
  return MYOMESH_TEST_RESULT();
}

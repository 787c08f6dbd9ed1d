// The exact inside test of ShellRows.h against CGAL's ray shooting (SurfaceEnclosure.h), on a
// small LV shell (rings of points at equal z, an apex on the axis): random points, points on rows
// through every shell vertex, and points on rows at the height of every ring (whose projected
// edges lie along the row), the same shell moved 1e5 mm away, and a lattice row walked through.
#include "CoreTestUtilities.h"
#include "ShellRows.h"
#include "SurfaceEnclosure.h"
#include "TestShells.h"

#include <cmath>
#include <cstdint>
#include <iostream>

using namespace myomesh;

namespace
{
// A deterministic generator of doubles in [0, 1).
struct Random
{
  std::uint64_t state = 88172645463325252ull;
  double Next()
  {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  }
};

void Check(const std::vector<Vec3>& points, const std::vector<Tri>& faces, const char* what)
{
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points)
  {
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  Random random;
  const auto in = [&](int k) { return lo[k] + (hi[k] - lo[k]) * (1.2 * random.Next() - 0.1); };
  std::vector<Vec3> queries;
  for (int i = 0; i < 4000; ++i)
  {
    queries.push_back({ in(0), in(1), in(2) });
  }
  for (const Vec3& v : points)
  {
    for (int i = 0; i < 3; ++i)
    {
      queries.push_back({ in(0), v[1], v[2] }); // a row through the vertex
      queries.push_back({ in(0), in(1), v[2] }); // a row at the vertex's ring height
    }
  }
  const EnclosureTest reference(points, faces, {});
  const ShellRows rows(points, faces, 0.1 * (hi[1] - lo[1]));
  std::size_t compared = 0, inside = 0, wrong = 0;
  for (const Vec3& p : queries)
  {
    const int expected = reference.Side(p);
    if (expected == 0)
    {
      continue; // on the surface
    }
    ++compared;
    inside += expected > 0;
    wrong += rows.Side(p) != expected;
  }
  // Points along one row, placed against the row's crossings found once.
  const ShellRows::Row row = rows.At(points[0][1], points[0][2]);
  const std::vector<std::pair<double, double>> spans = rows.InsideSpans(row);
  MYOMESH_CHECK(!spans.empty() && spans.size() * 2 == row.faces.size());
  const auto inSpan = [&](double x) {
    for (const auto& span : spans)
    {
      // The spans are widened to the faces' x ranges (see InsideSpans); the slack is only for
      // the query points' own rounding.
      const double slack = 1e-9 * (std::abs(span.first) + std::abs(span.second) + 1.0);
      if (x >= span.first - slack && x <= span.second + slack)
      {
        return true;
      }
    }
    return false;
  };
  std::size_t onRow = 0;
  for (int i = 0; i <= 200; ++i)
  {
    const Vec3 p{ lo[0] + (hi[0] - lo[0]) * (i / 200.0), row.y, row.z };
    const int expected = reference.Side(p);
    if (expected != 0)
    {
      ++onRow;
      wrong += rows.Side(row, p) != expected;
      wrong += expected > 0 && !inSpan(p[0]); // every inside point is in a span
    }
  }
  std::cout << what << ": " << compared << " points (" << inside << " inside) and " << onRow
            << " on one row, " << wrong << " placed differently from CGAL's ray shooting\n";
  MYOMESH_CHECK(wrong == 0 && inside > 500 && compared > 4000);
}
}

int main()
{
  Shell shell;
  MYOMESH_CHECK(myomesh_test::SmallLeftVentricleShell(shell));
  Check(shell.points, shell.faces, "LV shell");
  std::vector<Vec3> far = shell.points;
  for (Vec3& p : far)
  {
    for (double& x : p)
    {
      x += 1e5;
    }
  }
  Check(far, shell.faces, "the same 1e5 mm away");
  return MYOMESH_TEST_RESULT();
}

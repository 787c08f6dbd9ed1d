// Orient3D answers from a floating-point filter when it can: its sign must be the exact one,
// checked against CGAL's exact-constructions kernel on points where the filter is sure and on
// points built to lie on a plane up to rounding, where it must hand over.
#include "CoreTestUtilities.h"
#include "Predicates.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <cmath>
#include <random>

using namespace myomesh;

namespace
{
int ExactSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  auto p = [](const Vec3& v) { return K::Point_3(v[0], v[1], v[2]); };
  const CGAL::Orientation o = CGAL::orientation(p(a), p(b), p(c), p(d));
  return o == CGAL::POSITIVE ? 1 : (o == CGAL::NEGATIVE ? -1 : 0);
}
}

int main()
{
  std::mt19937_64 random(7);
  int mismatches = 0, zeros = 0;
  for (const double offset : { 0.0, 1e-5, 1.0, 1e3, 1e5 })
  {
    for (const double scale : { 1e-5, 1.0, 1e3 })
    {
      std::uniform_real_distribution<double> u(-scale, scale);
      auto point = [&]() { return Vec3{ offset + u(random), offset + u(random), offset + u(random) }; };
      for (int k = 0; k < 2000; ++k)
      {
        const Vec3 a = point(), b = point(), c = point();
        // A generic point, then one on the plane of (a, b, c) as far as doubles allow.
        const Vec3 d = point();
        const double s = 0.5 * (u(random) / scale + 1.0), t = 0.5 * (u(random) / scale + 1.0);
        Vec3 e;
        for (int i = 0; i < 3; ++i)
        {
          e[i] = a[i] + s * (b[i] - a[i]) + t * (c[i] - a[i]);
        }
        for (const Vec3& q : { d, e })
        {
          const int exact = ExactSign(a, b, c, q);
          zeros += exact == 0;
          if (exact::Orient3D(a, b, c, q) != exact || exact::Orient3D(b, a, c, q) != -exact)
          {
            ++mismatches;
          }
        }
      }
    }
  }
  // Exactly coplanar points in general position (integer multiples of a power of two, so the
  // fourth point a + i (b - a) + j (c - a) is exact), and the same point one ulp off the plane:
  // signs the filter cannot decide and must hand over.
  std::uniform_int_distribution<int> n(-1000, 1000);
  for (const double offset : { 0.0, 1.0, 1024.0, 65536.0 })
  {
    for (const double unit : { 1.0 / 1024.0, 1.0 / 64.0, 1.0 })
    {
      for (int k = 0; k < 2000; ++k)
      {
        auto point = [&]() { return Vec3{ offset + unit * n(random), offset + unit * n(random), offset + unit * n(random) }; };
        const Vec3 a = point(), b = point(), c = point();
        const int i = n(random) % 3, j = n(random) % 3;
        Vec3 e;
        for (int m = 0; m < 3; ++m)
        {
          e[m] = a[m] + i * (b[m] - a[m]) + j * (c[m] - a[m]);
        }
        Vec3 off = e;
        off[k % 3] = std::nextafter(off[k % 3], 1e300);
        for (const Vec3& q : { e, off })
        {
          const int exact = ExactSign(a, b, c, q);
          zeros += exact == 0;
          if (exact::Orient3D(a, b, c, q) != exact || exact::Orient3D(b, a, c, q) != -exact)
          {
            ++mismatches;
          }
        }
      }
    }
  }
  MYOMESH_CHECK(mismatches == 0);
  // Points exactly on the plane (the filter must never answer those itself).
  const Vec3 a{ 1e5, 1e5, 1e5 }, b{ 1e5 + 0.5, 1e5, 1e5 }, c{ 1e5, 1e5 + 0.25, 1e5 };
  MYOMESH_CHECK(exact::Orient3D(a, b, c, Vec3{ 1e5 + 0.125, 1e5 + 0.125, 1e5 }) == 0);
  // The coplanar cases were there to be checked.
  MYOMESH_CHECK(zeros > 1000);
  return MYOMESH_TEST_RESULT();
}

// Quality measures against closed-form values, and their invariance under rigid motion, scaling and
// vertex permutation (the mesher's inputs sit anywhere, at any scale, in any vertex order).
#include "CoreTestUtilities.h"
#include "Quality.h"

#include <cmath>
#include <cstdint>

using namespace myomesh;

namespace
{
bool Near(double value, double expected, double relative)
{
  return std::abs(value - expected) <= relative * std::max(1.0, std::abs(expected));
}

Vec3 Affine(const Vec3& p, double scale, const Vec3& offset)
{
  return { p[0] * scale + offset[0], p[1] * scale + offset[1], p[2] * scale + offset[2] };
}

// A small deterministic generator, so the random tetrahedra are the same on every platform.
double NextUniform(std::uint64_t& state)
{
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  return static_cast<double>(state >> 11) / 9007199254740992.0; // [0, 1)
}
}

int main()
{
  const double degrees = 180.0 / std::acos(-1.0);

  // Regular tetrahedron (edge 2 sqrt 2): ratio 1, every dihedral angle acos(1/3) = 70.5288 degrees.
  const Vec3 r0{ 1, 1, 1 }, r1{ 1, -1, -1 }, r2{ -1, 1, -1 }, r3{ -1, -1, 1 };
  MYOMESH_CHECK(Near(RadiusRatio(r0, r1, r2, r3), 1.0, 1e-14));
  MYOMESH_CHECK(Near(MinDihedralAngle(r0, r1, r2, r3), std::acos(1.0 / 3.0) * degrees, 1e-13));
  MYOMESH_CHECK(Near(MinDihedralAngle(r0, r1, r2, r3), 70.528779365509308, 1e-13));
  MYOMESH_CHECK(Near(std::abs(SignedVolume(r0, r1, r2, r3)), 8.0 / 3.0, 1e-14));
  // Height of a regular tetrahedron of edge e is e sqrt(2/3).
  MYOMESH_CHECK(
    Near(DistanceToPlane(r0, r1, r2, r3), 2.0 * std::sqrt(2.0) * std::sqrt(2.0 / 3.0), 1e-14));

  // Right-corner tetrahedron: r = 1/(3+sqrt 3), R = sqrt(3)/2, so 3r/R = sqrt(3) - 1; dihedral
  // angles 90 degrees at the three edges of the corner and atan(sqrt 2) = 54.7356 at the slanted
  // face.
  const Vec3 o{ 0, 0, 0 }, x{ 1, 0, 0 }, y{ 0, 1, 0 }, z{ 0, 0, 1 };
  MYOMESH_CHECK(Near(RadiusRatio(o, x, y, z), std::sqrt(3.0) - 1.0, 1e-14));
  MYOMESH_CHECK(Near(MinDihedralAngle(o, x, y, z), std::atan(std::sqrt(2.0)) * degrees, 1e-13));
  // VTK_TETRA order: (o,x,y,z) is positive, an odd permutation negative.
  MYOMESH_CHECK(Near(SignedVolume(o, x, y, z), 1.0 / 6.0, 1e-15));
  MYOMESH_CHECK(Near(SignedVolume(o, y, x, z), -1.0 / 6.0, 1e-15));
  MYOMESH_CHECK(Near(DistanceToPlane(o, x, y, z), 1.0, 1e-15));
  MYOMESH_CHECK(Near(DistanceToPlane(x, y, z, o), 1.0 / std::sqrt(3.0), 1e-15));
  // Sign-free: an odd permutation changes nothing.
  MYOMESH_CHECK(Near(RadiusRatio(o, y, x, z), RadiusRatio(o, x, y, z), 1e-15));
  MYOMESH_CHECK(Near(MinDihedralAngle(z, y, x, o), MinDihedralAngle(o, x, y, z), 1e-13));

  // Flat and degenerate: zero, not NaN.
  const Vec3 f3{ 0.4, 0.3, 0.0 };
  MYOMESH_CHECK(RadiusRatio(o, x, y, f3) == 0.0);
  MYOMESH_CHECK(MinDihedralAngle(o, x, y, f3) == 0.0);
  MYOMESH_CHECK(SignedVolume(o, x, y, f3) == 0.0);
  MYOMESH_CHECK(RadiusRatio(o, o, o, o) == 0.0);
  MYOMESH_CHECK(MinDihedralAngle(o, o, o, o) == 0.0);
  MYOMESH_CHECK(RadiusRatio(o, x, x, z) == 0.0);
  MYOMESH_CHECK(DistanceToPlane(o, x, Vec3{ 2, 0, 0 }, z) == 0.0);
  // A sliver (four almost coplanar points in convex position): small but positive.
  const Vec3 s0{ 0, 0, 0 }, s1{ 1, 0, 0 }, s2{ 1, 1, 1e-4 }, s3{ 0, 1, 0 };
  const double sliver = RadiusRatio(s0, s1, s2, s3);
  MYOMESH_CHECK(sliver > 0.0 && sliver < 1e-3);
  MYOMESH_CHECK(MinDihedralAngle(s0, s1, s2, s3) < 0.1);

  // Four rounded points of a cocircular trapezoid (two from each of two rings of a UV ellipsoid, as
  // a mesher once joined them): the circumcentre formula cancels to exactly 0 while the volume is
  // rounding; the ratio must come out tiny, not infinite.
  {
    const Vec3 p0{ -1.7738352609982286, -5.4593035804352148, 27.716385975338603 };
    const Vec3 p1{ -3.1422133736359896, -9.6707383703313941, 36.541818305704034 };
    const Vec3 p2{ -4.6439610037364023, -3.3740351676129574, 27.716385975338603 };
    const Vec3 p3{ -8.2264214120834911, -5.9768450091725684, 36.541818305704034 };
    const double flat = RadiusRatio(p0, p1, p2, p3);
    MYOMESH_CHECK(std::isfinite(flat) && flat >= 0.0 && flat < 1e-10);
    MYOMESH_CHECK(MinDihedralAngle(p0, p1, p2, p3) < 1e-6);
  }

  // Invariance: far from the origin and at a tiny scale, as the mesher's far-offset and tiny-scale
  // cases; a naive formula on absolute coordinates loses about 10 digits at +1e5.
  const Vec3 t0{ 0.1, 0.2, 0.3 }, t1{ 1.3, -0.2, 0.5 }, t2{ 0.4, 1.1, -0.1 }, t3{ 0.2, 0.5, 1.2 };
  const double rr = RadiusRatio(t0, t1, t2, t3);
  const double dihedral = MinDihedralAngle(t0, t1, t2, t3);
  const double volume = SignedVolume(t0, t1, t2, t3);
  const double distance = DistanceToPlane(t0, t1, t2, t3);
  MYOMESH_CHECK(rr > 0.1 && rr < 1.0);
  struct Transform
  {
    double scale;
    Vec3 offset;
  };
  for (const Transform& m :
    { Transform{ 1.0, { 1e5, 1e5, 1e5 } }, Transform{ 1.0, { -1e5, 3e4, 1e5 } },
      Transform{ 1e-5, { 0, 0, 0 } }, Transform{ 1e-5, { 1.0, 1.0, 1.0 } } })
  {
    const Vec3 a = Affine(t0, m.scale, m.offset), b = Affine(t1, m.scale, m.offset),
               c = Affine(t2, m.scale, m.offset), d = Affine(t3, m.scale, m.offset);
    // Rounding the coordinates themselves costs about 1e5 * 2^-53 / edge, relative.
    const double tolerance = 1e-9;
    MYOMESH_CHECK(Near(RadiusRatio(a, b, c, d), rr, tolerance));
    MYOMESH_CHECK(Near(MinDihedralAngle(a, b, c, d), dihedral, tolerance));
    const double cube = m.scale * m.scale * m.scale;
    MYOMESH_CHECK(
      std::abs(SignedVolume(a, b, c, d) - volume * cube) <= tolerance * std::abs(volume * cube));
    MYOMESH_CHECK(
      std::abs(DistanceToPlane(a, b, c, d) - distance * m.scale) <= tolerance * distance * m.scale);
  }

  // Random tetrahedra: the ratio stays in [0, 1] and no minimum dihedral angle exceeds the regular
  // tetrahedron's (a needle has a tiny ratio but 60-degree angles, so neither bounds the other).
  std::uint64_t state = 12345;
  const double regularAngle = std::acos(1.0 / 3.0) * degrees;
  for (int i = 0; i < 10000; ++i)
  {
    Vec3 p[4];
    for (Vec3& q : p)
    {
      q = { NextUniform(state), NextUniform(state), NextUniform(state) };
    }
    const double ratio = RadiusRatio(p[0], p[1], p[2], p[3]);
    const double angle = MinDihedralAngle(p[0], p[1], p[2], p[3]);
    MYOMESH_CHECK(ratio >= 0.0 && ratio <= 1.0 + 1e-12);
    MYOMESH_CHECK(angle >= 0.0 && angle <= regularAngle + 1e-9);
    // The face bound the input checks refuse thin triangles by: no tet beats it on any face.
    MYOMESH_CHECK(ratio <= FaceRadiusRatioBound(p[0], p[1], p[2]) * (1 + 1e-12));
    MYOMESH_CHECK(ratio <= FaceRadiusRatioBound(p[1], p[2], p[3]) * (1 + 1e-12));
    MYOMESH_CHECK(ratio <= FaceRadiusRatioBound(p[0], p[2], p[3]) * (1 + 1e-12));
    MYOMESH_CHECK(ratio <= FaceRadiusRatioBound(p[0], p[1], p[3]) * (1 + 1e-12));
  }

  // FaceRadiusRatioBound in closed form: 3 rho_in / rho_c is 1.5 for the equilateral triangle
  // (rho_c = 2 rho_in), at any scale and offset; 0 for collinear points; for a cap of height t
  // over an edge of length 1, about 12 t^2.
  const Vec3 e0{ 0, 0, 0 }, e1{ 1, 0, 0 }, e2{ 0.5, std::sqrt(3.0) / 2, 0 };
  MYOMESH_CHECK(Near(FaceRadiusRatioBound(e0, e1, e2), 1.5, 1e-14));
  for (const double scale : { 1e-80, 1e100 })
  {
    const Vec3 shift{ scale, 2 * scale, 3 * scale };
    MYOMESH_CHECK(Near(FaceRadiusRatioBound(Affine(e0, scale, shift), Affine(e1, scale, shift),
                         Affine(e2, scale, shift)),
      1.5, 1e-12));
  }
  MYOMESH_CHECK(FaceRadiusRatioBound(e0, e1, Vec3{ 0.25, 0, 0 }) == 0.0);
  MYOMESH_CHECK(FaceRadiusRatioBound(e0, e0, e1) == 0.0);
  MYOMESH_CHECK(Near(FaceRadiusRatioBound(e0, e1, Vec3{ 0.5, 1e-4, 0 }) / 1.2e-7, 1.0, 1e-3));
  return MYOMESH_TEST_RESULT();
}

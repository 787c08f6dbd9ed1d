#include "LeftVentricleGeometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace myomesh
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

// Angles u0 = u[0] < ... < u[n] = u1 spaced equally in arc length along the meridian
// (a sin u, c cos u). Equal angle steps would crowd the rings near the apex of a prolate
// ellipsoid (|d/du| ~ a there, ~ c at the equator), giving long thin triangles at the equator;
// equal arc length keeps the longitudinal edge length constant. For a sphere this is the
// uniform angle step of vtkSphereSource.
std::vector<double> ArcLengthAngles(double a, double c, double u0, double u1, int n)
{
  // Cumulative arc length on a fine uniform grid (composite Simpson per cell), then inverted by
  // linear interpolation: smooth integrand, so a few thousand cells are far more than enough.
  const int cells = 4096;
  const double h = (u1 - u0) / cells;
  auto speed = [a, c](double u) {
    return std::sqrt(a * a * std::cos(u) * std::cos(u) + c * c * std::sin(u) * std::sin(u));
  };
  std::vector<double> s(cells + 1, 0.0);
  for (int k = 0; k < cells; ++k)
  {
    const double ua = u0 + k * h;
    s[k + 1] = s[k] + h / 6.0 * (speed(ua) + 4.0 * speed(ua + 0.5 * h) + speed(ua + h));
  }

  std::vector<double> u(n + 1);
  u[0] = u0;
  u[n] = u1;
  int k = 0;
  for (int i = 1; i < n; ++i)
  {
    const double target = s[cells] * i / n;
    while (k < cells - 1 && s[k + 1] < target)
    {
      ++k;
    }
    const double t = (target - s[k]) / (s[k + 1] - s[k]);
    u[i] = u0 + (k + t) * h;
  }
  return u;
}

// Appends a ring of `count` points at height z with radii (rx, ry) in x and y; odd rings are
// turned by half a step so that the bands between rings are made of near-isosceles triangles
// instead of right-angled quad halves. Returns the id of the ring's first point.
Id AddRing(TriangleSurface& surface, double rx, double ry, double z, int count, bool offset)
{
  const Id first = static_cast<Id>(surface.points.size());
  const double step = 2.0 * Pi / count;
  for (int j = 0; j < count; ++j)
  {
    const double v = -Pi + (j + (offset ? 0.5 : 0.0)) * step;
    surface.points.push_back(Vec3{ rx * std::cos(v), ry * std::sin(v), z });
  }
  return first;
}

// Triangles between two rings of `count` points each (azimuth increasing with the index), the
// `upper` ring (further from the apex) turned by half a step relative to the `lower` ring:
// by +half (upperAhead) or -half. Winding: (lower_j, lower_j+1, upper) runs along increasing
// azimuth then up, so its normal (azimuth x up) points away from the axis, i.e. outwards.
void AddBand(TriangleSurface& surface, Id lower, Id upper, int count, bool upperAhead)
{
  for (int j = 0; j < count; ++j)
  {
    const Id a0 = lower + j, a1 = lower + (j + 1) % count;
    const Id b0 = upper + j, b1 = upper + (j + 1) % count;
    if (upperAhead)
    {
      // b0 lies between a0 and a1, b1 between a1 and a2.
      surface.triangles.push_back(Tri{ a0, a1, b0 });
      surface.triangles.push_back(Tri{ b0, a1, b1 });
    }
    else
    {
      // b0 lies between a(-1) and a0, b1 between a0 and a1.
      surface.triangles.push_back(Tri{ a0, a1, b1 });
      surface.triangles.push_back(Tri{ a0, b1, b0 });
    }
  }
}

// Fan from a pole on the axis to a ring. A pole below the ring (the apex, z < ring) needs the
// reverse of the band winding, (pole, a_j+1, a_j), for its normal to point down and out.
void AddFan(TriangleSurface& surface, Id pole, Id ring, int count, bool poleBelow)
{
  for (int j = 0; j < count; ++j)
  {
    const Id a0 = ring + j, a1 = ring + (j + 1) % count;
    surface.triangles.push_back(poleBelow ? Tri{ pole, a1, a0 } : Tri{ a0, a1, pole });
  }
}

void Require(bool condition, const std::string& message)
{
  if (!condition)
  {
    throw std::invalid_argument(message);
  }
}
}

TriangleSurface MakeTruncatedEllipsoid(const TruncatedEllipsoidParameters& p)
{
  const double rs = p.shortRadius, rl = p.longRadius, zBase = p.baseHeight;
  const int nv = p.circumferentialResolution, nu = p.longitudinalResolution;
  Require(std::isfinite(rs) && std::isfinite(rl) && rs > 0.0 && rl > 0.0,
    "truncated ellipsoid: the radii must be positive and finite");
  Require(std::isfinite(zBase) && zBase > -rl && zBase < rl,
    "truncated ellipsoid: the base height must lie strictly between -longRadius and longRadius");
  Require(nv >= 3, "truncated ellipsoid: circumferentialResolution must be at least 3");
  Require(nu >= 1, "truncated ellipsoid: longitudinalResolution must be at least 1");

  // u runs from the apex (-pi) to the base; sin(u) < 0 on that range only mirrors v, so the rings
  // are built from their radius |rs sin u| with the azimuth increasing counter-clockwise (seen
  // from +z), which is what the windings of AddBand/AddFan assume.
  const double uBase = -std::acos(zBase / rl);
  const std::vector<double> u = ArcLengthAngles(rs, rl, -Pi, uBase, nu);

  TriangleSurface surface;
  surface.points.reserve(1 + static_cast<std::size_t>(nu) * nv);
  surface.triangles.reserve(static_cast<std::size_t>(nv) * (2 * nu - 1));
  surface.points.push_back(Vec3{ 0.0, 0.0, -rl });
  const Id apex = 0;

  Id previous = -1;
  for (int i = 1; i <= nu; ++i)
  {
    const bool last = i == nu;
    // The base ring is put exactly on the plane z = zBase (rl cos(acos(zBase/rl)) may be off by an
    // ulp), with the radius that keeps it exactly on the ellipsoid.
    const double z = last ? zBase : rl * std::cos(u[i]);
    const double r = last ? rs * std::sqrt(1.0 - (zBase / rl) * (zBase / rl)) : rs * std::abs(std::sin(u[i]));
    const bool offset = i % 2 == 1;
    const Id ring = AddRing(surface, r, r, z, nv, offset);
    if (i == 1)
    {
      AddFan(surface, apex, ring, nv, /*poleBelow=*/true);
    }
    else
    {
      // Ring i-1 has the other offset: the upper ring is ahead when it is the offset one.
      AddBand(surface, previous, ring, nv, /*upperAhead=*/offset);
    }
    previous = ring;
  }
  return surface;
}

TriangleSurface MakeEllipsoid(const EllipsoidParameters& p)
{
  const double rx = p.radii[0], ry = p.radii[1], rz = p.radii[2];
  const int nv = p.thetaResolution, nphi = p.phiResolution;
  Require(std::isfinite(rx) && std::isfinite(ry) && std::isfinite(rz) && rx > 0.0 && ry > 0.0 &&
      rz > 0.0,
    "ellipsoid: the radii must be positive and finite");
  Require(nv >= 3, "ellipsoid: thetaResolution must be at least 3");
  Require(nphi >= 3, "ellipsoid: phiResolution must be at least 3 (two poles and one ring)");

  // Latitude lines as in vtkSphereSource: phiResolution of them from pole to pole, poles included.
  // Built from the south pole (z = -rz) up; the meridian spacing is equal in arc length along the
  // mean equatorial radius (exactly vtkSphereSource's spacing for a sphere).
  const int intervals = nphi - 1;
  const std::vector<double> u = ArcLengthAngles(0.5 * (rx + ry), rz, -Pi, 0.0, intervals);

  TriangleSurface surface;
  surface.points.reserve(2 + static_cast<std::size_t>(nphi - 2) * nv);
  surface.triangles.reserve(2 * static_cast<std::size_t>(nv) * (nphi - 2));
  surface.points.push_back(Vec3{ 0.0, 0.0, -rz });
  const Id south = 0;

  Id previous = -1;
  for (int i = 1; i < intervals; ++i)
  {
    const double s = std::abs(std::sin(u[i]));
    const bool offset = i % 2 == 1;
    const Id ring = AddRing(surface, rx * s, ry * s, rz * std::cos(u[i]), nv, offset);
    if (i == 1)
    {
      AddFan(surface, south, ring, nv, /*poleBelow=*/true);
    }
    else
    {
      AddBand(surface, previous, ring, nv, /*upperAhead=*/offset);
    }
    previous = ring;
  }
  const Id north = static_cast<Id>(surface.points.size());
  surface.points.push_back(Vec3{ 0.0, 0.0, rz });
  AddFan(surface, north, previous, nv, /*poleBelow=*/false);
  return surface;
}
}

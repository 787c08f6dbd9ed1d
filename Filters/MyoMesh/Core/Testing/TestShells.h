// Shells shared by several core tests.
#pragma once

#include "LeftVentricleGeometry.h"
#include "ShellPreparation.h"

#include <cmath>
#include <iostream>
#include <map>
#include <string>

namespace myomesh_test
{
// Unit icosphere, outward triangles.
inline myomesh::TriangleSurface Icosphere(int level)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  myomesh::TriangleSurface s;
  s.points = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t },
    { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  s.triangles = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 },
    { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 },
    { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  auto normalise = [](myomesh::Vec3 p) {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return myomesh::Vec3{ p[0] / n, p[1] / n, p[2] / n };
  };
  for (auto& p : s.points)
  {
    p = normalise(p);
  }
  for (int l = 0; l < level; ++l)
  {
    std::map<std::pair<myomesh::Id, myomesh::Id>, myomesh::Id> mid;
    auto m = [&](myomesh::Id a, myomesh::Id b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      const myomesh::Vec3& p = s.points[a];
      const myomesh::Vec3& q = s.points[b];
      s.points.push_back(normalise({ p[0] + q[0], p[1] + q[1], p[2] + q[2] }));
      return mid[key] = static_cast<myomesh::Id>(s.points.size()) - 1;
    };
    std::vector<myomesh::Tri> next;
    for (const myomesh::Tri& f : s.triangles)
    {
      const myomesh::Id ab = m(f[0], f[1]), bc = m(f[1], f[2]), ca = m(f[2], f[0]);
      next.push_back({ f[0], ab, ca });
      next.push_back({ f[1], bc, ab });
      next.push_back({ f[2], ca, bc });
      next.push_back({ ab, bc, ca });
    }
    s.triangles = next;
  }
  return s;
}

inline myomesh::TriangleSurface Scaled(
  myomesh::TriangleSurface s, myomesh::Vec3 radii, myomesh::Vec3 offset = { 0, 0, 0 })
{
  for (auto& p : s.points)
  {
    for (int k = 0; k < 3; ++k)
    {
      p[k] = p[k] * radii[k] + offset[k];
    }
  }
  return s;
}

// A small truncated-ellipsoid LV (Land et al. radii; 16 x 7 endocardial and 21 x 8 epicardial
// rings: the different counts keep the walls' points off common planes), open at the base. The
// mesher makes about 800 tets of it in a fraction of a second.
inline bool SmallLeftVentricleShell(myomesh::Shell& shell)
{
  myomesh::TruncatedEllipsoidParameters endo, epi;
  endo.shortRadius = 7;
  endo.longRadius = 17;
  endo.circumferentialResolution = 16;
  endo.longitudinalResolution = 7;
  epi.shortRadius = 10;
  epi.longRadius = 20;
  epi.circumferentialResolution = 21;
  epi.longitudinalResolution = 8;
  std::string error;
  if (!myomesh::PrepareShell(
        myomesh::MakeTruncatedEllipsoid(endo), myomesh::MakeTruncatedEllipsoid(epi), shell, error))
  {
    std::cerr << "PrepareShell: " << error << "\n";
    return false;
  }
  return true;
}

// Apex on the axis, then `rings` rings of `around` points from the apex to the base plane z =
// zBase (equal steps of the ellipsoid angle). Open at the base. Staggered: odd rings turned by
// half a step; otherwise the rings are aligned and every quad is split the same way.
inline myomesh::TriangleSurface TruncatedEllipsoid(
  double rs, double rl, double zBase, int around, int rings, bool staggered)
{
  const double pi = std::acos(-1.0);
  const double uBase = std::acos(zBase / rl);
  myomesh::TriangleSurface s;
  s.points.push_back({ 0.0, 0.0, -rl });
  for (int i = 1; i <= rings; ++i)
  {
    const double u = pi + (uBase - pi) * i / rings;
    for (int j = 0; j < around; ++j)
    {
      const double v = 2.0 * pi * j / around + (staggered && i % 2 ? pi / around : 0.0);
      s.points.push_back({ rs * std::sin(u) * std::cos(v), rs * std::sin(u) * std::sin(v), rl * std::cos(u) });
    }
  }
  auto at = [around](int ring, int j) { return static_cast<myomesh::Id>(1 + (ring - 1) * around + (j % around)); };
  for (int j = 0; j < around; ++j)
  {
    s.triangles.push_back({ 0, at(1, j + 1), at(1, j) });
  }
  for (int i = 1; i < rings; ++i)
  {
    for (int j = 0; j < around; ++j)
    {
      // Staggered, each quad between the rings split along the diagonal that leans the same way
      // on every ring: the triangles are skewed, and neighbouring ones nearly coplanar.
      if (staggered && i % 2)
      {
        s.triangles.push_back({ at(i, j), at(i, j + 1), at(i + 1, j) });
        s.triangles.push_back({ at(i, j + 1), at(i + 1, j + 1), at(i + 1, j) });
      }
      else
      {
        s.triangles.push_back({ at(i, j), at(i + 1, j + 1), at(i + 1, j) });
        s.triangles.push_back({ at(i, j), at(i, j + 1), at(i + 1, j + 1) });
      }
    }
  }
  return s;
}

inline myomesh::TriangleSurface StaggeredTruncatedEllipsoid(double rs, double rl, double zBase, int around, int rings)
{
  return TruncatedEllipsoid(rs, rl, zBase, around, rings, true);
}
}

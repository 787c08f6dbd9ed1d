// Shells shared by several core tests.
#pragma once

#include "LeftVentricleGeometry.h"
#include "ShellPreparation.h"

#include <cmath>
#include <iostream>
#include <string>

namespace myomesh_test
{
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

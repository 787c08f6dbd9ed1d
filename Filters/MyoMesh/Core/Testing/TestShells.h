// Shells shared by several core tests.
#pragma once

#include "LeftVentricleGeometry.h"
#include "ShellPreparation.h"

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
}

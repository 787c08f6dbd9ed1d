// An independent check of a tetrahedral mesh of a shell: it shares no code with the mesher.
#pragma once

#include "Types.h"

#include <string>

namespace myomesh
{
struct ValidationReport
{
  bool valid = false;
  Id tets = 0;
  Id nonPositiveTets = 0;      // exact orientation <= 0
  Id overusedFaces = 0;        // faces shared by more than two tets
  Id missingBoundaryFaces = 0; // expected boundary faces that are not faces of exactly one tet
  Id extraBoundaryFaces = 0;   // faces of exactly one tet that are not expected boundary faces
  Id misorientedBoundaryFaces = 0;
  double meshVolume = 0.0;
  double shellVolume = 0.0;
  double relativeVolumeError = 0.0;
  std::string message; // first problems found, human readable
};

// `boundary` are the expected boundary faces, oriented outwards (as in Shell::faces).
ValidationReport ValidateMesh(
  const std::vector<Vec3>& points, const std::vector<Tet>& tets, const std::vector<Tri>& boundary);
}

// First pass over one user surface: reject unusable input, merge exactly coincident points and
// reject degenerate or repeated triangles. Plain C++, used by PrepareShell.
#pragma once

#include "Types.h"

#include <string>

namespace myomesh
{
// One input surface with its used points merged; triangle i is still the user's triangle i.
struct CleanSurface
{
  std::string name; // "endocardium" or "epicardium", for messages
  std::vector<Vec3> points;
  // For each point: the user's id of the first input point at that position.
  std::vector<Id> pointInputIds;
  std::vector<Tri> triangles;
  Id mergedPoints = 0; // used input points that were exact duplicates of an earlier one
};

// Checks ids, finiteness, degeneracy and duplicates (the message names the surface and the user's
// ids); merges bitwise-equal points (-0.0 == 0.0, the first occurrence wins) and drops unused ones.
bool CleanSurfaceInput(
  const TriangleSurface& input, const std::string& name, CleanSurface& clean, std::string& error);
}

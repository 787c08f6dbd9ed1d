// Combinatorial checks of one triangle surface: 2-manifold, connected, orientable; orients it
// consistently and finds its boundary loops. Plain C++, used by PrepareShell.
#pragma once

#include "SurfaceCleaning.h"

namespace myomesh
{
struct SurfaceTopology
{
  // Each loop: point ids in the direction its edges have in the (re)oriented triangles.
  // Loops start at their smallest point id and are sorted by it.
  std::vector<std::vector<Id>> boundaryLoops;
  // flipped[t]: triangle t was reversed to agree with triangle 0.
  std::vector<char> flipped;
};

// Rejects edges of more than two triangles, vertices whose triangles form several fans, several
// connected pieces and non-orientable surfaces (the message names the surface and the user's ids).
// Otherwise reverses triangles in place so that all agree with triangle 0.
bool OrientConsistently(CleanSurface& surface, SurfaceTopology& topology, std::string& error);
}

// Moving interior points of a finished (possibly refined) mesh to where the mesh's
// piecewise-linear interpolant of a sampled field is closest to the field (r-adaptation): no
// tetrahedron is added, the connectivity and both surfaces stay as they are. Plain C++, no VTK.
#pragma once

#include "Mesher.h"
#include "Refinement.h"

namespace myomesh
{
struct RelocationOptions
{
  // Passes over the interior points; a point is looked at again in a later pass only when a
  // vertex of its star has moved since.
  int sweeps = 2;
  // A move is kept only when every tetrahedron around the point stays positive (exact test) and
  // keeps a radius ratio of at least min(qualityFloor, its own before the move). So every
  // tetrahedron ends at least at min(qualityFloor, where it started): a bad one is never made
  // worse, a good one never below the floor.
  double qualityFloor = 0.3;
};

struct RelocationStats
{
  Id candidates = 0; // interior points looked at (first pass)
  Id moved = 0;      // points that ended somewhere else
  Id evaluations = 0; // trial positions judged
  bool aborted = false; // callbacks.abort said stop; the points moved so far stay moved
};

// Moves the points labelled Interior (ids from mesh.numberOfShellPoints on; the shell's points
// and every point on a boundary face stay where they are) to lower the squared L2 error of the
// interpolant over their star, each new position's value sampled from the field. Deterministic:
// points in id order, a fixed search pattern. Progress (0..1) and abort polls every 256 points.
RelocationStats RelocateInteriorPoints(RefinableMesh& mesh, const RelocationOptions& options,
  const FieldSampler& sample, const MesherCallbacks& callbacks = {});
}

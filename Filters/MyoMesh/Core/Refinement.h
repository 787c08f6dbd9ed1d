// Adaptive subdivision of a finished tetrahedral mesh where a sampled field is inhomogeneous (the
// seed paper's second Steiner-point case). Works on the output of MeshShell: points, tets, and the
// boundary faces with the input triangle each one is. Plain C++, no VTK.
#pragma once

#include "Types.h"

#include <functional>

namespace myomesh
{
// What makes a tetrahedron "inhomogeneous" enough to be bisected.
enum class RefinementCriterion
{
  // The seed paper's: the population variance of its four vertex values exceeds
  // varianceThreshold. Large on any steep field, also on a linear one the mesh already
  // represents exactly.
  VertexVariance = 0,
  // The interpolation error the mesh makes: the largest |f(midpoint) - mean of the two ends| over
  // its six edges (the hierarchical surplus, f sampled at the midpoint), times
  // sqrt(volume / mean volume of the tetrahedra before refinement), exceeds
  // interpolationErrorThreshold. Zero on a linear field, large where the field bends, also
  // inside a tetrahedron whose vertices agree (a peak in the middle of the wall). The weight
  // makes the threshold the surplus tolerated in a tetrahedron of mean size, and smaller
  // tetrahedra tolerate more in proportion to their smaller share of the L2 error.
  InterpolationError = 1,
};

// Which edge of a chosen tetrahedron is bisected.
enum class RefinementSplit
{
  // Its longest edge, after Rivara's propagation path (Refinement.cxx): shapes are preserved.
  LongestEdge = 0,
  // With RefinementCriterion::InterpolationError: the edge whose midpoint the mesh misses most
  // (the largest surplus; edges shorter than 2 * minimumEdgeLength are passed over), with no
  // propagation path. The mesh stays conforming (every tetrahedron around the edge is cut), but
  // the cuts follow the direction the field bends in, not the tetrahedra's shape: fewer
  // tetrahedra for an L2 error where the field bends mostly one way (across the wall on a
  // blurred image), flatter ones. With the variance criterion the longest edge is cut anyway.
  LargestError = 1,
};

struct RefinementOptions
{
  RefinementCriterion criterion = RefinementCriterion::VertexVariance;
  RefinementSplit split = RefinementSplit::LongestEdge;
  // A tetrahedron is refined while the (population) variance of its four vertex values exceeds
  // this. A negative value refines every tetrahedron (uniform refinement, for comparisons),
  // whatever the criterion.
  double varianceThreshold = 100.0;
  // For RefinementCriterion::InterpolationError: the largest edge-midpoint surplus tolerated
  // (units of the field).
  double interpolationErrorThreshold = 5.0;
  // Only tetrahedra made by fewer than this many bisections are chosen (0: no refinement). The
  // conforming closure may still split a tetrahedron that was not chosen.
  int maximumLevel = 3;
  // A tetrahedron whose longest edge is shorter than 2 * minimumEdgeLength is not chosen (so a
  // chosen edge is never cut into halves shorter than this).
  double minimumEdgeLength = 0.0;
  // Safety bound on the mesh size; refinement stops (and says so) when it would be passed.
  Id maximumNumberOfTets = 5000000;
};

// The mesh being refined. On entry: the mesher's result and the boundary of the shell.
struct RefinableMesh
{
  std::vector<Vec3> points;
  std::vector<PointLabel> pointLabels;
  std::vector<Tet> tets; // positively oriented
  std::vector<TetOrigin> tetOrigins;
  std::vector<double> values; // the field at every point
  // Boundary faces, outward, and for each the index of the input (shell) face it is part of.
  // On entry these are the shell's faces (parent f for face f); refinement splits them.
  std::vector<Tri> boundaryFaces;
  std::vector<Id> boundaryParents;
  std::vector<FaceLabel> parentLabels; // label of each shell face (by parent index)
  // Points with ids below this are the shell's points: they never move, and new boundary points
  // are computed from them (see Refinement.cxx).
  Id numberOfShellPoints = 0;
  // Bisection level of every tetrahedron (0 for the mesher's); filled by RefineInhomogeneous.
  std::vector<int> tetLevels;
};

struct RefinementStats
{
  Id passes = 0;
  Id chosenTets = 0;      // tetrahedra chosen by the criterion
  Id splitEdges = 0;      // edges bisected (one new point each)
  Id boundarySplits = 0;  // of those, edges on the boundary (new point on an input triangle)
  Id closureSplits = 0;   // edges split only to keep the longest-edge rule (Rivara's LEPP)
  Id tetsBefore = 0;
  Id tetsAfter = 0;
  bool stoppedBySize = false;
};

// Value of the field at a new point (e.g. the image sampled there).
using FieldSampler = std::function<double(const Vec3&)>;

// Refines `mesh` in place. Every tetrahedron split keeps its orientation, every face stays shared
// by the same number of tetrahedra (no hanging nodes), split tetrahedra get TetOrigin::Refined,
// and a boundary edge is cut at its midpoint computed from the input triangle's own vertices.
RefinementStats RefineInhomogeneous(
  RefinableMesh& mesh, const RefinementOptions& options, const FieldSampler& sample);

// Population variance of four values.
double VertexVariance(double a, double b, double c, double d);

// |f(midpoint) - (fa + fb) / 2|: what linear interpolation along an edge misses at its middle.
double MidpointSurplus(double fa, double fb, double fMidpoint);
}

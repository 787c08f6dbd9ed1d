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
  Id foldedFaces = 0;          // interior faces whose two tets lie on the same side (folded)
  double meshVolume = 0.0;
  double shellVolume = 0.0;
  double relativeVolumeError = 0.0;
  std::string message; // first problems found, human readable
};

// `boundary` are the expected boundary faces, oriented outwards (as in Shell::faces).
ValidationReport ValidateMesh(
  const std::vector<Vec3>& points, const std::vector<Tet>& tets, const std::vector<Tri>& boundary);

// The first tet flat to rounding, or -1: its radius ratio in doubles below `minimumRadiusRatio`,
// or its volume in doubles not positive. An exactly positive tet can round to 0 or below (four
// points of a flat base ring whose heights differ by an ulp), with the sign depending on how the
// volume is written, and a solver or a checker that computes volumes in floating point sees it
// flat or inverted.
Id FirstFlatToRounding(
  const std::vector<Vec3>& points, const std::vector<Tet>& tets, double minimumRadiusRatio);

// The variant for a mesh refined after meshing (new points on the boundary): its boundary faces
// must be a refinement of the input triangles rather than the input triangles themselves.
struct RefinedValidationReport
{
  bool valid = false;
  Id tets = 0;
  Id nonPositiveTets = 0;          // exact orientation <= 0
  Id overusedFaces = 0;            // faces shared by more than two tets
  Id foldedFaces = 0;              // interior faces with both tets on the same side
  Id boundaryFaces = 0;            // faces of exactly one tet
  Id boundaryFacesOffInput = 0;    // boundary faces whose three vertices lie on no input triangle
  Id misorientedBoundaryFaces = 0; // tet on the outer side of its input triangle (exact)
  Id inputTrianglesNotCovered = 0; // area of its boundary faces != its area (relative 1e-9)
  double maximumRelativeAreaError = 0.0;
  double maximumPointDistance = 0.0; // of a boundary vertex from its input triangle, relative
  double meshVolume = 0.0;
  double shellVolume = 0.0;
  double relativeVolumeError = 0.0;
  std::string message;
};

// `inputPoints` and `inputBoundary` are the input triangles (oriented outwards, as Shell::faces)
// by their own coordinates. A boundary face of the mesh lies on an input triangle when each of its
// vertices is within `tolerance` * (the triangle's longest edge) of the triangle (plane distance
// and barycentric coordinates): refined boundary points are rounded points of the triangle.
// Checks: every tet exactly positive; every face shared by at most two tets, on opposite sides
// (conformity: a hanging node leaves a face of one tet inside the domain, which lies on no input
// triangle); every boundary face on an input triangle with the tet on its inner side; the
// boundary faces on each input triangle cover exactly its area; mesh volume = enclosed volume.
RefinedValidationReport ValidateRefinedMesh(const std::vector<Vec3>& points,
  const std::vector<Tet>& tets, const std::vector<Vec3>& inputPoints,
  const std::vector<Tri>& inputBoundary, double tolerance = 1e-10);
}

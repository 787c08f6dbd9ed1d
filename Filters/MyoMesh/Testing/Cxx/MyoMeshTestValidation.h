// The check every test applies to every mesh vtkMyocardiumMesher makes. It knows only the two
// input surfaces and the output grid, matches output points to input points by exact coordinates,
// orients the input surfaces itself, and hands the result to myomesh::ValidateMesh (which shares no
// code with the mesher). The output arrays are checked against the filter's documented contract.
#ifndef MyoMeshTestValidation_h
#define MyoMeshTestValidation_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>

class vtkDataObject;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace myomesh_test
{
struct MeshCheck
{
  bool valid = false;
  std::string problems; // one line per problem, empty when valid

  vtkIdType tets = 0;
  vtkIdType points = 0;
  vtkIdType steinerPoints = 0; // output points that are no input point
  vtkIdType baseFaces = 0;     // boundary faces that are no input triangle (the base ring)
  double relativeVolumeError = 0.0;
  // Computed here from the cells (not read from the filter's arrays).
  double radiusRatioMean = 0.0;
  double radiusRatioMinimum = 0.0;
  double minDihedralAngle = 0.0;
  // Tetrahedra whose radius ratio is below NumericallyFlatRadiusRatio: exactly positive, but their
  // volume is at the level of the coordinates' rounding. Not an error of the mesh's validity, but
  // useless elements (a mesher can always avoid them with a Steiner point).
  vtkIdType numericallyFlatTets = 0;
};

constexpr double NumericallyFlatRadiusRatio = 1e-10;

/**
 * Checks that `mesh` is a valid tetrahedral mesh of the myocardium between `endocardium` and
 * `epicardium` (as given to the filter: any orientation, possibly soup):
 *  - every cell is a VTK_TETRA with positive exact orientation, every face is shared by at most two
 *    tetrahedra, on opposite sides;
 *  - every input triangle is a boundary face, with the mesh on the myocardial side of it (the input
 *    surfaces oriented here, independently of the mesher);
 *  - every other boundary face has all its vertices on the base loops (open walls only);
 *  - every input point is an output point with bit-identical coordinates, no two output points
 *    coincide, every output point is used, and points that are no input point (Steiner points)
 *    are on no boundary face;
 *  - the mesh volume equals the volume enclosed by its boundary to 1e-9;
 *  - the arrays RadiusRatio, MinDihedralAngle, Origin, SurfaceLabel and the field data counts
 *    agree with the cells.
 */
MeshCheck CheckMyocardiumMesh(
  vtkPolyData* endocardium, vtkPolyData* epicardium, vtkUnstructuredGrid* mesh);

/** A single-value field data array of `data`, or NaN when it is missing or not one value (every
 * comparison with NaN is false, so a check on a missing array fails). */
double FieldNumber(vtkDataObject* data, const char* name);

/** One-line summary of a check: counts, quality and, when invalid, the first problems. */
std::string Summary(const MeshCheck& check);

/** The pair meshed by vtkMyocardiumMesher's Delaunay start (the other settings its defaults),
 * into `mesh`, and checked. */
MeshCheck MeshByDelaunayStart(
  vtkPolyData* endocardium, vtkPolyData* epicardium, vtkSmartPointer<vtkUnstructuredGrid>& mesh);
}

#endif

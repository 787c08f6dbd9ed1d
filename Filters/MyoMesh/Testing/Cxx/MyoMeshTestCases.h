// Input surfaces for the tests of vtkMyocardiumMesher: pairs of nested triangle surfaces
// (endocardium inside epicardium), each built to exercise one thing the mesher must get right.
// The generators are the tests' own (they do not use the module's vtkLeftVentricleSource except in
// the case named after it), so a bug shared by a generator and the mesher is unlikely.
#ifndef MyoMeshTestCases_h
#define MyoMeshTestCases_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

namespace myomesh_test
{
using Point = std::array<double, 3>;
using Triangle = std::array<vtkIdType, 3>;

struct SurfacePair
{
  std::string name;
  std::string description;
  vtkSmartPointer<vtkPolyData> endocardium;
  vtkSmartPointer<vtkPolyData> epicardium;
  bool open = false; // both walls open at a base (the mesher adds the base ring)
};

///@{
/** Building blocks: triangle surfaces with double-precision points. */
vtkSmartPointer<vtkPolyData> MakeSurface(
  const std::vector<Point>& points, const std::vector<Triangle>& triangles);
// vtkSphereSource UV sphere (2 theta (phi - 2) triangles) scaled to the semi-axes (a, b, c).
vtkSmartPointer<vtkPolyData> UVEllipsoid(int theta, int phi, double a, double b, double c);
// Subdivided icosahedron (20 * 4^level triangles) scaled to (a, b, c) and moved to centre.
vtkSmartPointer<vtkPolyData> IcoEllipsoid(
  int level, double a, double b, double c, const Point& centre = { 0, 0, 0 });
// Land et al. 2015 style truncated prolate ellipsoid, apex at (0,0,-rl), open at the plane
// z = zBase (exactly, unless exactBase is false), `around` points per ring and `rings` rings
// from apex to base.
vtkSmartPointer<vtkPolyData> TruncatedEllipsoid(
  double rs, double rl, double zBase, int around, int rings, bool exactBase = true);
// Axis-aligned box, each face an n x n grid of squares, each square cut into two triangles along
// one diagonal (alternating: the direction alternates between neighbouring squares and faces), then
// rotated about z by the angle of cosine c and sine s (3-4-5 values keep the coordinates exact, so
// the faces stay exactly planar).
vtkSmartPointer<vtkPolyData> Box(
  const Point& low, const Point& high, int n, bool alternating, double c = 1.0, double s = 0.0);
// Schoenhardt's twisted triangular prism: a non-convex octahedron no set of its own vertices
// tetrahedralises. Bottom triangle at z = -height/2, top one twisted by `twist` degrees.
vtkSmartPointer<vtkPolyData> SchoenhardtPrism(double radius, double height, double twist);
// Regular octahedron.
vtkSmartPointer<vtkPolyData> Octahedron(double radius, const Point& centre);
///@}

///@{
/** Transformations of a surface (new objects; the input is not changed). */
vtkSmartPointer<vtkPolyData> Transformed(vtkPolyData* surface, double scale, const Point& offset);
// Smooth radial displacement amplitude * field(direction from the origin).
vtkSmartPointer<vtkPolyData> Bumped(vtkPolyData* surface, double amplitude);
// Every second triangle reversed.
vtkSmartPointer<vtkPolyData> FlipEveryOther(vtkPolyData* surface);
// Every triangle with its own three points, as read from an STL file.
vtkSmartPointer<vtkPolyData> Soup(vtkPolyData* surface);
// The part below the plane z = baseZ (vtkClipPolyData, the usual cut at an LV's base),
// triangulated and with coincident points merged.
vtkSmartPointer<vtkPolyData> ClippedBelow(vtkPolyData* surface, double baseZ);
///@}

/** Number of edges (by point id) whose dihedral angle is reflex, seen from the side the
 * triangles' normals point to; for a consistently oriented closed surface with outward normals,
 * non-zero means non-convex. */
int CountReflexEdges(vtkPolyData* surface);

/** The valid cases, by name. `quick` leaves out the larger ones. */
std::vector<std::string> CaseNames(bool quick = false);
SurfacePair MakeCase(const std::string& name);
}

#endif

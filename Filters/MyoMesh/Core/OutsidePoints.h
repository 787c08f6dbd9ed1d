// Points outside the shell, near its middle, that the Delaunay start adds to its input and drops
// with the box corners: where a surface's points are cospherical (an icosphere's blood pool),
// CGAL's tetrahedralization of its inside is one big tie, broken point by point at exact cost.
#pragma once

#include "Types.h"

namespace myomesh
{
// Up to seven points on the principal axis of `points`, each certified outside the closed
// surface `faces` (the shell, oriented out of it): the segment from it along +x to beyond the
// points' box crosses the faces an even number of times, every crossing through a face's
// inside, decided by exact orientations. Candidates nearer a shell point than a quarter of the
// points' spread along the axis, or whose segment meets an edge or vertex, are left out.
std::vector<Vec3> OutsidePoints(const std::vector<Vec3>& points, const std::vector<Tri>& faces);
}

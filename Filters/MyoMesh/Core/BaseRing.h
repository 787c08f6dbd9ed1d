// The base ring: the band of triangles that closes the gap between the endocardial and epicardial
// base loops of an open pair of surfaces.
#pragma once

#include "Types.h"

#include <string>

namespace myomesh
{
// Zips the two loops together, starting at their closest pair of vertices and each step taking the
// shorter new diagonal. Both loops are point ids into `points` in the direction their edges run in
// their own outward-oriented surface (so both turn the same way around the ventricle's axis).
// The ring runs endocardial loop edges forwards and epicardial ones backwards, which agrees with the
// reversed endocardium and the epicardium: the whole boundary then faces out of the myocardium.
// Fails (with `error`) only when the zipper cannot avoid reusing a diagonal.
bool TriangulateBaseRing(const std::vector<Vec3>& points, const std::vector<Id>& endocardialLoop,
  const std::vector<Id>& epicardialLoop, std::vector<Tri>& ring, std::string& error);
}

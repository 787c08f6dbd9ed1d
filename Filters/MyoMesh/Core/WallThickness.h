// How thick the wall is, counted in surface edges: what decides whether the paper's advancing
// front can mesh it (MeshShell).
#pragma once

#include "ShellPreparation.h"

namespace myomesh
{
// The median, over the epicardial points, of the distance to the nearest endocardial point,
// divided by the median edge length of the endocardium or of the epicardium, whichever is
// shorter (base-ring faces are not counted). 0 when either surface has no face.
double WallThicknessInEdges(const Shell& shell);
}

// The worst-first order of the flips: tets by quality.
#pragma once

#include "Types.h"

#include <utility>
#include <vector>

namespace myomesh
{
// Sorts (quality, id) pairs whose ids increase into std::sort's order: by quality, ties by id
// (-0 equal to 0). A stable radix sort of the qualities' bits keeps the ids' order among ties.
// `scratch` is a second list of the same size, kept by the caller between calls. On the shared
// land-xl std::sort of the pairs was a twentieth of the flips (most tets are below the flips'
// threshold, and every pass sorts them again). Not for NaN.
void SortByQuality(
  std::vector<std::pair<double, Id>>& order, std::vector<std::pair<double, Id>>& scratch);
}

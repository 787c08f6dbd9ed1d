// SortByQuality against std::sort of the same (quality, id) pairs: the same order, ids included,
// on lists with ties, zeros of both signs, subnormals, negatives and one exponent throughout.
#include "CoreTestUtilities.h"
#include "QualityOrder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>

using namespace myomesh;

int main()
{
  std::uint64_t state = 20261221;
  auto unit = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) * 0x1p-53;
  };
  // Each kind draws qualities differently; ids increase by 1-3 (the flips' lists skip tets).
  const auto draw = [&](int kind) -> double {
    const double u = unit();
    switch (kind)
    {
      case 0:
        return 0.3 * u; // the flips' range
      case 1:
        return std::floor(u * 16) / 64; // many exact ties
      case 2:
        return u < 0.3 ? 0.0 : (u < 0.6 ? -0.0 : u); // zeros of both signs
      case 3:
        return u * std::numeric_limits<double>::denorm_min() * 1e6; // subnormals, and 0
      case 4:
        return u - 0.5; // negatives
      default:
        return 1.0 + std::floor(u * 4096) * 0x1p-40; // one exponent, low bits only
    }
  };
  std::vector<std::pair<double, Id>> order, expected, scratch;
  int lists = 0, wrong = 0;
  for (int kind = 0; kind < 6; ++kind)
  {
    for (std::size_t size : { 0, 1, 2, 7, 1000, 100000 })
    {
      order.clear();
      Id id = 0;
      for (std::size_t k = 0; k < size; ++k)
      {
        id += 1 + static_cast<Id>(unit() * 3);
        order.emplace_back(draw(kind), id);
      }
      expected = order;
      std::sort(expected.begin(), expected.end());
      SortByQuality(order, scratch);
      ++lists;
      // Bits compared for the ids and by value for the qualities (-0 and 0 are equal keys: which
      // of the two comes first among ties is decided by the id, as in std::sort).
      bool same = order.size() == expected.size();
      for (std::size_t k = 0; same && k < order.size(); ++k)
      {
        same = order[k].second == expected[k].second && order[k].first == expected[k].first;
      }
      wrong += same ? 0 : 1;
      MYOMESH_CHECK(same);
    }
  }
  std::cout << lists << " lists sorted, " << wrong << " not in std::sort's order\n";
  return MYOMESH_TEST_RESULT();
}

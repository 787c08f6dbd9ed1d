#include "QualityOrder.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace myomesh
{
void SortByQuality(std::vector<std::pair<double, Id>>& order, std::vector<std::pair<double, Id>>& scratch)
{
  constexpr int Bits = 11, Digits = (64 + Bits - 1) / Bits;
  constexpr std::size_t Buckets = std::size_t(1) << Bits;
  // Doubles' bits, made to order as unsigned integers do (-0 is 0 here, as in a comparison).
  const auto key = [](double q) {
    q = q == 0.0 ? 0.0 : q;
    std::uint64_t b;
    std::memcpy(&b, &q, sizeof b);
    return (b >> 63) ? ~b : (b | (std::uint64_t(1) << 63));
  };
  std::vector<std::size_t> counts(Digits * Buckets, 0);
  for (const auto& entry : order)
  {
    const std::uint64_t k = key(entry.first);
    for (int d = 0; d < Digits; ++d)
    {
      ++counts[d * Buckets + ((k >> (d * Bits)) & (Buckets - 1))];
    }
  }
  scratch.resize(order.size());
  for (int d = 0; d < Digits; ++d)
  {
    std::size_t* count = &counts[d * Buckets];
    if (std::count(count, count + Buckets, order.size()) == 1)
    {
      continue; // every key has this digit
    }
    std::size_t start = 0;
    for (std::size_t b = 0; b < Buckets; ++b)
    {
      const std::size_t n = count[b];
      count[b] = start;
      start += n;
    }
    for (const auto& entry : order)
    {
      scratch[count[(key(entry.first) >> (d * Bits)) & (Buckets - 1)]++] = entry;
    }
    order.swap(scratch);
  }
}
}

// Set membership by generation stamps: a new set in O(1), members marked and asked in O(1).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace myomesh
{
class Stamps
{
public:
  // Starts an empty set over indices [0, size); the old marks are forgotten at once, and the
  // array is cleared only when the counter wraps.
  void Start(std::size_t size)
  {
    if (this->Mark.size() < size)
    {
      this->Mark.resize(size, 0);
    }
    if (++this->Current == 0)
    {
      std::fill(this->Mark.begin(), this->Mark.end(), 0);
      this->Current = 1;
    }
  }
  // Makes room for indices up to `size` within the current set; they are not in it.
  void Grow(std::size_t size)
  {
    if (this->Mark.size() < size)
    {
      this->Mark.resize(size, 0);
    }
  }
  void Add(std::size_t i) { this->Mark[i] = this->Current; }
  bool Has(std::size_t i) const { return this->Mark[i] == this->Current; }

private:
  std::vector<std::uint32_t> Mark;
  std::uint32_t Current = 0;
};
}

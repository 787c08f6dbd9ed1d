#include "GaussianBlur.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace myomesh
{
namespace
{
// The weights of the offsets lo..hi (both kept), normalised to sum to one.
void Kernel(int lo, int hi, double sigma, std::vector<double>& weights)
{
  weights.assign(static_cast<std::size_t>(hi - lo + 1), 0.0);
  if (sigma == 0.0)
  {
    weights[0] = 1.0;
    return;
  }
  double sum = 0.0;
  for (int x = lo; x <= hi; ++x)
  {
    sum += weights[static_cast<std::size_t>(x - lo)] =
      std::exp(-static_cast<double>(x * x) / (sigma * sigma * 2.0));
  }
  for (double& w : weights)
  {
    w /= sum;
  }
}

// One axis: every line of voxels along it convolved with the (clipped) kernel.
void BlurAxis(const std::vector<double>& in, std::vector<double>& out,
  const std::array<int, 3>& dims, int axis, double sigma, int radius)
{
  const std::array<std::ptrdiff_t, 3> stride{ 1, dims[0],
    static_cast<std::ptrdiff_t>(dims[0]) * dims[1] };
  const int a = axis, b = axis == 0 ? 1 : 0, c = axis == 2 ? 1 : 2;
  std::vector<double> weights;
  for (int i = 0; i < dims[a]; ++i)
  {
    const int lo = std::max(-radius, -i), hi = std::min(radius, dims[a] - 1 - i);
    Kernel(lo, hi, sigma, weights);
    for (int k = 0; k < dims[c]; ++k)
    {
      for (int j = 0; j < dims[b]; ++j)
      {
        const std::ptrdiff_t at = i * stride[a] + j * stride[b] + k * stride[c];
        double sum = 0.0;
        for (int x = lo; x <= hi; ++x)
        {
          sum += weights[static_cast<std::size_t>(x - lo)] * in[static_cast<std::size_t>(at + x * stride[a])];
        }
        out[static_cast<std::size_t>(at)] = sum;
      }
    }
  }
}
}

void GaussianBlur(std::vector<double>& values, const std::array<int, 3>& dims, double sigma,
  double radiusFactor)
{
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 ||
    values.size() != static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) *
        static_cast<std::size_t>(dims[2]))
  {
    throw std::invalid_argument("GaussianBlur: the image's values do not match its dimensions");
  }
  if (!(sigma >= 0.0) || !(radiusFactor >= 0.0) || !(sigma * radiusFactor < 1e9))
  {
    throw std::invalid_argument("GaussianBlur: the width must be finite and not negative");
  }
  const int radius = static_cast<int>(sigma * radiusFactor);
  std::vector<double> other(values.size());
  for (int axis = 2; axis >= 0; --axis)
  {
    BlurAxis(values, other, dims, axis, sigma, radius);
    values.swap(other);
  }
}
}

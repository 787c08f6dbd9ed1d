// GaussianBlur against what a separable, truncated, renormalised Gaussian must give: a constant
// image unchanged (every clipped kernel sums to one), a point's response the product of three 1-D
// kernels, the total kept where no kernel is clipped, and near a face the kernel's outside
// samples dropped and the rest renormalised. Bit-equality with vtkImageGaussianSmooth was
// checked when the blur replaced it (the phantom's image at five widths, 0 voxels differing);
// the phantom's CLI tests pin the images it gives.
#include "CoreTestUtilities.h"
#include "GaussianBlur.h"

#include <cmath>
#include <iostream>

using namespace myomesh;

namespace
{
// The normalised 1-D weight of offset x among the offsets lo..hi.
double Weight(int x, int lo, int hi, double sigma)
{
  double sum = 0.0;
  for (int k = lo; k <= hi; ++k)
  {
    sum += std::exp(-static_cast<double>(k * k) / (sigma * sigma * 2.0));
  }
  return std::exp(-static_cast<double>(x * x) / (sigma * sigma * 2.0)) / sum;
}

std::size_t At(const std::array<int, 3>& dims, int x, int y, int z)
{
  return static_cast<std::size_t>(x + dims[0] * (y + dims[1] * z));
}
}

int main()
{
  const double sigma = 1.3, factor = 3.0;
  const int radius = static_cast<int>(sigma * factor); // 3
  {
    const std::array<int, 3> dims{ 7, 5, 4 }; // smaller than the kernel on two axes
    std::vector<double> image(dims[0] * dims[1] * dims[2], 42.5);
    GaussianBlur(image, dims, sigma, factor);
    double worst = 0.0;
    for (double v : image)
    {
      worst = std::max(worst, std::abs(v - 42.5));
    }
    std::cout << "constant image: largest change " << worst << "\n";
    MYOMESH_CHECK(worst <= 42.5 * 1e-14);
  }
  {
    const std::array<int, 3> dims{ 15, 16, 17 };
    std::vector<double> image(dims[0] * dims[1] * dims[2], 0.0);
    const int cx = 7, cy = 8, cz = 8; // at least radius from every face
    image[At(dims, cx, cy, cz)] = 1.0;
    GaussianBlur(image, dims, sigma, factor);
    double total = 0.0, worst = 0.0;
    for (int z = 0; z < dims[2]; ++z)
    {
      for (int y = 0; y < dims[1]; ++y)
      {
        for (int x = 0; x < dims[0]; ++x)
        {
          const int dx = x - cx, dy = y - cy, dz = z - cz;
          const double expected = std::abs(dx) > radius || std::abs(dy) > radius || std::abs(dz) > radius
            ? 0.0
            : Weight(dx, -radius, radius, sigma) * Weight(dy, -radius, radius, sigma) *
              Weight(dz, -radius, radius, sigma);
          const double v = image[At(dims, x, y, z)];
          total += v;
          worst = std::max(worst, std::abs(v - expected));
        }
      }
    }
    std::cout << "point response: largest error " << worst << ", total " << total << "\n";
    MYOMESH_CHECK(worst <= 1e-15);
    MYOMESH_CHECK(std::abs(total - 1.0) <= 1e-14);
  }
  {
    // A point on the x = 0 face of a 1-voxel-thick slab: along x only offsets 0..radius exist
    // for the voxels next to it, so voxel x gets the weight of offset -x among -x..min(radius,
    // n-1-x), and along y and z (one voxel) the weight is 1.
    const std::array<int, 3> dims{ 9, 1, 1 };
    std::vector<double> image(9, 0.0);
    image[0] = 1.0;
    GaussianBlur(image, dims, sigma, factor);
    double worst = 0.0;
    for (int x = 0; x < 9; ++x)
    {
      const double expected = x > radius ? 0.0 : Weight(-x, -std::min(radius, x), std::min(radius, 8 - x), sigma);
      worst = std::max(worst, std::abs(image[x] - expected));
    }
    std::cout << "point on a face: largest error " << worst << "\n";
    MYOMESH_CHECK(worst <= 1e-15);
  }
  {
    // No width: the image as it was.
    const std::array<int, 3> dims{ 3, 2, 2 };
    std::vector<double> image{ 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12 };
    const std::vector<double> before = image;
    GaussianBlur(image, dims, 0.0, 4.0);
    MYOMESH_CHECK(image == before);
  }
  return myomesh_test::Failures() == 0 ? 0 : 1;
}

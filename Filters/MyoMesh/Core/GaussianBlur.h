// A separable Gaussian blur of a 3-D image of doubles (the phantom's point spread function).
// Plain C++, no VTK: linking VTK::ImagingGeneral for vtkImageGaussianSmooth alone kept 2.7 MB
// of it and its dependencies resident in every run of the mesher.
#pragma once

#include <array>
#include <vector>

namespace myomesh
{
// Blurs `values` (x fastest, then y, then z; `dims` voxels per axis) in place with a Gaussian of
// `sigma` voxels on every axis, truncated at int(sigma * radiusFactor) voxels. Near the image's
// faces the kernel keeps only its samples inside and is normalised again over them. The result
// equals vtkImageGaussianSmooth's with the same standard deviations and radius factors, bit for
// bit: the same axis order (z, y, x), kernel, normalisation and order of summation (compiled
// without contracting a product and a sum into one rounding: see the core's CMakeLists.txt).
// Throws std::invalid_argument when `values` does not hold dims[0] dims[1] dims[2] voxels or
// the width is negative or not finite.
void GaussianBlur(std::vector<double>& values, const std::array<int, 3>& dims, double sigma,
  double radiusFactor);
}

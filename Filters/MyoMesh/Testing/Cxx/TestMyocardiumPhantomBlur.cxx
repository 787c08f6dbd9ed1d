// The phantom's blur (the core's GaussianBlur) against vtkImageGaussianSmooth, which it replaced
// so that the filter need not link VTK::ImagingGeneral: the same bytes on images of random
// counts, with kernels clipped at one or both faces of every axis, no width, and a kernel wider
// than the image. Only this test links VTK::ImagingGeneral.
#include "GaussianBlur.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkImageGaussianSmooth.h"
#include "vtkNew.h"
#include "vtkPointData.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <random>
#include <vector>

namespace
{
bool SameAsVTK(const std::array<int, 3>& dims, double sigma, double factor, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> counts(0.0, 100.0);
  const std::size_t n = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<double> values(n);
  for (double& v : values)
  {
    v = counts(rng);
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims[0], dims[1], dims[2]);
  vtkNew<vtkDoubleArray> scalars;
  scalars->SetNumberOfValues(static_cast<vtkIdType>(n));
  std::memcpy(scalars->GetPointer(0), values.data(), n * sizeof(double));
  image->GetPointData()->SetScalars(scalars);
  vtkNew<vtkImageGaussianSmooth> smooth;
  smooth->SetInputData(image);
  smooth->SetDimensionality(3);
  smooth->SetStandardDeviations(sigma, sigma, sigma);
  smooth->SetRadiusFactors(factor, factor, factor);
  smooth->Update();
  vtkDataArray* expected = smooth->GetOutput()->GetPointData()->GetScalars();

  myomesh::GaussianBlur(values, dims, sigma, factor);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double e = expected->GetComponent(static_cast<vtkIdType>(i), 0);
    differing += std::memcmp(&e, &values[i], sizeof(double)) != 0 ? 1 : 0;
  }
  std::cout << dims[0] << "x" << dims[1] << "x" << dims[2] << ", sigma " << sigma << ", factor "
            << factor << ": " << differing << " of " << n << " voxels differ\n";
  return expected->GetNumberOfTuples() == static_cast<vtkIdType>(n) && differing == 0;
}
}

int TestMyocardiumPhantomBlur(int, char*[])
{
  bool ok = true;
  ok = SameAsVTK({ 17, 13, 11 }, 1.3, 3.0, 1) && ok;  // radius 3: clipped near every face
  ok = SameAsVTK({ 9, 8, 7 }, 4.97, 4.0, 2) && ok;    // radius 19: clipped at both faces
  ok = SameAsVTK({ 1, 1, 40 }, 0.8, 4.0, 3) && ok;    // lines of one voxel
  ok = SameAsVTK({ 12, 10, 9 }, 0.0, 4.0, 4) && ok;   // no width
  ok = SameAsVTK({ 32, 32, 32 }, 0.7962391877700179, 4.0, 5) && ok; // the phantom's default
  return ok ? 0 : 1;
}

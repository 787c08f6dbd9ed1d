// Perfusion in vtkMyocardiumMesher: sampling (exact for linear fields, with and without a
// direction matrix, any scalar type, outside policy), bad perfusion input, adaptive subdivision
// (validity of the refined mesh, Origin), and the quantification on the phantom's synthetic
// SPECT against its true defect extent, with the table of extent against variance threshold.
#include "MeshValidation.h"
#include "MyoMeshTestValidation.h"
#include "ShellPreparation.h"
#include "vtkLeftVentricleSource.h"
#include "vtkMyocardiumMesher.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <string>

namespace
{
using myomesh_test::FieldNumber;
int failures = 0;
#define CHECK(condition, what)                                                                     \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << "FAILED: " << what << " (" #condition ")" << std::endl;                         \
      ++failures;                                                                                  \
    }                                                                                              \
  } while (false)

struct Phantom
{
  vtkNew<vtkLeftVentricleSource> source;
  Phantom(int endoAround = 16)
  {
    this->source->SetEndocardialCircumferentialResolution(endoAround);
    this->source->SetEndocardialLongitudinalResolution(endoAround * 10 / 24);
    this->source->SetEpicardialCircumferentialResolution(endoAround * 32 / 24);
    this->source->SetEpicardialLongitudinalResolution(endoAround * 12 / 24);
  }
};

// An image whose voxel values are f(world position of the voxel), stored as `type`.
vtkSmartPointer<vtkImageData> LinearImage(const std::function<double(const double*)>& f,
  const double origin[3], double spacing, const int dims[3], const double* direction,
  int type = VTK_DOUBLE)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  image->SetSpacing(spacing, spacing, spacing);
  if (direction)
  {
    image->SetDirectionMatrix(direction);
  }
  vtkSmartPointer<vtkDataArray> array;
  if (type == VTK_SHORT)
    array = vtkSmartPointer<vtkShortArray>::New();
  else if (type == VTK_FLOAT)
    array = vtkSmartPointer<vtkFloatArray>::New();
  else
    array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName("Counts");
  array->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    double x[3];
    image->GetPoint(i, x); // world position (VTK 9.2 applies the direction matrix)
    array->SetTuple1(i, f(x));
  }
  image->GetPointData()->SetScalars(array);
  return image;
}

struct Run
{
  vtkNew<vtkMyocardiumMesher> mesher;
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkTest::ErrorObserver> warnings;
  vtkUnstructuredGrid* output = nullptr;
  Run(vtkLeftVentricleSource* source, vtkImageData* image)
  {
    this->mesher->SetEndocardiumConnection(source->GetOutputPort(0));
    this->mesher->SetEpicardiumConnection(source->GetOutputPort(1));
    if (image)
      this->mesher->SetPerfusionData(image);
    this->mesher->AddObserver(vtkCommand::ErrorEvent, this->errors);
    this->mesher->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->errors);
    this->mesher->AddObserver(vtkCommand::WarningEvent, this->warnings);
  }
  vtkUnstructuredGrid* Update()
  {
    this->mesher->Update();
    this->output = this->mesher->GetOutput();
    return this->output;
  }
};

// The largest relative error of Perfusion against f at the mesh points.
double WorstSamplingError(vtkUnstructuredGrid* mesh, const std::function<double(const double*)>& f)
{
  vtkDataArray* p = mesh->GetPointData()->GetArray("Perfusion");
  if (!p)
    return std::numeric_limits<double>::infinity();
  double worst = 0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    const double expected = f(x);
    worst = std::max(worst, std::abs(p->GetTuple1(i) - expected) / std::max(1.0, std::abs(expected)));
  }
  return worst;
}

// The refined mesh against the input walls with the core's refined-mesh checker (the shell, i.e.
// the oriented input triangles plus the base ring, from the core's shell preparation).
myomesh::RefinedValidationReport ValidateRefined(vtkLeftVentricleSource* source, vtkUnstructuredGrid* mesh)
{
  auto surface = [](vtkPolyData* pd) {
    myomesh::TriangleSurface s;
    for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
    {
      myomesh::Vec3 p;
      pd->GetPoint(i, p.data());
      s.points.push_back(p);
    }
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
    {
      pd->GetCellPoints(c, ids);
      s.triangles.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2) });
    }
    return s;
  };
  myomesh::Shell shell;
  std::string error;
  myomesh::PrepareShell(surface(source->GetEndocardium()), surface(source->GetEpicardium()), shell, error);
  std::vector<myomesh::Vec3> points(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    mesh->GetPoint(i, points[i].data());
  std::vector<myomesh::Tet> tets;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    tets.push_back({ ids->GetId(0), ids->GetId(1), ids->GetId(2), ids->GetId(3) });
  }
  return myomesh::ValidateRefinedMesh(points, tets, shell.points, shell.faces);
}

void TestSampling()
{
  Phantom phantom;
  const auto f = [](const double* x) { return 50.0 + 1.5 * x[0] - 0.75 * x[1] + 2.25 * x[2]; };
  const double origin[3] = { -13.0, -12.5, -23.0 };
  const int dims[3] = { 14, 14, 16 };
  // Axis-aligned, double, no refinement and then with refinement (new points sampled too).
  for (int level : { 0, 3 })
  {
    auto image = LinearImage(f, origin, 2.0, dims, nullptr);
    Run run(phantom.source, image);
    run.mesher->SetMaximumSubdivisionLevel(level);
    run.mesher->SetPerfusionVarianceThreshold(1.0);
    vtkUnstructuredGrid* mesh = run.Update();
    const double worst = WorstSamplingError(mesh, f);
    std::cout << "linear field, axis-aligned, level " << level << ": " << mesh->GetNumberOfPoints()
              << " points, worst relative error " << worst << "\n";
    CHECK(!run.errors->GetError() && mesh->GetNumberOfCells() > 0, "linear field run");
    CHECK(worst < 1e-12, "linear field sampled exactly (axis-aligned)");
    CHECK(FieldNumber(mesh, "PointsOutsidePerfusion") == 0, "all points inside");
    if (level > 0)
    {
      CHECK(FieldNumber(mesh, "NumberOfRefinedTetrahedra") > 0, "refinement happened");
    }
  }
  // An extent that does not start at 0 (a cropped image): the same box, the voxel index offset.
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    const int shift[3] = { 5, -3, 7 };
    image->SetExtent(shift[0], shift[0] + dims[0] - 1, shift[1], shift[1] + dims[1] - 1, shift[2],
      shift[2] + dims[2] - 1);
    image->SetOrigin(origin[0] - 2.0 * shift[0], origin[1] - 2.0 * shift[1], origin[2] - 2.0 * shift[2]);
    image->SetSpacing(2.0, 2.0, 2.0);
    vtkNew<vtkDoubleArray> values;
    values->SetName("Counts");
    values->SetNumberOfTuples(image->GetNumberOfPoints());
    for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
    {
      double x[3];
      image->GetPoint(i, x);
      values->SetTuple1(i, f(x));
    }
    image->GetPointData()->SetScalars(values);
    Run run(phantom.source, image);
    run.mesher->SetMaximumSubdivisionLevel(0);
    vtkUnstructuredGrid* mesh = run.Update();
    const double worst = WorstSamplingError(mesh, f);
    std::cout << "linear field, extent from (5, -3, 7): worst relative error " << worst << "\n";
    CHECK(!run.errors->GetError() && worst < 1e-12, "linear field sampled exactly (shifted extent)");
    CHECK(FieldNumber(mesh, "PointsOutsidePerfusion") == 0, "all points inside (shifted extent)");
  }
  // Oblique image: rotated about z by 30 degrees and about x by 20 degrees, larger so the
  // rotated box still holds the ventricle. Ignoring the direction would sample another place.
  {
    const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), cx = std::cos(M_PI / 9),
                 sx = std::sin(M_PI / 9);
    // R = Rz * Rx
    const double direction[9] = { c, -s * cx, s * sx, s, c * cx, -c * sx, 0, sx, cx };
    // Centred on the ventricle (0, 0, -7.5): origin = centre - R (29, 29, 29).
    double obliqueOrigin[3] = { 0.0, 0.0, -7.5 };
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        obliqueOrigin[i] -= direction[3 * i + j] * 29.0;
    const int big[3] = { 30, 30, 30 };
    auto image = LinearImage(f, obliqueOrigin, 2.0, big, direction);
    Run run(phantom.source, image);
    run.mesher->SetMaximumSubdivisionLevel(0);
    vtkUnstructuredGrid* mesh = run.Update();
    const double worst = WorstSamplingError(mesh, f);
    vtkDataArray* valid = mesh->GetPointData()->GetArray("PerfusionValid");
    double validCount = 0;
    for (vtkIdType i = 0; valid && i < valid->GetNumberOfTuples(); ++i)
      validCount += valid->GetTuple1(i);
    std::cout << "linear field, oblique image: worst relative error " << worst << ", "
              << validCount << " of " << mesh->GetNumberOfPoints() << " points inside\n";
    CHECK(worst < 1e-12, "linear field sampled exactly (direction matrix)");
    CHECK(validCount == mesh->GetNumberOfPoints(), "oblique image holds the ventricle");
    // The same values without the direction matrix: sampled elsewhere, so they differ.
    image->SetDirectionMatrix(1, 0, 0, 0, 1, 0, 0, 0, 1);
    Run plain(phantom.source, image);
    plain.mesher->SetMaximumSubdivisionLevel(0);
    vtkUnstructuredGrid* wrong = plain.Update();
    CHECK(!plain.errors->GetError() && wrong->GetNumberOfCells() > 0 &&
        WorstSamplingError(wrong, f) > 1e-3,
      "dropping the direction matrix changes the samples");
  }
  // Any scalar type: integer counts 3i + 2j + k of the voxel index in a short array, named
  // (not the active scalars).
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(14, 14, 16);
    image->SetOrigin(origin);
    image->SetSpacing(2.0, 2.0, 2.0);
    vtkNew<vtkShortArray> counts;
    counts->SetName("Shorts");
    vtkNew<vtkDoubleArray> other;
    other->SetName("Other");
    for (int k = 0; k < 16; ++k)
      for (int j = 0; j < 14; ++j)
        for (int i = 0; i < 14; ++i)
        {
          counts->InsertNextValue(static_cast<short>(3 * i + 2 * j + k + 10));
          other->InsertNextValue(0.0);
        }
    image->GetPointData()->SetScalars(other);
    image->GetPointData()->AddArray(counts);
    Run run(phantom.source, image);
    run.mesher->SetPerfusionArrayName("Shorts");
    run.mesher->SetMaximumSubdivisionLevel(0);
    vtkUnstructuredGrid* mesh = run.Update();
    const auto g = [&](const double* x) {
      return 3 * (x[0] - origin[0]) / 2 + 2 * (x[1] - origin[1]) / 2 + (x[2] - origin[2]) / 2 + 10;
    };
    const double worst = WorstSamplingError(mesh, g);
    std::cout << "short array by name: worst relative error " << worst << "\n";
    CHECK(worst < 1e-12, "short array sampled exactly");
  }
  // Outside policy: an image that covers only z >= -8. Points below take the nearest value
  // (the linear field at the clamped point), PerfusionValid = 0, and a warning counts them.
  {
    const double partialOrigin[3] = { -13.0, -12.5, -8.0 };
    const int partial[3] = { 14, 14, 8 };
    auto image = LinearImage(f, partialOrigin, 2.0, partial, nullptr);
    Run run(phantom.source, image);
    run.mesher->SetMaximumSubdivisionLevel(0);
    vtkUnstructuredGrid* mesh = run.Update();
    vtkDataArray* valid = mesh->GetPointData()->GetArray("PerfusionValid");
    vtkDataArray* p = mesh->GetPointData()->GetArray("Perfusion");
    vtkIdType outside = 0;
    double worst = 0;
    for (vtkIdType i = 0; valid && p && i < mesh->GetNumberOfPoints(); ++i)
    {
      double x[3];
      mesh->GetPoint(i, x);
      const bool in = x[2] >= -8.0 - 1e-12 && x[2] <= 6.0 + 1e-12;
      outside += valid->GetTuple1(i) == 0;
      CHECK((valid->GetTuple1(i) != 0) == in, "PerfusionValid matches the image box");
      double clamped[3] = { x[0], x[1], std::max(-8.0, std::min(6.0, x[2])) };
      worst = std::max(worst, std::abs(p->GetTuple1(i) - f(clamped)));
    }
    const std::string warning = run.warnings->GetWarningMessage();
    const std::size_t start = warning.find(std::to_string(outside) + " of ");
    std::cout << "partial image: " << outside << " points outside, warning: "
              << (start == std::string::npos ? warning : warning.substr(start, 110)) << "\n";
    CHECK(outside > 0 && FieldNumber(mesh, "PointsOutsidePerfusion") == outside, "outside count");
    CHECK(run.warnings->GetWarning() &&
        run.warnings->GetWarningMessage().find(std::to_string(outside)) != std::string::npos,
      "warning with the count");
    CHECK(worst < 1e-9, "outside points take the nearest value");
  }
}

void TestBadInput()
{
  Phantom phantom;
  const auto f = [](const double* x) { return 50.0 + x[0]; };
  const int dims[3] = { 14, 14, 16 };
  const double origin[3] = { -13.0, -12.5, -23.0 };
  struct Case
  {
    const char* name;
    std::function<vtkSmartPointer<vtkImageData>()> make;
    const char* arrayName;
    const char* expected;
  };
  const Case cases[] = {
    { "not overlapping",
      [&]() {
        const double far[3] = { 500.0, 500.0, 500.0 };
        return LinearImage(f, far, 2.0, dims, nullptr);
      },
      nullptr, "contains no point of the myocardium" },
    { "empty image", []() { return vtkSmartPointer<vtkImageData>::New(); }, nullptr, "empty" },
    { "missing array", [&]() { return LinearImage(f, origin, 2.0, dims, nullptr); }, "NoSuchArray",
      "no point array named" },
    { "vector array",
      [&]() {
        auto image = LinearImage(f, origin, 2.0, dims, nullptr);
        vtkNew<vtkDoubleArray> v;
        v->SetName("Vectors");
        v->SetNumberOfComponents(3);
        v->SetNumberOfTuples(image->GetNumberOfPoints());
        v->Fill(1.0);
        image->GetPointData()->AddArray(v);
        return image;
      },
      "Vectors", "3 components" },
    { "no scalars",
      [&]() {
        auto image = LinearImage(f, origin, 2.0, dims, nullptr);
        image->GetPointData()->SetScalars(nullptr);
        image->GetPointData()->RemoveArray("Counts");
        return image;
      },
      nullptr, "no active point scalars" },
    { "NaN voxels",
      [&]() {
        auto image = LinearImage(f, origin, 2.0, dims, nullptr);
        image->GetPointData()->GetScalars()->SetTuple1(100, std::nan(""));
        image->GetPointData()->GetScalars()->SetTuple1(200, std::numeric_limits<double>::infinity());
        return image;
      },
      nullptr, "2 NaN or infinite voxels" },
    { "all zero",
      [&]() { return LinearImage([](const double*) { return 0.0; }, origin, 2.0, dims, nullptr); },
      nullptr, "reference" },
  };
  for (const Case& c : cases)
  {
    auto image = c.make();
    Run run(phantom.source, image);
    if (c.arrayName)
      run.mesher->SetPerfusionArrayName(c.arrayName);
    vtkUnstructuredGrid* mesh = run.Update();
    const std::string message = run.errors->GetErrorMessage();
    // Only the filter's text (the driver fails a test whose output shows VTK's error header).
    const std::size_t start = message.find("Invalid perfusion input");
    std::cout << "bad perfusion (" << c.name << "): "
              << (start == std::string::npos ? std::string("(no message)")
                                             : message.substr(start, message.find('\n', start) - start))
              << "\n";
    CHECK(run.errors->GetError(), std::string("error reported: ") + c.name);
    CHECK(message.find(c.expected) != std::string::npos, std::string("error text: ") + c.name);
    CHECK(mesh->GetNumberOfCells() == 0 && mesh->GetNumberOfPoints() == 0,
      std::string("empty output: ") + c.name);
  }
}

// The phantom's synthetic SPECT: quantification against the truth, the refined mesh's validity,
// and the table of defect extent against the variance threshold.
void TestPhantom()
{
  vtkNew<vtkLeftVentricleSource> source;
  source->SetPerfusionFWHM(0.0); // ideal image, no noise
  source->Update();
  vtkImageData* spect = source->GetPerfusion();
  CHECK(spect && spect->GetNumberOfPoints() == 64 * 64 * 64, "64^3 phantom image");
  const double truth = spect->GetFieldData()->GetArray("TrueDefectExtent")->GetTuple1(0);
  const double trueVolume = spect->GetFieldData()->GetArray("TrueMyocardialVolumeML")->GetTuple1(0);
  // Closed form of the truncated shells: pi rs^2 ((zb + rl) - (zb^3 + rl^3) / (3 rl^2)).
  auto shell = [](double rs, double rl) {
    return M_PI * rs * rs * ((5 + rl) - (125 + rl * rl * rl) / (3 * rl * rl));
  };
  CHECK(std::abs(trueVolume * 1000 - (shell(10, 20) - shell(7, 17))) < 1e-3 * trueVolume * 1000,
    "phantom's true myocardial volume");
  CHECK(truth > 5 && truth < 20, "phantom's true extent in a sensible range");

  std::printf("defect extent vs variance threshold (phantom without blur or noise, 64^3 image of "
              "2.56 mm, DefectThreshold 60 %%, MaximumSubdivisionLevel 8; true extent %.3f %%)\n",
    truth);
  std::printf("  %-10s %8s %10s %9s %9s %9s\n", "threshold", "tets", "extent %", "error pp",
    "severity", "seconds");
  double firstError = 0, lastError = 0;
  for (double threshold : { -2.0, 400.0, 100.0, 25.0, 5.0 })
  {
    Run run(source, source->GetPerfusion());
    run.mesher->SetMaximumSubdivisionLevel(threshold < -1 ? 0 : 8);
    run.mesher->SetPerfusionVarianceThreshold(threshold);
    const auto start = std::chrono::steady_clock::now();
    vtkUnstructuredGrid* mesh = run.Update();
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double extent = FieldNumber(mesh, "DefectExtent");
    const double error = extent - truth;
    if (threshold < -1)
      firstError = error;
    lastError = error;
    std::printf("  %-10s %8lld %10.3f %9.3f %9.2f %9.2f\n",
      threshold < -1 ? "none" : std::to_string(static_cast<int>(threshold)).c_str(),
      static_cast<long long>(mesh->GetNumberOfCells()), extent, error,
      FieldNumber(mesh, "DefectSeverity"), seconds);
    CHECK(!run.errors->GetError(), "phantom run");
    if (threshold == 100.0 || threshold == 5.0)
    {
      const myomesh::RefinedValidationReport r = ValidateRefined(source, mesh);
      std::cout << "    refined mesh (threshold " << threshold << "): valid " << r.valid << ", "
                << r.tets << " tets, boundary point distance " << r.maximumPointDistance
                << ", area error " << r.maximumRelativeAreaError << ", volume error "
                << r.relativeVolumeError << "\n" << r.message;
      CHECK(r.valid, "refined phantom mesh valid");
      // Origin marks the refined tetrahedra; the variance array is that of PerfusionPercent.
      vtkDataArray* origin = mesh->GetCellData()->GetArray("Origin");
      vtkIdType refined = 0;
      for (vtkIdType c = 0; origin && c < origin->GetNumberOfTuples(); ++c)
        refined += origin->GetTuple1(c) == 5;
      CHECK(refined == FieldNumber(mesh, "NumberOfRefinedTetrahedra") && refined > 0,
        "Origin 5 counts");
      CHECK(FieldNumber(mesh, "NumberOfTetrahedra") == mesh->GetNumberOfCells(), "tet count field");
      CHECK(std::abs(FieldNumber(mesh, "MyocardialVolumeML") * 1000 - r.meshVolume) <
          1e-9 * r.meshVolume,
        "myocardial volume is the mesh volume");
    }
  }
  CHECK(std::abs(lastError) < 2.0, "ideal phantom: measured extent within 2 points of the truth");
  CHECK(std::abs(lastError) < std::abs(firstError), "refinement brings the extent closer");

  // The closed-ellipsoid phantom (no base ring) refines validly too.
  {
    vtkNew<vtkLeftVentricleSource> closed;
    closed->SetShapeToEllipsoid();
    closed->SetPerfusionFWHM(0.0);
    Run run(closed, nullptr);
    run.mesher->SetPerfusionConnection(closed->GetOutputPort(2));
    run.mesher->SetPerfusionVarianceThreshold(25.0);
    run.mesher->SetMaximumSubdivisionLevel(5);
    vtkUnstructuredGrid* mesh = run.Update();
    const myomesh::RefinedValidationReport r = ValidateRefined(closed, mesh);
    std::cout << "closed ellipsoids: " << r.tets << " tets, valid " << r.valid << ", extent "
              << FieldNumber(mesh, "DefectExtent") << " (true "
              << closed->GetPerfusion()->GetFieldData()->GetArray("TrueDefectExtent")->GetTuple1(0)
              << ")\n" << r.message;
    CHECK(r.valid && FieldNumber(mesh, "NumberOfRefinedTetrahedra") > 0,
      "refined closed phantom valid");
  }

  // With the clinical blur (FWHM 12 mm at human size), the bias, reported (partial volume).
  source->SetPerfusionFWHM(4.8);
  Run blurred(source, source->GetPerfusion());
  blurred.mesher->SetPerfusionVarianceThreshold(25.0);
  blurred.mesher->SetMaximumSubdivisionLevel(6);
  vtkUnstructuredGrid* mesh = blurred.Update();
  std::printf("clinical blur (FWHM 4.8 mm at scale 1 = 12 mm at 2.5): extent %.3f %% (true %.3f, "
              "bias %+.3f points), severity %.2f, reference %.2f counts\n",
    FieldNumber(mesh, "DefectExtent"), truth, FieldNumber(mesh, "DefectExtent") - truth,
    FieldNumber(mesh, "DefectSeverity"), FieldNumber(mesh, "PerfusionReference"));
  CHECK(FieldNumber(mesh, "DefectExtent") > truth, "blur widens the apparent defect");

  // RelocateInteriorPoints on the blurred image: the same tetrahedra and surface points, a lower
  // L2 error, a valid mesh, and every moved point's Perfusion the image sampled where it now is.
  Run fixed(source, source->GetPerfusion()), moved(source, source->GetPerfusion());
  for (Run* r : { &fixed, &moved })
  {
    r->mesher->SetSubdivisionCriterionToInterpolationError();
    r->mesher->SetInterpolationErrorThreshold(5.0);
    r->mesher->SetMaximumSubdivisionLevel(10);
    r->mesher->ComputePerfusionErrorOn();
  }
  moved.mesher->RelocateInteriorPointsOn();
  vtkUnstructuredGrid* before = fixed.Update();
  vtkUnstructuredGrid* after = moved.Update();
  std::printf("relocation (blurred image, interpolation error 5, longest edge): %lld tets, L2 error "
              "%.3f -> %.3f, %g points moved, smallest radius ratio %.3g -> %.3g\n",
    static_cast<long long>(after->GetNumberOfCells()), FieldNumber(before, "PerfusionL2Error"),
    FieldNumber(after, "PerfusionL2Error"), FieldNumber(after, "RelocatedPoints"),
    FieldNumber(before, "RadiusRatioMinimum"), FieldNumber(after, "RadiusRatioMinimum"));
  CHECK(!moved.errors->GetError(), "relocated run");
  CHECK(after->GetNumberOfCells() == before->GetNumberOfCells() &&
      after->GetNumberOfPoints() == before->GetNumberOfPoints(),
    "relocation adds no point and no tetrahedron");
  CHECK(FieldNumber(after, "RelocatedPoints") > 0 && FieldNumber(before, "RelocatedPoints") == 0,
    "RelocatedPoints");
  CHECK(FieldNumber(after, "PerfusionL2Error") < 0.9 * FieldNumber(before, "PerfusionL2Error"),
    "relocation lowers the L2 error (measured: by a third)");
  CHECK(FieldNumber(after, "RadiusRatioMinimum") >=
      std::min(0.3, FieldNumber(before, "RadiusRatioMinimum")),
    "relocation keeps the smallest radius ratio");
  const myomesh::RefinedValidationReport rv = ValidateRefined(source, after);
  std::cout << "  relocated mesh: valid " << rv.valid << "\n" << rv.message;
  CHECK(rv.valid, "relocated mesh valid");
  vtkDataArray* label = after->GetPointData()->GetArray("SurfaceLabel");
  vtkDataArray* counts = after->GetPointData()->GetArray("Perfusion");
  vtkImageData* image = source->GetPerfusion();
  vtkDataArray* voxels = image->GetPointData()->GetScalars();
  vtkDataArray* percent = after->GetPointData()->GetArray("PerfusionPercent");
  vtkDataArray* inside = after->GetPointData()->GetArray("PerfusionValid");
  const double reference = FieldNumber(after, "PerfusionReference");
  vtkIdType movedPoints = 0, wrongSamples = 0, movedSurfacePoints = 0, wrongPercent = 0;
  for (vtkIdType i = 0; label && counts && i < after->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    after->GetPoint(i, x);
    before->GetPoint(i, y);
    if (x[0] == y[0] && x[1] == y[1] && x[2] == y[2])
      continue;
    ++movedPoints;
    movedSurfacePoints += label->GetTuple1(i) != 0;
    // Trilinear, written out here (the phantom's image has no direction matrix).
    int ijk[3];
    double t[3];
    for (int d = 0; d < 3; ++d)
    {
      const double u = (x[d] - image->GetOrigin()[d]) / image->GetSpacing()[d];
      ijk[d] = static_cast<int>(std::floor(u));
      t[d] = u - ijk[d];
    }
    double expected = 0;
    for (int k = 0; k < 8; ++k)
    {
      int c[3] = { ijk[0] + (k & 1), ijk[1] + ((k >> 1) & 1), ijk[2] + ((k >> 2) & 1) };
      const double w = ((k & 1) ? t[0] : 1 - t[0]) * (((k >> 1) & 1) ? t[1] : 1 - t[1]) *
        (((k >> 2) & 1) ? t[2] : 1 - t[2]);
      expected += w * voxels->GetTuple1(image->ComputePointId(c));
    }
    wrongSamples += std::abs(counts->GetTuple1(i) - expected) > 1e-9 * std::abs(expected);
    // The field the mesh carries (what relocation optimised) is the same sample, normalised.
    wrongPercent += !percent || !inside || inside->GetTuple1(i) != 1 ||
      std::abs(percent->GetTuple1(i) - 100.0 * counts->GetTuple1(i) / reference) >
        1e-12 * std::abs(percent->GetTuple1(i));
  }
  CHECK(wrongPercent == 0, "moved points' PerfusionPercent and PerfusionValid");
  CHECK(movedPoints == FieldNumber(after, "RelocatedPoints"),
    "the points that moved are those counted");
  CHECK(movedSurfacePoints == 0, "no surface or base-ring point moves");
  CHECK(wrongSamples == 0, "moved points sampled where they are");
}
}

int TestMyocardiumMesherPerfusion(int, char*[])
{
  TestSampling();
  TestBadInput();
  TestPhantom();
  std::cout << (failures ? "FAILED" : "passed") << " (" << failures << " failures)\n";
  return failures ? EXIT_FAILURE : EXIT_SUCCESS;
}

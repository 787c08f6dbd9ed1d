// A thin adapter: VTK data in, myomesh core, VTK data out. All geometry lives in Core/.
#include "vtkMyocardiumMesher.h"

#include "Mesher.h"
#include "PerfusionQuantification.h"
#include "Quality.h"
#include "Refinement.h"
#include "Relocation.h"
#include "ShellPreparation.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleStrip.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVersion.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMyocardiumMesher);

namespace
{
// Polygons and strips become triangles here so the core sees triangles only.
myomesh::TriangleSurface ToTriangles(vtkPolyData* input)
{
  // What vtkTriangleFilter (verts and lines off) gives, in its order: polygons first, each
  // triangle as it is and any other polygon by vtkPolygon::Triangulate, then the strips by
  // vtkTriangleStrip::DecomposeStrip. Done here with those two cell classes because linking
  // VTK::FiltersCore for the filter alone kept 5.9 MB of it resident in every run.
  myomesh::TriangleSurface surface;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return surface;
  }
  vtkPoints* points = input->GetPoints();
  const vtkIdType n = points->GetNumberOfPoints();
  surface.points.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->GetPoint(i, surface.points[i].data());
  }
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = input->GetPolys();
  surface.triangles.reserve(polys->GetNumberOfCells());
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> corners;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    if (npts == 3)
    {
      surface.triangles.push_back({ ids[0], ids[1], ids[2] });
    }
    else if (std::any_of(ids, ids + npts, [n](vtkIdType id) { return id < 0 || id >= n; }))
    {
      // A point id out of range: a fan keeps it, and the shell's checks refuse the surface
      // naming it (vtkPolygon would read past the points). A polygon of one or two points gives
      // no triangle here, as none in vtkTriangleFilter.
      for (vtkIdType i = 1; i + 1 < npts; ++i)
      {
        surface.triangles.push_back({ ids[0], ids[i], ids[i + 1] });
      }
    }
    else if (npts > 0)
    {
      polygon->PointIds->SetNumberOfIds(npts);
      polygon->Points->SetNumberOfPoints(npts);
      for (vtkIdType i = 0; i < npts; ++i)
      {
        polygon->PointIds->SetId(i, ids[i]);
        polygon->Points->SetPoint(i, points->GetPoint(ids[i]));
      }
      polygon->Triangulate(corners);
      for (vtkIdType t = 0; t + 2 < corners->GetNumberOfIds(); t += 3)
      {
        surface.triangles.push_back({ polygon->PointIds->GetId(corners->GetId(t)),
          polygon->PointIds->GetId(corners->GetId(t + 1)),
          polygon->PointIds->GetId(corners->GetId(t + 2)) });
      }
    }
  }
  vtkCellArray* strips = input->GetStrips();
  if (strips->GetNumberOfCells() > 0)
  {
    vtkNew<vtkCellArray> triangles;
    for (strips->InitTraversal(); strips->GetNextCell(npts, ids);)
    {
      vtkTriangleStrip::DecomposeStrip(static_cast<int>(npts), ids, triangles);
    }
    for (triangles->InitTraversal(); triangles->GetNextCell(npts, ids);)
    {
      if (npts == 3)
      {
        surface.triangles.push_back({ ids[0], ids[1], ids[2] });
      }
    }
  }
  return surface;
}

void FillFront(const myomesh::MeshResult& mesh, vtkPolyData* front);

template <typename ArrayT, typename ValueT>
void AddFieldValue(vtkFieldData* fd, const char* name, ValueT value)
{
  vtkNew<ArrayT> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  fd->AddArray(array);
}

// Trilinear sampling of one scalar point array of an image in world coordinates, in double
// precision. The world point goes to a continuous index through the image's own transform
// (vtkImageData::TransformPhysicalPointToContinuousIndex: origin, spacing, direction matrix); the
// voxel cell and its parametric coordinates come from that index and the weights are VTK's voxel
// shape functions (those of vtkVoxel::InterpolationFunctions, written out).
//
// Why not vtkImageInterpolator: it quantises positions to 2^-16 of a voxel (its fixed-point "fast
// floor", VTK_INTERPOLATE_FLOOR_TOL), so even a linear field comes out with relative errors of
// about 1e-5 where the sampling must be exact to rounding (measured: 1.3e-5 on the phantom).
class PerfusionSampler
{
public:
  // Returns an empty string when ready, else the reason the image cannot be used.
  std::string Initialize(vtkImageData* image, const char* arrayName)
  {
    if (!image || image->GetNumberOfPoints() == 0)
    {
      return "the perfusion image is empty (no points)";
    }
    int extent[6];
    image->GetExtent(extent);
    if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
    {
      return "the perfusion image is empty (empty extent)";
    }
    vtkDataArray* array = nullptr;
    std::string name;
    if (arrayName && *arrayName)
    {
      name = arrayName;
      vtkAbstractArray* abstract = image->GetPointData()->GetAbstractArray(arrayName);
      if (!abstract)
      {
        return "the perfusion image has no point array named '" + name + "'";
      }
      array = vtkDataArray::SafeDownCast(abstract);
      if (!array)
      {
        return "the perfusion array '" + name + "' is not numeric";
      }
    }
    else
    {
      array = image->GetPointData()->GetScalars();
      if (!array)
      {
        return "the perfusion image has no active point scalars (set PerfusionArrayName)";
      }
      name = array->GetName() ? array->GetName() : "(unnamed scalars)";
    }
    if (array->GetNumberOfComponents() != 1)
    {
      return "the perfusion array '" + name + "' has " +
        std::to_string(array->GetNumberOfComponents()) + " components; a scalar array is needed";
    }
    if (array->GetNumberOfTuples() != image->GetNumberOfPoints())
    {
      return "the perfusion array '" + name + "' does not have one value per voxel";
    }
    vtkIdType nonFinite = 0;
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      nonFinite += std::isfinite(array->GetComponent(i, 0)) ? 0 : 1;
    }
    if (nonFinite > 0)
    {
      return "the perfusion array '" + name + "' has " + std::to_string(nonFinite) +
        " NaN or infinite voxels";
    }
    this->Image = image;
    this->Image->GetExtent(this->Extent);
    // A copy as doubles (what GetComponent returns, so the same values): sampling reads eight of
    // them per point, and refinement and relocation sample millions of points.
    this->Values.resize(static_cast<std::size_t>(array->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      this->Values[static_cast<std::size_t>(i)] = array->GetComponent(i, 0);
    }
    return std::string();
  }

  // Value at world point p; false when p is outside the image extent (the value is then the one
  // at the nearest point of the image box: the continuous index clamped to the extent).
  bool Sample(const double p[3], double& value)
  {
    double ijk[3];
    this->Image->TransformPhysicalPointToContinuousIndex(p, ijk);
    bool inside = true;
    int cell[3];
    double pcoords[3];
    for (int d = 0; d < 3; ++d)
    {
      const int lo = this->Extent[2 * d], hi = this->Extent[2 * d + 1];
      // A slack of 1e-9 voxel: points on the image's boundary planes count as inside.
      if (ijk[d] < lo - 1e-9 || ijk[d] > hi + 1e-9)
      {
        inside = false;
      }
      const double x = std::min<double>(hi, std::max<double>(lo, ijk[d]));
      cell[d] = std::min(std::max(lo, static_cast<int>(std::floor(x))), std::max(lo, hi - 1));
      pcoords[d] = hi > lo ? x - cell[d] : 0.0;
    }
    // Written out rather than called: the call was an eighth of the relocation's time.
    const double r = pcoords[0], s = pcoords[1], t = pcoords[2];
    const double rm = 1.0 - r, sm = 1.0 - s, tm = 1.0 - t;
    const double weights[8] = { rm * sm * tm, r * sm * tm, rm * s * tm, r * s * tm, rm * sm * t,
      r * sm * t, rm * s * t, r * s * t };
    value = 0.0;
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    for (int k = 0; k < 8; ++k)
    {
      // vtkVoxel's corner order: bit 0 of k is i, bit 1 j, bit 2 k.
      int corner[3] = { cell[0] + (k & 1), cell[1] + ((k >> 1) & 1), cell[2] + ((k >> 2) & 1) };
      for (int d = 0; d < 3; ++d)
      {
        corner[d] = std::min(corner[d], this->Extent[2 * d + 1]);
      }
      if (weights[k] != 0.0)
      {
        // vtkImageData::ComputePointId's order: i fastest, then j, then k.
        const vtkIdType id = (corner[0] - this->Extent[0]) +
          nx * ((corner[1] - this->Extent[2]) + ny * (corner[2] - this->Extent[4]));
        value += weights[k] * this->Values[static_cast<std::size_t>(id)];
      }
    }
    return inside;
  }

private:
  vtkSmartPointer<vtkImageData> Image;
  std::vector<double> Values;
  int Extent[6];
};

// The p-th percentile (p in 0..100) of the values, linear between order statistics.
double Percentile(std::vector<double> values, double p)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const double position = p / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(position));
  if (i + 1 >= values.size())
  {
    return values.back();
  }
  const double f = position - static_cast<double>(i);
  return values[i] + f * (values[i + 1] - values[i]);
}

// Root-mean-square difference between the mesh's piecewise-linear field and the image, by
// quadrature: every tetrahedron cut into its 8 midpoint subtetrahedra (4 corners and the central
// octahedron split along one diagonal, all of volume V/8), the degree-2 four-point rule in each.
double PerfusionL2Error(const myomesh::RefinableMesh& mesh, double reference,
  PerfusionSampler& sampler)
{
  using B = std::array<double, 4>; // barycentric coordinates
  auto mid = [](int i, int j) {
    B b{ 0, 0, 0, 0 };
    b[i] += 0.5;
    b[j] += 0.5;
    return b;
  };
  const B v0{ 1, 0, 0, 0 }, v1{ 0, 1, 0, 0 }, v2{ 0, 0, 1, 0 }, v3{ 0, 0, 0, 1 };
  const B m01 = mid(0, 1), m02 = mid(0, 2), m03 = mid(0, 3), m12 = mid(1, 2), m13 = mid(1, 3),
          m23 = mid(2, 3);
  const std::array<std::array<B, 4>, 8> sub{ { { v0, m01, m02, m03 }, { m01, v1, m12, m13 },
    { m02, m12, v2, m23 }, { m03, m13, m23, v3 }, { m02, m13, m01, m03 }, { m02, m13, m03, m23 },
    { m02, m13, m23, m12 }, { m02, m13, m12, m01 } } };
  const double alpha = 0.5854101966249685, beta = 0.1381966011250105;
  std::vector<B> rule;
  for (const auto& t : sub)
  {
    for (int q = 0; q < 4; ++q)
    {
      B b{ 0, 0, 0, 0 };
      for (int k = 0; k < 4; ++k)
      {
        const double w = k == q ? alpha : beta;
        for (int c = 0; c < 4; ++c)
        {
          b[c] += w * t[k][c];
        }
      }
      rule.push_back(b);
    }
  }
  long double sum = 0.0L, volume = 0.0L;
  for (const myomesh::Tet& tet : mesh.tets)
  {
    const double v = myomesh::SignedVolume(
      mesh.points[tet[0]], mesh.points[tet[1]], mesh.points[tet[2]], mesh.points[tet[3]]);
    double e = 0.0;
    for (const B& b : rule)
    {
      double x[3] = { 0, 0, 0 };
      double fh = 0.0;
      for (int k = 0; k < 4; ++k)
      {
        for (int d = 0; d < 3; ++d)
        {
          x[d] += b[k] * mesh.points[tet[k]][d];
        }
        fh += b[k] * mesh.values[tet[k]];
      }
      double counts = 0.0;
      sampler.Sample(x, counts);
      const double diff = fh - 100.0 * counts / reference;
      e += diff * diff / rule.size();
    }
    sum += v * e;
    volume += v;
  }
  return volume > 0 ? std::sqrt(static_cast<double>(sum / volume)) : 0.0;
}

// Point and cell perfusion arrays and the hypoperfusion quantification in field data.
void AddPerfusionOutput(vtkUnstructuredGrid* output, const myomesh::RefinableMesh& mesh,
  const std::vector<double>& counts, const std::vector<unsigned char>& valid, double reference,
  double threshold, bool computeError, PerfusionSampler& sampler)
{
  const vtkIdType n = static_cast<vtkIdType>(mesh.points.size());
  vtkNew<vtkDoubleArray> perfusion;
  perfusion->SetName("Perfusion");
  perfusion->SetNumberOfValues(n);
  vtkNew<vtkDoubleArray> percent;
  percent->SetName("PerfusionPercent");
  percent->SetNumberOfValues(n);
  vtkNew<vtkUnsignedCharArray> validity;
  validity->SetName("PerfusionValid");
  validity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    perfusion->SetValue(i, counts[i]);
    percent->SetValue(i, mesh.values[i]);
    validity->SetValue(i, valid[i]);
  }
  output->GetPointData()->AddArray(perfusion);
  output->GetPointData()->AddArray(percent);
  output->GetPointData()->AddArray(validity);
  output->GetPointData()->SetActiveScalars("PerfusionPercent");

  const vtkIdType nTets = static_cast<vtkIdType>(mesh.tets.size());
  vtkNew<vtkDoubleArray> mean;
  mean->SetName("PerfusionMean");
  mean->SetNumberOfValues(nTets);
  vtkNew<vtkDoubleArray> variance;
  variance->SetName("PerfusionVariance");
  variance->SetNumberOfValues(nTets);
  for (vtkIdType t = 0; t < nTets; ++t)
  {
    const myomesh::Tet& tet = mesh.tets[t];
    const auto& v = mesh.values;
    mean->SetValue(t, 0.25 * (v[tet[0]] + v[tet[1]] + v[tet[2]] + v[tet[3]]));
    variance->SetValue(t, myomesh::VertexVariance(v[tet[0]], v[tet[1]], v[tet[2]], v[tet[3]]));
  }
  output->GetCellData()->AddArray(mean);
  output->GetCellData()->AddArray(variance);

  const myomesh::DefectQuantification q =
    myomesh::QuantifyDefect(mesh.points, mesh.tets, mesh.values, threshold);
  vtkFieldData* fd = output->GetFieldData();
  AddFieldValue<vtkDoubleArray>(fd, "PerfusionReference", reference);
  AddFieldValue<vtkDoubleArray>(fd, "DefectThreshold", threshold);
  AddFieldValue<vtkDoubleArray>(fd, "MyocardialVolumeML", q.myocardialVolume / 1000.0);
  AddFieldValue<vtkDoubleArray>(fd, "DefectVolumeML", q.defectVolume / 1000.0);
  AddFieldValue<vtkDoubleArray>(fd, "DefectExtent", q.extent);
  AddFieldValue<vtkDoubleArray>(fd, "DefectSeverity", q.severity);
  AddFieldValue<vtkDoubleArray>(fd, "MeanPerfusionPercent", q.meanField);
  AddFieldValue<vtkDoubleArray>(fd, "TotalPerfusionDeficit", q.totalDeficit);
  AddFieldValue<vtkIdTypeArray>(fd, "PointsOutsidePerfusion",
    static_cast<vtkIdType>(std::count(valid.begin(), valid.end(), 0)));
  if (computeError)
  {
    AddFieldValue<vtkDoubleArray>(fd, "PerfusionL2Error", PerfusionL2Error(mesh, reference, sampler));
  }
}

}

vtkMyocardiumMesher::vtkMyocardiumMesher()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
}

vtkMyocardiumMesher::~vtkMyocardiumMesher()
{
  this->SetPerfusionArrayName(nullptr);
}

void vtkMyocardiumMesher::SetEndocardiumConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(0, output);
}

void vtkMyocardiumMesher::SetEndocardiumData(vtkPolyData* surface)
{
  this->SetInputData(0, surface);
}

void vtkMyocardiumMesher::SetEpicardiumConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkMyocardiumMesher::SetEpicardiumData(vtkPolyData* surface)
{
  this->SetInputData(1, surface);
}

void vtkMyocardiumMesher::SetPerfusionConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(2, output);
}

void vtkMyocardiumMesher::SetPerfusionData(vtkImageData* image)
{
  this->SetInputData(2, image);
}

int vtkMyocardiumMesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkMyocardiumMesher::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkMyocardiumMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* endo = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* epi = vtkPolyData::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* front = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  front->Initialize();

  this->UpdateProgress(0.0);
  myomesh::Shell shell;
  myomesh::PreparationStats prepStats;
  std::string error;
  if (!myomesh::PrepareShell(ToTriangles(endo), ToTriangles(epi), shell, error, &prepStats))
  {
    vtkErrorMacro("Invalid input surfaces: " << error);
    return 0;
  }
  this->UpdateProgress(0.1);

  myomesh::MesherOptions options;
  options.method = static_cast<myomesh::Method>(this->Method);
  options.objective = static_cast<myomesh::Objective>(this->Objective);
  options.seed = this->Seed;
  options.maximumNumberOfSteps = this->MaximumNumberOfSteps;
  options.maximumCavityGrowth = this->MaximumCavityGrowth;
  options.maximumTestsPerFace = this->MaximumTestsPerFace;
  options.maximumFrontWallThickness = this->MaximumFrontWallThickness;
  options.frontPointRadiusRatio = this->FrontPointRadiusRatio;
  options.improveQuality = this->ImproveQuality;
  options.sliverRadiusRatio = this->SliverRadiusRatio;
  options.maximumEdgeLength = this->MaximumEdgeLength;
  options.targetDihedralAngle = this->TargetDihedralAngle;
  options.recordFront = this->MaximumNumberOfSteps >= 0;
  myomesh::MesherCallbacks callbacks;
  callbacks.progress = [this](double f) { this->UpdateProgress(0.1 + 0.85 * f); };
  callbacks.abort = [this]() {
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 2, 20220000)
    return this->CheckAbort();
#else
    return this->GetAbortExecute() != 0;
#endif
  };
  myomesh::MeshResult mesh;
  if (!myomesh::MeshShell(shell, options, mesh, error, callbacks))
  {
    if (error == "aborted")
    {
      // Cancelled (ParaView's abort, an observer's SetAbortExecute): an empty output and no
      // error, as VTK's own filters do; returning 0 would make the executive report a failure.
      return 1;
    }
    vtkErrorMacro("Meshing failed: " << error);
    return 0;
  }

  // The mesh that goes out: the mesher's, refined where the perfusion asks for it.
  myomesh::RefinableMesh work;
  work.points = mesh.points;
  work.pointLabels = mesh.pointLabels;
  work.tets = mesh.tets;
  work.tetOrigins = mesh.tetOrigins;

  vtkImageData* perfusionImage = vtkImageData::GetData(inputVector[2], 0);
  PerfusionSampler sampler;
  std::vector<double> counts;
  std::vector<unsigned char> valid;
  double reference = 0.0;
  myomesh::RefinementStats refinement;
  bool refined = false;
  myomesh::RelocationStats relocation; // all zero when relocation is off
  auto sampleRange = [&](std::size_t first) {
    for (std::size_t i = first; i < work.points.size(); ++i)
    {
      double value = 0.0;
      valid.push_back(sampler.Sample(work.points[i].data(), value) ? 1 : 0);
      counts.push_back(value);
    }
  };
  if (perfusionImage)
  {
    const std::string why = sampler.Initialize(perfusionImage, this->PerfusionArrayName);
    if (!why.empty())
    {
      vtkErrorMacro("Invalid perfusion input: " << why << ".");
      return 0;
    }
    sampleRange(0);
    std::vector<double> inside;
    for (std::size_t i = 0; i < counts.size(); ++i)
    {
      if (valid[i])
      {
        inside.push_back(counts[i]);
      }
    }
    if (inside.empty())
    {
      double ib[6];
      perfusionImage->GetBounds(ib);
      vtkErrorMacro("Invalid perfusion input: the image (bounds x "
        << ib[0] << ".." << ib[1] << ", y " << ib[2] << ".." << ib[3] << ", z " << ib[4] << ".."
        << ib[5] << ", before its direction matrix) contains no point of the myocardium.");
      return 0;
    }
    reference =
      this->PerfusionReference > 0.0 ? this->PerfusionReference : Percentile(inside, 95.0);
    if (!(reference > 0.0))
    {
      vtkErrorMacro("Invalid perfusion input: the reference (95th percentile of the myocardial "
                    "samples) is "
        << reference << "; set PerfusionReference to a positive value.");
      return 0;
    }
    for (double c : counts)
    {
      work.values.push_back(100.0 * c / reference);
    }
    const myomesh::FieldSampler percent = [&sampler, reference](const myomesh::Vec3& p)
    {
      double value = 0.0;
      sampler.Sample(p.data(), value);
      return 100.0 * value / reference;
    };
    work.numberOfShellPoints = static_cast<myomesh::Id>(shell.points.size());
    if (this->MaximumSubdivisionLevel > 0 && mesh.complete)
    {
      work.boundaryFaces = shell.faces;
      work.boundaryParents.resize(shell.faces.size());
      for (std::size_t f = 0; f < shell.faces.size(); ++f)
      {
        work.boundaryParents[f] = static_cast<myomesh::Id>(f);
      }
      work.parentLabels = shell.faceLabels;
      myomesh::RefinementOptions refineOptions;
      refineOptions.varianceThreshold = this->PerfusionVarianceThreshold;
      refineOptions.criterion = this->SubdivisionCriterion == INTERPOLATION_ERROR
        ? myomesh::RefinementCriterion::InterpolationError
        : myomesh::RefinementCriterion::VertexVariance;
      refineOptions.interpolationErrorThreshold = this->InterpolationErrorThreshold;
      refineOptions.split = this->SubdivisionEdge == LARGEST_ERROR_EDGE
        ? myomesh::RefinementSplit::LargestError
        : myomesh::RefinementSplit::LongestEdge;
      refineOptions.maximumLevel = this->MaximumSubdivisionLevel;
      refineOptions.minimumEdgeLength = this->MinimumEdgeLength;
      const std::size_t before = work.points.size();
      refinement = myomesh::RefineInhomogeneous(work, refineOptions, percent);
      refined = true;
      sampleRange(before);
      if (refinement.stoppedBySize)
      {
        vtkWarningMacro("Adaptive subdivision stopped at " << refinement.tetsAfter
                                                           << " tetrahedra (size bound).");
      }
    }
    if (this->RelocateInteriorPoints && mesh.complete)
    {
      myomesh::RelocationOptions relocateOptions;
      relocateOptions.qualityFloor = this->RelocationQualityFloor;
      myomesh::MesherCallbacks relocationCallbacks = callbacks;
      relocationCallbacks.progress = [this](double f) { this->UpdateProgress(0.95 + 0.04 * f); };
      relocation = myomesh::RelocateInteriorPoints(work, relocateOptions, percent, relocationCallbacks);
      if (relocation.aborted)
      {
        return 1; // cancelled, as in meshing: an empty output and no error
      }
      counts.clear();
      valid.clear();
      sampleRange(0); // the moved points' counts and flags
    }
    const vtkIdType outside = static_cast<vtkIdType>(std::count(valid.begin(), valid.end(), 0));
    if (outside > 0)
    {
      vtkWarningMacro(<< outside << " of " << valid.size()
                      << " mesh points are outside the perfusion image; they take the value at "
                         "the nearest point of the image and have PerfusionValid = 0.");
    }
  }

  // Points and tetrahedra.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(work.points.size()));
  for (std::size_t i = 0; i < work.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), work.points[i].data());
  }
  output->SetPoints(points);
  const vtkIdType nTets = static_cast<vtkIdType>(work.tets.size());
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(4 * nTets);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(nTets + 1);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(nTets);
  vtkNew<vtkDoubleArray> radiusRatio;
  radiusRatio->SetName("RadiusRatio");
  radiusRatio->SetNumberOfValues(nTets);
  vtkNew<vtkDoubleArray> minDihedral;
  minDihedral->SetName("MinDihedralAngle");
  minDihedral->SetNumberOfValues(nTets);
  vtkNew<vtkUnsignedCharArray> origin;
  origin->SetName("Origin");
  origin->SetNumberOfValues(nTets);
  double rrSum = 0.0, rrMin = nTets ? 1.0 : 0.0, dihedralMin = nTets ? 180.0 : 0.0, volume = 0.0;
  vtkIdType below10 = 0, refinedTets = 0;
  for (vtkIdType t = 0; t < nTets; ++t)
  {
    const myomesh::Tet& tet = work.tets[t];
    for (int k = 0; k < 4; ++k)
    {
      connectivity->SetValue(4 * t + k, tet[k]);
    }
    offsets->SetValue(t, 4 * t);
    types->SetValue(t, VTK_TETRA);
    const auto &a = work.points[tet[0]], &b = work.points[tet[1]], &c = work.points[tet[2]],
               &d = work.points[tet[3]];
    const double rr = myomesh::RadiusRatio(a, b, c, d);
    const double md = myomesh::MinDihedralAngle(a, b, c, d);
    radiusRatio->SetValue(t, rr);
    minDihedral->SetValue(t, md);
    origin->SetValue(t, static_cast<unsigned char>(work.tetOrigins[t]));
    refinedTets += work.tetOrigins[t] == myomesh::TetOrigin::Refined ? 1 : 0;
    rrSum += rr;
    rrMin = std::min(rrMin, rr);
    dihedralMin = std::min(dihedralMin, md);
    below10 += md < 10.0 ? 1 : 0;
    volume += myomesh::SignedVolume(a, b, c, d);
  }
  offsets->SetValue(nTets, 4 * nTets);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetCells(types, cells);
  output->GetCellData()->AddArray(radiusRatio);
  output->GetCellData()->AddArray(minDihedral);
  output->GetCellData()->AddArray(origin);
  output->GetCellData()->SetActiveScalars("RadiusRatio");

  vtkNew<vtkUnsignedCharArray> label;
  label->SetName("SurfaceLabel");
  label->SetNumberOfValues(static_cast<vtkIdType>(work.pointLabels.size()));
  for (std::size_t i = 0; i < work.pointLabels.size(); ++i)
  {
    label->SetValue(static_cast<vtkIdType>(i), static_cast<unsigned char>(work.pointLabels[i]));
  }
  output->GetPointData()->AddArray(label);

  // Counts and the quality summary, one tuple each, for scripts and the CLI's JSON.
  vtkFieldData* fd = output->GetFieldData();
  const myomesh::MesherStats& s = mesh.stats;
  AddFieldValue<vtkIdTypeArray>(fd, "NumberOfTetrahedra", nTets);
  AddFieldValue<vtkIdTypeArray>(fd, "NumberOfPoints", static_cast<vtkIdType>(work.points.size()));
  // Every point that is no input point: the mesher's Steiner points and the refinement's points.
  AddFieldValue<vtkIdTypeArray>(fd, "NumberOfSteinerPoints", s.steinerPoints + refinement.splitEdges);
  AddFieldValue<vtkIdTypeArray>(fd, "NumberOfAuxiliaryFrontFaces", s.auxiliaryFrontFaces);
  AddFieldValue<vtkIdTypeArray>(fd, "NumberOfCavities", s.cavities);
  AddFieldValue<vtkIdTypeArray>(fd, "CavitiesClosedDirectly", s.cavitiesClosedDirectly);
  AddFieldValue<vtkIdTypeArray>(fd, "CavitiesClosedByFlip", s.cavitiesClosedByFlip);
  AddFieldValue<vtkIdTypeArray>(fd, "CavitiesClosedBySteiner", s.cavitiesClosedBySteiner);
  AddFieldValue<vtkIdTypeArray>(fd, "CavityGrowths", s.cavityGrowths);
  AddFieldValue<vtkIdTypeArray>(fd, "CavityLastResortTetrahedra", s.lastResortTets);
  AddFieldValue<vtkIdTypeArray>(fd, "FlatGapsRemoved", s.flatGapsRemoved);
  AddFieldValue<vtkIdTypeArray>(fd, "NumberOfFrontPoints", s.frontPoints);
  AddFieldValue<vtkIdTypeArray>(fd, "MesherAttempts", s.attempts);
  AddFieldValue<vtkIdTypeArray>(fd, "MeshingMethod", static_cast<vtkIdType>(s.method));
  AddFieldValue<vtkDoubleArray>(fd, "WallThicknessInEdges", s.wallThickness);
  AddFieldValue<vtkIdTypeArray>(fd, "ImprovementFlips23", s.flips23);
  AddFieldValue<vtkIdTypeArray>(fd, "ImprovementFlips32", s.flips32);
  AddFieldValue<vtkIdTypeArray>(fd, "SmoothingMoves", s.smoothingMoves);
  AddFieldValue<vtkIdTypeArray>(fd, "SliverSteinerPoints", s.sliverPoints);
  AddFieldValue<vtkIdTypeArray>(fd, "InteriorEdgeSplits", s.interiorEdgeSplits);
  AddFieldValue<vtkIdTypeArray>(fd, "QualityRefinementPoints", s.qualityPoints);
  AddFieldValue<vtkIdTypeArray>(fd, "WallPoints", s.wallPoints);
  AddFieldValue<vtkIdTypeArray>(fd, "DelaunayCavityTetrahedra", s.delaunayTets);
  AddFieldValue<vtkIdTypeArray>(fd, "RecoveredShellEdges", s.recoveredEdges);
  AddFieldValue<vtkIdTypeArray>(fd, "UnrecoveredShellEdges", s.unrecoveredEdges);
  AddFieldValue<vtkIdTypeArray>(fd, "NumberOfBoundaryFaces", static_cast<vtkIdType>(shell.faces.size()));
  AddFieldValue<vtkIdTypeArray>(fd, "NumberOfBaseRingFaces", prepStats.baseRingTriangles);
  AddFieldValue<vtkIdTypeArray>(fd, "MergedInputPoints", prepStats.mergedPoints);
  AddFieldValue<vtkIdTypeArray>(fd, "ReorientedInputTriangles", prepStats.flippedTriangles);
  AddFieldValue<vtkDoubleArray>(fd, "RadiusRatioMean", nTets ? rrSum / nTets : 0.0);
  AddFieldValue<vtkDoubleArray>(fd, "RadiusRatioMinimum", rrMin);
  AddFieldValue<vtkDoubleArray>(fd, "MinDihedralAngleMinimum", dihedralMin);
  AddFieldValue<vtkIdTypeArray>(fd, "TetrahedraWithDihedralBelow10", below10);
  AddFieldValue<vtkDoubleArray>(fd, "MeshVolume", volume);
  AddFieldValue<vtkIdTypeArray>(fd, "Complete", mesh.complete ? 1 : 0);

  if (perfusionImage)
  {
    AddPerfusionOutput(output, work, counts, valid, reference, this->DefectThreshold,
      this->ComputePerfusionError, sampler);
    AddFieldValue<vtkIdTypeArray>(fd, "NumberOfMesherTetrahedra", s.tets);
    AddFieldValue<vtkIdTypeArray>(fd, "NumberOfRefinedTetrahedra", refinedTets);
    AddFieldValue<vtkIdTypeArray>(fd, "RefinementSplitEdges", refinement.splitEdges);
    AddFieldValue<vtkIdTypeArray>(fd, "RefinementBoundarySplits", refinement.boundarySplits);
    AddFieldValue<vtkIdTypeArray>(fd, "RefinementPasses", refinement.passes);
    AddFieldValue<vtkIdTypeArray>(fd, "Refined", refined ? 1 : 0);
    AddFieldValue<vtkIdTypeArray>(fd, "RelocatedPoints", relocation.moved);
  }

  if (!mesh.complete)
  {
    FillFront(mesh, front);
  }
  this->UpdateProgress(1.0);
  return 1;
}

namespace
{
void FillFront(const myomesh::MeshResult& mesh, vtkPolyData* front)
{
  // The front faces as triangles, then the candidate nodes as vertex cells; cell arrays tell
  // which face is active and which candidates pass the four restrictions.
  const myomesh::FrontSnapshot& snap = mesh.front;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  }
  front->SetPoints(points);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkCellArray> polys;
  for (myomesh::Id v : snap.candidates)
  {
    const vtkIdType id = v;
    verts->InsertNextCell(1, &id);
  }
  for (const myomesh::Tri& f : snap.faces)
  {
    const vtkIdType ids[3] = { f[0], f[1], f[2] };
    polys->InsertNextCell(3, ids);
  }
  front->SetVerts(verts);
  front->SetPolys(polys);
  // VTK orders cells verts first, then polys.
  vtkNew<vtkUnsignedCharArray> active;
  active->SetName("Active");
  vtkNew<vtkUnsignedCharArray> valid;
  valid->SetName("CandidateValid");
  for (std::size_t i = 0; i < snap.candidates.size(); ++i)
  {
    active->InsertNextValue(0);
    valid->InsertNextValue(snap.candidateValid[i] ? 1 : 0);
  }
  for (std::size_t i = 0; i < snap.faces.size(); ++i)
  {
    active->InsertNextValue(static_cast<myomesh::Id>(i) == snap.activeFace ? 1 : 0);
    valid->InsertNextValue(0);
  }
  front->GetCellData()->AddArray(active);
  front->GetCellData()->AddArray(valid);
}
}

void vtkMyocardiumMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->Method << "\n";
  os << indent << "Objective: " << this->Objective << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "MaximumNumberOfSteps: " << this->MaximumNumberOfSteps << "\n";
  os << indent << "MaximumCavityGrowth: " << this->MaximumCavityGrowth << "\n";
  os << indent << "MaximumTestsPerFace: " << this->MaximumTestsPerFace << "\n";
  os << indent << "MaximumFrontWallThickness: " << this->MaximumFrontWallThickness << "\n";
  os << indent << "FrontPointRadiusRatio: " << this->FrontPointRadiusRatio << "\n";
  os << indent << "ImproveQuality: " << this->ImproveQuality << "\n";
  os << indent << "SliverRadiusRatio: " << this->SliverRadiusRatio << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "TargetDihedralAngle: " << this->TargetDihedralAngle << "\n";
  os << indent << "PerfusionArrayName: "
     << (this->PerfusionArrayName ? this->PerfusionArrayName : "(active scalars)") << "\n";
  os << indent << "PerfusionReference: " << this->PerfusionReference << "\n";
  os << indent << "DefectThreshold: " << this->DefectThreshold << "\n";
  os << indent << "PerfusionVarianceThreshold: " << this->PerfusionVarianceThreshold << "\n";
  os << indent << "MaximumSubdivisionLevel: " << this->MaximumSubdivisionLevel << "\n";
  os << indent << "MinimumEdgeLength: " << this->MinimumEdgeLength << "\n";
  os << indent << "SubdivisionCriterion: " << this->SubdivisionCriterion << "\n";
  os << indent << "InterpolationErrorThreshold: " << this->InterpolationErrorThreshold << "\n";
  os << indent << "SubdivisionEdge: " << this->SubdivisionEdge << "\n";
  os << indent << "RelocateInteriorPoints: " << this->RelocateInteriorPoints << "\n";
  os << indent << "RelocationQualityFloor: " << this->RelocationQualityFloor << "\n";
  os << indent << "ComputePerfusionError: " << this->ComputePerfusionError << "\n";
}

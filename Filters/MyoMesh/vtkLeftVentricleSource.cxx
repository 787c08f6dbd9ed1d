#include "vtkLeftVentricleSource.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "GaussianBlur.h"
#include "LeftVentricleGeometry.h"
#include "PerfusionPhantom.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkLeftVentricleSource);

namespace
{
// Copies a core surface into `output`: double points (the base ring is exactly on z = zBase and
// must stay so) and one triangle per polygon cell.
void ToPolyData(const myomesh::TriangleSurface& surface, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(surface.points.size()));
  for (std::size_t i = 0; i < surface.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), surface.points[i].data());
  }

  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(3 * static_cast<vtkIdType>(surface.triangles.size()));
  vtkIdType k = 0;
  for (const myomesh::Tri& t : surface.triangles)
  {
    for (myomesh::Id id : t)
    {
      connectivity->SetValue(k++, static_cast<vtkIdType>(id));
    }
  }
  vtkNew<vtkCellArray> polys;
  polys->SetData(3, connectivity);

  output->Initialize();
  output->SetPoints(points);
  output->SetPolys(polys);
}
}

//------------------------------------------------------------------------------
vtkLeftVentricleSource::vtkLeftVentricleSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(3);
}

//------------------------------------------------------------------------------
int vtkLeftVentricleSource::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkImageData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
vtkImageData* vtkLeftVentricleSource::GetPerfusion()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(2));
}

//------------------------------------------------------------------------------
void vtkLeftVentricleSource::PerfusionGrid(double origin[3], double& spacing, int& dimension) const
{
  const double s = this->Scale;
  spacing = s * this->PerfusionVoxelSize;
  dimension = this->PerfusionDimension;
  const double zLow = -s * this->EpicardialLongRadius;
  const double zHigh =
    this->Shape == TRUNCATED_ELLIPSOID ? s * this->BaseHeight : s * this->EpicardialLongRadius;
  const double centre[3] = { 0.0, 0.0, 0.5 * (zLow + zHigh) };
  for (int d = 0; d < 3; ++d)
  {
    origin[d] = centre[d] - 0.5 * (dimension - 1) * spacing;
  }
}

//------------------------------------------------------------------------------
int vtkLeftVentricleSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(2);
  double origin[3], spacing;
  int n;
  this->PerfusionGrid(origin, spacing, n);
  const int extent[6] = { 0, n - 1, 0, n - 1, 0, n - 1 };
  const double spacings[3] = { spacing, spacing, spacing };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::SPACING(), spacings, 3);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_DOUBLE, 1);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkLeftVentricleSource::MakePerfusion(vtkImageData* image)
{
  const double s = this->Scale;
  myomesh::PerfusionPhantomParameters p;
  p.endoShort = s * this->EndocardialShortRadius;
  p.endoLong = s * this->EndocardialLongRadius;
  p.epiShort = s * this->EpicardialShortRadius;
  p.epiLong = s * this->EpicardialLongRadius;
  p.truncated = this->Shape == TRUNCATED_ELLIPSOID;
  p.baseHeight = s * this->BaseHeight;
  p.myocardium = this->MyocardialUptake;
  p.blood = this->BloodUptake;
  p.background = this->BackgroundUptake;
  p.defectDirection = { this->DefectDirection[0], this->DefectDirection[1],
    this->DefectDirection[2] };
  p.defectAngle = this->DefectAngle;
  p.defectTransmurality = this->DefectTransmurality;
  p.defectSeverity = this->DefectSeverity;
  if (!(p.epiShort > p.endoShort) || !(p.epiLong > p.endoLong))
  {
    vtkErrorMacro("The perfusion phantom needs the epicardium outside the endocardium.");
    return false;
  }
  const myomesh::PerfusionPhantom phantom(p);

  double origin[3], spacing;
  int n;
  this->PerfusionGrid(origin, spacing, n);
  // Without blur: the ideal image, with the myocardial uptake carried one interpolation cell
  // (sqrt(3) voxels, the farthest corner of a voxel cell) beyond the walls.
  const double guard = this->PerfusionFWHM > 0.0 ? 0.0 : std::sqrt(3.0) * spacing * 1.01;
  std::vector<double> counts(static_cast<std::size_t>(n) * n * n);
  std::size_t k = 0;
  for (int iz = 0; iz < n; ++iz)
  {
    for (int iy = 0; iy < n; ++iy)
    {
      for (int ix = 0; ix < n; ++ix)
      {
        const myomesh::Vec3 x{ origin[0] + ix * spacing, origin[1] + iy * spacing,
          origin[2] + iz * spacing };
        counts[k++] = phantom.Activity(x, guard);
      }
    }
  }
  if (this->PerfusionFWHM > 0.0)
  {
    // Gaussian PSF: sigma = FWHM / (2 sqrt(2 ln 2)), in voxels; kernel to 4 sigma.
    const double sigma = s * this->PerfusionFWHM / (2.0 * std::sqrt(2.0 * std::log(2.0))) / spacing;
    myomesh::GaussianBlur(counts, { n, n, n }, sigma, 4.0);
  }
  image->SetExtent(0, n - 1, 0, n - 1, 0, n - 1);
  image->SetOrigin(origin);
  image->SetSpacing(spacing, spacing, spacing);
  vtkNew<vtkDoubleArray> out;
  out->SetNumberOfValues(static_cast<vtkIdType>(counts.size()));
  std::copy(counts.begin(), counts.end(), out->GetPointer(0));
  out->SetName("Counts");
  if (this->PoissonNoise)
  {
    std::mt19937_64 rng(this->NoiseSeed);
    for (vtkIdType i = 0; i < out->GetNumberOfValues(); ++i)
    {
      const double mean = out->GetValue(i);
      if (mean > 0.0)
      {
        std::poisson_distribution<long long> poisson(mean);
        out->SetValue(i, static_cast<double>(poisson(rng)));
      }
    }
  }
  image->GetPointData()->SetScalars(out);

  const myomesh::PerfusionPhantom::Truth truth = phantom.ComputeTruth();
  auto add = [image](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(1);
    a->SetValue(0, value);
    image->GetFieldData()->AddArray(a);
  };
  add("TrueMyocardialVolumeML", truth.myocardialVolume / 1000.0);
  add("TrueDefectVolumeML", truth.defectVolume / 1000.0);
  add("TrueDefectExtent", truth.extent);
  // No defect volume (angle or transmurality 0): no defect, so no severity either.
  add("TrueDefectSeverity", truth.defectVolume > 0.0 ? this->DefectSeverity : 0.0);
  return true;
}

//------------------------------------------------------------------------------
int vtkLeftVentricleSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* outputs[2] = { vtkPolyData::GetData(outputVector, 0),
    vtkPolyData::GetData(outputVector, 1) };
  vtkImageData* perfusion = vtkImageData::GetData(outputVector, 2);
  if (!outputs[0] || !outputs[1] || !perfusion)
  {
    vtkErrorMacro("Missing output data objects.");
    return 0;
  }
  perfusion->Initialize();

  const double s = this->Scale;
  const double shortRadius[2] = { s * this->EndocardialShortRadius, s * this->EpicardialShortRadius };
  const double longRadius[2] = { s * this->EndocardialLongRadius, s * this->EpicardialLongRadius };
  const int circumferential[2] = { this->EndocardialCircumferentialResolution,
    this->EpicardialCircumferentialResolution };
  const int longitudinal[2] = { this->EndocardialLongitudinalResolution,
    this->EpicardialLongitudinalResolution };
  const char* names[2] = { "endocardium", "epicardium" };

  for (int wall = 0; wall < 2; ++wall)
  {
    myomesh::TriangleSurface surface;
    try
    {
      if (this->Shape == TRUNCATED_ELLIPSOID)
      {
        myomesh::TruncatedEllipsoidParameters p;
        p.shortRadius = shortRadius[wall];
        p.longRadius = longRadius[wall];
        p.baseHeight = s * this->BaseHeight;
        p.circumferentialResolution = circumferential[wall];
        p.longitudinalResolution = longitudinal[wall];
        surface = myomesh::MakeTruncatedEllipsoid(p);
      }
      else
      {
        // The seed paper's quadrics: closed prolate ellipsoids (rs, rs, rl). The longitudinal
        // resolution counts latitude intervals from pole to pole, as it counts rings from the
        // apex to the base of the truncated shape (vtkSphereSource's PhiResolution is one more).
        myomesh::EllipsoidParameters p;
        p.radii = { shortRadius[wall], shortRadius[wall], longRadius[wall] };
        p.thetaResolution = circumferential[wall];
        p.phiResolution = longitudinal[wall] + 1;
        surface = myomesh::MakeEllipsoid(p);
      }
    }
    catch (const std::invalid_argument& e)
    {
      vtkErrorMacro("Cannot build the " << names[wall] << ": " << e.what());
      outputs[0]->Initialize();
      outputs[1]->Initialize();
      return 0;
    }
    ToPolyData(surface, outputs[wall]);
  }
  if (!this->MakePerfusion(perfusion))
  {
    outputs[0]->Initialize();
    outputs[1]->Initialize();
    perfusion->Initialize();
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkLeftVentricleSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shape: "
     << (this->Shape == TRUNCATED_ELLIPSOID ? "TRUNCATED_ELLIPSOID" : "ELLIPSOID") << "\n";
  os << indent << "EndocardialShortRadius: " << this->EndocardialShortRadius << "\n";
  os << indent << "EndocardialLongRadius: " << this->EndocardialLongRadius << "\n";
  os << indent << "EpicardialShortRadius: " << this->EpicardialShortRadius << "\n";
  os << indent << "EpicardialLongRadius: " << this->EpicardialLongRadius << "\n";
  os << indent << "BaseHeight: " << this->BaseHeight << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "EndocardialCircumferentialResolution: "
     << this->EndocardialCircumferentialResolution << "\n";
  os << indent << "EndocardialLongitudinalResolution: " << this->EndocardialLongitudinalResolution
     << "\n";
  os << indent << "EpicardialCircumferentialResolution: "
     << this->EpicardialCircumferentialResolution << "\n";
  os << indent << "EpicardialLongitudinalResolution: " << this->EpicardialLongitudinalResolution
     << "\n";
  os << indent << "PerfusionDimension: " << this->PerfusionDimension << "\n";
  os << indent << "PerfusionVoxelSize: " << this->PerfusionVoxelSize << "\n";
  os << indent << "PerfusionFWHM: " << this->PerfusionFWHM << "\n";
  os << indent << "MyocardialUptake: " << this->MyocardialUptake << "\n";
  os << indent << "BloodUptake: " << this->BloodUptake << "\n";
  os << indent << "BackgroundUptake: " << this->BackgroundUptake << "\n";
  os << indent << "DefectDirection: " << this->DefectDirection[0] << " " << this->DefectDirection[1]
     << " " << this->DefectDirection[2] << "\n";
  os << indent << "DefectAngle: " << this->DefectAngle << "\n";
  os << indent << "DefectTransmurality: " << this->DefectTransmurality << "\n";
  os << indent << "DefectSeverity: " << this->DefectSeverity << "\n";
  os << indent << "PoissonNoise: " << this->PoissonNoise << "\n";
  os << indent << "NoiseSeed: " << this->NoiseSeed << "\n";
}

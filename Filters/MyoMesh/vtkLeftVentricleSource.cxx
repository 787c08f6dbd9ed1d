#include "vtkLeftVentricleSource.h"

#include "vtkCellArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "LeftVentricleGeometry.h"

#include <stdexcept>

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
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
int vtkLeftVentricleSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* outputs[2] = { vtkPolyData::GetData(outputVector, 0),
    vtkPolyData::GetData(outputVector, 1) };
  if (!outputs[0] || !outputs[1])
  {
    vtkErrorMacro("Missing output data objects.");
    return 0;
  }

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
}

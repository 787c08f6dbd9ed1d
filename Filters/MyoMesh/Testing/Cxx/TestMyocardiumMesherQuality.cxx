// The filter's quality arrays against references that share no code with it:
//  - RadiusRatio (3r/R) is the reciprocal of vtkMeshQuality's tet radius ratio R/(3r) (verdict: 1
//  for
//    the regular tetrahedron, larger is worse);
//  - MinDihedralAngle equals the smallest of the six dihedral angles computed here edge by edge
//    (the other two vertices projected onto the plane normal to the edge, vtkMath's angle).
// vtkMeshQuality's tet MinAngle is checked too, but in VTK 9.2 verdict does not compute the minimum
// dihedral angle: it takes acos between face normals of which two pairs are oriented alike, and so
// returns min(t01, 180-t02, t12, t03, 180-t13, t23) (tij: dihedral angle at edge ij of a positive
// tetrahedron). A cell passes when verdict's value is the true minimum or exactly that expression,
// so the test holds for a fixed verdict as well and still catches any other disagreement.
// The field data summaries must match the arrays.
#include "MyoMeshTestCases.h"
#include "MyoMeshTestValidation.h"
#include "vtkMyocardiumMesher.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

namespace
{
using namespace myomesh_test;

vtkDataArray* VerdictQuality(vtkMeshQuality* quality, vtkUnstructuredGrid* mesh, bool radiusRatio)
{
  quality->SetInputData(mesh);
  if (radiusRatio)
  {
    quality->SetTetQualityMeasureToRadiusRatio();
  }
  else
  {
    quality->SetTetQualityMeasureToMinAngle();
  }
  quality->Update();
  return quality->GetOutput()->GetCellData()->GetArray("Quality");
}

double Field(vtkUnstructuredGrid* mesh, const char* name)
{
  vtkDataArray* a = mesh->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() == 1 ? a->GetTuple1(0) : std::nan("");
}

// Relative agreement with an absolute floor for values near zero (where both sides are rounding).
bool Near(double a, double b, double relative, double absolute)
{
  return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b)) + absolute;
}

// Dihedral angle at edge (i, j), degrees.
double Dihedral(const std::array<std::array<double, 3>, 4>& p, int i, int j)
{
  int others[2], n = 0;
  for (int m = 0; m < 4; ++m)
  {
    if (m != i && m != j)
    {
      others[n++] = m;
    }
  }
  double e[3], u[3], v[3];
  vtkMath::Subtract(p[j].data(), p[i].data(), e);
  vtkMath::Normalize(e);
  vtkMath::Subtract(p[others[0]].data(), p[i].data(), u);
  vtkMath::Subtract(p[others[1]].data(), p[i].data(), v);
  const double ue = vtkMath::Dot(u, e), ve = vtkMath::Dot(v, e);
  for (int k = 0; k < 3; ++k)
  {
    u[k] -= ue * e[k];
    v[k] -= ve * e[k];
  }
  return vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(u, v));
}

struct Angles
{
  double minimum;     // the true minimum dihedral angle
  double verdictLike; // VTK 9.2 verdict's expression (see the top of the file)
};

Angles DihedralAngles(vtkUnstructuredGrid* mesh, vtkIdType cell)
{
  vtkNew<vtkIdList> ids;
  mesh->GetCellPoints(cell, ids);
  std::array<std::array<double, 3>, 4> p;
  for (int k = 0; k < 4; ++k)
  {
    mesh->GetPoint(ids->GetId(k), p[k].data());
  }
  double t[4][4];
  Angles a{ 180.0, 180.0 };
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      t[i][j] = Dihedral(p, i, j);
      a.minimum = std::min(a.minimum, t[i][j]);
    }
  }
  a.verdictLike =
    std::min({ t[0][1], 180.0 - t[0][2], t[1][2], t[0][3], 180.0 - t[1][3], t[2][3] });
  return a;
}

int CheckCase(const std::string& name)
{
  const SurfacePair c = MakeCase(name);
  vtkNew<vtkMyocardiumMesher> mesher;
  mesher->SetEndocardiumData(c.endocardium);
  mesher->SetEpicardiumData(c.epicardium);
  mesher->Update();
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  const MeshCheck check = CheckMyocardiumMesh(c.endocardium, c.epicardium, mesh);
  std::cout << name << ": " << Summary(check) << std::endl;
  if (!check.valid)
  {
    return 1;
  }
  vtkDataArray* ours = mesh->GetCellData()->GetArray("RadiusRatio");
  vtkDataArray* dihedral = mesh->GetCellData()->GetArray("MinDihedralAngle");
  vtkNew<vtkMeshQuality> rrQuality, angleQuality;
  vtkDataArray* verdictRR = VerdictQuality(rrQuality, mesh, true);
  vtkDataArray* verdictAngle = VerdictQuality(angleQuality, mesh, false);
  if (!ours || !dihedral || !verdictRR || !verdictAngle)
  {
    std::cerr << name << ": quality arrays missing" << std::endl;
    return 1;
  }

  int mismatches = 0;
  vtkIdType flat = 0, verdictDiffers = 0;
  double sum = 0.0, minimum = 1.0, minimumAngle = 180.0;
  const vtkIdType n = mesh->GetNumberOfCells();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double rr = ours->GetTuple1(i);
    const double angle = dihedral->GetTuple1(i);
    sum += rr;
    minimum = std::min(minimum, rr);
    minimumAngle = std::min(minimumAngle, angle);
    const Angles reference = DihedralAngles(mesh, i);
    // The ratio is computed from normalised edges: its rounding is absolute, about 1e-16.
    bool ok = Near(angle, reference.minimum, 1e-9, 1e-11);
    if (rr < NumericallyFlatRadiusRatio)
    {
      // Both sides compute noise for a numerically flat cell; CheckMyocardiumMesh counts these.
      ++flat;
    }
    else
    {
      // Verdict uses acos: its angles are good to about 1e-8 degrees, not better.
      const double v = verdictAngle->GetTuple1(i);
      const bool verdictOk = Near(v, reference.minimum, 1e-9, 1e-7) ||
        (Near(v, reference.verdictLike, 1e-9, 1e-7) && ++verdictDiffers);
      ok = ok && Near(rr, 1.0 / verdictRR->GetTuple1(i), 1e-9, 1e-14) && verdictOk;
    }
    if (!ok && mismatches++ < 5)
    {
      std::cerr << name << " cell " << i << ": RadiusRatio " << rr << " vs 1/verdict "
                << 1.0 / verdictRR->GetTuple1(i) << "; MinDihedralAngle " << angle
                << " vs reference " << reference.minimum << " (verdict "
                << verdictAngle->GetTuple1(i) << ", its expression " << reference.verdictLike << ")"
                << std::endl;
    }
  }
  std::cout << name << ": " << n << " cells compared, " << flat
            << " numerically flat ones skipped against verdict, " << verdictDiffers
            << " where verdict's MinAngle is its own expression rather than the minimum"
            << std::endl;
  if (!Near(Field(mesh, "RadiusRatioMean"), sum / n, 1e-12, 0.0) ||
    !Near(Field(mesh, "RadiusRatioMinimum"), minimum, 0.0, 0.0) ||
    !Near(Field(mesh, "MinDihedralAngleMinimum"), minimumAngle, 0.0, 0.0))
  {
    std::cerr << name << ": field data summaries do not match the cell arrays" << std::endl;
    ++mismatches;
  }
  return mismatches == 0 ? 0 : 1;
}
}

int TestMyocardiumMesherQuality(int, char*[])
{
  // The semantics assumed above, on the right-corner tetrahedron: verdict's radius ratio is
  // R/(3r) = 1/(sqrt 3 - 1) and its angle atan(sqrt 2) in degrees (all its expressions agree here).
  int failures = 0;
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0);
    points->InsertNextPoint(0, 0, 1);
    vtkNew<vtkUnstructuredGrid> corner;
    corner->SetPoints(points);
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    corner->InsertNextCell(VTK_TETRA, 4, ids);
    vtkNew<vtkMeshQuality> rrQuality, angleQuality;
    const double rr = VerdictQuality(rrQuality, corner, true)->GetTuple1(0);
    const double angle = VerdictQuality(angleQuality, corner, false)->GetTuple1(0);
    const double expectedAngle = vtkMath::DegreesFromRadians(std::atan(std::sqrt(2.0)));
    if (!Near(rr, 1.0 / (std::sqrt(3.0) - 1.0), 1e-12, 0.0) ||
      !Near(angle, expectedAngle, 1e-12, 0.0) ||
      !Near(DihedralAngles(corner, 0).minimum, expectedAngle, 1e-12, 0.0))
    {
      std::cerr << "reference semantics: verdict radius ratio " << rr << ", min angle " << angle
                << ", our reference " << DihedralAngles(corner, 0).minimum << std::endl;
      ++failures;
    }
  }
  for (const char* name :
    { "paper-phantom", "land-s", "box-grid", "box-rotated", "schoenhardt-shell" })
  {
    failures += CheckCase(name);
  }
  return failures == 0 ? 0 : 1;
}

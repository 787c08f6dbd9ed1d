// Runs vtkMyocardiumMesher on every valid test case and checks each mesh completely
// (CheckMyocardiumMesh); a case also fails when it contains numerically flat tetrahedra.
// Arguments: case names to run only those, or --all to add the larger cases.
#include "MyoMeshTestCases.h"
#include "MyoMeshTestValidation.h"
#include "vtkMyocardiumMesher.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace
{
using namespace myomesh_test;

// The generators must make what the cases claim, or a passing case proves less than its name.
int CheckGenerators()
{
  int failures = 0;
  auto expect = [&failures](bool ok, const std::string& what)
  {
    if (!ok)
    {
      std::cerr << "generator check failed: " << what << "\n";
      ++failures;
    }
  };
  // Table 1 of the seed paper: epi/endo faces 48/30, 560/140, 986/270.
  struct FaceCounts
  {
    const char* name;
    vtkIdType epi, endo;
  };
  const FaceCounts faces[] = { { "paper-quadric1", 48, 30 }, { "paper-phantom", 560, 140 },
    { "paper-quadric2", 986, 270 } };
  for (const auto& f : faces)
  {
    const SurfacePair c = MakeCase(f.name);
    expect(c.epicardium->GetNumberOfPolys() == f.epi && c.endocardium->GetNumberOfPolys() == f.endo,
      std::string(f.name) + " face counts");
  }
  // Convex surfaces have no reflex edge; the bumpy and Schoenhardt walls must have some.
  expect(CountReflexEdges(MakeCase("ico-m").epicardium) == 0, "icosphere convex");
  const SurfacePair bumpy = MakeCase("bumpy");
  expect(CountReflexEdges(bumpy.epicardium) > 0, "bumpy epicardium non-convex");
  expect(CountReflexEdges(bumpy.endocardium) > 0, "bumpy endocardium non-convex");
  expect(CountReflexEdges(MakeCase("schoenhardt-core").epicardium) == 3,
    "Schoenhardt prism has its three reflex edges");
  // Soup: three points per triangle, none shared.
  const SurfacePair soup = MakeCase("stl-soup");
  expect(soup.epicardium->GetNumberOfPoints() == 3 * soup.epicardium->GetNumberOfPolys(), "soup");
  expect(MakeCase("land-s").open && MakeCase("land-source").open, "land cases open");
  return failures;
}

// Aborts a run that takes longer than its budget (checked whenever the filter reports progress),
// so one slow case is reported as such and the others still run.
class TimeBudget : public vtkCommand
{
public:
  static TimeBudget* New() { return new TimeBudget; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count() >
      this->Seconds)
    {
      this->Exceeded = true;
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
  // A guard against a hang, not a speed test: generous, so that a loaded machine passes too.
  double Seconds = 120.0;
  bool Exceeded = false;
};

int RunCase(const SurfacePair& c, int objective, vtkTypeUInt64 seed,
  int method = vtkMyocardiumMesher::ADVANCING_FRONT)
{
  vtkNew<vtkMyocardiumMesher> mesher;
  mesher->SetMethod(method);
  mesher->SetEndocardiumData(c.endocardium);
  mesher->SetEpicardiumData(c.epicardium);
  mesher->SetObjective(objective);
  mesher->SetSeed(seed);
  vtkNew<TimeBudget> budget;
  mesher->AddObserver(vtkCommand::ProgressEvent, budget);
  const auto start = std::chrono::steady_clock::now();
  budget->Start = start;
  mesher->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const MeshCheck check = CheckMyocardiumMesh(c.endocardium, c.epicardium, mesher->GetOutput());
  std::cout << c.name << " (" << c.description << "; endo " << c.endocardium->GetNumberOfPolys()
            << " / epi " << c.epicardium->GetNumberOfPolys() << " faces, objective " << objective
            << ", seed " << seed << ", method " << method << ", " << seconds
            << " s): " << Summary(check) << std::endl;
  // Which parts of the mesher the case exercised.
  vtkFieldData* fields = mesher->GetOutput()->GetFieldData();
  std::cout << "    ";
  for (const char* name : { "NumberOfAuxiliaryFrontFaces", "NumberOfCavities",
         "CavitiesClosedDirectly", "CavitiesClosedByFlip", "CavitiesClosedBySteiner",
         "FlatGapsRemoved", "MesherAttempts", "MeshingMethod" })
  {
    vtkDataArray* a = fields ? fields->GetArray(name) : nullptr;
    std::cout << name << " " << (a && a->GetNumberOfTuples() == 1 ? a->GetTuple1(0) : -1) << " ";
  }
  std::cout << std::endl;
  if (budget->Exceeded)
  {
    std::cerr << c.name << ": aborted after " << budget->Seconds << " s" << std::endl;
    return 1;
  }
  // Rings at the same angles make planar trapezoids; the case exists to meet the flat gaps they
  // leave, so a run that met none no longer tests what its name says.
  vtkDataArray* gaps = fields ? fields->GetArray("FlatGapsRemoved") : nullptr;
  if (c.name == "uv-same-angles" && seed == 0 && method == vtkMyocardiumMesher::ADVANCING_FRONT &&
    objective == vtkMyocardiumMesher::DISTANCE_OVER_RADIUS_RATIO_SQUARED &&
    !(gaps && gaps->GetTuple1(0) > 0))
  {
    std::cerr << c.name << ": no flat gap was met" << std::endl;
    return 1;
  }
  if (check.valid && check.numericallyFlatTets > 0)
  {
    std::cerr << c.name << ": valid, but " << check.numericallyFlatTets
              << " tetrahedra are numerically flat" << std::endl;
  }
  return check.valid && check.numericallyFlatTets == 0 ? 0 : 1;
}
}

int TestMyocardiumMesherCases(int argc, char* argv[])
{
  std::vector<std::string> names;
  bool all = false;
  int objective = vtkMyocardiumMesher::DISTANCE_OVER_RADIUS_RATIO_SQUARED;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--all") == 0)
    {
      all = true;
    }
    else if (std::strncmp(argv[i], "--objective=", 12) == 0)
    {
      objective = std::atoi(argv[i] + 12);
    }
    else if (argv[i][0] != '-')
    {
      names.emplace_back(argv[i]);
    }
  }
  // Named cases only: for looking at one case; the full run adds the objective and seed variants.
  const bool variants = names.empty();
  if (names.empty())
  {
    names = CaseNames(!all);
  }

  int failures = CheckGenerators();
  std::vector<std::string> failed;
  for (const std::string& name : names)
  {
    if (RunCase(MakeCase(name), objective, 0))
    {
      failed.push_back(name);
    }
  }
  // The other method on every case: valid too.
  for (const std::string& name : names)
  {
    if (variants && RunCase(MakeCase(name), objective, 0, vtkMyocardiumMesher::DELAUNAY_THEN_FRONT))
    {
      failed.push_back(name + " (Delaunay then front)");
    }
  }
  // The other objective and other seeds (other starting triangles) must give valid meshes too.
  for (const char* name : { "paper-phantom", "land-s", "box-2", "bumpy" })
  {
    if (!variants)
    {
      break;
    }
    const SurfacePair c = MakeCase(name);
    if (RunCase(c, vtkMyocardiumMesher::INVERSE_RADIUS_RATIO, 0))
    {
      failed.push_back(std::string(name) + " (inverse radius ratio)");
    }
    for (vtkTypeUInt64 seed : { 1, 12345 })
    {
      if (RunCase(c, vtkMyocardiumMesher::DISTANCE_OVER_RADIUS_RATIO_SQUARED, seed))
      {
        failed.push_back(std::string(name) + " (seed " + std::to_string(seed) + ")");
      }
    }
  }
  if (!failed.empty())
  {
    std::cerr << failed.size() << " cases failed:";
    for (const std::string& f : failed)
    {
      std::cerr << " " << f;
    }
    std::cerr << std::endl;
  }
  return (failures == 0 && failed.empty()) ? 0 : 1;
}

// myomesh: the command-line front end of vtkMyocardiumMesher.
//
//   myomesh --endo FILE --epi FILE [--perfusion IMAGE] -o OUT.vtu [options]
//   myomesh --phantom [--phantom-shape ...] -o OUT.vtu [options]
//
// Exit status: 0 success, 1 the run failed (unreadable or bad input, mesher error, write error),
// 2 bad command line. Diagnostics go to stderr; stdout carries only the summary (JSON with --json).
#include "huge_pages.h"
#include "vtkLeftVentricleSource.h"
#include "vtkMyocardiumMesher.h"

#include "vtkAbstractArray.h"
#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataWriter.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkLogger.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkOutputWindow.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkPolyDataWriter.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkVariant.h"
#include "vtkVersion.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"
#include "vtkXMLWriter.h"

#include <dlfcn.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <initializer_list>
#include <utility>
#include <vector>

#ifndef MYOMESH_VERSION
#define MYOMESH_VERSION "unknown"
#endif

namespace fs = std::filesystem;

namespace
{
constexpr const char* Usage = R"(Usage:
  myomesh --endo FILE --epi FILE [--perfusion IMAGE] -o OUT.vtu [options]
  myomesh --phantom [phantom options] -o OUT.vtu [options]

Builds a tetrahedral mesh of the left-ventricle myocardium between the endocardium (inner wall)
and the epicardium (outer wall). Both surfaces are triangle surfaces, closed or each open at the
base with one boundary loop; polygons with more than three vertices are triangulated.

Input:
  --endo FILE            endocardial surface: .vtp, .vtk (legacy polydata), .stl, .ply or .obj
  --epi FILE             epicardial surface, same formats
  --perfusion FILE       perfusion image (SPECT counts) in the surfaces' world frame (mm):
                         .vti, .mha/.mhd (MetaImage), .nii/.nii.gz (NIfTI: placed by its
                         sform, else qform), .nrrd/.nhdr; sampled at every mesh point, with
                         --phantom it replaces the phantom's own image
  --phantom              mesh the built-in idealised ventricle (vtkLeftVentricleSource) instead
                         of --endo/--epi
Output:
  -o, --output FILE      the mesh: .vtu (XML) or .vtk (legacy); not written when the run fails
  --front FILE           when --max-steps stops the run early, write the front (output port 1)
                         to FILE (.vtp or .vtk); nothing is written for a complete run
  --json                 print a JSON summary on stdout: every single-tuple field-data array of
                         the mesh (name -> value), "output", "seconds" (wall time of meshing),
                         "hugePages" (whether the run's GLIBC_TUNABLES asks for huge pages)
  --compression NAME     the compressor of the XML files written (.vtu, .vtp, .vti): lz4
                         (default), zlib or none. LZ4 writes about 10x and reads about 5x
                         faster than zlib's fastest level, for files about 40 % larger.
                         VTK's XML readers (ParaView's too) read all three; for other
                         readers, use zlib
  --huge-pages WHEN      auto (default), on or off, for --endo/--epi runs: where the kernel
                         gives transparent huge pages only on request (mode "madvise"), restart
                         once the surfaces are read under GLIBC_TUNABLES=glibc.malloc.hugetlb=1
                         (glibc 2.35 or later), so that malloc asks; auto does so from 25 000
                         input triangles, where it took 5-18 % off the wall time for a peak
                         2-18 MB higher. A GLIBC_TUNABLES that already names the tunable is
                         left as it is. The same mesh either way
Mesher options (vtkMyocardiumMesher):
  --method NAME          front (the paper's advancing front, default) or delaunay (the Delaunay
                         cells inside the shell first, then the front); a failed run is
                         repeated with the other
  --objective NAME       node-selection criterion: paper (DistPlane / RadiusRatio^2, default)
                         or inverse-radius-ratio (1 / RadiusRatio, scale invariant)
  --seed N               seed choosing the first epicardial triangle (default 0)
  --max-steps N          stop after N tetrahedra (default -1: no limit); the partial mesh is
                         still written
  --max-cavity-growth N  times a cavity may absorb neighbouring tetrahedra (0..1000, default 8)
  --max-tests-per-face N work budget of one run: candidate tests (a node judged, or an
                         intersection test) per input face, at least 250 faces counted
                         (default 2000; successful runs take 40..2000); a run that uses it
                         up, or stalls (under 90 % filled, under 0.25 % more in the last
                         thirty-second of it), fails and the next variant starts
  --max-front-wall-thickness T
                         with --method front: where the wall is more than T surface edges
                         thick (field WallThicknessInEdges) start with the Delaunay start
                         instead, as the front rarely meshes such a wall (default 4; 0: never)
  --front-point-radius-ratio R
                         the front places a new interior point where the best existing node
                         gives a radius ratio below R (0..1, default 0.1; 0: the paper's pure
                         method, interior points only in cavities)
  --no-improve           no quality-improving flips, edge removal or smoothing of interior
                         points after meshing (the paper's output)
  --sliver-radius-ratio R  a tet still below radius ratio R after the flips gets an interior
                         point of its own (0..1, default 0.01; 0: none; tets flatter than
                         1e-6 are always repaired, by flips where they can be)
  --max-edge-length H    quality mode: bisect interior edges longer than H after meshing (default 0:
                         the paper's minimal mesh; surface edges are never split)
  --target-dihedral-angle A  quality mode: tets with a dihedral angle under A degrees get interior
                         points after meshing (Delaunay refinement, never across a surface; 0..60,
                         default 0: none; 18 is a good start)
Perfusion options (with --perfusion or --phantom):
  --perfusion-array NAME point array of the image to sample (default: the active scalars)
  --perfusion-reference C counts that make 100 % (default: 95th percentile of the samples)
  --defect-threshold P   defect below P % of the reference (default 60)
  --variance-threshold V refine tetrahedra whose PerfusionPercent variance exceeds V (%^2,
                         default 100; negative: refine every tetrahedron)
  --max-subdivision-level N  bisection levels of adaptive subdivision (0..30, default 3; 0: off)
  --min-edge-length L    do not refine tetrahedra whose longest edge is below 2 L (default 0)
  --subdivision-criterion NAME  variance (the paper's, default: vertex-value variance above
                         --variance-threshold) or interpolation-error (an edge misses the image
                         at its midpoint by more than --interpolation-error-threshold)
  --interpolation-error-threshold P  percentage points (default 5)
  --subdivision-edge NAME  longest (default: Rivara's longest-edge bisection) or largest-error
                         (with interpolation-error: the edge whose midpoint the mesh misses most;
                         fewer, flatter tetrahedra for the same L2 error)
  --relocate-points      after subdivision, move interior points to where the mesh interpolates
                         the image best (no tetrahedron added; surfaces untouched)
  --relocation-quality-floor R  a move keeps every radius ratio around the point at least
                         min(R, what it was) (0..1, default 0.3)
  --perfusion-error      add PerfusionL2Error (RMS of mesh field minus image, % points)
  --write-perfusion FILE also write the perfusion image used (.vti)
  --no-perfusion         with --phantom: mesh the phantom without its perfusion image
Phantom options (with --phantom):
  --phantom-shape NAME   truncated (Land et al. 2015, open at the base; default) or ellipsoid
                         (two closed ellipsoids)
  --phantom-scale S      multiplies every length (default 1; about 2.5 for a human ventricle)
  --phantom-resolution N one knob for both surfaces: N points around the endocardium; the
                         other three resolutions (endocardial rings, epicardial points and rings)
                         keep the proportions of the source's defaults (24, 10, 32, 12)
  --write-surfaces DIR   also write the phantom's surfaces as DIR/endo.vtp and DIR/epi.vtp
  --phantom-fwhm MM      PSF FWHM of the synthetic SPECT before scaling (default 4.8, i.e.
                         12 mm at scale 2.5; 0: ideal image without blur)
  --phantom-voxel-size MM voxel size before scaling (default 2.56: 6.4 mm at scale 2.5)
  --phantom-matrix N     voxels per side of the synthetic SPECT (default 64)
  --phantom-noise SEED   Poisson noise on the counts, with this seed
  --phantom-counts C     mean counts of normal myocardium (default 100; sets the noise level)
  --phantom-defect-direction X,Y,Z  defect centre direction from the origin (default 1,0,-0.8)
  --phantom-defect-angle DEG  defect half-angle (default 30; 0: no defect)
  --phantom-defect-severity P uptake reduction in the defect, % (default 60)
  --phantom-defect-transmurality F  fraction of the wall from the endocardium (default 1)
Other:
  -h, --help             show this help and exit
  --version              show the version and exit

Exit status: 0 success, 1 failure (bad input, mesher error, write error), 2 bad command line.
)";

struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};
struct RunError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Options
{
  bool help = false;
  bool version = false;
  std::string endocardium, epicardium, perfusion, output, front, surfacesDirectory;
  bool phantom = false;
  bool json = false;
  int compression = vtkXMLWriterBase::LZ4;
  enum class HugePages
  {
    Auto,
    On,
    Off
  } hugePages = HugePages::Auto;
  // Unset mesher options keep the filter's own defaults.
  std::optional<int> objective;
  std::optional<int> method;
  std::optional<vtkTypeUInt64> seed;
  std::optional<vtkIdType> maximumNumberOfSteps;
  std::optional<int> maximumCavityGrowth;
  std::optional<vtkIdType> maximumTestsPerFace;
  std::optional<double> maximumFrontWallThickness;
  std::optional<double> frontPointRadiusRatio;
  bool noImprove = false;
  std::optional<double> sliverRadiusRatio;
  std::optional<double> maximumEdgeLength;
  std::optional<double> targetDihedralAngle;
  std::optional<int> phantomShape;
  std::optional<double> phantomScale;
  std::optional<int> phantomResolution;
  // Perfusion.
  std::optional<std::string> perfusionArray;
  std::optional<double> perfusionReference, defectThreshold, varianceThreshold, minimumEdgeLength;
  std::optional<int> subdivisionCriterion;
  std::optional<double> interpolationErrorThreshold;
  std::optional<int> subdivisionEdge;
  std::optional<int> maximumSubdivisionLevel;
  bool relocatePoints = false;
  std::optional<double> relocationQualityFloor;
  bool perfusionError = false;
  bool noPerfusion = false;
  std::string writePerfusion;
  std::optional<double> phantomFWHM, phantomVoxelSize, phantomCounts, phantomDefectAngle,
    phantomDefectSeverity, phantomDefectTransmurality;
  std::optional<int> phantomMatrix;
  std::optional<vtkTypeUInt64> phantomNoise;
  std::optional<std::array<double, 3>> phantomDefectDirection;
};


std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string Extension(const std::string& path)
{
  return Lower(fs::path(path).extension().string());
}

bool IsPerfusionFile(const std::string& path)
{
  const std::string lower = Lower(path);
  for (const char* e : { ".vti", ".mha", ".mhd", ".nii", ".nii.gz", ".nrrd", ".nhdr" })
  {
    const std::string ext(e);
    if (lower.size() > ext.size() && lower.compare(lower.size() - ext.size(), ext.size(), ext) == 0)
      return true;
  }
  return false;
}

template <typename T>
T ParseInteger(const std::string& option, const std::string& text, T minimum, T maximum)
{
  T value{};
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value < minimum || value > maximum)
  {
    std::ostringstream message;
    message << "invalid value '" << text << "' for " << option << " (expected an integer in ["
            << minimum << ", " << maximum << "])";
    throw UsageError(message.str());
  }
  return value;
}

// One of a few named values of an option; the error lists them.
int ParseChoice(const std::string& option, const std::string& text,
  std::initializer_list<std::pair<const char*, int>> choices)
{
  std::string expected;
  std::size_t k = 0;
  for (const auto& choice : choices)
  {
    if (text == choice.first)
    {
      return choice.second;
    }
    expected += (k == 0 ? "" : (k + 1 == choices.size() ? " or " : ", ")) + std::string(choice.first);
    ++k;
  }
  throw UsageError("invalid value '" + text + "' for " + option + " (expected " + expected + ")");
}

double ParsePositive(const std::string& option, const std::string& text, double minimum, double maximum)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value) ||
    value < minimum || value > maximum)
  {
    std::ostringstream message;
    message << "invalid value '" << text << "' for " << option << " (expected a number in ["
            << minimum << ", " << maximum << "])";
    throw UsageError(message.str());
  }
  return value;
}

Options ParseCommandLine(int argc, char* argv[])
{
  Options o;
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    std::string name = args[i];
    std::optional<std::string> inlineValue; // --name=value
    if (name.rfind("--", 0) == 0 && name.find('=') != std::string::npos)
    {
      inlineValue = name.substr(name.find('=') + 1);
      name = name.substr(0, name.find('='));
    }
    auto value = [&]() -> std::string {
      if (inlineValue)
      {
        return *inlineValue;
      }
      if (i + 1 >= args.size())
      {
        throw UsageError("option " + name + " needs a value");
      }
      return args[++i];
    };
    auto flag = [&]() {
      if (inlineValue)
      {
        throw UsageError("option " + name + " takes no value");
      }
      return true;
    };

    if (name == "-h" || name == "--help")
      o.help = flag();
    else if (name == "--version")
      o.version = flag();
    else if (name == "--endo")
      o.endocardium = value();
    else if (name == "--epi")
      o.epicardium = value();
    else if (name == "--perfusion")
      o.perfusion = value();
    else if (name == "-o" || name == "--output")
      o.output = value();
    else if (name == "--front")
      o.front = value();
    else if (name == "--json")
      o.json = flag();
    else if (name == "--compression")
      o.compression = ParseChoice(name, value(),
        { { "lz4", vtkXMLWriterBase::LZ4 }, { "zlib", vtkXMLWriterBase::ZLIB },
          { "none", vtkXMLWriterBase::NONE } });
    else if (name == "--huge-pages")
      o.hugePages = static_cast<Options::HugePages>(ParseChoice(name, value(),
        { { "auto", static_cast<int>(Options::HugePages::Auto) },
          { "on", static_cast<int>(Options::HugePages::On) },
          { "off", static_cast<int>(Options::HugePages::Off) } }));
    else if (name == "--phantom")
      o.phantom = flag();
    else if (name == "--write-surfaces")
      o.surfacesDirectory = value();
    else if (name == "--method")
      o.method = ParseChoice(name, value(),
        { { "front", vtkMyocardiumMesher::ADVANCING_FRONT },
          { "delaunay", vtkMyocardiumMesher::DELAUNAY_THEN_FRONT } });
    else if (name == "--objective")
      o.objective = ParseChoice(name, value(),
        { { "paper", vtkMyocardiumMesher::DISTANCE_OVER_RADIUS_RATIO_SQUARED },
          { "inverse-radius-ratio", vtkMyocardiumMesher::INVERSE_RADIUS_RATIO } });
    else if (name == "--seed")
      o.seed = ParseInteger<vtkTypeUInt64>(name, value(), 0, std::numeric_limits<vtkTypeUInt64>::max());
    else if (name == "--max-steps")
      o.maximumNumberOfSteps = ParseInteger<vtkIdType>(name, value(),
        std::numeric_limits<vtkIdType>::min(), std::numeric_limits<vtkIdType>::max());
    else if (name == "--max-cavity-growth")
      o.maximumCavityGrowth = ParseInteger<int>(name, value(), 0, 1000);
    else if (name == "--max-tests-per-face")
      o.maximumTestsPerFace = ParseInteger<vtkIdType>(name, value(), 1, VTK_ID_MAX / 1000000);
    else if (name == "--max-front-wall-thickness")
      o.maximumFrontWallThickness = ParsePositive(name, value(), 0.0, 1e300);
    else if (name == "--no-improve")
      o.noImprove = true;
    else if (name == "--sliver-radius-ratio")
      o.sliverRadiusRatio = ParsePositive(name, value(), 0.0, 1.0);
    else if (name == "--max-edge-length")
      o.maximumEdgeLength = ParsePositive(name, value(), 0.0, 1e300);
    else if (name == "--target-dihedral-angle")
      o.targetDihedralAngle = ParsePositive(name, value(), 0.0, 60.0);
    else if (name == "--front-point-radius-ratio")
      o.frontPointRadiusRatio = ParsePositive(name, value(), 0.0, 1.0);
    else if (name == "--phantom-shape")
      o.phantomShape = ParseChoice(name, value(),
        { { "truncated", vtkLeftVentricleSource::TRUNCATED_ELLIPSOID },
          { "ellipsoid", vtkLeftVentricleSource::ELLIPSOID } });
    else if (name == "--phantom-scale")
      o.phantomScale = ParsePositive(name, value(), 1e-9, 1e9); // the source's clamp range
    else if (name == "--phantom-resolution")
      o.phantomResolution = ParseInteger<int>(name, value(), 3, 100000);
    else if (name == "--perfusion-array")
      o.perfusionArray = value();
    else if (name == "--perfusion-reference")
      o.perfusionReference = ParsePositive(name, value(), 1e-300, 1e300);
    else if (name == "--defect-threshold")
      o.defectThreshold = ParsePositive(name, value(), 0.0, 1000.0);
    else if (name == "--variance-threshold")
      o.varianceThreshold = ParsePositive(name, value(), -1e300, 1e300);
    else if (name == "--max-subdivision-level")
      o.maximumSubdivisionLevel = ParseInteger<int>(name, value(), 0, 30);
    else if (name == "--min-edge-length")
      o.minimumEdgeLength = ParsePositive(name, value(), 0.0, 1e300);
    else if (name == "--subdivision-criterion")
      o.subdivisionCriterion = ParseChoice(name, value(),
        { { "variance", vtkMyocardiumMesher::VERTEX_VARIANCE },
          { "interpolation-error", vtkMyocardiumMesher::INTERPOLATION_ERROR } });
    else if (name == "--subdivision-edge")
      o.subdivisionEdge = ParseChoice(name, value(),
        { { "longest", vtkMyocardiumMesher::LONGEST_EDGE },
          { "largest-error", vtkMyocardiumMesher::LARGEST_ERROR_EDGE } });
    else if (name == "--interpolation-error-threshold")
      o.interpolationErrorThreshold = ParsePositive(name, value(), 0.0, 1e300);
    else if (name == "--perfusion-error")
      o.perfusionError = flag();
    else if (name == "--relocate-points")
      o.relocatePoints = flag();
    else if (name == "--relocation-quality-floor")
      o.relocationQualityFloor = ParsePositive(name, value(), 0.0, 1.0);
    else if (name == "--no-perfusion")
      o.noPerfusion = flag();
    else if (name == "--write-perfusion")
      o.writePerfusion = value();
    else if (name == "--phantom-fwhm")
      o.phantomFWHM = ParsePositive(name, value(), 0.0, 1e9);
    else if (name == "--phantom-voxel-size")
      o.phantomVoxelSize = ParsePositive(name, value(), 1e-9, 1e9);
    else if (name == "--phantom-matrix")
      o.phantomMatrix = ParseInteger<int>(name, value(), 2, 1024);
    else if (name == "--phantom-noise")
      o.phantomNoise = ParseInteger<vtkTypeUInt64>(name, value(), 0, std::numeric_limits<vtkTypeUInt64>::max());
    else if (name == "--phantom-counts")
      o.phantomCounts = ParsePositive(name, value(), 0.0, 1e12);
    else if (name == "--phantom-defect-angle")
      o.phantomDefectAngle = ParsePositive(name, value(), 0.0, 180.0);
    else if (name == "--phantom-defect-severity")
      o.phantomDefectSeverity = ParsePositive(name, value(), 0.0, 100.0);
    else if (name == "--phantom-defect-transmurality")
      o.phantomDefectTransmurality = ParsePositive(name, value(), 0.0, 1.0);
    else if (name == "--phantom-defect-direction")
    {
      const std::string v = value();
      std::array<double, 3> d{};
      std::stringstream in(v);
      std::string item;
      int count = 0;
      while (std::getline(in, item, ','))
      {
        if (count < 3)
          d[count] = ParsePositive(name, item, -1e300, 1e300);
        ++count;
      }
      if (count != 3 || (d[0] == 0 && d[1] == 0 && d[2] == 0))
        throw UsageError("invalid value '" + v + "' for " + name + " (expected X,Y,Z, not all 0)");
      o.phantomDefectDirection = d;
    }
    else if (!name.empty() && name[0] == '-')
      throw UsageError("unknown option '" + args[i] + "'");
    else
      throw UsageError("unexpected argument '" + args[i] + "'");
  }
  if (o.help || o.version)
  {
    return o;
  }

  // Consistency, checked before anything is read so that a typo costs no meshing time.
  const bool anyPhantomOption = o.phantomShape || o.phantomScale || o.phantomResolution ||
    !o.surfacesDirectory.empty() || o.phantomFWHM || o.phantomVoxelSize || o.phantomMatrix ||
    o.phantomNoise || o.phantomCounts || o.phantomDefectAngle || o.phantomDefectSeverity ||
    o.phantomDefectTransmurality || o.phantomDefectDirection || o.noPerfusion;
  if (o.phantom)
  {
    if (!o.endocardium.empty() || !o.epicardium.empty())
      throw UsageError("--phantom replaces --endo/--epi: give one or the other");
  }
  else
  {
    if (anyPhantomOption)
      throw UsageError("--phantom-shape, --phantom-scale, --phantom-resolution, --write-surfaces, the other --phantom-* options and --no-perfusion need --phantom");
    if (o.endocardium.empty() || o.epicardium.empty())
      throw UsageError("both --endo and --epi are required (or --phantom)");
  }
  if (o.output.empty())
    throw UsageError("the output file is required (-o OUT.vtu)");
  const std::string outputExtension = Extension(o.output);
  if (outputExtension != ".vtu" && outputExtension != ".vtk")
    throw UsageError("unsupported output extension for '" + o.output + "' (expected .vtu or .vtk)");
  if (!o.front.empty() && Extension(o.front) != ".vtp" && Extension(o.front) != ".vtk")
    throw UsageError("unsupported extension for --front '" + o.front + "' (expected .vtp or .vtk)");
  for (const std::string* surface : { &o.endocardium, &o.epicardium })
  {
    const std::string e = Extension(*surface);
    if (!surface->empty() && e != ".vtp" && e != ".vtk" && e != ".stl" && e != ".ply" && e != ".obj")
      throw UsageError("unsupported surface format '" + *surface +
        "' (expected .vtp, .vtk, .stl, .ply or .obj)");
  }
  if (!o.perfusion.empty() && !IsPerfusionFile(o.perfusion))
    throw UsageError("unsupported perfusion format '" + o.perfusion +
      "' (expected .vti, .mha, .mhd, .nii, .nii.gz, .nrrd or .nhdr)");
  if (!o.writePerfusion.empty() && Extension(o.writePerfusion) != ".vti")
    throw UsageError("unsupported extension for --write-perfusion '" + o.writePerfusion + "' (expected .vti)");
  if (o.noPerfusion && !o.perfusion.empty())
    throw UsageError("--no-perfusion and --perfusion contradict each other");
  return o;
}

// Splits VTK's "ERROR: In /path/file.cxx, line 42\nvtkClass (0x1234): text\n\n" into the class
// name ("vtkClass", empty if absent) and the text.
std::pair<std::string, std::string> SplitVTKMessage(std::string s)
{
  static const std::regex location(R"(^(ERROR|Warning|Generic Warning|Debug): In [^\n]*\n)");
  static const std::regex object(R"(^([A-Za-z_][A-Za-z0-9_:]*) \((0x[0-9a-fA-F]+|nullptr)\): )");
  s = std::regex_replace(s, location, "", std::regex_constants::format_first_only);
  std::string className;
  std::smatch match;
  if (std::regex_search(s, match, object))
  {
    className = match[1];
    s = match.suffix();
  }
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
    s.pop_back();
  return { className, s };
}

// Collects the vtkErrorMacro/vtkWarningMacro text of the objects it observes. An observed object
// does not print its errors itself, so this is also what keeps VTK's raw "ERROR: In file, line"
// blocks off the terminal: the messages are reported once, cleaned, by main().
class MessageCollector : public vtkCommand
{
public:
  static MessageCollector* New() { return new MessageCollector; }

  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    const std::string text =
      SplitVTKMessage(callData ? static_cast<const char*>(callData) : "").second;
    if (event == vtkCommand::ErrorEvent)
      this->Errors.push_back(text);
    else
      std::cerr << "myomesh: warning: " << text << "\n";
  }

  void Observe(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }

  std::string Joined() const
  {
    std::string all;
    for (const std::string& e : this->Errors)
      all += (all.empty() ? "" : "\n") + e;
    return all;
  }

  std::vector<std::string> Errors;
};

// Messages of objects nobody observes (a reader's internal XML parser, a helper filter inside the
// mesher): one cleaned line each on stderr, never on stdout, which may be carrying JSON. The
// failure itself is still decided, and reported, by whoever observes the owning algorithm.
class StderrOutputWindow : public vtkOutputWindow
{
public:
  static StderrOutputWindow* New() { return new StderrOutputWindow; }
  vtkTypeMacro(StderrOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override { std::cerr << text; }
  void DisplayErrorText(const char* text) override { Print("", text); }
  void DisplayWarningText(const char* text) override { Print("warning: ", text); }
  void DisplayGenericWarningText(const char* text) override { Print("warning: ", text); }
  void DisplayDebugText(const char* text) override { Print("debug: ", text); }

private:
  static void Print(const char* kind, const char* text)
  {
    const auto [className, message] = SplitVTKMessage(text ? text : "");
    std::cerr << "myomesh: " << kind << (className.empty() ? "" : className + ": ") << message
              << "\n";
  }
};

// Checks a file before handing it to a VTK reader: VTK readers say little about a missing or empty
// file (or nothing at all, e.g. vtkSTLReader on an empty file gives an empty surface).
void CheckReadable(const std::string& path, const std::string& what)
{
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw RunError("cannot read the " + what + " '" + path + "': no such file");
  if (!fs::is_regular_file(path, ec))
    throw RunError("cannot read the " + what + " '" + path + "': not a regular file");
  if (!std::ifstream(path, std::ios::binary))
    throw RunError("cannot read the " + what + " '" + path + "': permission denied or unreadable");
  if (fs::file_size(path, ec) == 0)
    throw RunError("the " + what + " file '" + path + "' is empty");
}

// The optional readers' module (myomesh_readers.cxx): STL, OBJ and PLY surfaces, MetaImage, NRRD
// and NIfTI images; the .vtp, .vtk and .vti readers are linked. Loaded with the first file that
// needs it, from the libraries' directory next to the executable's (bin/../lib, in the build
// tree and in an install), else by name through the RUNPATH; a module of another version is
// refused (LD_LIBRARY_PATH could bring one from another build).
void* ReadersModule(std::string& why)
{
  static void* module = nullptr;
  static std::string error;
  static bool tried = false;
  if (!tried)
  {
    tried = true;
    std::vector<std::string> candidates;
    std::error_code ec;
    const fs::path executable = fs::read_symlink("/proc/self/exe", ec);
    if (!ec)
    {
      candidates.push_back(
        (executable.parent_path() / ".." / MYOMESH_LIBDIR / MYOMESH_READERS_MODULE).string());
    }
    candidates.emplace_back(MYOMESH_READERS_MODULE);
    for (const std::string& candidate : candidates)
    {
      module = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (module)
      {
        break;
      }
      const char* reason = dlerror();
      error = reason ? reason : "unknown error";
    }
    using Version = const char* (*)();
    const auto version =
      module ? reinterpret_cast<Version>(dlsym(module, "myomesh_readers_version")) : nullptr;
    if (module && (!version || std::string(version()) != MYOMESH_VERSION))
    {
      error = std::string("it is version ") + (version ? version() : "unknown") + ", myomesh is " +
        MYOMESH_VERSION;
      module = nullptr;
    }
  }
  why = error;
  return module;
}

// A symbol of the readers' module, or a RunError naming the file that needed it.
void* ReadersSymbol(const char* name, const std::string& path)
{
  std::string why;
  void* module = ReadersModule(why);
  void* symbol = module ? dlsym(module, name) : nullptr;
  if (!symbol)
  {
    throw RunError("cannot read '" + path + "': the readers module " MYOMESH_READERS_MODULE
      " could not be loaded (" + (module ? std::string("no ") + name + " in it" : why) + ")");
  }
  return symbol;
}

vtkSmartPointer<vtkAlgorithm> NewOptionalReader(const char* kind, const std::string& path)
{
  using NewReader = vtkAlgorithm* (*)(const char*, const char*);
  const auto newReader = reinterpret_cast<NewReader>(ReadersSymbol("myomesh_new_reader", path));
  vtkAlgorithm* reader = newReader(kind, path.c_str());
  if (!reader)
  {
    throw RunError(std::string("cannot read '") + path + "': no " + kind + " reader");
  }
  return vtkSmartPointer<vtkAlgorithm>::Take(reader);
}

// The NIfTI reader's sform, else its qform (row-major); false if it has neither.
bool NiftiMatrix(vtkAlgorithm* reader, const std::string& path, double m[16])
{
  using Matrix = bool (*)(vtkAlgorithm*, double*);
  return reinterpret_cast<Matrix>(ReadersSymbol("myomesh_nifti_matrix", path))(reader, m);
}

vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path, const std::string& what)
{
  CheckReadable(path, what);
  const std::string extension = Extension(path);
  // The readers share only vtkAlgorithm (the XML and legacy ones are not vtkPolyDataAlgorithms).
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".vtp")
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (extension == ".vtk")
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(path.c_str());
    if (!r->IsFilePolyData())
      throw RunError("the " + what + " '" + path + "' is not a legacy VTK polydata file");
    reader = r;
  }
  else // .stl, .ply or .obj; the extension was checked with the command line
  {
    reader = NewOptionalReader(extension.c_str() + 1, path);
  }

  vtkNew<MessageCollector> messages, executiveMessages;
  messages->Observe(reader);
  executiveMessages->Observe(reader->GetExecutive());
  reader->Update();
  if (!messages->Errors.empty() || !executiveMessages->Errors.empty() || reader->GetErrorCode() != 0)
  {
    const std::string detail = messages->Errors.empty() ? "read error" : messages->Joined();
    throw RunError("cannot read the " + what + " '" + path + "': " + detail);
  }
  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  // Polygons and triangle strips are what the mesher reads (it triangulates both).
  if (!surface || surface->GetNumberOfPoints() == 0 ||
    surface->GetNumberOfPolys() + surface->GetNumberOfStrips() == 0)
    throw RunError("the " + what + " '" + path + "' is empty (no points or no polygons)");
  return surface;
}

// The image in world coordinates. .vti (origin, spacing and, VTK >= 9, direction from the file),
// MetaImage (vtkMetaImageReader: origin and spacing; its TransformMatrix is not read), NRRD
// (vtkNrrdReader: origin and spacing), NIfTI (vtkNIFTIImageReader gives index * spacing and a
// qform/sform matrix to the scanner's RAS frame: the sform, else the qform, becomes origin and
// direction here).
vtkSmartPointer<vtkImageData> ReadPerfusion(const std::string& path)
{
  CheckReadable(path, "perfusion image");
  const std::string lower = Lower(path);
  auto endsWith = [&lower](const std::string& e) {
    return lower.size() > e.size() && lower.compare(lower.size() - e.size(), e.size(), e) == 0;
  };
  vtkSmartPointer<vtkAlgorithm> reader;
  bool nifti = false;
  if (endsWith(".vti"))
  {
    auto r = vtkSmartPointer<vtkXMLImageDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (endsWith(".mha") || endsWith(".mhd"))
  {
    reader = NewOptionalReader("mha", path);
  }
  else if (endsWith(".nrrd") || endsWith(".nhdr"))
  {
    reader = NewOptionalReader("nrrd", path);
  }
  else
  {
    reader = NewOptionalReader("nifti", path);
    nifti = true;
  }
  vtkNew<MessageCollector> messages, executiveMessages;
  messages->Observe(reader);
  executiveMessages->Observe(reader->GetExecutive());
  reader->Update();
  if (!messages->Errors.empty() || !executiveMessages->Errors.empty() || reader->GetErrorCode() != 0)
    throw RunError("cannot read the perfusion image '" + path + "': " +
      (messages->Errors.empty() ? std::string("read error") : messages->Joined()));
  vtkSmartPointer<vtkImageData> image = vtkSmartPointer<vtkImageData>::New();
  if (auto* read = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0)))
    image->ShallowCopy(read);
  if (image->GetNumberOfPoints() == 0 || !image->GetPointData()->GetScalars())
    throw RunError("the perfusion image '" + path + "' is empty");
  double m[16];
  if (nifti && NiftiMatrix(reader, path, m))
  {
    // world = M (origin + index * spacing); the reader's origin is the data origin.
    double o[3];
    image->GetOrigin(o);
    const double in[4] = { o[0], o[1], o[2], 1.0 };
    double out[4];
    vtkMatrix4x4::MultiplyPoint(m, in, out);
    image->SetOrigin(out[0], out[1], out[2]);
    double d[9];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        d[3 * i + j] = m[4 * i + j];
    image->SetDirectionMatrix(d);
  }
  return image;
}

// The compressor of an XML writer (a vtkXMLWriterBase::CompressorType).
void SetCompression(vtkXMLWriterBase* writer, int compression)
{
  writer->SetCompressorType(compression);
  // zlib's fastest level: the default (5) spent 6 % of the shared ico-xl's whole run
  // compressing, for files only a few percent smaller. LZ4's level 9 made the smallest of its
  // files (q12: 5.2 MB against 5.4 at level 5, written as fast).
  writer->SetCompressionLevel(compression == vtkXMLWriterBase::LZ4 ? 9 : 1);
}

// Writes with a writer chosen by extension; removes a half-written file on failure.
void WriteData(vtkDataObject* data, const std::string& path, bool unstructured, int compression)
{
  // The legacy writers (vtkWriter) and the XML ones (vtkXMLWriter) share only vtkAlgorithm.
  vtkSmartPointer<vtkAlgorithm> writer;
  std::function<int()> write;
  if (Extension(path) == ".vtk")
  {
    vtkSmartPointer<vtkDataWriter> legacy;
    if (unstructured)
      legacy = vtkSmartPointer<vtkUnstructuredGridWriter>::New();
    else
      legacy = vtkSmartPointer<vtkPolyDataWriter>::New();
    legacy->SetFileName(path.c_str());
    legacy->SetFileTypeToBinary();
    write = [legacy]() { return legacy->Write(); };
    writer = legacy;
  }
  else
  {
    vtkSmartPointer<vtkXMLWriter> xml;
    if (unstructured)
      xml = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    else
      xml = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    xml->SetFileName(path.c_str());
    SetCompression(xml, compression);
    // Raw appended data, as ParaView writes it: base64 made the shared ico-xl's file a third
    // larger (8.5 MB against 6.4) and its writing a quarter slower.
    xml->EncodeAppendedDataOff();
    write = [xml]() { return xml->Write(); };
    writer = xml;
  }
  writer->SetInputDataObject(data);

  vtkNew<MessageCollector> messages, executiveMessages;
  messages->Observe(writer);
  executiveMessages->Observe(writer->GetExecutive());
  const int ok = write();
  if (!ok || !messages->Errors.empty() || !executiveMessages->Errors.empty())
  {
    std::error_code ec;
    fs::remove(path, ec);
    throw RunError("cannot write '" + path + "'" +
      (messages->Errors.empty() ? std::string() : ": " + messages->Joined()));
  }
}

void WriteImage(vtkImageData* image, const std::string& path, int compression)
{
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetFileName(path.c_str());
  SetCompression(writer, compression);
  writer->SetInputData(image);
  vtkNew<MessageCollector> messages;
  messages->Observe(writer);
  if (!writer->Write() || !messages->Errors.empty())
  {
    std::error_code ec;
    fs::remove(path, ec);
    throw RunError("cannot write '" + path + "'" +
      (messages->Errors.empty() ? std::string() : ": " + messages->Joined()));
  }
}

// ---- summary -------------------------------------------------------------------------------

std::string JsonString(const std::string& s)
{
  std::string out = "\"";
  for (const char c : s)
  {
    switch (c)
    {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          out += buffer;
        }
        else
          out += c;
    }
  }
  return out + "\"";
}

// Shortest text that reads back to the same double; JSON has no NaN or infinity: null.
std::string JsonNumber(double value)
{
  if (!std::isfinite(value))
    return "null";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string JsonValue(vtkAbstractArray* array)
{
  const int components = array->GetNumberOfComponents();
  const int type = array->GetDataType();
  const bool numeric = vtkDataArray::SafeDownCast(array) != nullptr;
  const bool real = type == VTK_FLOAT || type == VTK_DOUBLE;
  std::vector<std::string> values;
  for (int c = 0; c < components; ++c)
  {
    const vtkVariant v = array->GetVariantValue(c); // tuple 0, component c
    if (!numeric)
      values.push_back(JsonString(v.ToString()));
    else if (real)
      values.push_back(JsonNumber(v.ToDouble()));
    // Integers stay exact (a 64-bit count must not pass through a double).
    else if (type == VTK_UNSIGNED_LONG || type == VTK_UNSIGNED_LONG_LONG)
      values.push_back(std::to_string(v.ToUnsignedLongLong()));
    else
      values.push_back(std::to_string(v.ToLongLong()));
  }
  if (components == 1)
    return values[0];
  std::string out = "[";
  for (std::size_t k = 0; k < values.size(); ++k)
    out += (k ? ", " : "") + values[k];
  return out + "]";
}

// Ordered key -> JSON value pairs; a later Set of the same key replaces the value in place.
class Summary
{
public:
  void Set(const std::string& key, const std::string& json)
  {
    for (auto& entry : this->Entries)
      if (entry.first == key)
      {
        entry.second = json;
        return;
      }
    this->Entries.emplace_back(key, json);
  }
  std::string Json() const
  {
    std::string out = "{\n";
    for (std::size_t k = 0; k < this->Entries.size(); ++k)
      out += "  " + JsonString(this->Entries[k].first) + ": " + this->Entries[k].second +
        (k + 1 < this->Entries.size() ? ",\n" : "\n");
    return out + "}\n";
  }
  std::vector<std::pair<std::string, std::string>> Entries;
};

Summary Summarize(vtkUnstructuredGrid* mesh, const std::string& output, const std::string& front,
  double seconds)
{
  Summary summary;
  // Every single-tuple field-data array, whatever the filter chooses to report.
  if (vtkFieldData* fields = mesh->GetFieldData())
  {
    for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = fields->GetAbstractArray(a);
      if (array && array->GetName() && array->GetNumberOfTuples() == 1 &&
        array->GetNumberOfComponents() >= 1)
        summary.Set(array->GetName(), JsonValue(array));
    }
  }
  summary.Set("output", JsonString(output));
  if (!front.empty())
    summary.Set("front", JsonString(front));
  summary.Set("seconds", JsonNumber(seconds));
  summary.Set("hugePages", myomesh_cli::HugePagesRequested() ? "true" : "false");
  summary.Set("outputPoints", std::to_string(mesh->GetNumberOfPoints()));
  summary.Set("outputCells", std::to_string(mesh->GetNumberOfCells()));
  return summary;
}

// The same field data for people: "name value" pairs, 4 significant digits, wrapped lines.
void PrintFieldData(vtkFieldData* fields, std::ostream& os)
{
  if (!fields)
    return;
  std::string line = " ";
  for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fields->GetAbstractArray(a);
    if (!array || !array->GetName() || array->GetNumberOfTuples() != 1)
      continue;
    std::ostringstream item;
    item << " " << array->GetName();
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      const vtkVariant v = array->GetVariantValue(c);
      const int type = array->GetDataType();
      if (type == VTK_FLOAT || type == VTK_DOUBLE)
        item << " " << std::setprecision(4) << v.ToDouble();
      else
        item << " " << v.ToString();
    }
    if (line.size() > 1 && line.size() + item.str().size() > 100)
    {
      os << line << "\n";
      line = " ";
    }
    line += item.str() + (a + 1 < fields->GetNumberOfArrays() ? "," : "");
  }
  if (line.size() > 1)
    os << line << "\n";
}

// ---- the run ---------------------------------------------------------------------------------

// The phantom's resolutions from the single --phantom-resolution knob, keeping the proportions of
// the source's defaults so that endocardial and epicardial triangles stay of similar size.
void SetPhantomResolution(vtkLeftVentricleSource* source, int n)
{
  const double base = source->GetEndocardialCircumferentialResolution();
  auto scaled = [&](int defaultValue, int minimum) {
    return std::max(minimum, static_cast<int>(std::lround(n * defaultValue / base)));
  };
  const int endoLong = scaled(source->GetEndocardialLongitudinalResolution(), 2);
  const int epiCirc = scaled(source->GetEpicardialCircumferentialResolution(), 3);
  const int epiLong = scaled(source->GetEpicardialLongitudinalResolution(), 2);
  source->SetEndocardialCircumferentialResolution(n);
  source->SetEndocardialLongitudinalResolution(endoLong);
  source->SetEpicardialCircumferentialResolution(epiCirc);
  source->SetEpicardialLongitudinalResolution(epiLong);
}

// From this many input triangles --huge-pages auto restarts with huge pages. Below it the gain
// is small and the larger peak can pass TetGen's (the shared land-l, 18 800 triangles: 47.5 ->
// 49.4 MB against TetGen's 47; the benchmark's land-l, 32 000: 53 -> 55 against 67).
constexpr vtkIdType HugePageTriangles = 25000;

// The triangles the mesher will make of a surface's polygons and strips (n - 2 of each).
vtkIdType Triangles(vtkPolyData* surface)
{
  vtkIdType triangles = 0;
  for (vtkCellArray* cells : { surface->GetPolys(), surface->GetStrips() })
  {
    if (cells)
    {
      triangles += cells->GetNumberOfConnectivityIds() - 2 * cells->GetNumberOfCells();
    }
  }
  return triangles;
}

// Holds what is written to std::cerr while it lives, and writes it out when it goes, unless the
// process image is replaced first (the new one writes it again).
class HeldErrorStream
{
public:
  HeldErrorStream()
    : Saved(std::cerr.rdbuf(this->Held.rdbuf()))
  {
  }
  HeldErrorStream(const HeldErrorStream&) = delete;
  HeldErrorStream& operator=(const HeldErrorStream&) = delete;
  ~HeldErrorStream()
  {
    std::cerr.rdbuf(this->Saved);
    std::cerr << this->Held.str();
  }

private:
  std::ostringstream Held;
  std::streambuf* Saved;
};

int Run(const Options& o, char* argv[])
{
  vtkSmartPointer<vtkPolyData> endocardium, epicardium;
  vtkSmartPointer<vtkImageData> phantomPerfusion;
  if (o.phantom)
  {
    vtkNew<vtkLeftVentricleSource> source;
    if (o.phantomFWHM)
      source->SetPerfusionFWHM(*o.phantomFWHM);
    if (o.phantomVoxelSize)
      source->SetPerfusionVoxelSize(*o.phantomVoxelSize);
    if (o.phantomMatrix)
      source->SetPerfusionDimension(*o.phantomMatrix);
    if (o.phantomNoise)
    {
      source->PoissonNoiseOn();
      source->SetNoiseSeed(*o.phantomNoise);
    }
    if (o.phantomCounts)
      source->SetMyocardialUptake(*o.phantomCounts);
    if (o.phantomDefectAngle)
      source->SetDefectAngle(*o.phantomDefectAngle);
    if (o.phantomDefectSeverity)
      source->SetDefectSeverity(*o.phantomDefectSeverity);
    if (o.phantomDefectTransmurality)
      source->SetDefectTransmurality(*o.phantomDefectTransmurality);
    if (o.phantomDefectDirection)
      source->SetDefectDirection(o.phantomDefectDirection->data());
    if (o.phantomShape)
      source->SetShape(*o.phantomShape);
    if (o.phantomScale)
      source->SetScale(*o.phantomScale);
    if (o.phantomResolution)
      SetPhantomResolution(source, *o.phantomResolution);
    vtkNew<MessageCollector> messages, executiveMessages;
    messages->Observe(source);
    executiveMessages->Observe(source->GetExecutive());
    source->Update();
    if (!messages->Errors.empty() || !executiveMessages->Errors.empty())
      throw RunError("the phantom could not be built" +
        (messages->Errors.empty() ? std::string() : ": " + messages->Joined()));
    endocardium = source->GetEndocardium();
    epicardium = source->GetEpicardium();
    if (!o.noPerfusion)
      phantomPerfusion = source->GetPerfusion();
    if (!o.surfacesDirectory.empty())
    {
      std::error_code ec;
      fs::create_directories(o.surfacesDirectory, ec);
      if (ec)
        throw RunError("cannot create the directory '" + o.surfacesDirectory + "': " + ec.message());
      const fs::path directory(o.surfacesDirectory);
      WriteData(endocardium, (directory / "endo.vtp").string(), false, o.compression);
      WriteData(epicardium, (directory / "epi.vtp").string(), false, o.compression);
    }
  }
  else
  {
    {
      HeldErrorStream held;
      endocardium = ReadSurface(o.endocardium, "endocardium");
      epicardium = ReadSurface(o.epicardium, "epicardium");
      const vtkIdType triangles = Triangles(endocardium) + Triangles(epicardium);
      if ((o.hugePages == Options::HugePages::On ||
            (o.hugePages == Options::HugePages::Auto && triangles >= HugePageTriangles)) &&
        myomesh_cli::HugePagesWouldHelp())
      {
        myomesh_cli::RunAgainWithHugePages(argv);
      }
    }
  }

  vtkNew<vtkMyocardiumMesher> mesher;
  mesher->SetEndocardiumData(endocardium);
  mesher->SetEpicardiumData(epicardium);
  vtkSmartPointer<vtkImageData> perfusion = phantomPerfusion;
  if (!o.perfusion.empty())
    perfusion = ReadPerfusion(o.perfusion);
  if (perfusion)
  {
    mesher->SetPerfusionData(perfusion);
    if (!o.writePerfusion.empty())
      WriteImage(perfusion, o.writePerfusion, o.compression);
  }
  else if (!o.writePerfusion.empty())
    throw RunError("--write-perfusion: there is no perfusion image (give --perfusion or --phantom)");
  if (o.perfusionArray)
    mesher->SetPerfusionArrayName(o.perfusionArray->c_str());
  if (o.perfusionReference)
    mesher->SetPerfusionReference(*o.perfusionReference);
  if (o.defectThreshold)
    mesher->SetDefectThreshold(*o.defectThreshold);
  if (o.varianceThreshold)
    mesher->SetPerfusionVarianceThreshold(*o.varianceThreshold);
  if (o.maximumSubdivisionLevel)
    mesher->SetMaximumSubdivisionLevel(*o.maximumSubdivisionLevel);
  if (o.minimumEdgeLength)
    mesher->SetMinimumEdgeLength(*o.minimumEdgeLength);
  if (o.subdivisionCriterion)
    mesher->SetSubdivisionCriterion(*o.subdivisionCriterion);
  if (o.interpolationErrorThreshold)
    mesher->SetInterpolationErrorThreshold(*o.interpolationErrorThreshold);
  if (o.subdivisionEdge)
    mesher->SetSubdivisionEdge(*o.subdivisionEdge);
  mesher->SetComputePerfusionError(o.perfusionError);
  mesher->SetRelocateInteriorPoints(o.relocatePoints);
  if (o.relocationQualityFloor)
    mesher->SetRelocationQualityFloor(*o.relocationQualityFloor);
  if (o.method)
    mesher->SetMethod(*o.method);
  if (o.objective)
    mesher->SetObjective(*o.objective);
  if (o.seed)
    mesher->SetSeed(*o.seed);
  if (o.maximumNumberOfSteps)
    mesher->SetMaximumNumberOfSteps(*o.maximumNumberOfSteps);
  if (o.maximumCavityGrowth)
    mesher->SetMaximumCavityGrowth(*o.maximumCavityGrowth);
  if (o.maximumTestsPerFace)
    mesher->SetMaximumTestsPerFace(*o.maximumTestsPerFace);
  if (o.maximumFrontWallThickness)
    mesher->SetMaximumFrontWallThickness(*o.maximumFrontWallThickness);
  if (o.frontPointRadiusRatio)
    mesher->SetFrontPointRadiusRatio(*o.frontPointRadiusRatio);
  if (o.maximumEdgeLength)
    mesher->SetMaximumEdgeLength(*o.maximumEdgeLength);
  if (o.targetDihedralAngle)
    mesher->SetTargetDihedralAngle(*o.targetDihedralAngle);
  if (o.noImprove)
    mesher->SetImproveQuality(false);
  if (o.sliverRadiusRatio)
    mesher->SetSliverRadiusRatio(*o.sliverRadiusRatio);

  // The filter's vtkErrorMacro text is the diagnosis; the executive only adds "returned failure
  // for request" with a dump of the request, so its errors just mark the failure.
  vtkNew<MessageCollector> filterMessages, executiveMessages;
  filterMessages->Observe(mesher);
  executiveMessages->Observe(mesher->GetExecutive());

  const auto start = std::chrono::steady_clock::now();
  mesher->Update();
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  if (!filterMessages->Errors.empty())
    throw RunError(filterMessages->Joined());
  if (!executiveMessages->Errors.empty() || mesher->GetErrorCode() != 0)
    throw RunError("vtkMyocardiumMesher failed without a message");
  if (!mesh || mesh->GetNumberOfCells() == 0)
    throw RunError("vtkMyocardiumMesher produced no tetrahedra");

  WriteData(mesh, o.output, true, o.compression);

  // Port 1 holds the front only when MaximumNumberOfSteps stopped the run.
  std::string frontWritten;
  auto* front = vtkPolyData::SafeDownCast(mesher->GetOutputDataObject(1));
  const bool stoppedEarly = front && front->GetNumberOfCells() > 0;
  if (!o.front.empty())
  {
    if (stoppedEarly)
    {
      WriteData(front, o.front, false, o.compression);
      frontWritten = o.front;
    }
    else
      std::cerr << "myomesh: note: the run completed, no front to write to '" << o.front << "'\n";
  }

  // The phantom's truth next to the measurement.
  if (perfusion && perfusion == phantomPerfusion && perfusion->GetFieldData())
  {
    vtkFieldData* truth = perfusion->GetFieldData();
    for (int a = 0; a < truth->GetNumberOfArrays(); ++a)
      if (vtkAbstractArray* array = truth->GetAbstractArray(a))
        mesh->GetFieldData()->AddArray(array);
  }
  if (o.json)
    std::cout << Summarize(mesh, o.output, frontWritten, seconds).Json();
  else
  {
    std::cout << "myomesh: wrote " << o.output << " (" << mesh->GetNumberOfPoints() << " points, "
              << mesh->GetNumberOfCells() << " tetrahedra) in " << seconds << " s"
              << (stoppedEarly ? ", stopped early by --max-steps" : "") << "\n";
    if (!frontWritten.empty())
      std::cout << "  front: " << frontWritten << "\n";
    PrintFieldData(mesh->GetFieldData(), std::cout);
  }
  return EXIT_SUCCESS;
}
}

int main(int argc, char* argv[])
{
  vtkNew<StderrOutputWindow> outputWindow;
  vtkOutputWindow::SetInstance(outputWindow);
  // vtkLogger would print each unobserved error a second time, in colour.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);

  Options options;
  try
  {
    options = ParseCommandLine(argc, argv);
  }
  catch (const UsageError& e)
  {
    std::cerr << "myomesh: error: " << e.what() << "\nTry 'myomesh --help' for the usage.\n";
    return 2;
  }
  if (options.help)
  {
    std::cout << Usage;
    return EXIT_SUCCESS;
  }
  if (options.version)
  {
    std::cout << "myomesh " << MYOMESH_VERSION << " (VTK " << vtkVersion::GetVTKVersion() << ")\n";
    return EXIT_SUCCESS;
  }

  try
  {
    return Run(options, argv);
  }
  catch (const RunError& e)
  {
    std::cerr << "myomesh: error: " << e.what() << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "myomesh: error: " << e.what() << "\n";
  }
  return EXIT_FAILURE;
}

// The narrow interface of the meshing core: a prepared shell in, a tetrahedral mesh out.
#pragma once

#include "ShellPreparation.h"
#include "Types.h"

#include <functional>

namespace myomesh
{
// The node-selection criterion of the advancing front; the smallest value wins.
enum class Objective : std::uint8_t
{
  DistanceOverRadiusRatioSquared = 0, // the paper's: DistPlane / RadiusRatio^2
  InverseRadiusRatio = 1              // scale-invariant: 1 / RadiusRatio
};

// How the volume is filled before the cavities are closed.
enum class Method : std::uint8_t
{
  // The paper's: one tetrahedron, then the front grows through the adjacency of what is built.
  AdvancingFront = 0,
  // The cells of the Delaunay tetrahedralization of the surface points that lie in the shell
  // first, after the shell edges it misses are put back by edge removals and, where those do not
  // suffice, interior points (all the cells inside when every shell face came back, else all but
  // those at a missing face, else those a front would accept: restriction (b), no folds, no
  // overlap with the frontier); the front then starts from every face they leave open. Much
  // faster on walls several elements thick, and it does not leave the seams where two arms of a
  // front meet.
  DelaunayThenFront = 1
};

struct MesherOptions
{
  Method method = Method::AdvancingFront;
  Objective objective = Objective::DistanceOverRadiusRatioSquared;
  // Picks the epicardial triangle of the initial tetrahedron (deterministically).
  std::uint64_t seed = 0;
  // Stop after this many tetrahedra (< 0: no limit). The result is then a partial mesh.
  Id maximumNumberOfSteps = -1;
  // Record the front (and the active face with its candidates) when stopping early.
  bool recordFront = false;
  // How many times a cavity may be grown by absorbing neighbouring tetrahedra before giving up.
  int maximumCavityGrowth = 8;
  // The front places a new interior point where the best existing node would give a tet with a
  // radius ratio below this: walls thicker than the triangles are wide cannot be filled from the
  // surface nodes alone. 0 gives the paper's pure method (points only in cavities).
  double frontPointRadiusRatio = 0.1;
  // A new front face keeps this fraction of the active face's longest edge away from frontier
  // vertices that are not its own (0: no test): passing closer leaves cracks.
  double frontClearance = 0.05;
  // The flattest tet (radius ratio) the cavity stage, the Delaunay start and the front's last
  // look at a face accept (the orientation is always checked exactly). Only the cavity stage's
  // last resort, where nothing else closes a small cavity, goes below it (MesherStats::
  // lastResortTets; the sliver pass after meshing repairs those tets where it can).
  double flatRadiusRatio = 1e-6;
  // Repeat a failed run with other starting triangles and clearances (a fixed sequence), then
  // with the other method, then (last) with flatRadiusRatio the smallest positive double.
  bool retryFailedRuns = true;
  // With retryFailedRuns and the front first: where the wall is more than this many surface
  // edges thick (WallThicknessInEdges, WallThickness.h) the front's runs are skipped and the
  // Delaunay start comes first (MeshShell). Above 4 edges the front's first run failed on 27 of
  // 29 pairs, and the Delaunay start after it gave the mesh it gives at once. 0: never.
  double maximumFrontWallThickness = 4.0;
  // Work budget of one run, in candidate tests (a candidate node judged against the restrictions,
  // or one intersection test) per input face (at least 250 faces): past it the run fails and the
  // next variant starts. Successful runs take 40 to 2000 per face (thin 40, the shared ico-m 1074,
  // the benchmark's ico-m between 1500 and 2000); failing ones go on for many thousands, and
  // every test past the budget is time before the next variant (the front alone on the shared
  // ico-l: 50.9 s at 4000, 33.8 s at 2000, 81.3 % and 78.6 % of the volume filled; its Delaunay
  // start takes 1.6 s). It keeps an input the mesher cannot handle from running on for an hour
  // or more, and being a count, not a clock, it gives the same outcome on every machine. A run
  // that stalls (FrontMesher::CheckProgress) fails before spending it all.
  Id maximumTestsPerFace = 2000;
  // 2-3 and 3-2 flips and edge removal on the finished mesh, worst tet first (never touching the
  // boundary), and smoothing of the interior points; false gives the paper's output as the front
  // and the cavities left it (but for tets flatter than flatRadiusRatio, see sliverRadiusRatio).
  bool improveQuality = true;
  // With improveQuality, a tet still below this radius ratio after the flips gets an interior
  // point of its own (SliverRemoval.h; 0: none). A tet flatter than flatRadiusRatio is repaired
  // in any case, also in the paper's output: by flips of those tets alone, else with a point.
  double sliverRadiusRatio = 0.01;
  // Above 0: after meshing, interior edges longer than this are bisected, longest first, until
  // none is (EdgeSplitting.h), before the flips and the smoothing; the surfaces are not touched.
  // 0 (default): the paper's minimal mesh, interior points only where the front, a cavity, the
  // boundary recovery or a sliver needs one.
  double maximumEdgeLength = 0.0;
  // Above 0 (degrees), with improveQuality: the shell is meshed again by the Delaunay start with
  // lattice points through the wall (WallPoints.h), and after the sliver points, tets with a
  // smaller dihedral angle get interior points (Delaunay refinement, QualityRefinement.h); the
  // surfaces are not touched. 0 (default): none.
  double targetDihedralAngle = 0.0;
  // The Delaunay start puts back the shell edges its cells miss (BoundaryRecovery.h) before it
  // keeps the cells inside; false keeps only the Delaunay cells themselves (a retry variant).
  bool recoverBoundary = true;
  // The recovered Delaunay start's tetrahedralization (recoverBoundary; the plain start and the
  // cavity fills are not affected) is computed on the coordinates in another order and with
  // other signs (0-47; RecoveredTriangulation): the same geometry, other ties broken. The last
  // retry variants use the five other orders of the axes, with its signs.
  int delaunayAxes = 0;
  // The recovered Delaunay start adds points outside the shell near its middle to its input
  // (OutsidePoints.h; none is kept), and takes the plain input where the recovery then leaves a
  // face missing. False: the plain input only, as before 2026-12-21.
  bool delaunayOutsidePoints = true;
};

struct MesherStats
{
  Id tets = 0;
  Id points = 0;
  Id steinerPoints = 0;
  Id auxiliaryFrontFaces = 0;  // faces that found no skirt candidate on the main front
  Id cavities = 0;             // connected regions left after the fronts
  Id cavitiesClosedDirectly = 0;
  Id cavitiesClosedByFlip = 0;
  Id cavitiesClosedBySteiner = 0;
  Id cavityGrowths = 0;
  // Tets made by the cavity stage's last resort, where tets flatter than flatRadiusRatio are
  // allowed.
  Id lastResortTets = 0;
  Id flatGapsRemoved = 0;      // four faces on four coplanar points, flipped away
  Id delaunayTets = 0;         // tets of cavities filled from their Delaunay tetrahedralization
  Id recoveredEdges = 0;       // Delaunay start: shell edges missing from the Delaunay cells, put back
  Id unrecoveredEdges = 0;     // Delaunay start: those left missing (the front meshes around them)
  Id frontPoints = 0;          // interior points placed by the front itself
  Id attempts = 1;             // runs it took (failed runs are repeated with other variants)
  Method method = Method::AdvancingFront; // the method of the run that made the mesh
  Id flips23 = 0;              // quality improvement
  Id flips32 = 0;
  Id interiorEdgeSplits = 0;   // points inserted for maximumEdgeLength
  Id smoothingMoves = 0;       // interior points moved to raise the worst tet around them
  Id sliverPoints = 0;         // interior points that replaced a sliver the flips left
  Id qualityPoints = 0;        // interior points of the quality refinement (targetDihedralAngle)
  Id wallPoints = 0;           // lattice points through the wall the quality mode's start used
  Id candidateTests = 0;       // candidate nodes judged plus intersection tests: the work budget's unit
  double wallThickness = 0.0;  // WallThicknessInEdges of the shell
};

// The front as it was when the mesher stopped early (for construction-step pictures).
struct FrontSnapshot
{
  std::vector<Tri> faces; // oriented towards the unmeshed region
  Id activeFace = -1;     // index into faces
  std::vector<Id> candidates;      // point ids of the active face's candidate nodes
  std::vector<bool> candidateValid; // whether each passed the four restrictions
};

struct MeshResult
{
  std::vector<Vec3> points;
  std::vector<PointLabel> pointLabels;
  std::vector<Tet> tets; // positively oriented (VTK_TETRA order)
  std::vector<TetOrigin> tetOrigins;
  // Internal to MeshShell: the tets' face adjacency where a run has it at hand (the Delaunay
  // start's complete recovery, or the front's tet links, LinkedAdjacency), for the steps after
  // meshing to take over; FinishMesh empties it, so a caller always sees it empty.
  std::vector<TetNeighbours> adjacency;
  MesherStats stats;
  bool complete = false; // false when stopped by maximumNumberOfSteps or abort
  FrontSnapshot front;
};

struct MesherCallbacks
{
  std::function<void(double)> progress; // fraction in [0,1]
  std::function<bool()> abort;          // polled; true stops the run
};

// Fills the shell. Returns false with `error` naming the problem (e.g. a cavity that could not be closed).
bool MeshShell(const Shell& shell, const MesherOptions& options, MeshResult& result, std::string& error,
  const MesherCallbacks& callbacks = {});
}

// Internal to the core: the state of one meshing run, shared by the advancing front
// (AdvancingFront.cxx) and the cavity closing that follows it (Cavity.cxx).
#pragma once

#include "BoundaryRecovery.h"
#include "Frontier.h"
#include "Mesher.h"
#include "Predicates.h"
#include "Stamps.h"
#include "TetComplex.h"

#include <cmath>
#include <queue>
#include <memory>

namespace myomesh
{
// How strictly a candidate tetrahedron is judged.
struct CandidateRules
{
  bool surfaceRule = true;   // restriction (b): no new face on one surface that is not an input face
  bool clippingPlanes = true; // restriction (c)
  // Objective multiplier per existing frontier face a candidate closes (1: no preference).
  double closingBonus = 1.0;
  // Exactly positive is not enough: a tet flatter than this is useless to a solver and is left
  // to the cavity stage, which can add a point instead.
  double minimumRadiusRatio = 1e-3;
  // Rejects a new face folded onto a frontier face across a shared edge (the two nearly coplanar,
  // on the same side of the edge) when the cosine of the angle between them exceeds this: such a
  // gap has almost no volume and no tet fills it later. Above 1: no test (the front's default; in
  // the front the test costs more cavities than it saves).
  double minimumGapCosine = 2.0;
  // A new face may not pass closer than this fraction of the active face's longest edge to a
  // frontier vertex that is not its own: such a tet leaves a crack no tet fills later. 0: off.
  double clearance = 0.0;
};

class FrontMesher
{
public:
  FrontMesher(const Shell& shell, const MesherOptions& options, const MesherCallbacks& callbacks);

  bool Run(MeshResult& result, std::string& error);
  // Before Run: interior points the Delaunay start takes with the shell's (WallPoints.h). One in
  // no tet of the result is dropped.
  void AddInteriorPoints(const std::vector<Vec3>& points);
  // After Run: whether it stopped because its budget of candidate tests was spent or it stalled.
  bool WorkLimitReached() const { return this->Exhausted; }
  // After Run: whether its Delaunay start's cells had the points outside the shell.
  bool UsedOutsidePoints() const { return this->OutsidePointsUsed; }

private:
  friend class CavityCloser;

  // --- advancing front (AdvancingFront.cxx)
  bool PlaceInitialTet(std::string& error);
  // Method::DelaunayThenFront: the Delaunay cells in the shell, their open faces activated;
  // false when the method is the front's own or no cell was taken.
  bool StartFromDelaunay();
  // The Delaunay start's boundary recovery, before any frontier exists: true when it is the whole
  // mesh (Recovered); otherwise FillByDelaunay takes it over (Recovery, null when it failed).
  bool RecoverShell();
  // The shell's faces into the frontier and BoundaryFaces, once, when a run first needs them: a
  // Delaunay start whose recovery is complete never does (6 % of the start on ico-7).
  void AddBoundaryFrontier();
  // Advances while the active queue has faces; returns false when stopped (steps or abort).
  bool Advance(TetOrigin origin);
  // Best valid candidate for the frontier face, or -1. `candidates` are point ids. With
  // `ranked`, also each candidate's objective value where it passed the rules and the radius
  // ratio bound (so that it was ranked, and tested for intersections unless a better one won),
  // +infinity where it did not.
  Id BestCandidate(Id slot, const std::vector<Id>& candidates, const CandidateRules& rules,
    Objective objective, double* bestValue = nullptr, std::vector<double>* ranked = nullptr);
  // Candidate lists come unsorted and without duplicates (BestCandidate does not depend on
  // their order): a mark per point replaces sorting the vertices of every face found.
  void SkirtCandidates(const Tri& face, std::vector<Id>& out);
  void NearbyCandidates(const Tri& face, double reach, std::vector<Id>& out);
  double LongestEdge(const Tri& face) const;
  // Restrictions (a)-(d) for the tetrahedron (face, d); face is a frontier face (oriented inwards).
  // Restrictions (a)-(c), the cheap ones; newFace[i] tells whether face i of the tet is new.
  bool PassesLocalRules(Id slot, Id d, const CandidateRules& rules, std::array<bool, 4>& newFace);
  bool Intersects(const Tet& tet, const std::array<bool, 4>& newFace);
  // Whether frontier face `slot` conflicts with the new faces of `tet` or has a vertex inside it.
  bool Blocks(const Frontier& front, Id slot, const Tet& tet, const Tri* faces, int count,
    const Vec3& lo, const Vec3& hi, const exact::TetSeparation& separation) const;
  // The same test against the faces of any frontier-like set; on the main frontier the blocker
  // found is kept for the next test.
  bool IntersectsAny(Frontier& front, const Tet& tet, const std::array<bool, 4>& newFace);
  // Whether the new face lies folded onto a frontier face sharing one of its edges.
  bool FoldsOntoFrontier(const Tri& face, Id activeSlot, double cosine) const;
  // All three vertices on the base loops (an open shell's base ring).
  bool OnBaseRing(const Tri& face) const;
  bool TooClose(const Tet& tet, const std::array<bool, 4>& newFace, double distance);
  double ObjectiveValue(const Tri& face, Id d, Objective objective) const;
  // Builds the tet on frontier face `slot` with apex d, updates frontier, adjacency and skirts.
  Id BuildTet(Id slot, Id d, TetOrigin origin);
  // Adds a positive tet in the unmeshed region next to the frontier: those of its faces on the
  // frontier are closed, the others join it (NewSlots).
  Id InsertTet(const Tet& tet, TetOrigin origin);
  // The same for tets that fill a region together (the recovered start): the faces they share
  // (`shared`: across face i of each, an index into `tets` or -1) are linked and never enter the
  // frontier.
  void InsertTets(
    const std::vector<Tet>& tets, const std::vector<TetNeighbours>& shared, TetOrigin origin);
  // Face i of the new tet `id`: closes the frontier face it matches, or joins the frontier.
  void JoinFace(Id id, int i);
  // Skirts and filled volume of a new tet.
  void Register(const Tet& tet);
  bool RetryAuxiliaryFaces();
  // Where the best existing node would make a poor tet (or there is none), a node near the ideal
  // apex of the face, or failing that a new point there; -1 when neither fits.
  Id IdealApex(Id slot, double minimumRadiusRatio);
  Id AddPoint(const Vec3& p);
  void DropLastPoint();
  void Snapshot(MeshResult& result);
  // The mesh made so far, compacted, with the front when it is recorded and incomplete.
  void Result(MeshResult& result);
  // The tet complex's links as the result's adjacency, when they are complete and consistent.
  void LinkedAdjacency(MeshResult& result) const;
  bool StepLimitReached() const;
  // True once the user aborted or the run used up its budget of candidate tests.
  bool Aborted();
  // Every sixty-fourth of the budget: ends a run that has stopped filling the shell (Exhausted).
  void CheckProgress();
  std::string ExhaustedMessage() const;

  // --- cavities (Cavity.cxx, DelaunayFill.cxx)
  // Builds the Delaunay cells of the region's vertices that lie inside the unmeshed region;
  // returns how many. A cell whose new face folds onto a frontier face sharing an edge by less
  // than the angle of `foldCosine` is left out.
  Id FillByDelaunay(const std::vector<Id>& region, double minimumRadiusRatio, double foldCosine);
  bool CloseCavities(std::string& error);
  // Four points of one surface, two of the tet's faces input faces still on the frontier.
  bool SurfaceSliver(const Tet& t) const;

  // Removes a tet: its frontier faces go, its other faces join the frontier facing into it.
  void RemoveTet(Id tet);
  void AddBoundaryToFrontier(Id shellFace);

  const Shell& Input;
  MesherOptions Options;
  MesherCallbacks Callbacks;
  std::vector<Vec3> Points;
  std::vector<int> PointSurface; // 1 endocardium, 2 epicardium, 0 interior
  std::vector<PointLabel> Labels;
  TetComplex Tets;
  // The whole mesh when the Delaunay start's recovery is complete and its independent check
  // passed: no front is left to advance, so its tets go to the result as they are, with the
  // recovery's adjacency, instead of through Tets and the frontier (inserting them was 7 % of the
  // start, and their memory).
  std::vector<Tet> Recovered;
  std::vector<TetNeighbours> RecoveredNeighbours;
  std::unique_ptr<RecoveredTriangulation> Recovery;
  bool OutsidePointsUsed = false;
  bool BoundaryAdded = false;
  std::unique_ptr<Frontier> Front;
  std::vector<std::vector<Id>> Skirt; // sorted neighbours of each point
  // Frontier faces to advance from, nearest to the initial tetrahedron first (ties: older first):
  // the front spreads as one wave and meets itself only at the far end of the shell, where a
  // small cavity is left, instead of folding onto itself and leaving cracks.
  struct ActiveEntry
  {
    double value;
    Id serial;
    Id slot;
    bool operator<(const ActiveEntry& o) const
    {
      return value > o.value || (value == o.value && serial > o.serial);
    }
  };
  std::priority_queue<ActiveEntry> Active;
  void Activate(Id slot);
  // Pops dead entries; the live top or nullptr.
  const ActiveEntry* TopActive();
  std::vector<Id> NewSlots;             // frontier faces made by the last BuildTet
  struct Blocker
  {
    Id slot;
    Id serial;
  };
  static constexpr std::size_t RecentBlockerCount = 8;
  std::vector<Blocker> RecentBlockers; // frontier faces that refused recent candidates
  exact::TetSeparation::Cache SeparationSigns; // the frontier vertices' signs, per candidate
  std::size_t NextBlocker = 0;
  // The points one query has collected (Start before each).
  void CollectOnce(Id v, std::vector<Id>& out)
  {
    if (!this->PointMarks.Has(static_cast<std::size_t>(v)))
    {
      this->PointMarks.Add(static_cast<std::size_t>(v));
      out.push_back(v);
    }
  }
  Stamps PointMarks;
  // IdealApex: the vertices that failed an earlier look of the current call carry its number,
  // and their objective value where they were ranked (+infinity where not).
  std::vector<std::uint32_t> ApexFailed;
  std::vector<double> ApexValue;
  std::uint32_t ApexCall = 0;
  std::unordered_map<FaceKey, Id, FaceKeyHash> BoundaryFaces; // key -> shell face
  MesherStats Stats;
  double ShellVolume = 0.0;
  double FilledVolume = 0.0;
  double MeanEdge = 1.0;
  Vec3 SeedPoint{ 0, 0, 0 }; // centre of the initial tetrahedron's epicardial face
  Id PendingFace = -1; // the face that would have been advanced next when a step limit hit
  bool Stopped = false;   // the user aborted
  bool Exhausted = false; // the run's work budget is spent, or it stalled: it fails, and the next variant runs
  Id TestLimit = 0;
  struct ProgressSample
  {
    Id tests;
    double bestFilled;
  };
  std::vector<ProgressSample> Progress; // at each CheckProgress
  std::size_t ProgressWindowStart = 0;  // the last sample a thirty-second of the budget back
  Id NextProgressCheck = 0;
  double BestFilled = 0.0;
  Id StalledAfter = 0; // > 0: the run stalled, after this many tests without progress
  Id WorkLimit = 0;
  Id PointLimit = 0; // cap on the points the front may place
  Id Seeds = 0;      // AddInteriorPoints' points, the first after the shell's
};
}

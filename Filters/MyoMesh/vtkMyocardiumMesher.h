/**
 * @class   vtkMyocardiumMesher
 * @brief   tetrahedral mesh of the myocardium between an endocardial and an epicardial surface
 *
 * Input port 0 is the endocardium (inner wall) and port 1 the epicardium (outer wall), both
 * vtkPolyData triangle surfaces, closed or each open at the base with a single boundary loop
 * (then a base ring is added between the two loops). Port 2 is an optional vtkImageData with
 * perfusion (SPECT counts) in the same world frame.
 *
 * The mesh is built by an advancing front that grows from one tetrahedron (an epicardial
 * triangle and its best endocardial node) through the adjacency of the elements already built;
 * faces left without a candidate are closed afterwards as cavities (directly, by flipping
 * neighbours, or with one Steiner point). The two surfaces are preserved exactly: every input
 * triangle is a boundary face of the output and no point is added on them.
 *
 * Output port 0: vtkUnstructuredGrid of VTK_TETRA cells with cell arrays RadiusRatio,
 * MinDihedralAngle, Origin (see myomesh::TetOrigin), point array SurfaceLabel
 * (0 interior, 1 endocardium, 2 epicardium, 3 base loop), and field data with counts and quality.
 * Output port 1: vtkPolyData of the current front when MaximumNumberOfSteps stops the run early
 * (cell array Active marks the active face; vertex cells mark candidate nodes with CandidateValid).
 *
 * Bad input (empty, non-finite, non-manifold, holes, self-intersection, intersecting or swapped
 * surfaces, degenerate triangles) is reported with vtkErrorMacro and gives an empty output.
 *
 * Perfusion (port 2, optional vtkImageData, e.g. SPECT counts in the surfaces' world frame, mm):
 *  - Sampling: trilinear interpolation at every mesh point, in world coordinates, in double
 *    precision: the point goes through the image's origin, spacing and direction matrix
 *    (TransformPhysicalPointToContinuousIndex), so oblique images are sampled in the right place;
 *    the weights are vtkVoxel's shape functions (written out). (vtkImageInterpolator is not used: it quantises
 *    positions to 2^-16 voxel, about 1e-5 relative error on a linear field.)
 *    Any scalar type. The array is PerfusionArrayName when set, else the active point scalars; it
 *    must be a one-component point array without NaN or infinite voxels (an error otherwise:
 *    non-finite counts have no meaningful interpolation, and silently replacing them would hide a
 *    broken reconstruction).
 *  - Outside the image: a point outside the image's extent takes the value at the nearest point of
 *    the image box (its continuous index clamped to the extent), gets PerfusionValid = 0, and a
 *    warning gives their number. An image that contains no mesh point at all, an empty image, a
 *    missing or non-scalar array are errors (vtkErrorMacro, empty output).
 *  - Arrays: point Perfusion (sampled counts), PerfusionPercent (100 * Perfusion / reference),
 *    PerfusionValid; cell PerfusionMean and PerfusionVariance (mean and population variance of
 *    the four vertex values of PerfusionPercent: the seed paper's homogeneity measure).
 *  - Reference: PerfusionReference when > 0, else the 95th percentile of the samples at the
 *    (unrefined) mesh points inside the image. Clinical perfusion scoring normalises to the
 *    normal myocardium's peak; the maximum itself is a single, noise-dominated voxel (Poisson
 *    noise, hot spots at the base), while a high percentile still measures the normally perfused
 *    wall as long as it is more than 5 % of the samples, and it is insensitive to a few outliers.
 *    The reference stays fixed during refinement.
 *  - Adaptive subdivision (MaximumSubdivisionLevel > 0): tetrahedra whose PerfusionVariance exceeds
 *    PerfusionVarianceThreshold (or, with SubdivisionCriterion INTERPOLATION_ERROR, whose edges
 *    miss the image at their midpoints by more than InterpolationErrorThreshold) are bisected
 *    (across their longest edge, or with SubdivisionEdge LARGEST_ERROR_EDGE the edge missed most)
 *    with conforming closure (myomesh::RefineInhomogeneous), new points sampled from the image;
 *    new boundary points lie on the input triangles (boundary faces become a refinement of them).
 *    Refined tetrahedra get Origin 5 (myomesh::TetOrigin::Refined).
 *  - Relocation (RelocateInteriorPoints, off by default; myomesh::RelocateInteriorPoints): after
 *    subdivision, the interior points move to where the mesh interpolates the image best, each
 *    sampled again; no tetrahedron added, surfaces untouched. Skipped, like subdivision, when the
 *    mesh is incomplete (MaximumNumberOfSteps).
 *  - Quantification (field data, exact integration of the piecewise-linear PerfusionPercent, no
 *    sampling): MyocardialVolumeML, DefectVolumeML and DefectExtent (% of the myocardium below
 *    DefectThreshold % of the reference), DefectSeverity (mean deficit 100 - PerfusionPercent
 *    inside the defect, percentage points), MeanPerfusionPercent, TotalPerfusionDeficit
 *    (= extent * severity / 100). Volumes assume mm coordinates (1 mL = 1000 mm^3).
 */
#ifndef vtkMyocardiumMesher_h
#define vtkMyocardiumMesher_h

#include "MyoMeshFiltersModule.h" // For export macro
#include "vtkUnstructuredGridAlgorithm.h"

class vtkImageData;
class vtkPolyData;

class MYOMESHFILTERS_EXPORT vtkMyocardiumMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMyocardiumMesher* New();
  vtkTypeMacro(vtkMyocardiumMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Convenience: connect or set the three inputs by name.
   */
  void SetEndocardiumConnection(vtkAlgorithmOutput* output);
  void SetEndocardiumData(vtkPolyData* surface);
  void SetEpicardiumConnection(vtkAlgorithmOutput* output);
  void SetEpicardiumData(vtkPolyData* surface);
  void SetPerfusionConnection(vtkAlgorithmOutput* output);
  void SetPerfusionData(vtkImageData* image);
  ///@}

  enum MethodType
  {
    ADVANCING_FRONT = 0,    // the paper's: one tetrahedron, then the front through the adjacency
    DELAUNAY_THEN_FRONT = 1 // the Delaunay cells inside the shell first, the front for the rest
  };

  ///@{
  /**
   * How the shell is filled before the cavities are closed. ADVANCING_FRONT (default) is the
   * paper's method. DELAUNAY_THEN_FRONT first takes the cells of the Delaunay tetrahedralization
   * of the surface points that the front's own restrictions accept, then advances the front from
   * every face they leave open: much faster on walls several elements thick, often better worst
   * tets, and no seam where two arms of a front meet. A run that fails with one method is repeated with the other
   * (field data MeshingMethod says which made the mesh).
   */
  vtkSetClampMacro(Method, int, ADVANCING_FRONT, DELAUNAY_THEN_FRONT);
  vtkGetMacro(Method, int);
  void SetMethodToAdvancingFront() { this->SetMethod(ADVANCING_FRONT); }
  void SetMethodToDelaunayThenFront() { this->SetMethod(DELAUNAY_THEN_FRONT); }
  ///@}

  enum ObjectiveType
  {
    DISTANCE_OVER_RADIUS_RATIO_SQUARED = 0, // the paper's criterion
    INVERSE_RADIUS_RATIO = 1                // scale invariant
  };

  ///@{
  /**
   * Node-selection criterion of the advancing front (smallest wins). Default: the paper's
   * DistPlane / RadiusRatio^2.
   */
  vtkSetClampMacro(Objective, int, DISTANCE_OVER_RADIUS_RATIO_SQUARED, INVERSE_RADIUS_RATIO);
  vtkGetMacro(Objective, int);
  ///@}

  ///@{
  /**
   * Seed choosing the epicardial triangle of the initial tetrahedron. Same seed, same mesh.
   */
  vtkSetMacro(Seed, vtkTypeUInt64);
  vtkGetMacro(Seed, vtkTypeUInt64);
  ///@}

  /**
   * SetSeed with a signed argument (negative values give 0). ParaView's client-server wrapping
   * does not wrap setters of unsigned 64-bit values, so the plugin's Seed property calls this.
   */
  void SetSeedAsIdType(vtkIdType seed) { this->SetSeed(seed < 0 ? 0 : static_cast<vtkTypeUInt64>(seed)); }

  ///@{
  /**
   * Stop after this many tetrahedra (construction-step pictures); negative (default) means no limit.
   * A stopped run returns the partial mesh on port 0 and the front on port 1.
   */
  vtkSetMacro(MaximumNumberOfSteps, vtkIdType);
  vtkGetMacro(MaximumNumberOfSteps, vtkIdType);
  ///@}

  ///@{
  /**
   * How many times a cavity may absorb its neighbouring tetrahedra before the run fails. Default 8.
   */
  vtkSetClampMacro(MaximumCavityGrowth, int, 0, 1000);
  vtkGetMacro(MaximumCavityGrowth, int);
  ///@}

  ///@{
  /**
   * Work budget of one meshing run, in candidate tests (a candidate node judged against the
   * front's restrictions, or one exact intersection test) per input face, counting at least 250
   * faces; default 2000. A run that uses it up fails and the next retry variant starts; when every
   * variant has failed the filter reports an error. A run also fails early when it stalls: under
   * 90 % of the volume filled and less than 0.25 % more over the last thirty-second of the budget.
   * Successful runs take 40 to 2000 per face; the budget bounds the time a surface the mesher
   * cannot handle takes to be refused, and being a count rather than a clock, the outcome does
   * not depend on the machine.
   */
  vtkSetClampMacro(MaximumTestsPerFace, vtkIdType, 1, VTK_ID_MAX / 1000000);
  vtkGetMacro(MaximumTestsPerFace, vtkIdType);
  ///@}

  ///@{
  /**
   * With Method ADVANCING_FRONT: where the wall is more than this many surface edges thick (the
   * median distance from an epicardial point to the nearest endocardial one, over the median
   * edge of the finer surface; field data WallThicknessInEdges), the front's runs are skipped
   * and the Delaunay start comes first. The front starts from one tetrahedron across the wall
   * and has rarely meshed a wall thicker than 4 edges (its first run failed on 27 of 29 pairs
   * between 4 and 6 edges, and on every one of 21 above), so there it mostly delayed the Delaunay
   * start's mesh. Not applied with MaximumNumberOfSteps (construction steps). 0: never skipped.
   * Default 4.
   */
  vtkSetClampMacro(MaximumFrontWallThickness, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumFrontWallThickness, double);
  ///@}

  ///@{
  /**
   * Where the best existing node for a front face would make a tetrahedron with a radius ratio
   * below this value, the front places a new interior point (or uses a node near the ideal apex)
   * instead. Walls several triangles thick cannot be filled well from the surface nodes alone.
   * 0 gives the paper's pure method: interior points only where a cavity needs one. Default 0.1.
   */
  vtkSetClampMacro(FrontPointRadiusRatio, double, 0.0, 1.0);
  vtkGetMacro(FrontPointRadiusRatio, double);
  ///@}

  ///@{
  /**
   * After meshing, 2-3 flips and edge removal (3-2, 4-4 and rings of up to 7 tets), worst
   * tetrahedron first, raise the smallest radius ratios; then the interior (Steiner) points move
   * where that raises the worst tet around them, and the flips run again. None of it touches the
   * two surfaces or the base ring; points are added only for the slivers the flips leave
   * (SliverRadiusRatio). Off gives the paper's output as the front and the cavities left it
   * (tetrahedra flatter than 1e-6 are still flipped away, or get a point). Default on.
   */
  vtkSetMacro(ImproveQuality, bool);
  vtkGetMacro(ImproveQuality, bool);
  vtkBooleanMacro(ImproveQuality, bool);
  ///@}

  ///@{
  /**
   * With ImproveQuality, a tetrahedron whose radius ratio is still below this after the flips is
   * replaced, with its neighbours, by a cone from one new interior point (when that raises the
   * worst radius ratio there); the surfaces keep every triangle. 0: no such point. Tetrahedra
   * flatter than 1e-6 are repaired in any case, also without ImproveQuality (by flips of those
   * alone where they can be). Default 0.01.
   */
  vtkSetClampMacro(SliverRadiusRatio, double, 0.0, 1.0);
  vtkGetMacro(SliverRadiusRatio, double);
  ///@}

  ///@{
  /**
   * Quality mode: above 0, after meshing, interior edges longer than this (world units) are
   * bisected, longest first, until none is; the new interior points then take part in the
   * quality improvement (flips and smoothing). Edges of the surfaces and of the base ring are
   * never split, so the boundary stays the input triangles. Default 0: the paper's minimal mesh.
   * Field data InteriorEdgeSplits counts the points inserted; a value asking for more than 20
   * million tetrahedra is an error.
   */
  vtkSetClampMacro(MaximumEdgeLength, double, 0.0, 1e300);
  vtkGetMacro(MaximumEdgeLength, double);
  ///@}

  ///@{
  /**
   * Quality mode: above 0 (degrees), with ImproveQuality, the shell is meshed by the Delaunay
   * start with interior points (field data WallPoints counts those used): a
   * body-centred cubic lattice inside the wall (cube edge 1.8 times the median surface edge, each
   * point 0.6 times the shortest edge of every surface triangle away from it), so that no tet
   * reaches across a wall thicker than its triangles, and a point over the short edge of every
   * acute needle triangle (the fans at the apex of a surface made of rings). Then tetrahedra
   * with a smaller dihedral angle get interior points after the sliver points, worst first
   * (Delaunay refinement: the circumcentre or another point near the tet, joined to the tets
   * whose circumsphere holds it; never across a surface, and never making a tet worse than the
   * mesh's worst or, where it replaces better ones, than half this angle). The smoothing and
   * flips follow (flips by radius ratio, then by dihedral angle over the tets under 1.4 times
   * this angle), and the points and smoothing repeat (up to 6 rounds) while a round raises the
   * smallest angle. Last, the interior points whose star has an angle under twice this one are
   * smoothed by dihedral angle and the angle flips run once more. 18 meets the benchmark's
   * quality goals (README). Field data QualityRefinementPoints counts the refinement's points;
   * their tets have Origin 9. Default 0: none.
   */
  vtkSetClampMacro(TargetDihedralAngle, double, 0.0, 60.0);
  vtkGetMacro(TargetDihedralAngle, double);
  ///@}

  ///@{
  /**
   * Name of the point array of the perfusion image to sample; empty or null (default) uses the
   * active point scalars.
   */
  vtkSetStringMacro(PerfusionArrayName);
  vtkGetStringMacro(PerfusionArrayName);
  ///@}

  ///@{
  /**
   * Counts that make 100 % in PerfusionPercent. <= 0 (default): the 95th percentile of the samples
   * at the mesh points (see the class documentation for why).
   */
  vtkSetMacro(PerfusionReference, double);
  vtkGetMacro(PerfusionReference, double);
  ///@}

  ///@{
  /**
   * Defect threshold in percent of the reference. Default 60: threshold methods for defect size on
   * perfusion SPECT normalised to the normal wall commonly use 50-60 % of peak counts; 60 % is
   * the upper end, which counts a moderate reduction (about 40 % less uptake) as a defect while
   * staying below the 70-80 % seen in normal walls after partial-volume loss and attenuation.
   */
  vtkSetClampMacro(DefectThreshold, double, 0.0, 1000.0);
  vtkGetMacro(DefectThreshold, double);
  ///@}

  ///@{
  /**
   * Adaptive subdivision: a tetrahedron is refined while the variance of PerfusionPercent over its
   * four vertices exceeds PerfusionVarianceThreshold (%^2; default 100, i.e. a standard deviation
   * of 10 percentage points), it has been bisected fewer than MaximumSubdivisionLevel times
   * (default 3; 0 disables refinement) and its longest edge is at least 2 * MinimumEdgeLength
   * (default 0, world units). A negative threshold refines every tetrahedron (uniform refinement).
   */
  vtkSetMacro(PerfusionVarianceThreshold, double);
  vtkGetMacro(PerfusionVarianceThreshold, double);
  vtkSetClampMacro(MaximumSubdivisionLevel, int, 0, 30);
  vtkGetMacro(MaximumSubdivisionLevel, int);
  vtkSetClampMacro(MinimumEdgeLength, double, 0.0, 1e300);
  vtkGetMacro(MinimumEdgeLength, double);
  ///@}

  enum SubdivisionCriterionType
  {
    VERTEX_VARIANCE = 0,    // the paper's: variance of the four vertex values
    INTERPOLATION_ERROR = 1 // the largest edge-midpoint surplus |f(mid) - mean of the ends|
  };

  ///@{
  /**
   * Which tetrahedra adaptive subdivision bisects. VERTEX_VARIANCE (default, the paper's):
   * PerfusionVariance above PerfusionVarianceThreshold; it flags every steep region, also where
   * the field is linear and the mesh already reproduces it. INTERPOLATION_ERROR: the image is
   * sampled at the midpoint of each edge, and a tetrahedron is bisected while one of its edges
   * misses the midpoint value by more than InterpolationErrorThreshold (percentage points,
   * default 5) times sqrt(mean tetrahedron volume before refinement / its volume): the threshold
   * holds for a tetrahedron of mean size, and a smaller one, whose share of the L2 error is
   * smaller, tolerates more. It flags where the field bends, including a peak inside a
   * tetrahedron whose vertices agree (the middle of a blurred wall), not where it is steep but
   * linear, and reaches a given L2 error with fewer tetrahedra (README,
   * scripts/perfusion_benchmark.py). A negative PerfusionVarianceThreshold still means uniform
   * refinement.
   */
  vtkSetClampMacro(SubdivisionCriterion, int, VERTEX_VARIANCE, INTERPOLATION_ERROR);
  vtkGetMacro(SubdivisionCriterion, int);
  void SetSubdivisionCriterionToVertexVariance() { this->SetSubdivisionCriterion(VERTEX_VARIANCE); }
  void SetSubdivisionCriterionToInterpolationError()
  {
    this->SetSubdivisionCriterion(INTERPOLATION_ERROR);
  }
  vtkSetClampMacro(InterpolationErrorThreshold, double, 0.0, 1e300);
  vtkGetMacro(InterpolationErrorThreshold, double);
  ///@}

  enum SubdivisionEdgeType
  {
    LONGEST_EDGE = 0, // Rivara's longest-edge bisection: shapes preserved
    LARGEST_ERROR_EDGE = 1 // the edge whose midpoint the mesh misses most
  };

  ///@{
  /**
   * Which edge of a tetrahedron chosen by adaptive subdivision is bisected. LONGEST_EDGE
   * (default): its longest, after Rivara's propagation path, which keeps the tetrahedra's
   * shapes. LARGEST_ERROR_EDGE, with SubdivisionCriterion INTERPOLATION_ERROR: the edge whose
   * midpoint the mesh misses most (edges shorter than 2 MinimumEdgeLength passed over); every
   * tetrahedron around it is cut, so the mesh stays conforming, but the cuts follow the
   * direction the field bends in (across a blurred wall): a given L2 error with fewer tetrahedra
   * (README, scripts/perfusion_benchmark.py), flatter ones. Ignored with VERTEX_VARIANCE.
   */
  vtkSetClampMacro(SubdivisionEdge, int, LONGEST_EDGE, LARGEST_ERROR_EDGE);
  vtkGetMacro(SubdivisionEdge, int);
  void SetSubdivisionEdgeToLongest() { this->SetSubdivisionEdge(LONGEST_EDGE); }
  void SetSubdivisionEdgeToLargestError() { this->SetSubdivisionEdge(LARGEST_ERROR_EDGE); }
  ///@}

  ///@{
  /**
   * When on (off by default), the interior points (Steiner points of the mesher and of adaptive
   * subdivision; never a point of either surface or the base ring) are moved, after
   * subdivision, to where the mesh interpolates the perfusion image best: each point in turn,
   * the squared L2 error of PerfusionPercent over the tetrahedra around it lowered by a compass
   * search, its value sampled again at the new position. No tetrahedron is added and the
   * connectivity is unchanged. A move is kept only when every tetrahedron around the point
   * stays positive (exact test) and keeps a radius ratio of at least
   * min(RelocationQualityFloor, its own before the move): no tetrahedron is pushed below the
   * floor, and one already below it is never made worse. With subdivision it reaches a
   * given L2 error with several times fewer tetrahedra (README, scripts/perfusion_benchmark.py).
   * Field data RelocatedPoints counts the points moved.
   */
  vtkSetMacro(RelocateInteriorPoints, bool);
  vtkGetMacro(RelocateInteriorPoints, bool);
  vtkBooleanMacro(RelocateInteriorPoints, bool);
  vtkSetClampMacro(RelocationQualityFloor, double, 0.0, 1.0);
  vtkGetMacro(RelocationQualityFloor, double);
  ///@}

  ///@{
  /**
   * When on, field data PerfusionL2Error gets the root-mean-square difference (percentage points)
   * between the mesh-interpolated PerfusionPercent and the image, by quadrature (each tetrahedron
   * cut into 8, 4 points each). For benchmarks; off by default (it samples the image 32 times per
   * tetrahedron).
   */
  vtkSetMacro(ComputePerfusionError, bool);
  vtkGetMacro(ComputePerfusionError, bool);
  vtkBooleanMacro(ComputePerfusionError, bool);
  ///@}

protected:
  vtkMyocardiumMesher();
  ~vtkMyocardiumMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Method = ADVANCING_FRONT;
  int Objective = DISTANCE_OVER_RADIUS_RATIO_SQUARED;
  vtkTypeUInt64 Seed = 0;
  vtkIdType MaximumNumberOfSteps = -1;
  int MaximumCavityGrowth = 8;
  vtkIdType MaximumTestsPerFace = 2000;
  double MaximumFrontWallThickness = 4.0;
  double FrontPointRadiusRatio = 0.1;
  bool ImproveQuality = true;
  double SliverRadiusRatio = 0.01;
  double MaximumEdgeLength = 0.0;
  double TargetDihedralAngle = 0.0;
  char* PerfusionArrayName = nullptr;
  double PerfusionReference = 0.0;
  double DefectThreshold = 60.0;
  double PerfusionVarianceThreshold = 100.0;
  int MaximumSubdivisionLevel = 3;
  double MinimumEdgeLength = 0.0;
  int SubdivisionCriterion = VERTEX_VARIANCE;
  double InterpolationErrorThreshold = 5.0;
  int SubdivisionEdge = LONGEST_EDGE;
  bool RelocateInteriorPoints = false;
  double RelocationQualityFloor = 0.3;
  bool ComputePerfusionError = false;

private:
  vtkMyocardiumMesher(const vtkMyocardiumMesher&) = delete;
  void operator=(const vtkMyocardiumMesher&) = delete;
};

#endif

<ServerManagerConfiguration>
  <!-- The phantom: Sources > Cardiac > Left Ventricle Phantom. Two output ports, so one source
       feeds both mesher inputs. Ranges are those of the UI sliders; the class clamps far wider. -->
  <ProxyGroup name="sources">
    <SourceProxy name="LeftVentriclePhantom"
                 class="vtkLeftVentricleSource"
                 label="Left Ventricle Phantom">
      <Documentation
        short_help="Idealised left-ventricle endocardium and epicardium, and a synthetic perfusion SPECT."
        long_help="Two triangle surfaces of an idealised left ventricle (output 0 the endocardium, output 1 the epicardium) and a synthetic perfusion SPECT of it (output 2, image data).">
        Truncated ellipsoid (default): the Land et al. 2015 benchmark ventricle, open at a flat base
        at z = BaseHeight, apex towards -z; the mesher closes the base with a ring of triangles.
        Closed ellipsoids: the two full quadrics (no base). All lengths in mm, multiplied by Scale.
        Output 2 (Perfusion): a cube of Perfusion Dimension^3 voxels centred on the ventricle,
        point scalars Counts: Myocardial Uptake in the myocardium, reduced by Defect Severity
        percent in the defect, Blood Uptake in the cavity, Background Uptake elsewhere, blurred by
        a Gaussian of Perfusion FWHM, optionally with Poisson noise. Connect it to the Myocardium
        Mesher's Perfusion input. Its field data hold the truth: TrueMyocardialVolumeML,
        TrueDefectVolumeML, TrueDefectExtent (% of the myocardium), TrueDefectSeverity.
      </Documentation>
      <OutputPort name="Endocardium" index="0" />
      <OutputPort name="Epicardium" index="1" />
      <OutputPort name="Perfusion" index="2" />

      <IntVectorProperty name="Shape"
                         command="SetShape"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Truncated ellipsoid" />
          <Entry value="1" text="Closed ellipsoids" />
        </EnumerationDomain>
        <Documentation>
          Truncated ellipsoid: open at the flat base (Land et al. 2015). Closed ellipsoids: two
          closed surfaces, no base.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EndocardialShortRadius"
                            label="Endocardial Short Radius"
                            command="SetEndocardialShortRadius"
                            number_of_elements="1"
                            default_values="7.0">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
        <Documentation>Short (equatorial) semi-axis of the endocardium, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndocardialLongRadius"
                            label="Endocardial Long Radius"
                            command="SetEndocardialLongRadius"
                            number_of_elements="1"
                            default_values="17.0">
        <DoubleRangeDomain name="range" min="0.1" max="200" />
        <Documentation>Long (apex-base) semi-axis of the endocardium, mm.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EpicardialShortRadius"
                            label="Epicardial Short Radius"
                            command="SetEpicardialShortRadius"
                            number_of_elements="1"
                            default_values="10.0">
        <DoubleRangeDomain name="range" min="0.1" max="100" />
        <Documentation>
          Short semi-axis of the epicardium, mm. Must exceed the endocardial one (the wall
          thickness at the equator is their difference).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EpicardialLongRadius"
                            label="Epicardial Long Radius"
                            command="SetEpicardialLongRadius"
                            number_of_elements="1"
                            default_values="20.0">
        <DoubleRangeDomain name="range" min="0.1" max="200" />
        <Documentation>
          Long semi-axis of the epicardium, mm. Must exceed the endocardial one.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BaseHeight"
                            label="Base Height"
                            command="SetBaseHeight"
                            number_of_elements="1"
                            default_values="5.0">
        <DoubleRangeDomain name="range" min="-50" max="50" />
        <Documentation>
          Height (z, mm) of the plane that truncates both ellipsoids; truncated shape only.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Scale"
                            command="SetScale"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0.01" max="100" />
        <Documentation>
          Multiplies every length (about 2.5 gives a human-size ventricle).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="EndocardialCircumferentialResolution"
                         label="Endocardial Circumferential Resolution"
                         command="SetEndocardialCircumferentialResolution"
                         number_of_elements="1"
                         default_values="24">
        <IntRangeDomain name="range" min="3" max="256" />
        <Documentation>Points around the long axis on each endocardial ring.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EndocardialLongitudinalResolution"
                         label="Endocardial Longitudinal Resolution"
                         command="SetEndocardialLongitudinalResolution"
                         number_of_elements="1"
                         default_values="10">
        <IntRangeDomain name="range" min="2" max="256" />
        <Documentation>Rings (latitude lines) from apex to base on the endocardium.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EpicardialCircumferentialResolution"
                         label="Epicardial Circumferential Resolution"
                         command="SetEpicardialCircumferentialResolution"
                         number_of_elements="1"
                         default_values="32">
        <IntRangeDomain name="range" min="3" max="256" />
        <Documentation>Points around the long axis on each epicardial ring.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="EpicardialLongitudinalResolution"
                         label="Epicardial Longitudinal Resolution"
                         command="SetEpicardialLongitudinalResolution"
                         number_of_elements="1"
                         default_values="12">
        <IntRangeDomain name="range" min="2" max="256" />
        <Documentation>Rings (latitude lines) from apex to base on the epicardium.</Documentation>
      </IntVectorProperty>

      <!-- Output 2: the synthetic SPECT. -->
      <IntVectorProperty name="PerfusionDimension"
                         label="Perfusion Dimension"
                         command="SetPerfusionDimension"
                         number_of_elements="1"
                         default_values="64">
        <IntRangeDomain name="range" min="2" max="256" />
        <Documentation>
          Voxels along each side of the cubic SPECT image (clinical: a 64 x 64 matrix).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PerfusionVoxelSize"
                            label="Perfusion Voxel Size"
                            command="SetPerfusionVoxelSize"
                            number_of_elements="1"
                            default_values="2.56">
        <DoubleRangeDomain name="range" min="0.1" max="20" />
        <Documentation>
          Voxel size, mm before Scale. The default 2.56 is the clinical 6.4 mm at the human size
          Scale = 2.5.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PerfusionFWHM"
                            label="Perfusion FWHM"
                            command="SetPerfusionFWHM"
                            number_of_elements="1"
                            default_values="4.8">
        <DoubleRangeDomain name="range" min="0" max="20" />
        <Documentation>
          Full width at half maximum of the Gaussian point-spread function, mm before Scale
          (default 4.8: 12 mm at Scale 2.5, clinical SPECT is about 10-15 mm). 0 gives the ideal,
          partial-volume-free image.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MyocardialUptake"
                            label="Myocardial Uptake"
                            command="SetMyocardialUptake"
                            number_of_elements="1"
                            default_values="100.0">
        <DoubleRangeDomain name="range" min="0" max="10000" />
        <Documentation>
          Mean counts per voxel of normal myocardium. With Poisson Noise it also sets the noise
          level (relative noise 1 / sqrt(counts)).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BloodUptake"
                            label="Blood Uptake"
                            command="SetBloodUptake"
                            number_of_elements="1"
                            default_values="15.0">
        <DoubleRangeDomain name="range" min="0" max="10000" />
        <Documentation>Mean counts per voxel in the blood pool (the cavity).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BackgroundUptake"
                            label="Background Uptake"
                            command="SetBackgroundUptake"
                            number_of_elements="1"
                            default_values="5.0">
        <DoubleRangeDomain name="range" min="0" max="10000" />
        <Documentation>Mean counts per voxel outside the ventricle.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PoissonNoise"
                         label="Poisson Noise"
                         command="SetPoissonNoise"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Replace each voxel by a Poisson draw of its mean count (after the blur).
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="NoiseSeed"
                            label="Noise Seed"
                            command="SetNoiseSeedAsIdType"
                            number_of_elements="1"
                            default_values="0">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>Seed of the Poisson noise: the same seed gives the same image.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="PoissonNoise"
                                   value="1" />
        </Hints>
      </IdTypeVectorProperty>

      <!-- The perfusion defect. -->
      <DoubleVectorProperty name="DefectDirection"
                            label="Defect Direction"
                            command="SetDefectDirection"
                            number_of_elements="3"
                            default_values="1.0 0.0 -0.8">
        <DoubleRangeDomain name="range" min="-1 -1 -1" max="1 1 1" />
        <Documentation>
          Direction of the defect's centre seen from the origin (the ellipsoids' centre); need not
          be a unit vector. The default points to the lateral wall towards the apex.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefectAngle"
                            label="Defect Angle"
                            command="SetDefectAngle"
                            number_of_elements="1"
                            default_values="30.0">
        <DoubleRangeDomain name="range" min="0" max="180" />
        <Documentation>
          Angular size: half-angle (degrees) of the cone around Defect Direction that holds the
          defect. 0: no defect.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefectTransmurality"
                            label="Defect Transmurality"
                            command="SetDefectTransmurality"
                            number_of_elements="1"
                            default_values="1.0">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Depth of the defect: the fraction of the wall thickness it takes from the endocardium
          (1: transmural, 0.5: the subendocardial half).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefectSeverity"
                            label="Defect Severity"
                            command="SetDefectSeverity"
                            number_of_elements="1"
                            default_values="60.0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>
          Reduction of the myocardial uptake inside the defect, percent (100: no uptake).
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Perfusion SPECT">
        <Property name="PerfusionDimension" />
        <Property name="PerfusionVoxelSize" />
        <Property name="PerfusionFWHM" />
        <Property name="MyocardialUptake" />
        <Property name="BloodUptake" />
        <Property name="BackgroundUptake" />
        <Property name="PoissonNoise" />
        <Property name="NoiseSeed" />
      </PropertyGroup>
      <PropertyGroup label="Perfusion Defect">
        <Property name="DefectDirection" />
        <Property name="DefectAngle" />
        <Property name="DefectTransmurality" />
        <Property name="DefectSeverity" />
      </PropertyGroup>

      <Hints>
        <ShowInMenu category="Cardiac" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <!-- The mesher: Filters > Cardiac > Myocardium Mesher. Three named inputs, one per port. -->
  <ProxyGroup name="filters">
    <SourceProxy name="MyocardiumMesher"
                 class="vtkMyocardiumMesher"
                 label="Myocardium Mesher">
      <Documentation
        short_help="Tetrahedral mesh of the myocardium between two surfaces."
        long_help="Advancing-front tetrahedral mesh of the left-ventricle myocardium between an endocardial and an epicardial triangle surface.">
        The mesh grows from one tetrahedron through the adjacency of the elements already built;
        faces left without a candidate are closed as cavities. Both surfaces are preserved: every
        input triangle is a boundary face of the output and no point is added on them. Each wall
        is closed, or open at the base with one boundary loop (a base ring is then added).
        Output 0 (Mesh): tetrahedra with cell arrays RadiusRatio, MinDihedralAngle, Origin, point
        array SurfaceLabel (0 interior, 1 endocardium, 2 epicardium, 3 base loop) and field data
        with counts and quality. Output 1 (Front): when Maximum Number Of Steps stops the run, the
        current front (cell array Active marks the active face; vertex cells are the candidate
        nodes, CandidateValid tells which pass the restrictions). Invalid input gives an error
        and an empty output.
        With a Perfusion image (optional; e.g. the phantom's Perfusion output): the image is
        sampled at every mesh point (trilinear, world coordinates), giving point arrays
        Perfusion (counts), PerfusionPercent (percent of the reference) and PerfusionValid (0
        where the point lies outside the image and took the nearest value), cell arrays
        PerfusionMean and PerfusionVariance (of the four vertex values); tetrahedra whose
        variance exceeds the threshold are bisected (conforming, Origin 5); and the field data
        hold the quantification, integrated exactly over the piecewise-linear field:
        MyocardialVolumeML, DefectVolumeML, DefectExtent (% of the myocardium below Defect
        Threshold), DefectSeverity (mean deficit in the defect, percentage points),
        MeanPerfusionPercent, TotalPerfusionDeficit, PerfusionReference.
      </Documentation>

      <InputProperty name="Endocardium"
                     port_index="0"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The inner wall: a triangle surface (polygons are triangulated), closed or open at the base.
        </Documentation>
      </InputProperty>
      <InputProperty name="Epicardium"
                     port_index="1"
                     command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData" />
        </DataTypeDomain>
        <Documentation>
          The outer wall, enclosing the endocardium without touching it.
        </Documentation>
      </InputProperty>
      <InputProperty name="Perfusion"
                     port_index="2"
                     command="SetInputConnection"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array"
                          attribute_type="point"
                          number_of_components="1"
                          optional="1" />
        <Documentation>
          Optional perfusion image (e.g. SPECT counts) in the surfaces' world frame (mm), such as
          the Left Ventricle Phantom's Perfusion output. Without it the mesh has no perfusion
          arrays and is not refined.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>

      <IntVectorProperty name="Method"
                         command="SetMethod"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Advancing front (paper)" />
          <Entry value="1" text="Delaunay, then front" />
        </EnumerationDomain>
        <Documentation>
          How the shell is filled before the cavities are closed: the paper's advancing front
          from one tetrahedron, or first the Delaunay cells of the surface points that lie in the
          shell (faster on walls several elements thick), then the front. A run that fails with one is repeated
          with the other; the field data MeshingMethod says which made the mesh.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Objective"
                         command="SetObjective"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Distance / RadiusRatio^2 (paper)" />
          <Entry value="1" text="1 / RadiusRatio (scale invariant)" />
        </EnumerationDomain>
        <Documentation>
          Node-selection criterion of the advancing front; the candidate with the smallest value
          wins. The paper's criterion is the distance to the face's plane over the squared
          radius ratio of the new tetrahedron.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="Seed"
                            command="SetSeedAsIdType"
                            number_of_elements="1"
                            default_values="0">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          Chooses the epicardial triangle of the first tetrahedron. The same seed gives the same
          mesh.
        </Documentation>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="MaximumNumberOfSteps"
                            label="Maximum Number Of Steps"
                            command="SetMaximumNumberOfSteps"
                            number_of_elements="1"
                            default_values="-1">
        <IntRangeDomain name="range" min="-1" max="10000" />
        <Documentation>
          Stop after this many tetrahedra to look at the construction (-1: no limit). A stopped
          run gives the partial mesh on the Mesh output and the front on the Front output.
        </Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="MaximumCavityGrowth"
                         label="Maximum Cavity Growth"
                         command="SetMaximumCavityGrowth"
                         number_of_elements="1"
                         default_values="8"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>
          How many times a cavity may absorb its neighbouring tetrahedra before the run fails.
          Larger values rescue harder inputs at the cost of time.
        </Documentation>
      </IntVectorProperty>
      <IdTypeVectorProperty name="MaximumTestsPerFace"
                            label="Maximum Tests Per Face"
                            command="SetMaximumTestsPerFace"
                            number_of_elements="1"
                            default_values="2000"
                            panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100000" />
        <Documentation>
          Work budget of one meshing run, in candidate tests (a candidate node judged, or one
          intersection test) per input face, counting at least 250 faces. A run that uses it up
          fails and the next retry variant starts; so does a run that stalls (under 90 % of the
          volume filled, and less than 0.25 % more over the last thirty-second of the budget). Successful
          runs take 40 to 2000 per face.
        </Documentation>
      </IdTypeVectorProperty>

      <DoubleVectorProperty name="MaximumFrontWallThickness"
                            label="Maximum Front Wall Thickness"
                            command="SetMaximumFrontWallThickness"
                            number_of_elements="1"
                            default_values="4"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          With the advancing front: where the wall is more than this many surface edges thick
          (field data WallThicknessInEdges), the front's runs are skipped and the Delaunay start
          comes first; the front's first run has rarely meshed such a wall. 0: never skipped.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="ImproveQuality"
                         label="Improve Quality"
                         command="SetImproveQuality"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          After meshing, 2-3 flips and edge removal (3-2, 4-4 and rings of up to 7 tets), worst
          tetrahedron first, raise the smallest radius ratios; then the interior (Steiner) points
          move where that raises the worst tet around them, and the flips run again. None of it
          touches the two surfaces or the base ring; points are added only for the slivers the
          flips leave (Sliver Radius Ratio). Off gives the paper's output as the front and the
          cavities left it (tetrahedra flatter than 1e-6 are still flipped away, or get a point).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaximumEdgeLength"
                            label="Maximum Edge Length"
                            command="SetMaximumEdgeLength"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>
          Quality mode: above 0, interior edges longer than this (world units) are bisected,
          longest first, after meshing, and the new interior points take part in the quality
          improvement. Surface and base-ring edges are never split. 0: the paper's minimal mesh.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetDihedralAngle"
                            label="Target Dihedral Angle"
                            command="SetTargetDihedralAngle"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0" max="60" />
        <Documentation>
          Quality mode: above 0 (degrees), with Improve Quality, the wall is meshed again with
          lattice points inside it (where it is thicker than its triangles), tetrahedra with a
          smaller dihedral angle get interior points, worst first (Delaunay refinement, never
          across a surface, never making the worst tetrahedron worse), and the interior points are
          smoothed by dihedral angle. 18 is a good start. 0: none.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="SliverRadiusRatio"
                            label="Sliver Radius Ratio"
                            command="SetSliverRadiusRatio"
                            number_of_elements="1"
                            default_values="0.01"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          With Improve Quality, a tetrahedron whose radius ratio is still below this after the
          flips is replaced, with its neighbours, by a cone from one new interior point when that
          raises the worst radius ratio there. The surfaces keep every triangle. 0: no such
          point (tetrahedra flatter than 1e-6 are repaired in any case, by flips where they can
          be).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="FrontPointRadiusRatio"
                            label="Front Point Radius Ratio"
                            command="SetFrontPointRadiusRatio"
                            number_of_elements="1"
                            default_values="0.1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Where the best surface node for a front face would make a tetrahedron with a radius
          ratio below this value, the front uses a node near the face's ideal apex or places a new
          interior point there. Walls several triangles thick need it. 0 gives the paper's pure
          method: interior points only where a cavity needs one.
        </Documentation>
      </DoubleVectorProperty>

      <!-- Perfusion: used only when the Perfusion input is connected. -->
      <StringVectorProperty name="PerfusionArrayName"
                            label="Perfusion Array Name"
                            command="SetPerfusionArrayName"
                            number_of_elements="1"
                            default_values="">
        <ArrayListDomain name="array_list"
                         attribute_type="Scalars"
                         input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Perfusion" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The one-component point array of the Perfusion image to sample (default: its active
          scalars, e.g. the phantom's Counts). Empty: the active point scalars.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="PerfusionReference"
                            label="Perfusion Reference"
                            command="SetPerfusionReference"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Counts that make 100 % in PerfusionPercent. 0 (default): the 95th percentile of the
          samples at the mesh points, i.e. the normally perfused wall; the maximum itself is a
          single noise-dominated voxel. The reference stays fixed during refinement.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefectThreshold"
                            label="Defect Threshold"
                            command="SetDefectThreshold"
                            number_of_elements="1"
                            default_values="60.0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>
          Myocardium below this percentage of the reference is the defect (DefectVolumeML,
          DefectExtent, DefectSeverity). Default 60: SPECT defect-size thresholds are commonly
          50-60 % of the normal wall's counts.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PerfusionVarianceThreshold"
                            label="Perfusion Variance Threshold"
                            command="SetPerfusionVarianceThreshold"
                            number_of_elements="1"
                            default_values="100.0">
        <DoubleRangeDomain name="range" min="-1" max="2500" />
        <Documentation>
          Adaptive subdivision: a tetrahedron whose PerfusionVariance (population variance of
          PerfusionPercent over its four vertices, %^2) exceeds this value is bisected across its
          longest edge, with conforming closure. Default 100: a standard deviation of 10
          percentage points. A negative value refines every tetrahedron (uniform refinement).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumSubdivisionLevel"
                         label="Maximum Subdivision Level"
                         command="SetMaximumSubdivisionLevel"
                         number_of_elements="1"
                         default_values="3">
        <IntRangeDomain name="range" min="0" max="10" />
        <Documentation>
          How many times a tetrahedron may be bisected (0: no refinement).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumEdgeLength"
                            label="Minimum Edge Length"
                            command="SetMinimumEdgeLength"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>
          A tetrahedron is bisected only while its longest edge is at least twice this length
          (world units, mm). 0: no bound besides Maximum Subdivision Level.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SubdivisionCriterion"
                         label="Subdivision Criterion"
                         command="SetSubdivisionCriterion"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Vertex variance (paper)" />
          <Entry value="1" text="Interpolation error" />
        </EnumerationDomain>
        <Documentation>
          Which tetrahedra adaptive subdivision bisects. Vertex variance (the paper's):
          PerfusionVariance above Perfusion Variance Threshold, which flags every steep region,
          also where the field is linear. Interpolation error: the image is sampled at each
          edge's midpoint and a tetrahedron is bisected while an edge misses it by more than
          Interpolation Error Threshold; it flags where the field bends (a blurred wall's
          mid-wall peak) and reaches a given L2 error with fewer tetrahedra.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SubdivisionEdge"
                         label="Subdivision Edge"
                         command="SetSubdivisionEdge"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Longest edge" />
          <Entry value="1" text="Largest error edge" />
        </EnumerationDomain>
        <Documentation>
          Which edge of a tetrahedron chosen for subdivision is bisected. Longest edge (Rivara's
          bisection, shapes preserved), or, with the interpolation-error criterion, the edge whose
          midpoint the mesh misses most: the cuts follow the direction the field bends in, fewer
          and flatter tetrahedra for the same L2 error.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="InterpolationErrorThreshold"
                            label="Interpolation Error Threshold"
                            command="SetInterpolationErrorThreshold"
                            number_of_elements="1"
                            default_values="5.0">
        <DoubleRangeDomain name="range" min="0" max="100" />
        <Documentation>
          With the interpolation-error criterion: the largest tolerated difference (percentage
          points of the reference) between the image at an edge's midpoint and the mean of the
          edge's two vertex values, in a tetrahedron of the mean size before refinement (a
          smaller one tolerates more, by the square root of the volume ratio).
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RelocateInteriorPoints"
                         label="Relocate Interior Points"
                         command="SetRelocateInteriorPoints"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          After subdivision, move the interior points (never a point of either surface or the
          base ring) to where the mesh interpolates the image best, one at a time, each sampled
          again where it lands. No tetrahedron is added. With subdivision it reaches a given L2
          error with several times fewer tetrahedra than uniform refinement. Field data
          RelocatedPoints counts the points moved.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="RelocationQualityFloor"
                            label="Relocation Quality Floor"
                            command="SetRelocationQualityFloor"
                            number_of_elements="1"
                            default_values="0.3"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          A move is kept only when every tetrahedron around the point stays positive and keeps
          a radius ratio of at least the smaller of this and its own before the move.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputePerfusionError"
                         label="Compute Perfusion Error"
                         command="SetComputePerfusionError"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Field data PerfusionL2Error: the root-mean-square difference (percentage points)
          between the mesh-interpolated PerfusionPercent and the image, by quadrature. For
          benchmarks; it samples the image 32 times per tetrahedron.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Perfusion">
        <Property name="PerfusionArrayName" />
        <Property name="PerfusionReference" />
        <Property name="DefectThreshold" />
        <Property name="PerfusionVarianceThreshold" />
        <Property name="MaximumSubdivisionLevel" />
        <Property name="MinimumEdgeLength" />
        <Property name="SubdivisionCriterion" />
        <Property name="InterpolationErrorThreshold" />
        <Property name="SubdivisionEdge" />
        <Property name="RelocateInteriorPoints" />
        <Property name="RelocationQualityFloor" />
        <Property name="ComputePerfusionError" />
      </PropertyGroup>

      <OutputPort name="Mesh" index="0" />
      <OutputPort name="Front" index="1" />
      <Hints>
        <ShowInMenu category="Cardiac" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

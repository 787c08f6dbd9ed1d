# Tests of vtkMyocardiumMesher. Every mesh a test makes goes through CheckMyocardiumMesh
# (MyoMeshTestValidation), which uses the core's independent myomesh::ValidateMesh.
vtk_add_test_cxx(MyoMeshFiltersMyoMeshCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestMyocardiumMesherCases.cxx
  TestMyocardiumMesherBadInput.cxx
  TestMyocardiumMesherQuality.cxx
  TestMyocardiumMesherDeterminism.cxx
  TestMyocardiumMesherPartial.cxx
  TestMyocardiumMeshCheck.cxx
  TestMyocardiumMesherPerfusion.cxx
  TestMyocardiumMesherSegmentation.cxx
  TestMyocardiumMesherFlatCaps.cxx
  TestMyocardiumPhantomBlur.cxx)

# Regression image tests (vtkRegressionTestImage): the baseline is
# ../Data/Baseline/<TestName>.png (alternates <TestName>_1.png, ...). They render, so they need an
# X server: run under xvfb-run (scripts/test.sh). A failing test writes its picture and a .diff.png
# into the -T directory, which vtkTesting does not create.
file(MAKE_DIRECTORY "${_vtk_build_TEST_OUTPUT_DIRECTORY}")
vtk_add_test_cxx(MyoMeshFiltersMyoMeshCxxTests tests
  NO_DATA
  TestMyocardiumMesherQualityCut.cxx
  TestMyocardiumMesherConstructionSteps.cxx
  TestMyocardiumMesherPerfusionCut.cxx)

# One driver for all, with VTK's rendering test factory (offscreen-capable render windows,
# -V/-T handling). Linking VTK::RenderingOpenGL2 needs GLEW::GLEW and MPI::MPI_C to exist: see
# CMake/MyoMeshVTKDependencies.cmake.
vtk_test_cxx_executable(MyoMeshFiltersMyoMeshCxxTests tests
  RENDERING_FACTORY
  MyoMeshTestCases.cxx
  MyoMeshTestRendering.cxx
  MyoMeshTestValidation.cxx)
# MyoMeshCore: ValidateMesh, the exact predicates and the quality measures of the plain C++ core.
target_link_libraries(MyoMeshFiltersMyoMeshCxxTests PRIVATE MyoMeshCore)

# The test names are <module>Cxx-<file>; find them rather than spelling the prefix.
get_property(all_tests DIRECTORY PROPERTY TESTS)
foreach (test IN LISTS all_tests)
  if (test MATCHES "Cxx-TestMyocardiumMesherBadInput$")
    # Bad input must be refused within seconds (the test also times each case itself).
    set_tests_properties("${test}" PROPERTIES TIMEOUT 60)
  elseif (test MATCHES "Cxx-TestMyocardiumMesher(QualityCut|ConstructionSteps|PerfusionCut)$")
    set_tests_properties("${test}" PROPERTIES TIMEOUT 120 LABELS "rendering")
  elseif (test MATCHES "Cxx-TestMyocardium")
    set_tests_properties("${test}" PROPERTIES TIMEOUT 600)
  endif ()
endforeach ()


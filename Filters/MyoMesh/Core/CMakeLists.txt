# The meshing core: plain C++ in namespace myomesh, no vtkObject. CGAL stays inside these sources.
add_library(MyoMeshCore STATIC
  AdvancingFront.cxx
  BaseRing.cxx
  BoundaryRecovery.cxx
  Cavity.cxx
  DelaunayFill.cxx
  EdgeSplitting.cxx
  GaussianBlur.cxx
  Frontier.cxx
  Improvement.cxx
  Kernel.cxx
  OutsidePoints.cxx
  LeftVentricleGeometry.cxx
  MeshValidation.cxx
  PerfusionPhantom.cxx
  PerfusionQuantification.cxx
  Predicates.cxx
  Quality.cxx
  QualityRefinement.cxx
  Refinement.cxx
  Relocation.cxx
  ShellDiagnostics.cxx
  ShellPreparation.cxx
  ShellRows.cxx
  Smoothing.cxx
  SliverRemoval.cxx
  SurfaceCleaning.cxx
  SurfaceEnclosure.cxx
  SurfaceIntersection.cxx
  SurfaceTopology.cxx
  TetComplex.cxx
  Types.cxx
  WallPoints.cxx
  WallThickness.cxx)
set_target_properties(MyoMeshCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The phantom's blur equals vtkImageGaussianSmooth bit for bit only if each product and sum is
# rounded on its own, as in ParaView's generic x86-64 VTK: no fused multiply-add, whatever -march.
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(GaussianBlur.cxx PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif ()
target_include_directories(MyoMeshCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/myomesh/core>")
# Threads: independent steps run on two cores (Concurrency.h).
find_package(Threads REQUIRED)
target_link_libraries(MyoMeshCore PRIVATE CGAL::CGAL Threads::Threads)
target_compile_features(MyoMeshCore PUBLIC cxx_std_17)
install(TARGETS MyoMeshCore EXPORT MyoMesh ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

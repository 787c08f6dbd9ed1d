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
  QualityOrder.cxx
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
# Each product and sum rounded on its own, whatever -march: no fused multiply-add. The phantom's
# blur then equals vtkImageGaussianSmooth bit for bit (ParaView's VTK is generic x86-64), and the
# predicates' error bounds and error-free sums hold. Other compilers need their own flag for
# this; only GCC and Clang are built here. PUBLIC: Orient3D's filter is inline in Predicates.h,
# so C++ code that includes it needs it too.
target_compile_options(MyoMeshCore PUBLIC
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang>:-ffp-contract=off>)
# The core's headers are not installed: it is not an API of its own (the module's classes are),
# so the include directory is the build tree's only.
target_include_directories(MyoMeshCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
# Threads: independent steps run on two cores (Concurrency.h). CGAL::CGAL is an alias of CGAL's
# imported target CGAL, the name an export writes; the package's config file finds CGAL again for
# a static build, where consumers link the core.
find_package(Threads REQUIRED)
target_link_libraries(MyoMeshCore PRIVATE CGAL::CGAL Threads::Threads)
target_compile_features(MyoMeshCore PUBLIC cxx_std_17)
# A shared module holds the core whole; only a static one needs its archive at a consumer's link.
if (NOT BUILD_SHARED_LIBS)
  install(TARGETS MyoMeshCore EXPORT MyoMesh ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

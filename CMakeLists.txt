cmake_minimum_required(VERSION 3.16)
project(MyoMesh VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/CMake")

option(BUILD_TESTING "Build the MyoMesh tests" ON)
# Shared: the Python extension, the ParaView plugin and downstream programs then load one copy of
# the module (and of its vtkObject classes) instead of each linking its own.
option(BUILD_SHARED_LIBS "Build the VTK module as a shared library" ON)
option(MYOMESH_WRAP_PYTHON "Build the Python package 'myomesh' (VTK's Python wrapping)" ON)
option(MYOMESH_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin (needs ParaView's CMake package)" ON)
# Same layout as Debian's python3-paraview (vtkmodules in <prefix>/lib/python3/dist-packages), so an
# install to /usr/local is importable without PYTHONPATH.
set(MYOMESH_PYTHON_DESTINATION "lib/python3/dist-packages"
  CACHE STRING "Where the Python package goes, relative to the prefix (build and install tree)")
mark_as_advanced(MYOMESH_PYTHON_DESTINATION)

# ParaView 5.11 ships the VTK we build against (see README: VTK_DIR). CXX only: with C enabled,
# the MPI C check of its VTK-m fails (Debian ships no openmpi headers with ParaView).
set(myomesh_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersGeneral FiltersSources FiltersGeometry FiltersVerdict FiltersExtraction
  FiltersModeling
  IOXML IOLegacy IOGeometry IOPLY IOImage
  ImagingGeneral # tests only: the phantom's blur against vtkImageGaussianSmooth
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionStyle
  TestingCore TestingRendering)
if (MYOMESH_WRAP_PYTHON)
  # Without these two the wrapping fails: no Python3::Module target, no Python.h.
  list(APPEND myomesh_vtk_components Python WrappingPythonCore)
endif ()
find_package(VTK 9.1 REQUIRED COMPONENTS ${myomesh_vtk_components})
if (MYOMESH_BUILD_PARAVIEW_PLUGIN)
  # RemotingCore only: a bare find_package(ParaView) wants Qt5's CMake configs, and components such
  # as RemotingServerManager make it require VTK modules (double-conversion) whose -dev packages
  # Debian does not install with paraview-dev. All ParaView targets are imported either way, and the
  # plugin needs no Qt code of its own.
  get_filename_component(myomesh_paraview_hint "${VTK_DIR}/.." ABSOLUTE)
  find_package(ParaView REQUIRED
    COMPONENTS RemotingCore
    HINTS "${myomesh_paraview_hint}")
endif ()
# GLEW::GLEW and MPI::MPI_C, named by ParaView's VTK targets (see the file for why).
include(MyoMeshVTKDependencies)
find_package(CGAL REQUIRED)

if (BUILD_TESTING)
  include(CTest)
  enable_testing()
endif ()

# The meshing core: plain C++ (namespace myomesh), no VTK.
add_subdirectory(Filters/MyoMesh/Core)

vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Filters/MyoMesh/vtk.module"
  REQUEST_MODULES MyoMesh::FiltersMyoMesh
  PROVIDES_MODULES myomesh_modules
  ENABLE_TESTS "${BUILD_TESTING}")

set(myomesh_cmake_destination "${CMAKE_INSTALL_LIBDIR}/cmake/MyoMesh")
vtk_module_build(
  MODULES ${myomesh_modules}
  INSTALL_EXPORT MyoMesh
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/myomesh"
  CMAKE_DESTINATION "${myomesh_cmake_destination}"
  TEST_DIRECTORY_NAME "Testing/Cxx"
  TEST_INPUT_DATA_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/Filters/MyoMesh/Testing"
  TEST_OUTPUT_DATA_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Testing/Data")

# Python: one extension module per VTK module (myomesh/MyoMeshFilters*.so) plus the package's
# __init__.py (Wrapping/Python). The extension imports the vtkmodules it depends on by itself.
if (MYOMESH_WRAP_PYTHON)
  vtk_module_wrap_python(
    MODULES ${myomesh_modules}
    TARGET MyoMesh::MyoMeshPython
    WRAPPED_MODULES myomesh_python_wrapped_modules
    PYTHON_PACKAGE myomesh
    HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/myomesh"
    MODULE_DESTINATION "${MYOMESH_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION "${myomesh_cmake_destination}"
    BUILD_STATIC OFF)
  add_subdirectory(Wrapping/Python)
endif ()

# ParaView: the plugin wraps the module built above (client-server wrapping + the server-manager
# XML); the module itself is not built twice.
if (MYOMESH_BUILD_PARAVIEW_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewPlugin/paraview.plugin"
    PROVIDES_PLUGINS myomesh_plugins
    ENABLE_BY_DEFAULT ON)
  # Installed (and built) under lib/paraview-5.11/plugins/MyoMesh/, where ParaView keeps its own.
  # The help generator needs Qt5's CMake configs, hence no XML documentation; the properties'
  # <Documentation> still shows as tooltips and in the Properties panel.
  paraview_plugin_build(
    PLUGINS ${myomesh_plugins}
    LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
    PLUGINS_FILE_NAME "MyoMesh.plugins.xml"
    DISABLE_XML_DOCUMENTATION ON)
endif ()

add_subdirectory(Applications)

# The CMake package: find_package(MyoMesh) + MyoMesh::FiltersMyoMesh for downstream projects.
include(MyoMeshPackage)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()

# Installs the CMake package that lets a downstream project write
#   find_package(MyoMesh REQUIRED)
#   target_link_libraries(app PRIVATE MyoMesh::FiltersMyoMesh)
#   vtk_module_autoinit(TARGETS app MODULES MyoMesh::FiltersMyoMesh)
# The targets come from vtk_module_build's export set "MyoMesh"; the module properties file it
# writes next to them (MyoMesh-vtk-module-properties.cmake) is what vtk_module_autoinit and
# vtk_module_wrap_* read downstream.
include(CMakePackageConfigHelpers)

install(EXPORT MyoMesh
  NAMESPACE MyoMesh::
  FILE MyoMesh-targets.cmake
  DESTINATION "${myomesh_cmake_destination}"
  COMPONENT development)

# find_package calls made by the modules (vtk_module_find_package), replayed downstream.
vtk_module_export_find_packages(
  CMAKE_DESTINATION "${myomesh_cmake_destination}"
  FILE_NAME "MyoMesh-vtk-module-find-packages.cmake"
  MODULES ${myomesh_modules})

set(MYOMESH_CONFIG_VTK_DIR "${VTK_DIR}")
set(MYOMESH_CONFIG_WRAP_PYTHON "${MYOMESH_WRAP_PYTHON}")
set(MYOMESH_CONFIG_PARAVIEW_PLUGIN "${MYOMESH_BUILD_PARAVIEW_PLUGIN}")
# 1 or 0, whatever spelling BUILD_SHARED_LIBS was given (empty builds static libraries).
if (BUILD_SHARED_LIBS)
  set(MYOMESH_CONFIG_STATIC 0)
else ()
  set(MYOMESH_CONFIG_STATIC 1)
endif ()
set(MYOMESH_CONFIG_CGAL_DIR "${CGAL_DIR}")
set(MYOMESH_CONFIG_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/${PARAVIEW_PLUGIN_SUBDIR}/MyoMesh")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/MyoMeshConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/CMakeFiles/MyoMeshConfig.cmake"
  INSTALL_DESTINATION "${myomesh_cmake_destination}"
  PATH_VARS MYOMESH_PYTHON_DESTINATION MYOMESH_CONFIG_PLUGIN_SUBDIR)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/CMakeFiles/MyoMeshConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${CMAKE_BINARY_DIR}/CMakeFiles/MyoMeshConfig.cmake"
    "${CMAKE_BINARY_DIR}/CMakeFiles/MyoMeshConfigVersion.cmake"
  DESTINATION "${myomesh_cmake_destination}"
  COMPONENT development)

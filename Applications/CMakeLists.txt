add_executable(myomesh myomesh.cxx huge_pages.cxx)
target_link_libraries(myomesh PRIVATE
  MyoMesh::FiltersMyoMesh
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOXML VTK::IOLegacy ${CMAKE_DL_LIBS})
target_compile_definitions(myomesh PRIVATE MYOMESH_VERSION="${PROJECT_VERSION}"
  MYOMESH_READERS_MODULE="$<TARGET_FILE_NAME:MyoMeshReaders>"
  MYOMESH_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
# Registers the object-factory overrides of the modules linked above (none are needed today, but
# an executable outside vtk_module_build must do this itself).
vtk_module_autoinit(TARGETS myomesh MODULES
  MyoMesh::FiltersMyoMesh
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::IOXML VTK::IOLegacy)
# Installed next to lib/: find libMyoMeshFilters and the readers' module there wherever the
# prefix is.
set_target_properties(myomesh PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS myomesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The readers only some files need (STL, OBJ, PLY; MetaImage, NRRD, NIfTI), loaded by myomesh
# when one does: linked, VTK::IOGeometry's dependencies were resident in every run.
add_library(MyoMeshReaders MODULE myomesh_readers.cxx)
target_link_libraries(MyoMeshReaders PRIVATE VTK::CommonCore VTK::CommonExecutionModel
  VTK::IOGeometry VTK::IOPLY VTK::IOImage)
target_compile_definitions(MyoMeshReaders PRIVATE MYOMESH_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS MyoMeshReaders MODULES VTK::IOGeometry VTK::IOPLY VTK::IOImage)
add_dependencies(myomesh MyoMeshReaders)
install(TARGETS MyoMeshReaders LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")

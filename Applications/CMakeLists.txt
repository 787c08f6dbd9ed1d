add_executable(myomesh myomesh.cxx)
target_link_libraries(myomesh PRIVATE
  MyoMesh::FiltersMyoMesh
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore
  VTK::IOXML VTK::IOLegacy VTK::IOGeometry VTK::IOPLY VTK::IOImage)
install(TARGETS myomesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# cmake -P script behind the test MyoMesh-InstallAndConsume (see Testing/CMakeLists.txt): installs
# the build tree into WORK_DIR/prefix and uses each part of it from there only.
cmake_minimum_required(VERSION 3.16)

function (step what)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "COMMAND")
  message(STATUS "${what}")
  execute_process(COMMAND ${arg_COMMAND}
    RESULT_VARIABLE result
    OUTPUT_VARIABLE output
    ERROR_VARIABLE output)
  if (NOT result EQUAL 0)
    message(FATAL_ERROR "${what} failed (${result}):\n${output}")
  endif ()
  message("${output}")
endfunction ()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

step("install into ${prefix}"
  COMMAND "${CMAKE_COMMAND}" --install "${MYOMESH_BUILD_DIR}" --prefix "${prefix}")

set(expected
  "include/myomesh/vtkMyocardiumMesher.h"
  "include/myomesh/vtkLeftVentricleSource.h"
  "include/myomesh/MyoMeshFiltersModule.h"
  "${LIBDIR}/libMyoMeshReaders.so"
  "${LIBDIR}/cmake/MyoMesh/MyoMeshConfig.cmake"
  "${LIBDIR}/cmake/MyoMesh/MyoMeshConfigVersion.cmake"
  "${LIBDIR}/cmake/MyoMesh/MyoMesh-targets.cmake"
  "${LIBDIR}/cmake/MyoMesh/MyoMesh-vtk-module-properties.cmake"
  "bin/myomesh")
if (SHARED)
  list(APPEND expected "${LIBDIR}/libMyoMeshFilters.so")
else ()
  # A consumer of the static module links the core's archive too (and CGAL, found again).
  list(APPEND expected "${LIBDIR}/libMyoMeshFilters.a" "${LIBDIR}/libMyoMeshCore.a")
endif ()
if (WRAP_PYTHON)
  list(APPEND expected "${PYTHON_DESTINATION}/myomesh/__init__.py")
endif ()
if (PARAVIEW_PLUGIN)
  list(APPEND expected
    "${LIBDIR}/${PLUGIN_SUBDIR}/MyoMesh/MyoMesh.so"
    "${LIBDIR}/${PLUGIN_SUBDIR}/MyoMesh.plugins.xml")
endif ()
foreach (file IN LISTS expected)
  if (NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif ()
endforeach ()

# The exported targets name only include directories and libraries the prefix and the system have.
step("the package's targets"
  COMMAND "${CMAKE_COMMAND}" -S "${MYOMESH_SOURCE_DIR}/Testing/ExportedTargets"
    -B "${WORK_DIR}/exported_targets" "-DCMAKE_PREFIX_PATH=${prefix}")

# C++: the README's downstream project, finding MyoMesh through CMAKE_PREFIX_PATH alone (the
# package brings the VTK it was built with).
set(downstream "${WORK_DIR}/mesh_phantom")
step("configure Examples/Cxx/MeshPhantom against the install"
  COMMAND "${CMAKE_COMMAND}" -S "${MYOMESH_SOURCE_DIR}/Examples/Cxx/MeshPhantom" -B "${downstream}"
    "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
step("build it" COMMAND "${CMAKE_COMMAND}" --build "${downstream}")
step("run it" COMMAND "${downstream}/mesh_phantom" "${WORK_DIR}/downstream.vtu")
if (NOT EXISTS "${WORK_DIR}/downstream.vtu")
  message(FATAL_ERROR "mesh_phantom wrote no ${WORK_DIR}/downstream.vtu")
endif ()
# The installed tool, relocated (RPATH relative to the prefix).
step("installed myomesh --phantom"
  COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
    "${prefix}/bin/myomesh" --phantom -o "${WORK_DIR}/cli.vtu")
# STL goes through the readers' module, which the installed tool loads from the prefix: two
# nested tetrahedra, as ASCII STL.
function(write_tetrahedron_stl path scale shift)
  set(v0 "${shift} ${shift} ${shift}")
  math(EXPR far "${shift} + ${scale}")
  set(v1 "${far} ${shift} ${shift}")
  set(v2 "${shift} ${far} ${shift}")
  set(v3 "${shift} ${shift} ${far}")
  set(text "solid tet\n")
  foreach (face "v0;v2;v1" "v0;v1;v3" "v0;v3;v2" "v1;v2;v3")
    string(APPEND text "facet normal 0 0 0\nouter loop\n")
    foreach (corner IN LISTS face)
      string(APPEND text "vertex ${${corner}}\n")
    endforeach ()
    string(APPEND text "endloop\nendfacet\n")
  endforeach ()
  string(APPEND text "endsolid tet\n")
  file(WRITE "${path}" "${text}")
endfunction()
write_tetrahedron_stl("${WORK_DIR}/endo.stl" 3 2)
write_tetrahedron_stl("${WORK_DIR}/epi.stl" 12 0)
step("installed myomesh reads STL"
  COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
    "${prefix}/bin/myomesh" --endo "${WORK_DIR}/endo.stl" --epi "${WORK_DIR}/epi.stl"
    -o "${WORK_DIR}/stl.vtu")
if (NOT EXISTS "${WORK_DIR}/stl.vtu")
  message(FATAL_ERROR "the installed myomesh wrote no ${WORK_DIR}/stl.vtu from STL")
endif ()

if (WRAP_PYTHON)
  # The installed package and the installed library behind it (not the build tree's).
  step("Python package from the install"
    COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
      "PYTHONPATH=${prefix}/${PYTHON_DESTINATION}" "${PYTHON}"
      "${MYOMESH_SOURCE_DIR}/Testing/Python/TestMyoMeshPython.py"
      --output "${WORK_DIR}/python.vtu"
      --expect-package-dir "${prefix}/${PYTHON_DESTINATION}"
      --expect-library-dir "${prefix}/${LIBDIR}")
endif ()

if (PARAVIEW_PLUGIN)
  # The installed plugin through PV_PLUGIN_PATH, as a user of the install sets it.
  step("ParaView plugin from the install"
    COMMAND "${CMAKE_COMMAND}" -E env "PV_PLUGIN_PATH=${prefix}/${LIBDIR}/${PLUGIN_SUBDIR}/MyoMesh"
      "${PVBATCH}" "${MYOMESH_SOURCE_DIR}/Examples/ParaView/mesh_phantom.py" "${WORK_DIR}/pv.vtu")
endif ()

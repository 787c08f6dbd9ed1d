# Configured by MyoMesh-InstallAndConsume against the install prefix: every MyoMesh:: target the
# package imports must name only what a consumer can use. CMake checks an imported target's
# include directories only once something compiles against it, and takes a bare link item for a
# library file, so a wrong one passes find_package and fails a consumer later.
cmake_minimum_required(VERSION 3.21) # IMPORTED_TARGETS
project(ExportedTargets LANGUAGES CXX)

find_package(MyoMesh REQUIRED)

get_directory_property(imported IMPORTED_TARGETS)
set(checked "")
foreach (target IN LISTS imported)
  if (NOT target MATCHES "^MyoMesh::")
    continue ()
  endif ()
  list(APPEND checked "${target}")
  get_target_property(directories "${target}" INTERFACE_INCLUDE_DIRECTORIES)
  foreach (directory IN LISTS directories)
    if (directory AND NOT EXISTS "${directory}")
      message(FATAL_ERROR "${target} names the include directory ${directory}, not installed")
    endif ()
  endforeach ()
  get_target_property(libraries "${target}" INTERFACE_LINK_LIBRARIES)
  foreach (library IN LISTS libraries)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" library "${library}")
    if (library AND NOT TARGET "${library}" AND NOT EXISTS "${library}")
      message(FATAL_ERROR "${target} links ${library}, neither a target nor a file")
    endif ()
  endforeach ()
endforeach ()
if (NOT "MyoMesh::FiltersMyoMesh" IN_LIST checked)
  message(FATAL_ERROR "the package imports no MyoMesh::FiltersMyoMesh (found: ${checked})")
endif ()
message(STATUS "checked ${checked}")

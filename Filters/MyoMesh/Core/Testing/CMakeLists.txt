# Unit tests of the plain C++ core: each file is a program whose non-zero exit is a failure.
function(myomesh_core_test name)
  add_executable(Core-${name} ${name}.cxx)
  target_link_libraries(Core-${name} PRIVATE MyoMeshCore)
  add_test(NAME MyoMeshCore-${name} COMMAND Core-${name})
endfunction()

myomesh_core_test(TestPredicates)
myomesh_core_test(TestQuality)
myomesh_core_test(TestMeshValidation)
myomesh_core_test(TestLeftVentricleGeometry)
myomesh_core_test(TestAdvancingFront)
myomesh_core_test(TestShellPreparation)

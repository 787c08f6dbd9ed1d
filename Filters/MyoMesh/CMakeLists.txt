set(classes
  vtkLeftVentricleSource
  vtkMyocardiumMesher)

vtk_module_add_module(MyoMesh::FiltersMyoMesh
  CLASSES ${classes})
vtk_module_link(MyoMesh::FiltersMyoMesh PRIVATE MyoMeshCore)

// Internal to the core: CGAL's Delaunay tetrahedralization with an id on every vertex (the point
// index) and on every cell (the caller's cell index, -1 for cells it does not use).
#pragma once

#include "Types.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

namespace myomesh
{
namespace delaunay
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_3<Id, Kernel>;
using CellBase = CGAL::Triangulation_cell_base_with_info_3<Id, Kernel,
  CGAL::Delaunay_triangulation_cell_base_3<Kernel>>;
using DataStructure = CGAL::Triangulation_data_structure_3<VertexBase, CellBase>;
using Triangulation = CGAL::Delaunay_triangulation_3<Kernel, DataStructure>;
}
}

#include "SurfaceEnclosure.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>

namespace myomesh
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

double Determinant(const Vec3& a, const Vec3& b, const Vec3& c)
{
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
}

Vec3 Minus(const Vec3& a, const Vec3& b)
{
  return Vec3{ a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
}

Vec3 LoopCentroid(const std::vector<Vec3>& points, const std::vector<Id>& loop)
{
  // Averaging offsets from the first loop point keeps the digits far from the origin.
  const Vec3& o = points[loop.front()];
  Vec3 sum = { 0.0, 0.0, 0.0 };
  for (const Id v : loop)
  {
    const Vec3 d = Minus(points[v], o);
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += d[k];
    }
  }
  const double n = static_cast<double>(loop.size());
  return Vec3{ o[0] + sum[0] / n, o[1] + sum[1] / n, o[2] + sum[2] / n };
}

EnclosedVolume SignedVolume(const std::vector<Vec3>& points, const std::vector<Tri>& triangles,
  const std::vector<Id>& boundaryLoop)
{
  EnclosedVolume result;
  if (triangles.empty())
  {
    return result;
  }
  const Vec3 o = points[triangles.front()[0]];
  const auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const double det = Determinant(Minus(a, o), Minus(b, o), Minus(c, o)) / 6.0;
    result.volume += det;
    result.magnitude += std::abs(det);
  };
  for (const Tri& t : triangles)
  {
    add(points[t[0]], points[t[1]], points[t[2]]);
  }
  if (!boundaryLoop.empty())
  {
    // The loop runs along its triangles' edges, so the cap runs each edge backwards: (b, a, centre).
    const Vec3 centre = LoopCentroid(points, boundaryLoop);
    for (std::size_t k = 0; k < boundaryLoop.size(); ++k)
    {
      const Vec3& a = points[boundaryLoop[k]];
      const Vec3& b = points[boundaryLoop[(k + 1) % boundaryLoop.size()]];
      add(b, a, centre);
    }
  }
  return result;
}

struct EnclosureTest::Internals
{
  Mesh mesh;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, K>> side;
};

EnclosureTest::EnclosureTest(const std::vector<Vec3>& points, const std::vector<Tri>& triangles,
  const std::vector<Id>& boundaryLoop)
  : Internal(new Internals)
{
  Mesh& mesh = Internal->mesh;
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(points.size() + 1);
  for (const Vec3& p : points)
  {
    vertices.push_back(mesh.add_vertex(K::Point_3(p[0], p[1], p[2])));
  }
  // Only the triangles' geometry matters to ray shooting, so faces Surface_mesh refuses to link
  // (they would make it non-manifold) go in as separate triangles rather than being dropped.
  const auto addTriangle = [&](Id a, Id b, Id c) {
    if (mesh.add_face(vertices[a], vertices[b], vertices[c]) == Mesh::null_face())
    {
      const K::Point_3 pa = mesh.point(vertices[a]), pb = mesh.point(vertices[b]),
                       pc = mesh.point(vertices[c]);
      mesh.add_face(mesh.add_vertex(pa), mesh.add_vertex(pb), mesh.add_vertex(pc));
    }
  };
  for (const Tri& t : triangles)
  {
    addTriangle(t[0], t[1], t[2]);
  }
  if (!boundaryLoop.empty())
  {
    const Vec3 c = LoopCentroid(points, boundaryLoop);
    vertices.push_back(mesh.add_vertex(K::Point_3(c[0], c[1], c[2])));
    const Id centre = static_cast<Id>(vertices.size()) - 1;
    for (std::size_t k = 0; k < boundaryLoop.size(); ++k)
    {
      addTriangle(boundaryLoop[(k + 1) % boundaryLoop.size()], boundaryLoop[k], centre);
    }
  }
  Internal->side.reset(new CGAL::Side_of_triangle_mesh<Mesh, K>(mesh));
}

EnclosureTest::~EnclosureTest() = default;

int EnclosureTest::Side(const Vec3& p) const
{
  switch ((*Internal->side)(K::Point_3(p[0], p[1], p[2])))
  {
    case CGAL::ON_BOUNDED_SIDE:
      return 1;
    case CGAL::ON_UNBOUNDED_SIDE:
      return -1;
    default:
      return 0;
  }
}
}

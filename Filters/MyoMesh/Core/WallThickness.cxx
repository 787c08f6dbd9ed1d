#include "WallThickness.h"

#include "Concurrency.h"
#include "VectorMath.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <algorithm>
#include <cmath>

namespace myomesh
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

double Median(std::vector<double>& values)
{
  if (values.empty())
  {
    return 0.0;
  }
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}
}

double WallThicknessInEdges(const Shell& shell)
{
  std::vector<double> endoEdges, epiEdges;
  for (std::size_t i = 0; i < shell.faces.size(); ++i)
  {
    if (shell.faceLabels[i] == FaceLabel::BaseRing)
    {
      continue;
    }
    std::vector<double>& edges = shell.faceLabels[i] == FaceLabel::Endocardium ? endoEdges : epiEdges;
    const Tri& f = shell.faces[i];
    for (int k = 0; k < 3; ++k)
    {
      edges.push_back(Norm(Sub(shell.points[f[k]], shell.points[f[(k + 1) % 3]])));
    }
  }
  const double edge = std::min(Median(endoEdges), Median(epiEdges));
  if (endoEdges.empty() || epiEdges.empty() || !(edge > 0.0))
  {
    return 0.0;
  }
  // Every shell point is on a face (preparation drops the unused ones): the endocardium's come
  // first, then the epicardium's.
  const auto endoCount = static_cast<std::size_t>(shell.numberOfEndocardialPoints);
  using Search = CGAL::Orthogonal_k_neighbor_search<CGAL::Search_traits_3<K>>;
  std::vector<K::Point_3> endo;
  for (std::size_t v = 0; v < endoCount; ++v)
  {
    endo.emplace_back(shell.points[v][0], shell.points[v][1], shell.points[v][2]);
  }
  Search::Tree tree(endo.begin(), endo.end());
  // Built here, not at the first query: the queries then only read it, and the epicardium's two
  // halves are asked on two cores (the search was a thirtieth of the shared ico-xl's run).
  tree.build();
  std::vector<double> distances(shell.points.size() - endoCount);
  const auto nearest = [&](std::size_t low, std::size_t high) {
    for (std::size_t v = low; v < high; ++v)
    {
      const Search search(tree, K::Point_3(shell.points[v][0], shell.points[v][1], shell.points[v][2]), 1);
      // The search reports squared distances; the nearest one's value does not depend on ties.
      distances[v - endoCount] = std::sqrt(search.begin()->second);
    }
  };
  const std::size_t half = endoCount + distances.size() / 2;
  RunBoth([&] { nearest(endoCount, half); }, [&] { nearest(half, shell.points.size()); });
  return Median(distances) / edge;
}
}

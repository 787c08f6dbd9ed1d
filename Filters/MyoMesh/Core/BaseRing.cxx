#include "BaseRing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/property_map/property_map.hpp>

#include <set>

namespace myomesh
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;

double SquaredDistance(const Vec3& a, const Vec3& b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

// Closest (endocardial, epicardial) loop positions, by a k-d tree over the epicardial loop so that
// long loops stay O(n log n). Ties go to the smallest positions, for determinism.
std::pair<std::size_t, std::size_t> ClosestPair(const std::vector<Vec3>& points,
  const std::vector<Id>& endo, const std::vector<Id>& epi)
{
  using PointMap = boost::iterator_property_map<const K::Point_3*,
    boost::typed_identity_property_map<std::size_t>>;
  using Traits = CGAL::Search_traits_adapter<std::size_t, PointMap, CGAL::Search_traits_3<K>>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using Tree = Search::Tree;

  std::vector<K::Point_3> epiPoints;
  epiPoints.reserve(epi.size());
  for (const Id v : epi)
  {
    epiPoints.emplace_back(points[v][0], points[v][1], points[v][2]);
  }
  const PointMap map(epiPoints.data());
  Tree tree(boost::counting_iterator<std::size_t>(0),
    boost::counting_iterator<std::size_t>(epiPoints.size()), Tree::Splitter(), Traits(map));
  Search::Distance distance(map);

  std::pair<std::size_t, std::size_t> best = { 0, 0 };
  double bestDistance = SquaredDistance(points[endo[0]], points[epi[0]]);
  for (std::size_t i = 0; i < endo.size(); ++i)
  {
    const Vec3& p = points[endo[i]];
    Search search(tree, K::Point_3(p[0], p[1], p[2]), 1, 0, true, distance);
    for (const auto& neighbour : search)
    {
      const std::size_t j = neighbour.first;
      const double d = SquaredDistance(p, points[epi[j]]);
      if (d < bestDistance || (d == bestDistance && std::make_pair(i, j) < best))
      {
        bestDistance = d;
        best = { i, j };
      }
    }
  }
  return best;
}
}

bool TriangulateBaseRing(const std::vector<Vec3>& points, const std::vector<Id>& endocardialLoop,
  const std::vector<Id>& epicardialLoop, std::vector<Tri>& ring, std::string& error)
{
  ring.clear();
  const std::size_t n = endocardialLoop.size();
  const std::size_t m = epicardialLoop.size();
  if (n < 3 || m < 3)
  {
    error = "a base loop has fewer than three points";
    return false;
  }
  const auto start = ClosestPair(points, endocardialLoop, epicardialLoop);
  const auto E = [&](std::size_t i) { return endocardialLoop[(start.first + i) % n]; };
  const auto P = [&](std::size_t j) { return epicardialLoop[(start.second + j) % m]; };

  // A diagonal (E(i), P(j)) used twice would give an edge of four triangles; the first and last
  // diagonal are the same one, which is how the band closes.
  std::set<std::pair<std::size_t, std::size_t>> diagonals = { { 0, 0 } };
  const auto isNew = [&](std::size_t i, std::size_t j) {
    const bool closing = i == n && j == m;
    return closing || diagonals.count({ i % n, j % m }) == 0;
  };
  std::size_t i = 0, j = 0;
  ring.reserve(n + m);
  while (i < n || j < m)
  {
    const bool canAdvanceEndo = i < n && isNew(i + 1, j);
    const bool canAdvanceEpi = j < m && isNew(i, j + 1);
    bool advanceEndo = canAdvanceEndo;
    if (canAdvanceEndo && canAdvanceEpi)
    {
      advanceEndo = SquaredDistance(points[E(i + 1)], points[P(j)]) <=
        SquaredDistance(points[E(i)], points[P(j + 1)]);
    }
    else if (!canAdvanceEpi && !canAdvanceEndo)
    {
      error = "the base ring between the endocardial and epicardial base loops could not be "
              "triangulated: the loops are too different in shape to zip together";
      return false;
    }
    if (advanceEndo)
    {
      ring.push_back(Tri{ E(i), E(i + 1), P(j) });
      ++i;
    }
    else
    {
      ring.push_back(Tri{ E(i), P(j + 1), P(j) });
      ++j;
    }
    diagonals.insert({ i % n, j % m });
  }
  return true;
}
}

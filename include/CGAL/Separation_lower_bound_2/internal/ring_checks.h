// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_RING_CHECKS_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_RING_CHECKS_H

#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/internal/boundary_incidence.h>
#include <CGAL/Separation_lower_bound_2/internal/segment_pairs.h>

#include <CGAL/enum.h>
#include <CGAL/intersections.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace internal {

// Removes consecutive repeated vertices, cyclically (so also a closing point equal to the first).
template <class K>
Ring<K> remove_repeated_vertices(Ring<K> ring)
{
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  while(ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

// Throws Invalid_input unless `ring` (already without repeated consecutive vertices) bounds
// a simple polygon of nonzero area. Collinear consecutive vertices are allowed, a spike
// (an edge doubling back on the previous one) is not.
template <class K>
void check_simple_ring(const Ring<K>& ring, const std::string& name)
{
  typedef typename K::Point_2 Point_2;
  typedef typename K::Segment_2 Segment_2;
  {
    std::vector<Point_2> distinct(ring);
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if(distinct.size() < 3)
      throw Invalid_input(name + " has fewer than 3 distinct vertices (" + std::to_string(distinct.size()) + ")");
    bool all_collinear = true;
    for(std::size_t i = 2; i < distinct.size() && all_collinear; ++i)
      all_collinear = (CGAL::orientation(distinct[0], distinct[1], distinct[i]) == CGAL::COLLINEAR);
    if(all_collinear) throw Invalid_input(name + " has zero area (all its vertices are collinear)");
  }
  const std::size_t n = ring.size();
  // spikes: edge i+1 doubling back on edge i
  for(std::size_t i = 0; i < n; ++i) {
    const Point_2& p = ring[i];
    const Point_2& q = ring[(i + 1) % n];
    const Point_2& r = ring[(i + 2) % n];
    if(CGAL::orientation(p, q, r) == CGAL::COLLINEAR && ((q - p) * (r - q)) < 0)
      throw Invalid_input(name + " is not simple: it doubles back on itself at vertex " +
                          std::to_string((i + 1) % n) + " " + approx_point_string<K>(q));
  }
  const std::vector<Segment_2> edges = ring_edges<K>(ring);
  std::string problem;
  for_each_box_self_overlap(edges, [&](std::size_t i, std::size_t j) {
    if(!problem.empty()) return;
    if(i > j) std::swap(i, j);
    const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
    if(adjacent) return; // sharing a vertex; doubling back was checked above
    if(CGAL::do_intersect(edges[i], edges[j])) {
      problem = name + " is not simple: edges " + std::to_string(i) + " and " + std::to_string(j) +
                " intersect near " + approx_point_string<K>(edges[j].source());
      auto inter = CGAL::intersection(edges[i], edges[j]);
      if(inter)
        if(const Point_2* pt = boost::get<Point_2>(&*inter))
          problem = name + " is not simple: edges " + std::to_string(i) + " and " + std::to_string(j) +
                    " intersect at " + approx_point_string<K>(*pt);
    }
  });
  if(!problem.empty()) throw Invalid_input(problem);
}

// Throws unless the rings do not meet at all.
template <class K>
void check_disjoint_rings(const Ring<K>& a, const std::string& name_a, const Ring<K>& b, const std::string& name_b)
{
  const auto ea = ring_edges<K>(a), eb = ring_edges<K>(b);
  bool meet = false;
  for_each_box_overlap(ea, eb, [&](std::size_t i, std::size_t j) {
    if(!meet && CGAL::do_intersect(ea[i], eb[j])) meet = true;
  });
  if(meet) throw Invalid_input(name_a + " touches or crosses " + name_b);
}

template <class K>
bool is_counterclockwise(const Ring<K>& ring)
{
  K k;
  return CGAL::orientation_2(ring.begin(), ring.end(), k) == CGAL::COUNTERCLOCKWISE;
}

} // namespace internal
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_RING_CHECKS_H

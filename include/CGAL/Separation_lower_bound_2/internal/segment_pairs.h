// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SEGMENT_PAIRS_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SEGMENT_PAIRS_H

#include <CGAL/Bbox_2.h>
#include <CGAL/box_intersection_d.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace internal {

// Bounding-box filter over segments (or anything with bbox()): calls f(i, j)
// for every pair whose closed boxes overlap, i indexing `a` and j indexing `b`.
// The boxes of exact kernels enclose the exact objects, so no pair that
// really touches is missed; the caller decides with exact predicates.
template <class Object, class F>
void for_each_box_overlap(const std::vector<Object>& a, const std::vector<Object>& b, F f)
{
  typedef CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t> Box;
  std::vector<Box> ba, bb;
  ba.reserve(a.size());
  bb.reserve(b.size());
  for(std::size_t i = 0; i < a.size(); ++i) ba.push_back(Box(a[i].bbox(), i));
  for(std::size_t j = 0; j < b.size(); ++j) bb.push_back(Box(b[j].bbox(), j));
  CGAL::box_intersection_d(ba.begin(), ba.end(), bb.begin(), bb.end(),
                           [&](const Box& x, const Box& y) { f(x.info(), y.info()); });
}

// Same within one sequence: f(i, j) once per overlapping pair, i != j.
template <class Object, class F>
void for_each_box_self_overlap(const std::vector<Object>& a, F f)
{
  typedef CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t> Box;
  std::vector<Box> ba;
  ba.reserve(a.size());
  for(std::size_t i = 0; i < a.size(); ++i) ba.push_back(Box(a[i].bbox(), i));
  CGAL::box_self_intersection_d(ba.begin(), ba.end(),
                                [&](const Box& x, const Box& y) { f(x.info(), y.info()); });
}

} // namespace internal
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SEGMENT_PAIRS_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_PLANNING_BOX_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_PLANNING_BOX_2_H

#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>

#include <CGAL/Iso_rectangle_2.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
The box of the plan (\ref secDPBox): the axis-aligned square centred on the bounding box of A
and B, its side `(1 + 2 * margin)` times the larger side of that bounding box. With B not
given (the square block around A) and margin 0 it is B's outer ring. Exact.
\throws Invalid_input if `margin < 0`.
*/
template <class K>
CGAL::Iso_rectangle_2<K> planning_box_2(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair,
                                        const typename K::FT& margin = typename K::FT(0))
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  if(margin < 0) throw Separation_lower_bound_2::Invalid_input("the box margin must not be negative");
  std::vector<Point> all(pair.atomic().vertices_begin(), pair.atomic().vertices_end());
  all.insert(all.end(), pair.divisible().outer_boundary().vertices_begin(), pair.divisible().outer_boundary().vertices_end());
  const internal::Exact_box<K> b(all);
  const FT half = (CGAL::max)(b.x1 - b.x0, b.y1 - b.y0) * (FT(1) + FT(2) * margin) / FT(2);
  const FT cx = (b.x0 + b.x1) / FT(2), cy = (b.y0 + b.y1) / FT(2);
  return CGAL::Iso_rectangle_2<K>(Point(cx - half, cy - half), Point(cx + half, cy + half));
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
The largest coordinate magnitude the planner accepts, 2^500 (about 3.3e150): CGAL 5.5's
Boolean set operations, which the planner uses, crash on Epeck coordinates whose squares
overflow a double. The reader and the verifier have no such limit.
*/
inline double max_planning_coordinate() { return std::ldexp(1.0, 500); }

/*!
\ingroup PkgDisassemblyPlanning2Ref
Refuses a planning box (`planning_box_2()`) that reaches beyond `max_planning_coordinate()`.
\throws Invalid_input with a one-line message saying how far it reaches.
*/
template <class K>
void check_planning_range_2(const CGAL::Iso_rectangle_2<K>& box)
{
  const typename K::FT limit(max_planning_coordinate());
  for(const typename K::FT& c : {box.xmin(), box.ymin(), box.xmax(), box.ymax()})
    if(CGAL::abs(c) > limit) {
      std::ostringstream reach;
      const double d = CGAL::to_double(CGAL::abs(c));
      if(std::isfinite(d)) reach << "about " << std::setprecision(3) << d;
      else reach << "beyond 1.8e308";
      throw Separation_lower_bound_2::Invalid_input("the planner supports coordinates up to 2^500 (about 3.3e150) in magnitude, its box included; this instance's box reaches " +
                                                   reach.str());
    }
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_PLANNING_BOX_2_H

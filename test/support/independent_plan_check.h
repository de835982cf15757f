// SPDX-License-Identifier: GPL-3.0-or-later
// A slow check of a plan that shares no code with verify_plan_2(): CGAL's regularised Boolean
// set operations on exact polygons decide the tiling and every sweep. It implements the plan
// semantics of the manual (doc/Disassembly_planning_2): the parts are simple, convex and
// counter-clockwise; their union is B and their areas add up to B's (interiors pairwise
// disjoint); each move's sweep of each part (the convex hull of the part and its translate)
// has no area in common with A or with any part of a piece still present; a piece is gone once
// all its parts lie in one closed half-plane beyond a side of the box, and its later moves are
// ignored; every piece is gone at the end. Tests use it to decide what the verifier must say.
#ifndef DIVSEP_TEST_INDEPENDENT_PLAN_CHECK_H
#define DIVSEP_TEST_INDEPENDENT_PLAN_CHECK_H

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/convex_hull_2.h>

#include <CGAL/Disassembly_planning_2/Plan_2.h>

#include <cstddef>
#include <iterator>
#include <map>
#include <vector>

namespace divsep_test {

template <class K>
struct Independent_plan_check
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  typedef CGAL::Polygon_2<K> Polygon;

  // exact boxes: a regularised intersection needs overlapping interiors of the boxes first
  static bool boxes_overlap(const Polygon& p, const Polygon& q)
  {
    return p.left_vertex()->x() < q.right_vertex()->x() && q.left_vertex()->x() < p.right_vertex()->x() &&
           p.bottom_vertex()->y() < q.top_vertex()->y() && q.bottom_vertex()->y() < p.top_vertex()->y();
  }

  static bool areas_meet(const Polygon& p, const Polygon& q)
  {
    if(!boxes_overlap(p, q)) return false;
    CGAL::Polygon_set_2<K> s(p);
    s.intersection(q);
    return !s.is_empty();
  }

  static Polygon sweep(const Polygon& p, const typename K::Vector_2& v)
  {
    std::vector<Point> pts(p.vertices_begin(), p.vertices_end()), hull;
    for(const Point& q : p.vertices()) pts.push_back(q + v);
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
    return Polygon(hull.begin(), hull.end());
  }

  // true iff the plan is valid; assumes its A and B form a valid instance inside the box
  static bool valid(const CGAL::Disassembly_planning_2::Plan_2<K>& plan)
  {
    std::map<std::size_t, std::size_t> index;
    std::vector<std::vector<Polygon>> parts;
    FT sum = 0;
    std::vector<Polygon> every;
    for(const auto& piece : plan.pieces) {
      if(!index.emplace(piece.id, parts.size()).second || piece.parts.empty()) return false;
      parts.push_back(piece.parts);
      for(const Polygon& p : piece.parts) {
        if(p.size() < 3 || !p.is_simple() || !p.is_convex() || p.orientation() != CGAL::COUNTERCLOCKWISE) return false;
        sum += p.area();
        every.push_back(p);
      }
    }
    CGAL::Polygon_set_2<K> all;
    all.join(every.begin(), every.end());
    FT b_area = plan.divisible.outer_boundary().area();
    for(auto h = plan.divisible.holes_begin(); h != plan.divisible.holes_end(); ++h) b_area += h->area(); // holes are clockwise
    if(CGAL::abs(b_area) != sum) return false;
    CGAL::Polygon_set_2<K> difference(all);
    difference.symmetric_difference(plan.divisible);
    if(!difference.is_empty()) return false;
    const auto& box = plan.box;
    std::vector<bool> gone(parts.size(), false);
    for(const auto& m : plan.moves) {
      const auto it = index.find(m.piece);
      if(it == index.end()) return false;
      const std::size_t i = it->second;
      if(gone[i]) continue;
      for(const Polygon& p : parts[i]) {
        const Polygon s = sweep(p, m.translation);
        if(areas_meet(s, plan.atomic)) return false;
        for(std::size_t j = 0; j < parts.size(); ++j)
          if(j != i && !gone[j])
            for(const Polygon& q : parts[j])
              if(areas_meet(s, q)) return false;
      }
      bool left = true, right = true, below = true, above = true;
      for(Polygon& p : parts[i]) {
        Polygon moved;
        for(const Point& q : p.vertices()) {
          const Point v = q + m.translation;
          left = left && v.x() <= box.xmin();
          right = right && v.x() >= box.xmax();
          below = below && v.y() <= box.ymin();
          above = above && v.y() >= box.ymax();
          moved.push_back(v);
        }
        p = moved;
      }
      gone[i] = left || right || below || above;
    }
    for(bool g : gone)
      if(!g) return false;
    return true;
  }
};

} // namespace divsep_test

#endif // DIVSEP_TEST_INDEPENDENT_PLAN_CHECK_H

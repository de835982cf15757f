// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_PLANNING_GEOMETRY_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_PLANNING_GEOMETRY_2_H

// The planners' geometry: convex parts, their sweeps and overlap tests, triangulations. The
// verifier does not use it (it has its own, Verification_geometry_2.h): a wrong helper here
// makes a plan that verify_plan_2() rejects, never one it accepts.

#include <CGAL/Bbox_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Filtered_kernel.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/ch_graham_andrew.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {
namespace internal {

/// Eager exact rationals: the planners' sweeps and cell classifications are degenerate all the
/// time (collinear hull points, grid lines through vertices), which a lazy kernel decides only
/// exactly, one predicate at a time.
typedef CGAL::Filtered_kernel<CGAL::Simple_cartesian<CGAL::Exact_rational>> Exact_kernel;

template <class K>
CGAL::Polygon_2<Exact_kernel> converted(const CGAL::Polygon_2<K>& p)
{
  CGAL::Cartesian_converter<K, Exact_kernel> to_exact;
  std::vector<typename Exact_kernel::Point_2> q;
  q.reserve(p.size());
  std::transform(p.vertices_begin(), p.vertices_end(), std::back_inserter(q), to_exact);
  return CGAL::Polygon_2<Exact_kernel>(q.begin(), q.end());
}

template <class K>
CGAL::Polygon_with_holes_2<Exact_kernel> converted(const CGAL::Polygon_with_holes_2<K>& p)
{
  CGAL::Polygon_with_holes_2<Exact_kernel> out(converted(p.outer_boundary()));
  for(auto h = p.holes_begin(); h != p.holes_end(); ++h) out.add_hole(converted(*h));
  return out;
}

/// A convex polygon, its vertices counter-clockwise.
template <class K>
using Convex = std::vector<typename K::Point_2>;

/// The vertices of the convex polygon `p`, counter-clockwise (reversed if `p` is clockwise).
template <class K>
Convex<K> ccw_convex(const CGAL::Polygon_2<K>& p)
{
  Convex<K> c(p.vertices_begin(), p.vertices_end());
  if(p.orientation() == CGAL::CLOCKWISE) std::reverse(c.begin(), c.end());
  return c;
}

/// `c` translated by `t`: each vertex one construction from `c`'s (a polygon moved along a path
/// is placed from its first placement each time, so its lazy points stay shallow).
template <class K>
Convex<K> translated(const Convex<K>& c, const typename K::Vector_2& t)
{
  Convex<K> out;
  out.reserve(c.size());
  for(const auto& q : c) out.push_back(q + t);
  return out;
}

/// The mean of the vertices of `p` (inside it if `p` is convex), exact.
template <class K>
typename K::Point_2 vertex_centroid(const CGAL::Polygon_2<K>& p)
{
  typename K::FT sx = 0, sy = 0;
  for(const auto& q : p.vertices()) {
    sx += q.x();
    sy += q.y();
  }
  const typename K::FT n(static_cast<int>(p.size()));
  return typename K::Point_2(sx / n, sy / n);
}

/// Interval enclosures of the vertices of a convex polygon: the overlap tests filter their
/// orientations on them (for exact rationals, converting a coordinate to an interval costs far
/// more than the interval arithmetic).
typedef std::array<CGAL::Interval_nt<false>, 2> Enclosure;

// (points of a lazy kernel such as Epeck have their approximation at hand: `x()` would make a
// new lazy number per coordinate)
template <class P, class = void>
struct Has_approximation : std::false_type
{};
template <class P>
struct Has_approximation<P, std::void_t<decltype(std::declval<const P&>().approx())>> : std::true_type
{};

template <class K>
std::vector<Enclosure> enclosures(const Convex<K>& p)
{
  typedef typename K::Point_2 Point;
  std::vector<Enclosure> out;
  out.reserve(p.size());
  std::transform(p.begin(), p.end(), std::back_inserter(out), [](const Point& v) {
    if constexpr(Has_approximation<Point>::value) {
      const auto& a = v.approx();
      return Enclosure{CGAL::Interval_nt<false>(a.x()), CGAL::Interval_nt<false>(a.y())};
    } else {
      return Enclosure{CGAL::Interval_nt<false>(CGAL::to_interval(v.x())), CGAL::Interval_nt<false>(CGAL::to_interval(v.y()))};
    }
  });
  return out;
}

/// Do the interiors of the convex polygons `p` and `q` (their vertices enclosed by `ep` and `eq`)
/// miss each other? They do iff the line of an edge of one of them has the other in its closed
/// right side. Exact: an orientation the intervals leave uncertain is decided by the kernel.
template <class K>
bool interiors_disjoint(const Convex<K>& p, const std::vector<Enclosure>& ep, const Convex<K>& q, const std::vector<Enclosure>& eq)
{
  // first all in intervals, under one rounding mode: an edge separates certainly (no vertex of
  // the other certainly or possibly left of it), or certainly not (one certainly left); decided
  // if one edge separates certainly or all certainly do not
  {
    CGAL::Protect_FPU_rounding<true> upward;
    auto separates = [](const std::vector<Enclosure>& er, const std::vector<Enclosure>& es) {
      bool unknown = false;
      for(std::size_t i = 0, j = er.size() - 1; i < er.size(); j = i++) {
        bool certainly_not = false, possibly_not = false;
        for(std::size_t k = 0; k < es.size() && !certainly_not; ++k) {
          const CGAL::Uncertain<CGAL::Orientation> o = CGAL::orientationC2(er[j][0], er[j][1], er[i][0], er[i][1], es[k][0], es[k][1]);
          if(!CGAL::is_certain(o)) possibly_not = true;
          else if(CGAL::get_certain(o) == CGAL::LEFT_TURN) certainly_not = true;
        }
        if(!certainly_not && !possibly_not) return CGAL::make_uncertain(true);
        if(!certainly_not) unknown = true;
      }
      return unknown ? CGAL::Uncertain<bool>::indeterminate() : CGAL::make_uncertain(false);
    };
    const CGAL::Uncertain<bool> a = separates(ep, eq);
    if(CGAL::is_certain(a) && CGAL::get_certain(a)) return true;
    const CGAL::Uncertain<bool> b = separates(eq, ep);
    if(CGAL::is_certain(b) && CGAL::get_certain(b)) return true;
    if(CGAL::is_certain(a) && CGAL::is_certain(b)) return false;
  }
  // then exactly where the intervals left it open
  auto left_turn = [](const typename K::Point_2& a, const typename K::Point_2& b, const typename K::Point_2& c,
                      const Enclosure& ea, const Enclosure& eb, const Enclosure& ec) {
    {
      CGAL::Protect_FPU_rounding<true> upward;
      const CGAL::Uncertain<CGAL::Orientation> o = CGAL::orientationC2(ea[0], ea[1], eb[0], eb[1], ec[0], ec[1]);
      if(CGAL::is_certain(o)) return CGAL::get_certain(o) == CGAL::LEFT_TURN;
    }
    return CGAL::left_turn(a, b, c);
  };
  auto an_edge_separates = [&](const Convex<K>& r, const std::vector<Enclosure>& er, const Convex<K>& s, const std::vector<Enclosure>& es) {
    for(std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
      bool none_left = true;
      for(std::size_t k = 0; k < s.size() && none_left; ++k) none_left = !left_turn(r[j], r[i], s[k], er[j], er[i], es[k]);
      if(none_left) return true;
    }
    return false;
  };
  return an_edge_separates(p, ep, q, eq) || an_edge_separates(q, eq, p, ep);
}

/// Do the interiors of the convex polygons `p` and `q` miss each other?
template <class K>
bool interiors_disjoint(const Convex<K>& p, const Convex<K>& q)
{
  return interiors_disjoint<K>(p, enclosures<K>(p), q, enclosures<K>(q));
}

template <class K>
CGAL::Bbox_2 bbox_of(const Convex<K>& p)
{
  return CGAL::bbox_2(p.begin(), p.end());
}

/// The sides of `box` beyond which the point `y` lies (closed half-planes): bits 1, 2, 4, 8 for
/// x <= xmin, x >= xmax, y <= ymin, y >= ymax. A set of points lies beyond the sides of the AND
/// of its points' bits. Exact.
template <class K>
unsigned box_sides_of(const typename K::Point_2& y, const CGAL::Iso_rectangle_2<K>& box)
{
  return (y.x() <= box.xmin() ? 1u : 0u) | (y.x() >= box.xmax() ? 2u : 0u) | (y.y() <= box.ymin() ? 4u : 0u) |
         (y.y() >= box.ymax() ? 8u : 0u);
}

/// The nonzero direction `d` scaled to twice the side of `box` (its larger extent) in x or y,
/// whichever is larger: a translation that takes anything inside the box out of it.
template <class K>
typename K::Vector_2 out_of_box(const typename K::Vector_2& d, const CGAL::Iso_rectangle_2<K>& box)
{
  typedef typename K::FT FT;
  const FT side = (CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin());
  return d * (FT(2) * side / (CGAL::max)(CGAL::abs(d.x()), CGAL::abs(d.y())));
}

/// The region swept by the convex polygon `r` (either orientation) translated by `v`: the
/// convex hull of `r` and its translate, counter-clockwise, read off `r`'s edges (those that `v`
/// leaves behind stay, those it leads with move by `v`; no point sorting, so no exact
/// comparisons of the translates); the Graham-Andrew hull where `r` is degenerate.
template <class K>
Convex<K> swept_hull(const Convex<K>& r, const typename K::Vector_2& v)
{
  const std::size_t n = r.size();
  auto graham = [&]() {
    Convex<K> points;
    points.reserve(2 * n);
    for(const auto& p : r) {
      points.push_back(p);
      points.push_back(p + v);
    }
    Convex<K> hull;
    CGAL::ch_graham_andrew(points.begin(), points.end(), std::back_inserter(hull));
    return hull;
  };
  if(n < 3 || v == CGAL::NULL_VECTOR) return graham();
  // r's orientation, at its lexicographically smallest vertex (a corner)
  const std::size_t lo = static_cast<std::size_t>(std::min_element(r.begin(), r.end(), [](const auto& a, const auto& b) {
                           return CGAL::compare_xy(a, b) == CGAL::SMALLER;
                         }) - r.begin());
  const CGAL::Orientation o = CGAL::orientation(r[(lo + n - 1) % n], r[lo], r[(lo + 1) % n]);
  if(o == CGAL::COLLINEAR) return graham();
  // per edge i (r[i] to r[i + 1]): 1 where v points to r's side of it (left behind), -1 where
  // away (it leads), 0 along it; a zero-length edge is degenerate
  std::vector<int> side(n);
  for(std::size_t i = 0; i < n; ++i) {
    const typename K::Vector_2 e = r[(i + 1) % n] - r[i];
    side[i] = static_cast<int>(CGAL::orientation(e, v)) * static_cast<int>(o);
    if(side[i] == 0 && e == CGAL::NULL_VECTOR) return graham();
  }
  Convex<K> hull;
  hull.reserve(n + 2);
  for(std::size_t i = 0; i < n; ++i) {
    const int in = side[(i + n - 1) % n], out = side[i];
    if(in < 0 && out > 0) { // from the leading side to the trailing one
      hull.push_back(r[i] + v);
      hull.push_back(r[i]);
      continue;
    }
    if(in > 0 || out > 0) hull.push_back(r[i]);
    if(in < 0 || out < 0) hull.push_back(r[i] + v);
  }
  if(o == CGAL::CLOCKWISE) std::reverse(hull.begin(), hull.end());
  return hull;
}

/// The exact bounding box of points: two convex polygons whose boxes' interiors miss each other
/// have disjoint interiors (the cheap exact answer for pieces side by side).
template <class K>
struct Exact_box
{
  typename K::FT x0, y0, x1, y1;

  explicit Exact_box(const Convex<K>& p)
  {
    const auto xs = std::minmax_element(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
    const auto ys = std::minmax_element(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.y() < b.y(); });
    x0 = xs.first->x();
    x1 = xs.second->x();
    y0 = ys.first->y();
    y1 = ys.second->y();
  }
};

/// The triangles of the region at odd nesting depth of a set of disjoint rings (the interior of
/// A for {A}; a polygon with holes for {outer, holes...}), in the order of the constrained
/// triangulation's finite faces: the parity of the constraints crossed from the infinite face.
template <class K>
std::vector<Convex<K>> odd_depth_triangles(const std::vector<std::vector<typename K::Point_2>>& rings)
{
  typedef CGAL::Triangulation_vertex_base_2<K> Vb;
  typedef CGAL::Triangulation_face_base_with_info_2<signed char, K> Fbi; // -1 unseen, else the parity
  typedef CGAL::Constrained_triangulation_face_base_2<K, Fbi> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef CGAL::Constrained_triangulation_2<K, Tds> CT;
  CT ct;
  for(const auto& r : rings)
    for(std::size_t i = 0; i < r.size(); ++i) ct.insert_constraint(r[i], r[(i + 1) % r.size()]);
  for(auto f = ct.all_faces_begin(); f != ct.all_faces_end(); ++f) f->info() = -1;
  std::vector<typename CT::Face_handle> stack{ct.infinite_face()};
  ct.infinite_face()->info() = 0;
  while(!stack.empty()) {
    const typename CT::Face_handle f = stack.back();
    stack.pop_back();
    for(int i = 0; i < 3; ++i) {
      const typename CT::Face_handle g = f->neighbor(i);
      if(g->info() != -1) continue;
      g->info() = static_cast<signed char>(ct.is_constrained(typename CT::Edge(f, i)) ? 1 - f->info() : f->info());
      stack.push_back(g);
    }
  }
  std::vector<Convex<K>> out;
  for(auto f = ct.finite_faces_begin(); f != ct.finite_faces_end(); ++f)
    if(f->info() == 1) out.push_back({f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()});
  return out;
}

/// The triangles of a polygon with holes, counter-clockwise (the convex parts of a plan's piece).
template <class K>
std::vector<CGAL::Polygon_2<K>> triangles_of(const CGAL::Polygon_with_holes_2<K>& p)
{
  std::vector<std::vector<typename K::Point_2>> rings{{p.outer_boundary().vertices_begin(), p.outer_boundary().vertices_end()}};
  for(auto h = p.holes_begin(); h != p.holes_end(); ++h) rings.push_back({h->vertices_begin(), h->vertices_end()});
  std::vector<CGAL::Polygon_2<K>> out;
  for(const auto& t : odd_depth_triangles<K>(rings)) {
    CGAL::Polygon_2<K> tri(t.begin(), t.end());
    if(tri.orientation() == CGAL::CLOCKWISE) tri.reverse_orientation();
    if(tri.orientation() == CGAL::COUNTERCLOCKWISE) out.push_back(std::move(tri));
  }
  return out;
}

/// Convex polygons with their boxes: which of them a query polygon's interior meets.
template <class K>
class Boxed
{
public:
  void add(Convex<K> p)
  {
    m_boxes.push_back(bbox_of<K>(p));
    m_enclosed.push_back(enclosures<K>(p));
    m_polygons.push_back(std::move(p));
  }

  /// Does the interior of `q` meet the interior of one of the polygons? `misses(box)`: true
  /// only if `q` certainly misses a polygon in that box (a filter before the exact test).
  template <class Misses>
  bool meets(const Convex<K>& q, const Misses& misses) const
  {
    const CGAL::Bbox_2 b = bbox_of<K>(q);
    std::vector<Enclosure> eq; // (made once a box overlaps)
    for(std::size_t i = 0; i < m_polygons.size(); ++i)
      if(CGAL::do_overlap(b, m_boxes[i]) && !misses(m_boxes[i])) {
        if(eq.empty()) eq = enclosures<K>(q);
        if(!interiors_disjoint<K>(m_polygons[i], m_enclosed[i], q, eq)) return true;
      }
    return false;
  }
  bool meets(const Convex<K>& q) const
  {
    return meets(q, [](const CGAL::Bbox_2&) { return false; });
  }

private:
  std::vector<Convex<K>> m_polygons;
  std::vector<std::vector<Enclosure>> m_enclosed; // per polygon, its vertices' enclosures
  std::vector<CGAL::Bbox_2> m_boxes;
};

// do two convex polygons have edges overlapping in a segment of positive length? Exact.
template <class K>
bool share_a_segment(const Convex<K>& a, const Convex<K>& b)
{
  for(std::size_t i = 0; i < a.size(); ++i) {
    const auto& p = a[i];
    const auto& q = a[(i + 1) % a.size()];
    const auto lo = (CGAL::min)(p, q), hi = (CGAL::max)(p, q); // lexicographic: the order along the line
    for(std::size_t j = 0; j < b.size(); ++j) {
      const auto& r = b[j];
      const auto& s = b[(j + 1) % b.size()];
      if(CGAL::orientation(p, q, r) != CGAL::COLLINEAR || CGAL::orientation(p, q, s) != CGAL::COLLINEAR) continue;
      if((CGAL::max)(lo, (CGAL::min)(r, s)) < (CGAL::min)(hi, (CGAL::max)(r, s))) return true;
    }
  }
  return false;
}

} // namespace internal
} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_PLANNING_GEOMETRY_2_H

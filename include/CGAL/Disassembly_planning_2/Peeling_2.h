// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_PEELING_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_PEELING_2_H

#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>

#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Envelope_diagram_1.h>
#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/envelope_2.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <list>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
The shadow of A along a path (\ref secDPPathPeeling): the points x from which the polyline
x, x + m_1, x + m_1 + m_2, ... of the translations `moves` meets A, i.e. the union over the
moves of A - (m_1 + ... + m_(i-1)) swept along -m_i (the Minkowski sum of A and the path
reversed), as a polygon set. A point outside it follows the path without touching the interior
of A. Exact: the union of the translates of A and of the quadrilaterals swept by their edges.
Empty for no moves.
*/
template <class K>
CGAL::Polygon_set_2<K> path_shadow_2(const CGAL::Polygon_2<K>& a, const std::vector<typename K::Vector_2>& moves)
{
  typedef typename K::Point_2 Point;
  typedef typename K::Vector_2 Vector;
  std::vector<CGAL::Polygon_2<K>> parts;
  CGAL::Polygon_2<K> aa = a;
  if(aa.orientation() == CGAL::CLOCKWISE) aa.reverse_orientation();
  Vector at = CGAL::NULL_VECTOR; // the translation of the path before the move
  for(const Vector& along : moves) {
    CGAL::Polygon_2<K> t;
    for(const Point& v : aa.vertices()) t.push_back(v - at);
    parts.push_back(t);
    for(std::size_t i = 0; i < t.size(); ++i) {
      const Point& p = t.vertex(static_cast<int>(i));
      const Point& q = t.vertex(static_cast<int>((i + 1) % t.size()));
      if(CGAL::orientation(p, q, q - along) == CGAL::COLLINEAR) continue; // parallel to the move: no area
      CGAL::Polygon_2<K> quad;
      for(const Point& v : {p, q, q - along, p - along}) quad.push_back(v);
      if(quad.orientation() == CGAL::CLOCKWISE) quad.reverse_orientation();
      parts.push_back(quad);
    }
    at = at + along;
  }
  CGAL::Polygon_set_2<K> s;
  s.join(parts.begin(), parts.end());
  return s;
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
The shadow of A along the direction d (directional peeling, \ref secDPPeeling): the points x from which
the segment x + t d, 0 <= t <= L, meets A, i.e. A swept along -d by L (the Minkowski sum of A
and the segment from 0 to -L d), as a polygon set: `path_shadow_2()` of the one move `along` = L d.
With L d at least the box side in x or y, a point of the box outside the shadow leaves the box
along d without touching the interior of A.
*/
template <class K>
CGAL::Polygon_set_2<K> shadow_2(const CGAL::Polygon_2<K>& a, const typename K::Vector_2& along)
{
  return path_shadow_2(a, std::vector<typename K::Vector_2>{along});
}

namespace internal {

// the four cardinal directions, the four diagonal ones and the eight (2, 1)-like ones between
// them, counter-clockwise from +x
template <class K>
std::vector<typename K::Vector_2> lattice_directions()
{
  const int d[16][2] = {{1, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 1}, {-1, 2}, {-1, 1}, {-2, 1},
                        {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2}, {0, -1}, {1, -2}, {1, -1}, {2, -1}};
  std::vector<typename K::Vector_2> out;
  for(const auto& v : d) out.emplace_back(v[0], v[1]);
  return out;
}

// A's shadow along d (shadow_2() of a long enough translation, out_of_box()) within `box`, where
// A lies: the same points of the box, from A's upper envelope in d instead of the union of
// A's edge sweeps (n log n, not n^2 for the many crossings of those sweeps). In the coordinates
// (u, v) = (x d_y - y d_x, x d_x + y d_y), exact (a rotation and a scaling: d goes to +v), a
// point of the box meets A going along +d before it leaves the box exactly when it lies under
// the upper envelope of A's edges not parallel to d (CGAL::upper_envelope_x_monotone_2()); the
// polygon returned is the region under that envelope down to below the box, mapped back. Outside
// the box it differs from the shadow.
template <class K>
CGAL::Polygon_set_2<K> box_shadow_2(const CGAL::Polygon_2<K>& a, const typename K::Vector_2& d, const CGAL::Iso_rectangle_2<K>& box)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  typedef CGAL::Arr_segment_traits_2<K> Traits;
  typedef typename Traits::X_monotone_curve_2 Segment;
  typedef CGAL::Envelope_diagram_1<Traits> Diagram;
  // (d scaled to a largest coordinate of 1: the same direction, and no products of tiny or huge
  // numbers where A's edges give d)
  const FT scale = (CGAL::max)(CGAL::abs(d.x()), CGAL::abs(d.y()));
  const FT dx = d.x() / scale, dy = d.y() / scale, s = dx * dx + dy * dy;
  // (exact values made at once: the envelope's predicates are degenerate at every vertex, and
  // exact values computed there from the whole expression each time would cost far more)
  auto flat = [](FT x) {
    CGAL::exact(x);
    return x;
  };
  auto to_uv = [&](const Point& p) { return Point(flat(p.x() * dy - p.y() * dx), flat(p.x() * dx + p.y() * dy)); };
  auto from_uv = [&](const Point& q) { return Point(flat((q.x() * dy + q.y() * dx) / s), flat((q.y() * dy - q.x() * dx) / s)); };
  std::vector<Segment> edges;
  for(std::size_t i = 0; i < a.size(); ++i) {
    const Point p = to_uv(a.vertex(static_cast<int>(i))), q = to_uv(a.vertex(static_cast<int>((i + 1) % a.size())));
    if(p.x() != q.x()) edges.emplace_back(p, q);
  }
  CGAL::Polygon_set_2<K> out;
  if(edges.empty()) return out;
  Diagram diagram;
  CGAL::upper_envelope_x_monotone_2(edges.begin(), edges.end(), diagram);
  FT low = to_uv(box.vertex(0)).y();
  for(int k = 1; k < 4; ++k) low = (CGAL::min)(low, to_uv(box.vertex(k)).y());
  low = low - FT(1);
  auto at = [](const Segment& e, const FT& u) {
    const Point &p = e.source(), &q = e.target();
    return p.y() + (q.y() - p.y()) * (u - p.x()) / (q.x() - p.x());
  };
  std::vector<Point> ring; // in (u, v): up at the left, along the envelope, down at the right
  auto add = [&](const Point& q) {
    if(ring.empty() || ring.back() != q) ring.push_back(q);
  };
  for(auto e = diagram.leftmost(); e != diagram.rightmost();) {
    const auto v = e->right();
    const auto next = v->right();
    const FT u = v->point().x();
    if(e->is_empty()) add(Point(u, low));
    else add(Point(u, at(e->curve(), u)));
    if(next->is_empty()) add(Point(u, low));
    else add(Point(u, at(next->curve(), u)));
    e = next;
  }
  CGAL::Polygon_2<K> p;
  for(const Point& q : ring) p.push_back(from_uv(q));
  if(p.size() < 3) return out;
  if(p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
  out.insert(p);
  return out;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
One peel: the regions of the remaining material whose points all leave along `direction` at
once (their segments to beyond the box miss the interior of A, and every point on such a
segment is in the peel too), each region a connected polygon with holes, in an order where no
region's sweep meets a region after it. Regions whose sweeps block each other in a cycle form
one `group` and move together; every region counts as a piece.
*/
template <class K>
struct Peel_2
{
  typename K::Vector_2 direction;                          ///< as given
  typename K::Vector_2 translation;                        ///< L d: beyond the box from anywhere in it
  std::vector<CGAL::Polygon_with_holes_2<K>> regions;      ///< the connected regions, in moving order
  std::vector<std::size_t> group;                          ///< per region: its move (regions of one group move together)
  typename K::FT area = 0;                                 ///< of all the regions
};

namespace internal {

// Kahn's order of n items, `before[b]` listing the items that must move before b: the items
// in a valid order, and those left over (in a cycle, or waiting on one), in index order
inline std::pair<std::vector<std::size_t>, std::vector<std::size_t>> moving_order(const std::vector<std::vector<std::size_t>>& before)
{
  const std::size_t n = before.size();
  std::vector<std::size_t> waiting(n, 0), order, left;
  std::vector<std::vector<std::size_t>> after(n);
  for(std::size_t b = 0; b < n; ++b) {
    waiting[b] = before[b].size();
    for(std::size_t a : before[b]) after[a].push_back(b);
  }
  std::list<std::size_t> ready;
  for(std::size_t r = 0; r < n; ++r)
    if(waiting[r] == 0) ready.push_back(r);
  std::vector<bool> placed(n, false);
  while(!ready.empty()) {
    const std::size_t r = ready.front();
    ready.pop_front();
    placed[r] = true;
    order.push_back(r);
    for(std::size_t b : after[r])
      if(--waiting[b] == 0) ready.push_back(b);
  }
  for(std::size_t r = 0; r < n; ++r)
    if(!placed[r]) left.push_back(r);
  return {order, left};
}

// exact area of a polygon with holes (outer counter-clockwise, holes clockwise or not)
template <class K>
typename K::FT area_of(const CGAL::Polygon_with_holes_2<K>& p)
{
  typename K::FT s = CGAL::abs(p.outer_boundary().area());
  for(auto h = p.holes_begin(); h != p.holes_end(); ++h) s -= CGAL::abs(h->area());
  return s;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
The peel of `remaining` along `direction` (see `Peel_2`): `remaining` minus `shadow`, the
shadow of A along `translation` (`shadow_2()`, with `translation` = L d long enough to leave
the box from anywhere in it), cut into its connected regions and ordered.
*/
template <class K>
Peel_2<K> peel_2(const CGAL::Polygon_set_2<K>& remaining, const CGAL::Polygon_set_2<K>& shadow,
                 const typename K::Vector_2& direction, const typename K::Vector_2& translation)
{
  Peel_2<K> peel;
  peel.direction = direction;
  peel.translation = translation;
  CGAL::Polygon_set_2<K> free;
  free.difference(remaining, shadow); // (into the empty set: no copy of `remaining` first)
  std::vector<CGAL::Polygon_with_holes_2<K>> regions;
  free.polygons_with_holes(std::back_inserter(regions));
  if(regions.empty()) return peel;
  const std::size_t n = regions.size();
  if(n == 1) { // (nothing to order)
    peel.area = internal::area_of(regions[0]);
    peel.regions = std::move(regions);
    peel.group.push_back(0);
    return peel;
  }
  // convex parts of each region, and which region's sweep meets which (a before b when b's
  // sweep meets a)
  std::vector<std::vector<internal::Convex<K>>> parts(n);
  std::vector<std::vector<internal::Convex<K>>> sweeps(n);
  for(std::size_t r = 0; r < n; ++r)
    for(const auto& t : internal::triangles_of(regions[r])) {
      parts[r].push_back(internal::Convex<K>(t.vertices_begin(), t.vertices_end()));
      sweeps[r].push_back(internal::swept_hull<K>(parts[r].back(), translation));
    }
  std::vector<std::vector<std::size_t>> before(n); // before[b]: the regions that must move before b
  std::vector<CGAL::Bbox_2> region_box(n), sweep_box(n);
  for(std::size_t r = 0; r < n; ++r) {
    region_box[r] = sweep_box[r] = regions[r].outer_boundary().bbox();
    for(const auto& s : sweeps[r]) sweep_box[r] += internal::bbox_of<K>(s);
  }
  for(std::size_t b = 0; b < n; ++b)
    for(std::size_t a = 0; a < n; ++a) {
      if(a == b || !CGAL::do_overlap(sweep_box[b], region_box[a])) continue;
      bool meets = false;
      for(std::size_t i = 0; i < sweeps[b].size() && !meets; ++i)
        for(std::size_t j = 0; j < parts[a].size() && !meets; ++j)
          meets = !internal::interiors_disjoint<K>(sweeps[b][i], parts[a][j]);
      if(meets) before[b].push_back(a);
    }
  const auto order = internal::moving_order(before);
  for(std::size_t r = 0; r < n; ++r) peel.area += internal::area_of(regions[r]);
  for(std::size_t r : order.first) {
    peel.regions.push_back(regions[r]);
    peel.group.push_back(peel.group.size());
  }
  const std::size_t groups = order.first.size();
  for(std::size_t r : order.second) {
    peel.regions.push_back(regions[r]);
    peel.group.push_back(groups);
  }
  return peel;
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
The directions tried by the peeling when none are given: the four cardinal ones, the four
diagonal ones and the eight (2, 1)-like ones between them, then for the edges of A their two
senses and their two normals (at most `max_from_edges` of these, taken evenly along A: the
cost of peeling grows with the number of directions); each direction once (parallel vectors of
the same sense are the same direction, compared exactly).
*/
template <class K>
std::vector<typename K::Vector_2> default_peel_directions(const CGAL::Polygon_2<K>& a, std::size_t max_from_edges = 64)
{
  typedef typename K::Vector_2 Vector;
  std::vector<Vector> ds;
  auto add = [&](const Vector& v) {
    if(v == CGAL::NULL_VECTOR) return;
    for(const Vector& u : ds)
      if(CGAL::determinant(u, v) == 0 && u * v > 0) return;
    ds.push_back(v);
  };
  for(const Vector& v : internal::lattice_directions<K>()) add(v);
  std::vector<Vector> from_edges;
  for(std::size_t i = 0; i < a.size(); ++i) {
    const Vector e = a.vertex(static_cast<int>((i + 1) % a.size())) - a.vertex(static_cast<int>(i));
    for(const Vector& v : {e, -e, Vector(-e.y(), e.x()), Vector(e.y(), -e.x())}) from_edges.push_back(v);
  }
  // at most `max_from_edges` of them, evenly along A
  const std::size_t step = (from_edges.size() + max_from_edges - 1) / (std::max)(std::size_t(1), max_from_edges);
  for(std::size_t k = 0; k < from_edges.size(); k += (std::max)(std::size_t(1), step)) add(from_edges[k]);
  return ds;
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_PEELING_2_H

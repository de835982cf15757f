// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_TRANSIT_SQUARE_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_TRANSIT_SQUARE_2_H

#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Separation_lower_bound_2/internal/exact_value.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>

#include <array>
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <optional>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
The transit square of two adjacent convex polygons P (`from`) and Q (`to`) sharing the
segment `shared` (\ref secDPTransit): the largest square with one side on `shared` that lies in Q
and whose mirror image across `shared` lies in P. `square` is that square (in Q), `mirror`
its mirror (in P); together they form a rectangle inside P and Q. Exact, without square roots:
in the frame of the segment (its direction d and d rotated by a quarter turn, both of length
|d|) the square is [a0, a0 + h] x [0, h], found by a two-variable linear program.
*/
template <class K>
struct Transit_square_2
{
  std::size_t from = 0;               ///< the cell P the square's mirror lies in
  std::size_t to = 0;                 ///< the cell Q the square lies in; `exit` for the outside of the box
  typename K::Segment_2 shared;       ///< the common segment, Q on its left
  std::array<typename K::Point_2, 4> square; ///< in Q: counter-clockwise corners
  std::array<typename K::Point_2, 4> mirror; ///< its mirror image in P: counter-clockwise corners
  typename K::FT side_in_segment_units; ///< h: the side is h |d|
  typename K::FT axis_aligned_side;     ///< the side of the largest axis-aligned square inside `square`
  static constexpr std::size_t exit = static_cast<std::size_t>(-1); ///< the cell index of the outside of the box
};

namespace internal {

// a . x + b . y >= c
template <class FT>
struct Half_plane_2v { FT a, b, c; };

// The vertex of the feasible polygon of the half-planes `hs` that maximises y; the first three
// bound a triangle; nothing when infeasible. Of two optimal vertices (an optimal edge), the one
// whose two first non-parallel tight half-planes come first in (i, j) order: the vertex a scan
// of all pairs i < j, keeping the first best, would return. Seidel's incremental algorithm (in a
// fixed order) finds the optimum of (y, -x), then the optimal edge's other end, in expected
// O(n) steps instead of that scan's O(n^3).
template <class FT>
std::optional<std::pair<FT, FT>> maximise_second(const std::vector<Half_plane_2v<FT>>& hs)
{
  typedef Half_plane_2v<FT> H;
  typedef std::pair<FT, FT> P;
  const std::size_t n = hs.size();
  if(n < 3) return std::nullopt;
  auto holds = [](const H& h, const P& q) { return h.a * q.first + h.b * q.second >= h.c; };
  // the half-planes in the order they are added: the bounding three first
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  for(std::size_t k = n; k > 4; --k) std::swap(order[k - 1], order[3 + (k * 2654435761u) % (k - 3)]);
  // on the line of h, the point maximising (y, -x) lexicographically (`lowest_x`) or (y, x)
  // within the half-planes order[0 .. k); nothing if there is none
  auto on_line = [&](const H& h, std::size_t k, bool lowest_x) -> std::optional<P> {
    if(h.a == 0 && h.b == 0) return std::nullopt;
    const P p0 = h.a != 0 ? P(h.c / h.a, FT(0)) : P(FT(0), h.c / h.b);
    const FT dx = h.b, dy = -h.a; // along the line
    std::optional<FT> lo, hi;
    for(std::size_t m = 0; m < k; ++m) {
      const H& g = hs[order[m]];
      const FT alpha = g.a * dx + g.b * dy, beta = g.c - (g.a * p0.first + g.b * p0.second);
      if(alpha == 0) {
        if(beta > 0) return std::nullopt;
        continue;
      }
      const FT t = beta / alpha;
      if(alpha > 0) { if(!lo || t > *lo) lo = t; }
      else if(!hi || t < *hi) hi = t;
    }
    if(lo && hi && *lo > *hi) return std::nullopt;
    const bool up = dy > 0 || (dy == 0 && (lowest_x ? dx < 0 : dx > 0)); // the objective grows with t
    const std::optional<FT>& t = up ? hi : lo;
    if(!t) return std::nullopt; // unbounded: not with the bounding triangle among them
    return P(p0.first + *t * dx, p0.second + *t * dy);
  };
  // the optimum of the bounding triangle, then each half-plane in turn
  std::optional<P> v;
  for(std::size_t k = 0; k < 3; ++k) {
    const auto q = on_line(hs[k], 3, true);
    if(q && (!v || q->second > v->second || (q->second == v->second && q->first < v->first))) v = q;
  }
  if(!v) return std::nullopt;
  for(std::size_t k = 3; k < n; ++k) {
    if(holds(hs[order[k]], *v)) continue;
    v = on_line(hs[order[k]], k, true);
    if(!v) return std::nullopt;
  }
  // the optimal edge's other end: its highest x on the line y = y*
  const P w = *on_line(H{FT(0), FT(1), v->second}, n, false);
  // the first pair (i, j), i < j, of non-parallel half-planes tight at q
  auto first_pair = [&](const P& q) {
    std::vector<std::size_t> tight;
    for(std::size_t k = 0; k < n; ++k)
      if(hs[k].a * q.first + hs[k].b * q.second == hs[k].c) tight.push_back(k);
    for(std::size_t x = 0; x < tight.size(); ++x)
      for(std::size_t y = x + 1; y < tight.size(); ++y)
        if(hs[tight[x]].a * hs[tight[y]].b != hs[tight[x]].b * hs[tight[y]].a) return std::make_pair(tight[x], tight[y]);
    return std::make_pair(n, n);
  };
  if(w.first != v->first && first_pair(w) < first_pair(*v)) return w;
  return v;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
The transit square from `p` into `q` across `shared`, a segment on the boundary of both,
oriented with `q` on its left; `q` may be null for the exit (the open half-plane left of
`shared`, beyond a side of the box). Empty only if `shared` is degenerate.
*/
template <class K>
std::optional<Transit_square_2<K>> transit_square_2(const CGAL::Polygon_2<K>& p, const CGAL::Polygon_2<K>* q,
                                                    const typename K::Segment_2& shared)
{
  typedef typename K::FT FT;
  typedef typename K::Vector_2 Vector;
  // the linear program on the exact numbers behind FT (no lazy expressions to build)
  typedef Separation_lower_bound_2::internal::Exact_value_t<FT> ET;
  typedef internal::Half_plane_2v<ET> H;
  auto exact = [](const FT& v) -> ET { return ET(Separation_lower_bound_2::internal::exact_value(v)); };
  const typename K::Point_2 o = shared.source();
  const Vector d = shared.target() - o;
  if(d == CGAL::NULL_VECTOR) return std::nullopt;
  const Vector n(-d.y(), d.x()); // into q
  const ET ox = exact(o.x()), oy = exact(o.y()), dx = exact(d.x()), dy = exact(d.y());
  // variables (a0, h); the base [a0, a0 + h] within the segment, h >= 0
  std::vector<H> hs{{ET(1), ET(0), ET(0)}, {ET(-1), ET(-1), ET(-1)}, {ET(0), ET(1), ET(0)}};
  // the square and its mirror lie within |d| <= |d.x| + |d.y| of the segment: in the box r; an
  // edge with all of r strictly on its inner side is never tight, and an edge straight on from
  // the one before repeats its half-plane: both are left out (neither changes the vertex the
  // program returns: the tight half-planes of the first index of each line stay)
  const FT reach = CGAL::abs(d.x()) + CGAL::abs(d.y());
  const CGAL::Iso_rectangle_2<K> r(typename K::Point_2((CGAL::min)(o.x(), shared.target().x()) - reach, (CGAL::min)(o.y(), shared.target().y()) - reach),
                                   typename K::Point_2((CGAL::max)(o.x(), shared.target().x()) + reach, (CGAL::max)(o.y(), shared.target().y()) + reach));
  // every corner o + (a0 + u h) d + s v h n, u, v in {0, 1}, inside the convex polygon; the
  // worst corner per edge: s = +1 for q, -1 for the mirror in p
  auto constrain = [&](const CGAL::Polygon_2<K>& poly, int s) {
    const bool ccw = poly.orientation() == CGAL::COUNTERCLOCKWISE;
    for(std::size_t i = 0; i < poly.size(); ++i) {
      typename K::Point_2 e0 = poly.vertex(static_cast<int>(i)), e1 = poly.vertex(static_cast<int>((i + 1) % poly.size()));
      if(i > 0 && CGAL::collinear(poly.vertex(static_cast<int>(i - 1)), poly.vertex(static_cast<int>(i)), poly.vertex(static_cast<int>((i + 1) % poly.size())))) continue;
      if(!ccw) std::swap(e0, e1);
      bool inner = true;
      for(int c = 0; c < 4 && inner; ++c) inner = CGAL::orientation(e0, e1, r.vertex(c)) == CGAL::LEFT_TURN;
      if(inner) continue;
      const ET x0 = exact(e0.x()), y0 = exact(e0.y());
      const ET ex = exact(e1.x()) - x0, ey = exact(e1.y()) - y0, px = ox - x0, py = oy - y0;
      // determinants with e: of o - e0, of d, of n = (-dy, dx) (times s)
      const ET c0 = ex * py - ey * px, ca = ex * dy - ey * dx, cb = ET(s) * (ex * dx + ey * dy);
      // c0 + ca (a0 + u h) + cb v h >= 0 for every corner
      hs.push_back({ca, (CGAL::min)(ca, ET(0)) + (CGAL::min)(cb, ET(0)), -c0});
    }
  };
  if(q) constrain(*q, 1);
  constrain(p, -1);
  const auto best = internal::maximise_second(hs);
  if(!best) return std::nullopt;
  const FT a0(best->first), h(best->second);
  Transit_square_2<K> t;
  t.shared = shared;
  const typename K::Point_2 b0 = o + d * a0, b1 = o + d * (a0 + h);
  t.square = {b0, b1, b1 + n * h, b0 + n * h};
  t.mirror = {b0 - n * h, b1 - n * h, b1, b0};
  t.side_in_segment_units = h;
  // a square of side L turned by theta holds an axis-aligned one of side L / (|cos| + |sin|):
  // here L = h |d| and |cos| + |sin| = (|d.x| + |d.y|) / |d|
  t.axis_aligned_side = h * d.squared_length() / (CGAL::abs(d.x()) + CGAL::abs(d.y()));
  return t;
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
The transit squares of a convex decomposition (\ref secDPTransit): for every two cells sharing a
segment of positive length, both directions, and for every cell edge on a side of the box, the
square into the exit. Cells are compared pairwise after a bounding-box test.
*/
template <class K>
std::vector<Transit_square_2<K>> transit_squares_2(const Convex_decomposition_2<K>& d, const CGAL::Iso_rectangle_2<K>& box)
{
  typedef typename K::Point_2 Point;
  typedef typename K::Segment_2 Segment;
  std::vector<Transit_square_2<K>> out;
  const auto& cells = d.cells;
  auto push = [&](std::size_t from, std::size_t to, const Segment& s) {
    auto t = transit_square_2(cells[from].polygon, to == Transit_square_2<K>::exit ? nullptr : &cells[to].polygon, s);
    if(!t) return;
    t->from = from;
    t->to = to;
    out.push_back(*t);
  };
  // each cell's edges and their boxes (a box test first: exact tests only where boxes meet)
  std::vector<std::vector<Segment>> edges(cells.size());
  std::vector<std::vector<CGAL::Bbox_2>> boxes(cells.size());
  std::vector<CGAL::Bbox_2> cell_box(cells.size());
  for(std::size_t i = 0; i < cells.size(); ++i) {
    const auto& p = cells[i].polygon;
    cell_box[i] = p.bbox();
    for(std::size_t a = 0; a < p.size(); ++a) {
      edges[i].emplace_back(p.vertex(static_cast<int>(a)), p.vertex(static_cast<int>((a + 1) % p.size())));
      boxes[i].push_back(edges[i].back().bbox());
    }
  }
  for(std::size_t i = 0; i < cells.size(); ++i) {
    const auto& p = cells[i].polygon;
    for(std::size_t j = i + 1; j < cells.size(); ++j) {
      const auto& q = cells[j].polygon;
      if(!CGAL::do_overlap(cell_box[i], cell_box[j])) continue;
      // the common boundary of two convex polygons is one segment: the extremes of the overlaps
      std::optional<Point> lo, hi;
      for(std::size_t a = 0; a < p.size(); ++a) {
        if(!CGAL::do_overlap(boxes[i][a], cell_box[j])) continue;
        const Segment& e = edges[i][a];
        for(std::size_t b = 0; b < q.size(); ++b) {
          if(!CGAL::do_overlap(boxes[i][a], boxes[j][b])) continue;
          const Segment& f = edges[j][b];
          if(!CGAL::collinear(e.source(), e.target(), f.source()) || !CGAL::collinear(e.source(), e.target(), f.target())) continue;
          const auto x = CGAL::intersection(e, f);
          if(!x) continue;
          const Segment* s = boost::get<Segment>(&*x);
          if(!s) continue;
          for(const Point& v : {s->source(), s->target()}) {
            if(!lo || CGAL::compare_xy(v, *lo) == CGAL::SMALLER) lo = v;
            if(!hi || CGAL::compare_xy(v, *hi) == CGAL::LARGER) hi = v;
          }
        }
      }
      if(!lo || *lo == *hi) continue;
      // orient the segment with q on its left (p, counter-clockwise, runs it the other way)
      Segment s(*lo, *hi);
      typename K::Vector_2 sum = CGAL::NULL_VECTOR; // the vertex average: inside the convex q
      for(const Point& v : q.vertices()) sum = sum + (v - CGAL::ORIGIN);
      const Point qc = CGAL::ORIGIN + sum / typename K::FT(static_cast<int>(q.size()));
      if(CGAL::orientation(s.source(), s.target(), qc) != CGAL::LEFT_TURN) s = s.opposite();
      push(i, j, s);
      push(j, i, s.opposite());
    }
    // the exit: an edge on a side of the box, the outside on its left
    for(std::size_t a = 0; a < p.size(); ++a) {
      const Point& u = p.vertex(static_cast<int>(a));
      const Point& v = p.vertex(static_cast<int>((a + 1) % p.size()));
      if(internal::on_box_side(u, v, box)) push(i, Transit_square_2<K>::exit, Segment(v, u)); // p is on the right of v -> u
    }
  }
  return out;
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
The grid (\ref secDPTransit): the spanning tree of the polygon graph (the cells and the exit,
joined by their transit squares) that maximises its smallest axis-aligned transit square (the
paper's "remove the smallest edges while connected": Kruskal on the squares, largest first),
and the grid width w, half of that smallest square. `tree` holds indices into the transit
squares (one direction per joined pair).
*/
template <class K>
struct Grid_2
{
  typename K::FT width = 0;      ///< w, half the tree's smallest axis-aligned transit square
  std::vector<std::size_t> tree; ///< indices into the transit squares, one per joined pair
};

/// The grid of `cells` cells with transit squares `ts`; nothing when some cell cannot reach the exit.
template <class K>
std::optional<Grid_2<K>> grid_2(std::size_t cells, const std::vector<Transit_square_2<K>>& ts)
{
  std::vector<std::size_t> order(ts.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ts[a].axis_aligned_side > ts[b].axis_aligned_side; });
  std::vector<std::size_t> parent(cells + 1); // node `cells` is the exit
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto node = [&](std::size_t c) { return c == Transit_square_2<K>::exit ? cells : c; };
  Grid_2<K> g;
  for(std::size_t k : order) {
    const std::size_t a = find(node(ts[k].from)), b = find(node(ts[k].to));
    if(a == b) continue;
    parent[a] = b;
    g.tree.push_back(k);
    g.width = ts[k].axis_aligned_side / 2; // the smallest so far: the squares come largest first
  }
  if(g.tree.size() != cells) return std::nullopt; // a spanning tree of cells + 1 nodes has `cells` edges
  return g;
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_TRANSIT_SQUARE_2_H

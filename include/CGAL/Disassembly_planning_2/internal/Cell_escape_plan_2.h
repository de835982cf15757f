// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_CELL_ESCAPE_PLAN_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_CELL_ESCAPE_PLAN_2_H

// The cell stage of upper_bound_2() with Grouping::paths: the convex cells of what is left,
// halved until each has a way out among A alone, leave one after another along those ways.

#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Disassembly_planning_2/Path_peeling_2.h>
#include <CGAL/Disassembly_planning_2/Translation_space_2.h>
#include <CGAL/Disassembly_planning_2/Upper_bound_result_2.h>
#include <CGAL/Disassembly_planning_2/internal/Escape_moves_2.h>
#include <CGAL/Disassembly_planning_2/internal/Exact_clipping_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>

#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <iterator>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {
namespace internal {

// The two halves of the convex counter-clockwise ring `r` across its longest extent: its two
// farthest vertices p, q, the cut through a point near their midpoint, nearly perpendicular to
// q - p (the direction rounded to integers of at most 8, the point to a multiple of the
// largest power of two at most |q - p|_inf / 4): the cuts' coordinates stay short however
// often cells are halved
template <class K>
std::pair<std::vector<typename K::Point_2>, std::vector<typename K::Point_2>> halves(const std::vector<typename K::Point_2>& r)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  typedef typename K::Vector_2 Vector;
  std::size_t i = 0, j = 0;
  FT far = -1;
  for(std::size_t a = 0; a < r.size(); ++a)
    for(std::size_t b = a + 1; b < r.size(); ++b) {
      const FT d = CGAL::squared_distance(r[a], r[b]);
      if(d > far) {
        far = d;
        i = a;
        j = b;
      }
    }
  const Vector d = r[j] - r[i];
  const FT span = (CGAL::max)(CGAL::abs(d.x()), CGAL::abs(d.y()));
  FT s = 1;
  while(s < span / 4) s *= 2;
  while(s > span / 4) s /= 2;
  const Point mid = snapped<K>(CGAL::midpoint(r[i], r[j]), s);
  const Vector u(FT(static_cast<double>(floor_to_long(d.x() / span * 8 + FT(0.5)))), FT(static_cast<double>(floor_to_long(d.y() / span * 8 + FT(0.5)))));
  const Point a = mid, b = mid + u.perpendicular(CGAL::COUNTERCLOCKWISE);
  return {cleaned<K>(clip_left<K>(r, a, b)), cleaned<K>(clip_left<K>(r, b, a))};
}

// Growing the pieces of the cell stage (\ref secDPCellEscapes): the rings `rings` that go, in
// the order `order` (the others stay), each with its way `ways`. In that order,
// a ring not yet taken starts a piece; a later ring not taken that shares a segment of its
// boundary with the piece joins it while the union still leaves at the piece's time along a
// way that meets neither A (`atomic`, in the convex parts `atomic_parts`) nor the rings present
// then (those staying, those after it in the order not taken): the piece's own way, if the
// ring's sweep along it is free, or the union's way among A (escape_moves_among_atomic()) if
// that misses the rings present; where no ring joins so, the union's way among A and the rings
// present (escape_moves_among_atomic_and()) for a ring whose union's way among A met some. The
// rings between keep their ways: they leave later than before and meet fewer rings. Per piece,
// its parts and its way, in order. Nothing more grows once `limit` has passed (the pieces made
// stand).
template <class K>
std::vector<std::pair<std::vector<CGAL::Polygon_2<K>>, std::vector<typename K::Vector_2>>>
grown_pieces(const CGAL::Polygon_2<K>& atomic, const std::vector<CGAL::Polygon_2<K>>& atomic_parts, const std::vector<CGAL::Polygon_2<K>>& rings,
             const std::vector<std::vector<typename K::Vector_2>>& ways, const std::vector<std::size_t>& order,
             const CGAL::Iso_rectangle_2<K>& box, const typename K::FT& step, std::chrono::steady_clock::time_point limit)
{
  typedef typename K::Vector_2 Vector;
  const std::size_t n = rings.size();
  std::vector<std::size_t> at(n, n); // position in `order`
  for(std::size_t i = 0; i < order.size(); ++i) at[order[i]] = i;
  // the rings that go and share a segment, per ring
  std::vector<Convex<K>> convex;
  std::vector<CGAL::Bbox_2> boxes;
  for(const auto& r : rings) {
    convex.emplace_back(r.vertices_begin(), r.vertices_end());
    boxes.push_back(r.bbox());
  }
  std::vector<std::vector<std::size_t>> touching(n);
  for(std::size_t a : order)
    for(std::size_t b : order)
      if(a < b && CGAL::do_overlap(boxes[a], boxes[b]) && share_a_segment<K>(convex[a], convex[b])) {
        touching[a].push_back(b);
        touching[b].push_back(a);
      }
  std::vector<char> taken(n, 0);
  std::vector<std::pair<std::vector<CGAL::Polygon_2<K>>, std::vector<Vector>>> out;
  for(std::size_t i = 0; i < order.size(); ++i) {
    const std::size_t c = order[i];
    if(taken[c]) continue;
    taken[c] = 1;
    std::vector<std::size_t> members{c};
    std::vector<CGAL::Polygon_2<K>> parts{rings[c]};
    std::vector<Vector> way = ways[c];
    // A's parts and the rings present at the piece's time (not taken: those after it in the
    // order and those staying) but `d`
    auto present = [&](std::size_t d) {
      std::vector<CGAL::Polygon_2<K>> p = atomic_parts;
      for(std::size_t e = 0; e < n; ++e)
        if(e != d && !taken[e]) p.push_back(rings[e]);
      return p;
    };
    for(bool grew = std::chrono::steady_clock::now() < limit; grew && std::chrono::steady_clock::now() < limit;) {
      grew = false;
      std::vector<std::size_t> next; // the rings not taken that touch the piece, in order
      for(std::size_t m : members)
        for(std::size_t d : touching[m])
          if(!taken[d]) next.push_back(d);
      std::sort(next.begin(), next.end(), [&](std::size_t a, std::size_t b) { return at[a] < at[b]; });
      next.erase(std::unique(next.begin(), next.end()), next.end());
      // (first by the piece's way or the union's way among A; only where neither joins any ring,
      // by the union's way among A and the rings present, for the rings whose way among A met some)
      std::vector<std::size_t> met;
      auto join = [&](std::size_t d, std::vector<CGAL::Polygon_2<K>> grown, std::vector<Vector> w) {
        taken[d] = 1;
        members.push_back(d);
        parts = std::move(grown);
        way = std::move(w);
        grew = true;
      };
      for(std::size_t d : next) {
        if(std::chrono::steady_clock::now() >= limit) break;
        const std::vector<CGAL::Polygon_2<K>> obstacles = present(d);
        std::vector<CGAL::Polygon_2<K>> grown = parts;
        grown.push_back(rings[d]);
        if(path_blockers<K>({rings[d]}, way, obstacles).empty()) {
          join(d, std::move(grown), way);
          break;
        }
        const auto among = escape_moves_among_atomic(atomic, atomic_parts, grown, box, step);
        if(!among || !*among || (*among)->empty()) continue;
        if(path_blockers<K>(grown, **among, obstacles).empty()) {
          join(d, std::move(grown), **among);
          break;
        }
        met.push_back(d);
      }
      for(std::size_t k = 0; !grew && k < met.size() && std::chrono::steady_clock::now() < limit; ++k) {
        const std::size_t d = met[k];
        const std::vector<CGAL::Polygon_2<K>> obstacles = present(d);
        std::vector<CGAL::Polygon_2<K>> grown = parts;
        grown.push_back(rings[d]);
        const std::vector<CGAL::Polygon_2<K>> others(obstacles.begin() + static_cast<std::ptrdiff_t>(atomic_parts.size()), obstacles.end());
        try {
          const auto with = escape_moves_among_atomic_and(atomic, atomic_parts, grown, others, box, step, limit, "cell escapes (growing)");
          if(with && !with->empty() && path_blockers<K>(grown, *with, obstacles).empty()) join(d, std::move(grown), *with);
        } catch(const Time_limit_reached&) { // (nothing grows any more)
          break;
        }
      }
    }
    out.push_back({std::move(parts), std::move(way)});
  }
  return out;
}

// Cell escapes (\ref secDPCellEscapes): the full convex cells of `material` (of
// convex_decomposition_2() with A), each halved (halves()) until it has an escape path among A
// alone (escape_moves(); Translation_space_2 only for cells of at most 6 vertices or halved
// for the last time), at most `max_halvings` times. A cell with a path goes after the cells its
// sweep along the path meets (path_blockers()): those in its way leave first, so that it meets
// nothing but A. Cells left waiting (on one another, or on a cell without a path) are tried
// again among A and the cells present (escape_moves_among_atomic_and(), then escape_moves());
// those still waiting then stay, with the cells without a path. The cells that go,
// grown into pieces in that order (grown_pieces()), are appended to `out.plan` (counted in
// `out.cell_regions`); `left` gets what stays.
// Cells not tried by `stage_end` stay (then `out.cells_stopped`). Throws Time_limit_reached once
// `deadline` has passed.
template <class K>
void cell_escape_plan(const CGAL::Polygon_2<K>& atomic, const std::vector<CGAL::Polygon_with_holes_2<K>>& material, std::size_t max_halvings,
                      std::chrono::steady_clock::time_point deadline, std::chrono::steady_clock::time_point stage_end, Upper_bound_2<K>& out,
                      std::vector<CGAL::Polygon_with_holes_2<K>>& left)
{
  typedef typename K::Point_2 Point;
  typedef typename K::Vector_2 Vector;
  typedef std::vector<Point> Ring;
  const auto limit = (std::min)(deadline, stage_end);
  const CGAL::Iso_rectangle_2<K>& box = out.plan.box;
  const std::vector<CGAL::Polygon_2<K>> atomic_parts = merged_convex_parts(atomic);
  const typename K::FT step = snap_step(box);
  const Convex_decomposition_2<K> dec = convex_decomposition_2(atomic, material, box);
  std::deque<std::pair<Ring, std::size_t>> todo; // a ring, and how often it was halved
  for(const auto& cell : dec.cells)
    if(cell.full) {
      CGAL::Polygon_2<K> p = cell.polygon;
      if(p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
      Ring r = cleaned<K>(Ring(p.vertices_begin(), p.vertices_end()));
      if(!r.empty()) todo.push_back({std::move(r), 0});
    }
  // the way out of `p` among `obstacles` (escape_moves(); A's parts alone: `among_atomic`); none: empty
  auto way_out = [&](const CGAL::Polygon_2<K>& p, const std::vector<CGAL::Polygon_2<K>>& obstacles, std::vector<char> in, bool among_atomic = false,
                     bool ask_space = true) {
    return escape_moves({p}, obstacles, std::move(in), box, step, limit, "cell escapes", among_atomic ? &atomic : nullptr, ask_space)
        .value_or(std::vector<Vector>());
  };
  std::vector<CGAL::Polygon_2<K>> rings;
  std::vector<std::vector<Vector>> ways; // per ring: its way out (none: it stays)
  try {
    while(!todo.empty()) {
      check_deadline(limit, "cell escapes");
      const auto [r, halved] = todo.front(); // (in `todo` until tried: stopped, it stays)
      const CGAL::Polygon_2<K> p(r.begin(), r.end());
      // (a cell that can still be halved, not small, is halved at once where the sum finds no way)
      const bool ask_space = halved == max_halvings || r.size() <= 6;
      std::vector<Vector> way = way_out(p, atomic_parts, std::vector<char>(atomic_parts.size(), 0), true, ask_space);
      todo.pop_front();
      if(!way.empty()) {
        rings.push_back(p);
        ways.push_back(std::move(way));
        continue;
      }
      if(halved < max_halvings) {
        auto [a, b] = halves<K>(r);
        for(Ring* h : {&a, &b})
          if(!h->empty()) todo.push_back({std::move(*h), halved + 1});
        continue;
      }
      rings.push_back(p);
      ways.emplace_back();
    }
  } catch(const Time_limit_reached&) {
    if(std::chrono::steady_clock::now() >= deadline) throw;
    out.cells_stopped = true;
    for(const auto& t : todo) {
      rings.emplace_back(t.first.begin(), t.first.end());
      ways.emplace_back();
    }
  }
  // what each ring's way meets: those go first. A ring goes once all of them are gone; where
  // none is left to go so, the rings waiting (on one another, or on a ring without a way) are
  // tried again among A and all the rings still present, and the first to find a way goes next
  const std::size_t n = rings.size();
  std::vector<std::vector<std::size_t>> waits_for(n), waited_by(n);
  std::vector<std::size_t> waiting(n, 0), order; // waiting: of waits_for, the rings not gone
  std::vector<char> gone(n, 0);
  for(std::size_t c = 0; c < n; ++c) {
    if(ways[c].empty()) continue;
    check_deadline(deadline, "cell escapes (their order)");
    for(std::size_t b : path_blockers({rings[c]}, ways[c], rings))
      if(b != c) {
        waits_for[c].push_back(b);
        waited_by[b].push_back(c);
      }
    waiting[c] = waits_for[c].size();
  }
  auto go = [&](std::size_t first) {
    const std::size_t from = order.size();
    order.push_back(first);
    gone[first] = 1;
    for(std::size_t k = from; k < order.size(); ++k)
      for(std::size_t d : waited_by[order[k]])
        if(!gone[d] && --waiting[d] == 0 && !ways[d].empty()) {
          order.push_back(d);
          gone[d] = 1;
        }
  };
  for(std::size_t c = 0; c < n; ++c)
    if(!gone[c] && !ways[c].empty() && waiting[c] == 0) go(c);
  // (tried nearest the exit first, by the length of their ways among A, rounded: an order only;
  // after each ring that goes, from the nearest again)
  std::vector<std::pair<double, std::size_t>> by_length;
  for(std::size_t c = 0; c < n; ++c)
    if(!ways[c].empty()) {
      double l = 0;
      for(const Vector& m : ways[c]) l += std::sqrt(CGAL::to_double(m.squared_length()));
      by_length.push_back({l, c});
    }
  std::sort(by_length.begin(), by_length.end());
  try {
    for(bool progress = true; progress;) {
      progress = false;
      for(const auto& [length, c] : by_length) {
        if(gone[c]) continue;
        // among A and the rings present (those its way meets among the obstacles from the start)
        check_deadline(limit, "cell escapes (the rings waiting)");
        std::vector<char> hit(n, 0);
        for(std::size_t b : waits_for[c]) hit[b] = 1;
        std::vector<CGAL::Polygon_2<K>> obstacles = atomic_parts, present;
        std::vector<char> in(obstacles.size(), 0);
        for(std::size_t d = 0; d < n; ++d)
          if(d != c && !gone[d]) {
            obstacles.push_back(rings[d]);
            present.push_back(rings[d]);
            in.push_back(hit[d]);
          }
        // (first among A's sum and the sums of the rings present, then the translation space)
        std::vector<Vector> way =
            escape_moves_among_atomic_and(atomic, atomic_parts, {rings[c]}, present, box, step, limit, "cell escapes (the rings waiting)")
                .value_or(std::vector<Vector>());
        if(way.empty()) way = way_out(rings[c], obstacles, std::move(in));
        if(way.empty()) continue;
        ways[c] = std::move(way);
        go(c);
        progress = true;
        break;
      }
    }
  } catch(const Time_limit_reached&) {
    if(std::chrono::steady_clock::now() >= deadline) throw;
    out.cells_stopped = true;
  }
  // the pieces: in that order, each ring that goes grown by the later rings it touches while
  // the union has a way out among A and the rings present at its time (grown_pieces())
  for(auto& [parts, way] : grown_pieces(atomic, atomic_parts, rings, ways, order, box, step, limit)) {
    Piece_2<K> piece{out.plan.pieces.size(), std::move(parts)};
    for(const Vector& m : way) out.plan.moves.push_back({piece.id, m});
    out.plan.pieces.push_back(std::move(piece));
    ++out.cell_regions;
  }
  std::vector<CGAL::Polygon_2<K>> stays;
  for(std::size_t c = 0; c < n; ++c)
    if(!gone[c]) stays.push_back(rings[c]);
  CGAL::Polygon_set_2<K> rest;
  rest.join(stays.begin(), stays.end());
  left.clear();
  rest.polygons_with_holes(std::back_inserter(left));
}

} // namespace internal
} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_CELL_ESCAPE_PLAN_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_SIMPLIFIED_PLAN_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_SIMPLIFIED_PLAN_2_H

// upper_bound_2() on an A of many vertices: the plan made among a simpler polygon containing A,
// the slivers between the two carried along or sent after the pieces next to them.

#include <CGAL/Disassembly_planning_2/Outer_simplification_2.h>
#include <CGAL/Disassembly_planning_2/Path_peeling_2.h>
#include <CGAL/Disassembly_planning_2/Upper_bound_result_2.h>
#include <CGAL/Disassembly_planning_2/internal/Cell_escape_plan_2.h>
#include <CGAL/Disassembly_planning_2/internal/Escape_moves_2.h>
#include <CGAL/Disassembly_planning_2/internal/Staged_plans_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>
#include <CGAL/Disassembly_planning_2/merge_pieces_2.h>
#include <CGAL/Disassembly_planning_2/planning_box_2.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>

#include <CGAL/Polygon_set_2.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {
namespace internal {

// The sides of `box` beyond which all of `parts`, moved by `offset`, lie (box_sides_of())
template <class K>
unsigned sides_beyond(const std::vector<CGAL::Polygon_2<K>>& parts, const typename K::Vector_2& offset, const CGAL::Iso_rectangle_2<K>& box)
{
  unsigned sides = 15;
  for(const auto& part : parts)
    for(const auto& x : part.vertices()) sides &= box_sides_of<K>(x + offset, box);
  return sides;
}

template <class K>
typename K::Vector_2 sum_of(const std::vector<typename K::Vector_2>& moves)
{
  typename K::Vector_2 t = CGAL::NULL_VECTOR;
  for(const auto& m : moves) t = t + m;
  return t;
}

// Carries slivers along (\ref secDPSimplified): in the order of the pieces of `plan` (made among
// a polygon containing A), each piece P takes the triangles `tris` not taken yet that share a
// segment with it whose sweeps along P's moves miss A (`atomic_parts`), the later pieces and the
// triangles not taken, and that end beyond a side of the box that all of P ends beyond; again
// while it grows. Returns the triangles left; `regions_fewer` gets
// how many connected regions fewer the pieces that grew have than before.
template <class K>
std::vector<CGAL::Polygon_2<K>> carry_slivers(Plan_2<K>& plan, const std::vector<std::vector<typename K::Vector_2>>& moves,
                                              const std::vector<CGAL::Polygon_2<K>>& atomic_parts, const std::vector<CGAL::Polygon_2<K>>& tris,
                                              std::size_t& regions_fewer, std::chrono::steady_clock::time_point deadline)
{
  const std::size_t n = plan.pieces.size();
  std::vector<char> free(tris.size(), 1);
  std::vector<Convex<K>> tc;
  std::vector<CGAL::Bbox_2> tb;
  for(const auto& t : tris) {
    tc.emplace_back(t.vertices_begin(), t.vertices_end());
    tb.push_back(t.bbox());
  }
  // the later pieces' parts: a suffix, shortened as the pieces go
  std::vector<CGAL::Polygon_2<K>> later;
  std::vector<std::size_t> start(n + 1, 0);
  for(std::size_t k = 0; k < n; ++k) {
    start[k] = later.size();
    later.insert(later.end(), plan.pieces[k].parts.begin(), plan.pieces[k].parts.end());
  }
  start[n] = later.size();
  for(std::size_t k = 0; k < n; ++k) {
    check_deadline(deadline, "the slivers of the simplified A");
    const std::vector<CGAL::Polygon_2<K>> after(later.begin() + static_cast<std::ptrdiff_t>(start[k + 1]), later.end());
    std::vector<Convex<K>> mine;
    std::vector<CGAL::Bbox_2> mb;
    CGAL::Bbox_2 all;
    for(const auto& p : plan.pieces[k].parts) {
      mine.emplace_back(p.vertices_begin(), p.vertices_end());
      mb.push_back(p.bbox());
      all += mb.back();
    }
    const std::vector<CGAL::Polygon_2<K>> before = plan.pieces[k].parts;
    const typename K::Vector_2 total = sum_of<K>(moves[k]);
    unsigned sides = sides_beyond<K>(before, total, plan.box); // (the piece's, as it grows)
    bool grew_at_all = false;
    for(bool grew = true; grew;) {
      grew = false;
      for(std::size_t t = 0; t < tris.size(); ++t) {
        if(!free[t] || !CGAL::do_overlap(tb[t], all)) continue;
        bool next_to = false;
        for(std::size_t q = 0; q < mine.size() && !next_to; ++q) next_to = CGAL::do_overlap(tb[t], mb[q]) && share_a_segment<K>(tc[t], mine[q]);
        const unsigned ends = sides & sides_beyond<K>({tris[t]}, total, plan.box);
        if(!next_to || ends == 0 || !path_blockers<K>({tris[t]}, moves[k], atomic_parts).empty() || !path_blockers<K>({tris[t]}, moves[k], after).empty())
          continue;
        std::vector<CGAL::Polygon_2<K>> others;
        for(std::size_t u = 0; u < tris.size(); ++u)
          if(free[u] && u != t) others.push_back(tris[u]);
        if(!path_blockers<K>({tris[t]}, moves[k], others).empty()) continue;
        free[t] = 0;
        sides = ends;
        plan.pieces[k].parts.push_back(tris[t]);
        mine.push_back(tc[t]);
        mb.push_back(tb[t]);
        all += tb[t];
        grew = grew_at_all = true;
      }
    }
    if(grew_at_all && before.size() > 1) {
      const std::size_t a = regions_of(before), b = regions_of(plan.pieces[k].parts);
      if(b < a) regions_fewer += a - b;
    }
  }
  std::vector<CGAL::Polygon_2<K>> left;
  for(std::size_t t = 0; t < tris.size(); ++t)
    if(free[t]) left.push_back(tris[t]);
  return left;
}

// Sends the regions `regions` (of the slivers not carried) after the pieces next to them
// (\ref secDPSimplified), in passes while one goes (one may wait for another in its way), then
// the regions left split into their triangles, again: a region or triangle that shares a
// segment with a piece P (of those before `first_component`) goes right after P: a short move
// along an outward normal of an edge of `simplified` near it (1, 2, 4, 8 or 16 times
// `length`), then P's moves, if its sweeps miss A and everything still present and it ends
// beyond a side of the box. Those placed
// are new pieces of `plan` (their number in `placed`); returns what is left.
template <class K>
std::vector<CGAL::Polygon_with_holes_2<K>> send_slivers_after(Plan_2<K>& plan, const std::vector<std::vector<typename K::Vector_2>>& moves,
                                                              std::size_t first_component, const std::vector<CGAL::Polygon_2<K>>& atomic_parts,
                                                              const CGAL::Polygon_2<K>& simplified, const std::vector<CGAL::Polygon_with_holes_2<K>>& regions,
                                                              const typename K::FT& length, std::size_t& placed, std::chrono::steady_clock::time_point deadline)
{
  typedef typename K::Vector_2 Vector;
  typedef typename K::FT FT;
  const std::size_t n = plan.pieces.size();
  constexpr std::size_t nowhere = static_cast<std::size_t>(-1);
  std::vector<std::vector<CGAL::Polygon_2<K>>> items; // a region's triangles, or one triangle of a region split
  std::vector<char> split, gone;
  std::vector<std::size_t> after_piece;
  for(const auto& r : regions) {
    items.push_back(triangles_of(r));
    split.push_back(0);
    gone.push_back(0);
    after_piece.push_back(nowhere);
  }
  // the outward normals of the simplified polygon's edges (counter-clockwise), of short exact
  // coordinates: the edge's normal over its larger coordinate, rounded to 1/64
  std::vector<std::pair<CGAL::Bbox_2, Vector>> normals;
  for(auto e = simplified.edges_begin(); e != simplified.edges_end(); ++e) {
    const Vector d = e->to_vector();
    const double dx = CGAL::to_double(d.x()), dy = CGAL::to_double(d.y()), l = std::sqrt(dx * dx + dy * dy);
    if(!(l > 0)) continue;
    normals.push_back({e->bbox(), Vector(FT(std::round(dy / l * 64)) / FT(64), FT(std::round(-dx / l * 64)) / FT(64))});
  }
  std::vector<std::vector<std::pair<std::size_t, std::vector<Vector>>>> sent(n); // per piece: the items after it, with their moves
  // one item after a piece next to it, if it can go so; true if it went
  auto try_item = [&](std::size_t r) {
    check_deadline(deadline, "the slivers of the simplified A");
    CGAL::Bbox_2 rb;
    std::vector<Convex<K>> rc;
    for(const auto& t : items[r]) {
      rb += t.bbox();
      rc.emplace_back(t.vertices_begin(), t.vertices_end());
    }
    bool done = false;
    for(std::size_t k = 0; k < first_component && k < n && !done; ++k) {
      bool next_to = false;
      for(const auto& p : plan.pieces[k].parts) {
        if(!CGAL::do_overlap(p.bbox(), rb)) continue;
        const Convex<K> pc(p.vertices_begin(), p.vertices_end());
        for(std::size_t t = 0; t < rc.size() && !next_to; ++t) next_to = share_a_segment<K>(rc[t], pc);
        if(next_to) break;
      }
      if(!next_to) continue;
      // present at that time: A, the later pieces, the items not gone by then
      std::vector<CGAL::Polygon_2<K>> obstacles = atomic_parts;
      for(std::size_t j = k + 1; j < n; ++j) obstacles.insert(obstacles.end(), plan.pieces[j].parts.begin(), plan.pieces[j].parts.end());
      for(std::size_t q = 0; q < items.size(); ++q)
        if(q != r && !(gone[q] && (after_piece[q] == nowhere || after_piece[q] <= k))) obstacles.insert(obstacles.end(), items[q].begin(), items[q].end());
      for(const auto& [nb, normal] : normals) {
        if(done) break;
        if(!CGAL::do_overlap(nb, rb) || normal == CGAL::NULL_VECTOR) continue;
        for(int s = 1; s <= 16 && !done; s *= 2) {
          std::vector<Vector> way{normal * (length * FT(s))};
          way.insert(way.end(), moves[k].begin(), moves[k].end());
          if(sides_beyond<K>(items[r], sum_of<K>(way), plan.box) != 0 && path_blockers<K>(items[r], way, obstacles).empty()) {
            sent[k].push_back({r, std::move(way)});
            gone[r] = 1;
            after_piece[r] = k;
            done = true;
          }
        }
      }
    }
    return done;
  };
  // in passes while one places something (an item may wait for one that blocks it), then the
  // items left split into their triangles, again
  for(bool splitting = false;;) {
    bool progress = false;
    for(std::size_t r = 0; r < items.size(); ++r)
      if(!gone[r] && try_item(r)) progress = true;
    if(progress) continue;
    if(splitting) break;
    splitting = true;
    const std::size_t before = items.size();
    for(std::size_t r = 0; r < before; ++r) {
      if(gone[r] || split[r] || items[r].size() < 2) continue;
      gone[r] = 1; // (replaced by its triangles)
      const std::vector<CGAL::Polygon_2<K>> ts = items[r];
      for(const auto& t : ts) {
        items.push_back({t});
        split.push_back(1);
        gone.push_back(0);
        after_piece.push_back(nowhere);
      }
    }
  }
  Plan_2<K> out = plan;
  out.pieces.clear();
  out.moves.clear();
  placed = 0;
  for(std::size_t k = 0; k < n; ++k) {
    const std::size_t id = out.pieces.size();
    out.pieces.push_back({id, std::move(plan.pieces[k].parts)});
    for(const auto& m : moves[k]) out.moves.push_back({id, m});
    for(auto& [r, way] : sent[k]) {
      const std::size_t j = out.pieces.size();
      out.pieces.push_back({j, items[r]});
      for(const auto& m : way) out.moves.push_back({j, m});
      ++placed;
    }
  }
  plan = std::move(out);
  std::vector<CGAL::Polygon_2<K>> rest;
  for(std::size_t r = 0; r < items.size(); ++r)
    if(!gone[r]) rest.insert(rest.end(), items[r].begin(), items[r].end());
  CGAL::Polygon_set_2<K> u;
  u.join(rest.begin(), rest.end());
  std::vector<CGAL::Polygon_with_holes_2<K>> left;
  u.polygons_with_holes(std::back_inserter(left));
  return left;
}

// `r` with points added on its edges longer than `most` (equally spaced, exact), so that its
// triangles are no longer than that along the edges
template <class K>
CGAL::Polygon_2<K> subdivided(const CGAL::Polygon_2<K>& r, const typename K::FT& most)
{
  CGAL::Polygon_2<K> out;
  const double m = CGAL::to_double(most);
  for(auto e = r.edges_begin(); e != r.edges_end(); ++e) {
    out.push_back(e->source());
    const double l = std::sqrt(CGAL::to_double(e->squared_length()));
    const int pieces = m > 0 ? static_cast<int>((std::min)(std::ceil(l / m), 4096.0)) : 1;
    for(int i = 1; i < pieces; ++i) out.push_back(e->source() + e->to_vector() * (typename K::FT(i) / typename K::FT(pieces)));
  }
  return out;
}

// The plan of `pair` made among the outer simplification of A (\ref secDPSimplified): with
// tolerance `options.simplify_tolerance` times the box side; B less the simplified A planned by
// `plan_of` (called with the simplification off and no verification), the slivers of B inside the
// simplified A carried along (carry_slivers()), sent after the pieces next to them
// (send_slivers_after()), the rest by cell escapes (to their end) and the
// grid plan. Not merged, not verified. None, with `problem` saying why, where that cannot be
// done (nothing to simplify; the simplified instance invalid or in another box; the rest's grid
// too fine or the plan on the simplified A impossible or refused). The simplified A into
// `outline`, if given, with the plan.
template <class K, class Planner>
std::optional<Upper_bound_2<K>> simplified_plan(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair, const Upper_bound_options<K>& options,
                                                const Planner& plan_of, std::string& problem, CGAL::Polygon_2<K>* outline = nullptr)
{
  typedef std::chrono::steady_clock Clock;
  typedef CGAL::Polygon_with_holes_2<K> PWH;
  typedef typename K::FT FT;
  const auto t0 = Clock::now();
  const CGAL::Iso_rectangle_2<K> box = planning_box_2(pair, options.margin);
  const FT length = (box.xmax() - box.xmin()) * FT(options.simplify_tolerance);
  const CGAL::Polygon_2<K>& atomic = pair.atomic();
  const CGAL::Polygon_2<K> simplified = outer_simplification_2(atomic, length);
  if(simplified.size() >= atomic.size()) {
    problem = "nothing to simplify";
    return std::nullopt;
  }
  CGAL::Polygon_set_2<K> rest(pair.divisible()), slivers(pair.divisible());
  rest.difference(CGAL::Polygon_set_2<K>(simplified));
  slivers.intersection(CGAL::Polygon_set_2<K>(simplified));
  std::vector<PWH> bs, ss;
  rest.polygons_with_holes(std::back_inserter(bs));
  slivers.polygons_with_holes(std::back_inserter(ss));
  if(bs.size() != 1) {
    problem = "B less the simplified A is not one region";
    return std::nullopt;
  }
  std::optional<Separation_lower_bound_2::Interlocked_pair_2<K>> simple;
  try {
    simple.emplace(simplified, bs.front());
  } catch(const Separation_lower_bound_2::Invalid_input& e) {
    problem = std::string("the simplified instance is not valid: ") + e.what();
    return std::nullopt;
  }
  if(planning_box_2(*simple, options.margin) != box) {
    problem = "the simplified instance has another box";
    return std::nullopt;
  }
  Upper_bound_options<K> sub = options;
  sub.simplify_above = 0;
  sub.verify = false;
  const double before = std::chrono::duration<double>(Clock::now() - t0).count();
  Upper_bound_2<K> out;
  try {
    out = plan_of(*simple, sub);
  } catch(const std::length_error& e) {
    problem = std::string("on the simplified A: ") + e.what();
    return std::nullopt;
  } catch(const Separation_lower_bound_2::Invalid_input& e) { // (refused there, A itself may do)
    problem = std::string("on the simplified A: ") + e.what();
    return std::nullopt;
  }
  const auto t1 = Clock::now();
  out.merged = false; // (merged again once the slivers are in)
  out.plan.atomic = atomic;
  out.plan.divisible = pair.divisible();
  out.simplified_vertices = simplified.size();
  bool ids_are_positions = true; // (carry_slivers() and send_slivers_after() take the one for the other)
  for(std::size_t k = 0; k < out.plan.pieces.size(); ++k) ids_are_positions = ids_are_positions && out.plan.pieces[k].id == k;
  const auto moves = ids_are_positions ? moves_per_piece(out.plan) : std::nullopt;
  std::vector<CGAL::Polygon_2<K>> tris;
  // (the slivers' long edges cut into pieces of 8 tolerances: long thin triangles along a wall,
  // taken by one piece, would be in the way of all the others along it)
  for(const PWH& s : ss) {
    PWH cut(subdivided(s.outer_boundary(), length * 8));
    for(auto h = s.holes_begin(); h != s.holes_end(); ++h) cut.add_hole(subdivided(*h, length * 8));
    for(auto& t : triangles_of(cut)) tris.push_back(std::move(t));
  }
  out.sliver_triangles = tris.size();
  const std::vector<CGAL::Polygon_2<K>> atomic_parts = merged_convex_parts(atomic);
  std::vector<PWH> left;
  if(moves) {
    std::size_t fewer = 0;
    const std::vector<CGAL::Polygon_2<K>> rest_tris = carry_slivers(out.plan, *moves, atomic_parts, tris, fewer, options.deadline);
    out.merged_regions += fewer;
    out.slivers_carried = tris.size() - rest_tris.size();
    CGAL::Polygon_set_2<K> u;
    u.join(rest_tris.begin(), rest_tris.end());
    std::vector<PWH> regions;
    u.polygons_with_holes(std::back_inserter(regions));
    const std::size_t first = out.components() > 0 ? out.first_component : out.plan.pieces.size();
    std::size_t placed = 0;
    left = send_slivers_after(out.plan, *moves, first, atomic_parts, simplified, regions, length, placed, options.deadline);
    out.sliver_regions = placed;
    if(out.components() > 0) out.first_component += placed; // (all sent before the components)
  } else {
    for(const PWH& s : ss) left.push_back(s);
  }
  if(!left.empty()) {
    // the rest among A alone, after every piece: cell escapes, then the grid plan
    // (to the end, within `options.deadline` only: stopped, they would go to a grid as fine as
    // that of A itself)
    const auto stage_end = (Clock::time_point::max)();
    std::vector<PWH> stays;
    cell_escape_plan<K>(atomic, left, options.max_halvings, options.deadline, stage_end, out, stays);
    if(!stays.empty()) {
      if(out.components() > 0) {
        problem = "slivers left for a second grid plan";
        return std::nullopt;
      }
      out.first_component = out.plan.pieces.size();
      const std::string p = grid_plan(atomic, stays, options, out);
      if(!p.empty()) {
        problem = "the slivers of the simplified A: " + p;
        return std::nullopt;
      }
    }
  }
  out.timings.simplification = before + std::chrono::duration<double>(Clock::now() - t1).count();
  out.timings.total += out.timings.simplification;
  if(outline) *outline = simplified;
  return out;
}

} // namespace internal
} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_SIMPLIFIED_PLAN_2_H

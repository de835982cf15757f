// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_VERIFY_PLAN_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_VERIFY_PLAN_2_H

#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Disassembly_planning_2/internal/Verification_geometry_2.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/IO/exact_number_io.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Interval_nt.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

namespace internal {
namespace verification {

typedef std::chrono::steady_clock::time_point Time_point;

// thrown by `out_of_time()` through the checks, caught by verify_plan_exact()
struct Stopped
{
  std::string where;
};

// every 64th call (`k`), once `deadline` has passed: throws Stopped
inline void out_of_time(std::size_t k, Time_point deadline, const char* where)
{
  if((k & 63) == 0 && deadline != (Time_point::max)() && std::chrono::steady_clock::now() >= deadline) throw Stopped{where};
}

// The plan's parts, as the moves leave them: per piece its convex parts, and every part
// numbered with its box (floating point, to filter) and its exact box.
template <class K>
struct Parts
{
  std::map<std::size_t, std::size_t> index;            // piece id -> position
  std::vector<std::vector<Convex<K>>> of_piece;        // per piece, its parts where they are now
  std::vector<std::pair<std::size_t, std::size_t>> owner; // per part: (piece position, part)
  std::vector<std::vector<std::size_t>> ids;           // per piece: its parts' numbers
  std::vector<CGAL::Bbox_2> boxes;
  std::vector<Exact_box<K>> exact_boxes;
  std::vector<std::vector<Enclosure>> enclosed; // per part: its vertices' enclosures

  const Convex<K>& part(std::size_t g) const { return of_piece[owner[g].first][owner[g].second]; }
  std::string name(const Plan_2<K>& plan, std::size_t g) const
  {
    return "piece " + std::to_string(plan.pieces[owner[g].first].id) + ", part " + std::to_string(owner[g].second);
  }
};

// the plan's A and B form a valid instance inside a non-empty box; the problem, or empty
template <class K>
std::string instance_problem(const Plan_2<K>& plan)
{
  try {
    Separation_lower_bound_2::Interlocked_pair_2<K> pair(plan.atomic, plan.divisible);
  } catch(const Separation_lower_bound_2::Invalid_input& e) {
    return std::string("the plan's A and B are not a valid instance: ") + e.what();
  }
  const auto& box = plan.box;
  if(!(box.xmin() < box.xmax() && box.ymin() < box.ymax())) return "the box is empty";
  auto in_box = [&](const CGAL::Polygon_2<K>& p) {
    for(const auto& q : p.vertices())
      if(box.has_on_unbounded_side(q)) return false;
    return true;
  };
  if(!in_box(plan.atomic) || !in_box(plan.divisible.outer_boundary())) return "A and B do not lie in the box";
  return {};
}

// reads the parts: each simple, convex, counter-clockwise; their total area in `area`
template <class K>
std::string read_parts(const Plan_2<K>& plan, Parts<K>& ps, typename K::FT& area, std::size_t& count)
{
  ps.of_piece.resize(plan.pieces.size());
  for(std::size_t i = 0; i < plan.pieces.size(); ++i) {
    const auto& piece = plan.pieces[i];
    const std::string name = "piece " + std::to_string(piece.id);
    if(!ps.index.emplace(piece.id, i).second) return "two pieces are called " + std::to_string(piece.id);
    if(piece.parts.empty()) return name + " has no parts";
    for(std::size_t j = 0; j < piece.parts.size(); ++j) {
      const CGAL::Polygon_2<K>& p = piece.parts[j];
      const std::string part = name + ", part " + std::to_string(j);
      if(p.size() < 3) return part + " has fewer than 3 vertices";
      if(!p.is_simple()) return part + " is not simple";
      if(!p.is_convex()) return part + " is not convex";
      if(p.orientation() != CGAL::COUNTERCLOCKWISE) return part + " is not counter-clockwise (or has no area)";
      area += p.area();
      ps.of_piece[i].push_back(Convex<K>(p.vertices_begin(), p.vertices_end()));
      ++count;
    }
  }
  for(std::size_t i = 0; i < ps.of_piece.size(); ++i) {
    ps.ids.emplace_back();
    for(std::size_t j = 0; j < ps.of_piece[i].size(); ++j) {
      ps.ids[i].push_back(ps.owner.size());
      ps.owner.push_back({i, j});
      ps.boxes.push_back(bbox_of<K>(ps.of_piece[i][j]));
      ps.exact_boxes.emplace_back(ps.of_piece[i][j]);
      ps.enclosed.push_back(enclosures<K>(ps.of_piece[i][j]));
    }
  }
  return {};
}

// the triangles of the complement of B inside a frame around everything: the box, B and the
// parts, one unit beyond their exact extremes
template <class K>
Boxed<K> outside_of_b(const Plan_2<K>& plan, const Parts<K>& ps)
{
  typedef typename K::Point_2 Point;
  const auto& box = plan.box;
  typename K::FT x0 = box.xmin(), y0 = box.ymin(), x1 = box.xmax(), y1 = box.ymax();
  auto extend = [&](const Point& q) {
    if(q.x() < x0) x0 = q.x();
    if(x1 < q.x()) x1 = q.x();
    if(q.y() < y0) y0 = q.y();
    if(y1 < q.y()) y1 = q.y();
  };
  for(const Point& q : plan.divisible.outer_boundary().vertices()) extend(q);
  for(const auto& piece_parts : ps.of_piece)
    for(const Convex<K>& p : piece_parts)
      for(const Point& q : p) extend(q);
  x0 -= 1;
  y0 -= 1;
  x1 += 1;
  y1 += 1;
  std::vector<std::vector<Point>> rings{{Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)},
                                        {plan.divisible.outer_boundary().vertices_begin(), plan.divisible.outer_boundary().vertices_end()}};
  for(auto h = plan.divisible.holes_begin(); h != plan.divisible.holes_end(); ++h) rings.push_back({h->vertices_begin(), h->vertices_end()});
  Boxed<K> out;
  for(auto& t : odd_depth_triangles<K>(rings)) out.add(std::move(t));
  return out;
}

// the tiling: parts pairwise interior-disjoint, inside B, and as large as B; fills `grid`
template <class K>
std::string tiling_problem(const Plan_2<K>& plan, const Parts<K>& ps, const typename K::FT& parts_area, Box_grid& grid, Time_point deadline)
{
  for(std::size_t g = 0; g < ps.owner.size(); ++g) {
    out_of_time(g, deadline, "the tiling");
    const Convex<K>& p = ps.part(g);
    std::size_t hit = static_cast<std::size_t>(-1);
    grid.for_each_candidate(ps.boxes[g], [&](std::size_t h) {
      if(hit == static_cast<std::size_t>(-1) && CGAL::do_overlap(ps.boxes[g], ps.boxes[h]) && !interiors_disjoint<K>(ps.part(h), ps.enclosed[h], p, ps.enclosed[g])) hit = h;
    });
    if(hit != static_cast<std::size_t>(-1)) return ps.name(plan, g) + " overlaps " + ps.name(plan, hit);
    grid.insert(g, ps.boxes[g]);
  }
  const Boxed<K> outside_b = outside_of_b(plan, ps);
  for(std::size_t g = 0; g < ps.owner.size(); ++g) {
    out_of_time(g, deadline, "the tiling");
    if(outside_b.first_overlap(ps.part(g), ps.enclosed[g]) != static_cast<std::size_t>(-1)) return ps.name(plan, g) + " is not inside B";
  }
  typename K::FT b_area = CGAL::abs(plan.divisible.outer_boundary().area());
  for(auto h = plan.divisible.holes_begin(); h != plan.divisible.holes_end(); ++h) b_area -= CGAL::abs(h->area());
  if(parts_area != b_area)
    return "the pieces do not tile B: their area is " + Separation_lower_bound_2::to_exact_string(parts_area) + ", B's is " +
           Separation_lower_bound_2::to_exact_string(b_area) + " (a gap)";
  return {};
}

// all the parts in one closed half-plane beyond a side of the box
template <class K>
bool beyond_a_side(const std::vector<Convex<K>>& parts, const CGAL::Iso_rectangle_2<K>& box)
{
  bool left = true, right = true, below = true, above = true;
  for(const auto& p : parts)
    for(const auto& q : p) {
      left = left && q.x() <= box.xmin();
      right = right && q.x() >= box.xmax();
      below = below && q.y() <= box.ymin();
      above = above && q.y() >= box.ymax();
    }
  return left || right || below || above;
}

// the part of a piece still present, other than piece i's, whose interior the sweep meets; or -1
template <class K>
std::size_t first_part_swept(const Convex<K>& swept, const std::vector<Enclosure>& hull, std::size_t i, const Parts<K>& ps, Box_grid& grid)
{
  // only the grid cells the sweep may meet (an interval test against its edges), the parts
  // whose exact boxes overlap its own
  const CGAL::Bbox_2 sb = bbox_of<K>(swept);
  const Exact_box<K> sx(swept);
  auto x_range = [&](double ylo, double yhi) { return x_extent(hull, ylo, yhi); };
  std::size_t hit = static_cast<std::size_t>(-1);
  grid.for_each_candidate(sb, [&](std::size_t h) {
    if(hit == static_cast<std::size_t>(-1) && ps.owner[h].first != i && CGAL::do_overlap(sb, ps.boxes[h]) &&
       sx.interiors_overlap(ps.exact_boxes[h]) && !interiors_disjoint<K>(swept, hull, ps.part(h), ps.enclosed[h]))
      hit = h;
  }, x_range);
  return hit;
}

// the moves, in order: every sweep misses A and the parts still present; every piece leaves
template <class K>
std::string moves_problem(const Plan_2<K>& plan, Parts<K>& ps, Box_grid& grid, Time_point deadline)
{
  Boxed<K> a_triangles;
  for(auto& t : odd_depth_triangles<K>({{plan.atomic.vertices_begin(), plan.atomic.vertices_end()}})) a_triangles.add(std::move(t));
  std::vector<bool> gone(ps.of_piece.size(), false);
  for(std::size_t m = 0; m < plan.moves.size(); ++m) {
    out_of_time(m, deadline, "the moves");
    const auto& mv = plan.moves[m];
    const auto it = ps.index.find(mv.piece);
    const std::string name = "move " + std::to_string(m) + " (piece " + std::to_string(mv.piece) + " by " + text<K>(mv.translation) + ")";
    if(it == ps.index.end()) return name + ": there is no such piece";
    const std::size_t i = it->second;
    if(gone[i]) continue; // out of the box already: nothing left to hit
    for(std::size_t j = 0; j < ps.of_piece[i].size(); ++j) {
      const Convex<K> swept = swept_hull<K>(ps.of_piece[i][j], mv.translation);
      const std::vector<Enclosure> enclosed = enclosures<K>(swept);
      if(a_triangles.first_overlap(swept, enclosed) != static_cast<std::size_t>(-1)) return name + ": part " + std::to_string(j) + " sweeps through A";
      const std::size_t hit = first_part_swept(swept, enclosed, i, ps, grid); // (gone pieces are no longer in the grid)
      if(hit != static_cast<std::size_t>(-1)) return name + ": part " + std::to_string(j) + " sweeps through " + ps.name(plan, hit);
    }
    for(std::size_t j = 0; j < ps.of_piece[i].size(); ++j) {
      const std::size_t g = ps.ids[i][j];
      grid.erase(g, ps.boxes[g]);
      for(auto& q : ps.of_piece[i][j]) q = q + mv.translation;
      ps.boxes[g] = bbox_of<K>(ps.of_piece[i][j]);
      ps.exact_boxes[g] = Exact_box<K>(ps.of_piece[i][j]);
      ps.enclosed[g] = enclosures<K>(ps.of_piece[i][j]);
    }
    gone[i] = beyond_a_side<K>(ps.of_piece[i], plan.box);
    if(!gone[i])
      for(std::size_t g : ps.ids[i]) grid.insert(g, ps.boxes[g]);
  }
  for(std::size_t i = 0; i < ps.of_piece.size(); ++i)
    if(!gone[i]) return "piece " + std::to_string(plan.pieces[i].id) + " never leaves the box";
  return {};
}

// verify_plan_2() in the verifier's kernel
template <class K>
Plan_verdict verify_plan_exact(const Plan_2<K>& plan, Time_point deadline)
{
  const auto t0 = std::chrono::steady_clock::now();
  Plan_verdict v;
  v.pieces = plan.pieces.size();
  v.moves = plan.moves.size();
  std::string problem;
  try {
    problem = instance_problem(plan);
    Parts<K> ps;
    typename K::FT area = 0;
    if(problem.empty()) problem = read_parts(plan, ps, area, v.parts);
    if(problem.empty()) {
      CGAL::Bbox_2 region = plan.box.bbox();
      for(const auto& b : ps.boxes) region += b;
      Box_grid grid(region, ps.owner.size());
      problem = tiling_problem(plan, ps, area, grid, deadline);
      if(problem.empty()) problem = moves_problem(plan, ps, grid, deadline);
    }
    v.complete = true;
  } catch(const Stopped& s) {
    v.stopped = true;
    problem = "the time limit stopped the verification in " + s.where;
  }
  v.valid = problem.empty();
  v.problem = std::move(problem);
  v.timings.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return v;
}

} // namespace verification
} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref

Verifies a plan exactly, independently of how it was made, and reports the first violation
(the plan semantics of the manual, \ref secDPPlanSemantics). It reads only A, B, the box, the
pieces and the moves, and checks:
- A and B form a valid interlocked pair and lie in the box;
- every part is a simple, convex, counter-clockwise polygon of positive area;
- the pieces tile B: no two parts overlap (interiors), every part lies in B, and their areas
  add up to B's (so that no gap is left);
- every move sweeps each part of the moving piece (the convex hull of the part and its
  translate) without meeting the interior of A or of any part of a piece still present;
- every piece is gone in the end: all its parts in one closed half-plane beyond a box side.

Only orientation predicates and exact sums of areas are used, on the plan's coordinates
converted to exact rationals (`CGAL::Exact_rational`, any kernel: a plan in doubles is
verified exactly too); an orientation is computed in interval arithmetic on enclosures of the
coordinates made once per polygon, and exactly wherever the intervals leave its sign open;
boxes filter the pairs, and a sweep is only compared with the parts
near the sweep itself, not with everything in its bounding box. The verifier shares no
geometry code with the planners.

With a `deadline`, the check stops once it has passed (asked every 64 parts and every 64
moves): the verdict is then not valid, `stopped` and not `complete`, and proves nothing.
*/
template <class K>
Plan_verdict verify_plan_2(const Plan_2<K>& plan, std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)())
{
  namespace V = internal::verification;
  typedef V::Kernel EK;
  if constexpr(std::is_same<K, EK>::value) {
    return V::verify_plan_exact(plan, deadline);
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    CGAL::Cartesian_converter<K, EK> c;
    Plan_2<EK> e;
    e.atomic = V::converted(plan.atomic);
    e.divisible = CGAL::Polygon_with_holes_2<EK>(V::converted(plan.divisible.outer_boundary()));
    for(auto h = plan.divisible.holes_begin(); h != plan.divisible.holes_end(); ++h) e.divisible.add_hole(V::converted(*h));
    e.box = CGAL::Iso_rectangle_2<EK>(c(plan.box.min()), c(plan.box.max()));
    e.pieces.reserve(plan.pieces.size());
    for(const auto& p : plan.pieces) {
      Piece_2<EK> q{p.id, {}};
      for(const auto& part : p.parts) q.parts.push_back(V::converted(part));
      e.pieces.push_back(std::move(q));
    }
    e.moves.reserve(plan.moves.size());
    for(const auto& m : plan.moves) e.moves.push_back({m.piece, c(m.translation)});
    Plan_verdict v = V::verify_plan_exact(e, deadline);
    v.timings.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return v;
  }
}

namespace internal {

// the same cyclic sequence of vertices, in either direction
template <class K>
bool same_ring(const CGAL::Polygon_2<K>& a, const CGAL::Polygon_2<K>& b)
{
  const std::size_t n = a.size();
  if(b.size() != n) return false;
  for(std::size_t s = 0; s < n; ++s)
    for(bool forward : {true, false}) {
      bool same = true;
      for(std::size_t i = 0; i < n && same; ++i)
        same = a.vertex(static_cast<int>(i)) == b.vertex(static_cast<int>(forward ? (s + i) % n : (s + n - i) % n));
      if(same) return true;
    }
  return false;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
True iff the plan's A and B are those of `pair`: the same rings (up to the first vertex and
the orientation), B's holes in any order.
*/
template <class K>
bool is_plan_for(const Plan_2<K>& plan, const Separation_lower_bound_2::Interlocked_pair_2<K>& pair)
{
  if(!internal::same_ring(plan.atomic, pair.atomic())) return false;
  if(!internal::same_ring(plan.divisible.outer_boundary(), pair.divisible().outer_boundary())) return false;
  if(plan.divisible.number_of_holes() != pair.divisible().number_of_holes()) return false;
  for(auto h = plan.divisible.holes_begin(); h != plan.divisible.holes_end(); ++h) {
    bool found = false;
    for(auto g = pair.divisible().holes_begin(); g != pair.divisible().holes_end() && !found; ++g) found = internal::same_ring(*h, *g);
    if(!found) return false;
  }
  return true;
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_VERIFY_PLAN_2_H

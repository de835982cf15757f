// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_UPPER_BOUND_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_UPPER_BOUND_2_H

#include <CGAL/Disassembly_planning_2/Upper_bound_result_2.h>
#include <CGAL/Disassembly_planning_2/internal/Simplified_plan_2.h>
#include <CGAL/Disassembly_planning_2/internal/Staged_plans_2.h>
#include <CGAL/Disassembly_planning_2/merge_pieces_2.h>
#include <CGAL/Disassembly_planning_2/planning_box_2.h>
#include <CGAL/Disassembly_planning_2/verify_plan_2.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <future>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

namespace internal {

// the plan kept, verified if asked (the verification's seconds added to the total)
template <class K>
Upper_bound_2<K> verified(Upper_bound_2<K> out, const Upper_bound_options<K>& options)
{
  if(options.verify) {
    typedef std::chrono::steady_clock Clock;
    const auto t = Clock::now();
    out.verification = verify_plan_2(out.plan, options.deadline);
    out.timings.verification = std::chrono::duration<double>(Clock::now() - t).count();
    out.timings.total += out.timings.verification;
    if(out.verification.stopped) throw Time_limit_reached(out.verification.problem + " (nothing is proven)");
    if(!out.verification.valid) throw std::logic_error("internal error: the plan does not verify: " + out.verification.problem);
  }
  return out;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref

Computes an upper bound on the number of pieces B must be cut into, with its certificate: a
complete translational disassembly plan (the paper's Theorem 4 and Algorithm 1 made
rigorous, \ref secDPGridPlan). Exact throughout:

1. box - A is cut into convex polygons respecting the boundary of B (`convex_decomposition_2()`);
2. each adjacent pair, and each polygon on a box side with the exit, gets its transit square
   (`transit_squares_2()`); `grid_2()` finds the spanning tree rooted at the exit that
   maximises its smallest axis-aligned transit square (the paper's grid width w is half of that
   one). Each polygon P gets its own grid: its width w_P is the smallest axis-aligned transit
   square a on P's way to the exit (the maximum spanning tree maximises this bottleneck for every
   polygon at once; w_P >= 2 w), its origin the lower left corner of the axis-aligned square
   inscribed in P's transit square S_P towards its parent, so that the cell (0, 0) lies in S_P;
3. the components are P's grid cells intersected with the full polygon P, those crossing the
   border of S_P cut along it; each component is one convex piece;
4. the polygons are emptied breadth first from the exit (parents before children). In P with
   parent Q: first the components inside S_P cross into the square S_Q (in the emptied Q) by
   the translation taking S_P onto S_Q, the foremost along it first (a sweep inside the
   rectangle S_P + S_Q only enters grid cells further along, and nothing of P outside S_P);
   then the others move, nearest first, into the cell (0, 0) of the emptied S_P (inside the
   convex P every grid cell such a sweep enters is strictly nearer to the target than the
   piece's own, hence empty already; parts of one cell go in an order where none blocks another)
   and cross into S_Q. Every piece goes on at once through the emptied ancestors: in each, to a
   square of side w_P inside its transit square, then across it, and finally into the exit
   square beyond a side of the box.

With `options.grouping` `paper`, the grid is the paper's single grid (width w, through the
box's corner; each polygon's target cell a cell of it inside its transit square) and its
cells are grouped first (`grid_grouping_2()` with `Grid_grouping_rule::paper`, the paper's
Algorithm 2): cells move in 4-connected groups, straight out of the box or into cells cleared
before and on with the moves of what cleared them; the components of the cells that never moved
then follow the grid plan (with less material present, their ways stay free).

With `peel`, directional peeling comes first (\ref secDPPeeling): for a direction d, every point of the
remaining material whose segment along d to beyond the box misses the interior of A leaves at
once (any point on that segment has the same property, so nothing left behind is hit): the
remaining material minus the shadow of A (`shadow_2()`, `peel_2()`), one piece per connected
region, moved one after another in an order where none blocks a later one (regions blocking each
other in a cycle move together). The direction peeling the most area per region is taken,
greedily, until no direction peels anything; where that takes all of B, the greedy runs again
from the `options.peel_restarts` next best first peels and keeps a run of fewer pieces. What is left gets the grid plan above, or, if that
makes fewer pieces, grouped cells on its single grid (`Grid_grouping_rule::most_per_piece`, the
peels' regions a landing place too) and the grid plan for the rest. With `paths`, path peeling
(\ref secDPPathPeeling) follows the same peels, for at most `options.path_seconds`, and the
`peel` plan is made too. `best` makes the plans without grouping, `paper`, `peel` and `paths`,
and keeps the one with the fewest pieces. Where the grid of the plan without grouping would be
too fine (`options.max_components`), `peel`, `paths` and `best` still plan what the peels leave
(`pieces_without_grouping` is then 0). Every connected region counts as a piece (`pieces()`),
whether or not it shares a plan entry.

When A has more than `options.simplify_above` vertices (\ref secDPSimplified), the plan is made
first among `outer_simplification_2()` of A (a simple polygon containing A, each of its steps
moving the boundary at most `options.simplify_tolerance` times the box side) with the grouping asked for; the slivers of B inside
the simplified A are then carried along by the pieces next to them, sent right after them, or
planned by cell escapes and the grid plan among A alone. Where that cannot be done, A itself is
planned as above.

Unless `options.verify` is false, the plan is checked by `verify_plan_2()` before it is returned.
`options.deadline` bounds all of it (see `Upper_bound_options::deadline`).

\throws Invalid_input if some region of box - A cannot reach the exit, the margin is negative,
or the box reaches beyond `max_planning_coordinate()`.
\throws std::length_error if the grid would have more than `options.max_components` cells
(with `peel`, `paths` and `best`: for what every plan tried leaves to it).
\throws Time_limit_reached if `options.deadline` passes before a plan is made and verified.
\throws std::logic_error if the plan does not verify (a bug: please report it).
*/
template <class K>
Upper_bound_2<K> upper_bound_2(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair,
                               const Upper_bound_options<K>& options = Upper_bound_options<K>())
{
  check_planning_range_2(planning_box_2(pair, options.margin));
  if(options.simplify_above > 0 && options.simplify_tolerance > 0 && pair.atomic().size() > options.simplify_above) {
    // among a simpler polygon containing A, if that can be done; A itself otherwise
    std::string why;
    auto plan_of = [](const Separation_lower_bound_2::Interlocked_pair_2<K>& p, const Upper_bound_options<K>& o) { return upper_bound_2<K>(p, o); };
    CGAL::Polygon_2<K> outline;
    if(std::optional<Upper_bound_2<K>> s = internal::simplified_plan<K>(pair, options, plan_of, why, &outline)) {
      internal::merged(*s, options, &outline); // (escape paths among the simplified A less the pieces: far fewer vertices)
      return internal::verified(std::move(*s), options);
    }
  }
  const auto start = std::chrono::steady_clock::now(); // (the total: wall-clock seconds from here)
  // the plan without grouping first: its grid gives the grouped cells' width, its components
  // the grouped plans' budget (they fall back to no grouping at all where the grid gets too
  // fine); where its grid is too fine, only the peels can make a plan; only the plan kept is verified
  std::string problem;
  Upper_bound_2<K> none = internal::plan_with<K>(pair, options, Grouping::none, nullptr, nullptr, problem);
  const std::string none_problem = problem;
  const bool have_none = none_problem.empty();
  if(!have_none && (options.grouping == Grouping::none || options.grouping == Grouping::paper)) throw std::length_error(problem);
  if(options.grouping == Grouping::none) return internal::verified(std::move(none), options);
  std::vector<Upper_bound_2<K>> plans;
  std::vector<std::pair<Grouping, std::size_t>> tried;
  if(have_none) tried.push_back({Grouping::none, none.pieces()});
  std::vector<Grouping> skipped;
  // with `best`, the other groupings get half of the time left (the rest: the verification)
  Upper_bound_options<K> grouped = options;
  if(options.grouping == Grouping::best && options.deadline != (std::chrono::steady_clock::time_point::max)()) {
    const auto now = std::chrono::steady_clock::now();
    grouped.deadline = options.deadline <= now ? now : now + (options.deadline - now) / 2;
  }
  std::optional<internal::Peeled_2<K>> peeled; // shared by `peel` and `paths`
  bool path_stopped = false, cells_stopped = false;
  // the plan of grouping g, merged; none if skipped (the time is up) or refused (`problem`)
  struct Made
  {
    std::optional<Upper_bound_2<K>> plan;
    bool skipped = false;
    std::string problem;
  };
  auto make = [&](Grouping g, bool needed) {
    Made m;
    if(options.grouping == Grouping::best && std::chrono::steady_clock::now() >= grouped.deadline) {
      m.skipped = true;
      return m;
    }
    try {
      if(g != Grouping::paper && !peeled) {
        peeled.emplace(internal::peeled_2(pair, grouped));
      }
      m.plan = internal::plan_with(pair, grouped, g, have_none ? &none : nullptr, g == Grouping::paper ? nullptr : &*peeled, m.problem);
    } catch(const Time_limit_reached&) {
      if(needed) throw;
      m.skipped = true;
      return m;
    }
    if(m.problem.empty()) internal::merged(*m.plan, grouped);
    return m;
  };
  auto take = [&](Grouping g, Made m, bool needed) {
    if(m.skipped) {
      skipped.push_back(g);
      return;
    }
    path_stopped = path_stopped || m.plan->path_stopped;
    cells_stopped = cells_stopped || m.plan->cells_stopped;
    if(!m.problem.empty()) {
      problem = m.problem;
      if(needed && have_none) throw std::length_error(problem); // the paper's single grid too fine
      return;
    }
    tried.push_back({g, m.plan->pieces()});
    plans.push_back(std::move(*m.plan));
  };
  // (`paths` makes the `peel` plan too, see `Grouping`; the paper's single grid is no coarser
  // than the grid of the plan without grouping.) With `best` on more than one thread, the
  // `paper` plan is made beside the others (it shares nothing with them but the input)
  const bool beside = options.grouping == Grouping::best && have_none && internal::thread_count(options.threads) > 1;
  std::future<Made> paper;
  if(beside) paper = std::async(std::launch::async, [&] { return make(Grouping::paper, false); });
  for(Grouping g : {Grouping::paper, Grouping::peel, Grouping::paths})
    if(options.grouping == g || options.grouping == Grouping::best || (options.grouping == Grouping::paths && g == Grouping::peel)) {
      if(g == Grouping::paper && (!have_none || beside)) continue;
      const bool needed = options.grouping == g && plans.empty(); // no other plan to fall back on
      take(g, make(g, needed), needed);
    }
  if(beside) {
    // (first among the plans, the tried after the plan without grouping and the skipped, as when made first)
    const std::size_t plans_before = plans.size(), tried_before = tried.size(), skipped_before = skipped.size();
    take(Grouping::paper, paper.get(), false);
    std::rotate(plans.begin(), plans.begin() + plans_before, plans.end());
    std::rotate(tried.begin() + 1, tried.begin() + tried_before, tried.end());
    std::rotate(skipped.begin(), skipped.begin() + skipped_before, skipped.end());
  }
  if(!have_none && plans.empty()) throw std::length_error(none_problem); // the peels did not make the grid coarse enough
  if(have_none) {
    internal::merged(none, grouped); // after the others took its components as their budget
    tried.front().second = none.pieces();
  }
  if(plans.empty()) {
    none.tried = tried;
    none.skipped = skipped;
    none.pieces_without_grouping = none.pieces();
    none.path_stopped = path_stopped;
    none.cells_stopped = cells_stopped;
    none.timings.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return internal::verified(std::move(none), options);
  }
  std::size_t best = 0;
  for(std::size_t k = 0; k < plans.size(); ++k)
    if(plans[k].pieces() < plans[best].pieces()) best = k;
  const std::size_t without = have_none ? none.pieces() : 0;
  Upper_bound_2<K> kept = !have_none || plans[best].pieces() <= without || options.grouping != Grouping::best ? std::move(plans[best]) : std::move(none);
  kept.pieces_without_grouping = without;
  kept.tried = std::move(tried);
  kept.skipped = std::move(skipped);
  kept.timings.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  kept.path_stopped = path_stopped;
  kept.cells_stopped = cells_stopped;
  return internal::verified(std::move(kept), options);
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_UPPER_BOUND_2_H

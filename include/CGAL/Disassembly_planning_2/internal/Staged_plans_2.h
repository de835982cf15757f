// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_STAGED_PLANS_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_STAGED_PLANS_2_H

// The stages of upper_bound_2(): the peels, the grouped cells and the grid plan, in one plan.

#include <CGAL/Disassembly_planning_2/Grid_grouping_2.h>
#include <CGAL/Disassembly_planning_2/Peeling_2.h>
#include <CGAL/Disassembly_planning_2/Upper_bound_result_2.h>
#include <CGAL/Disassembly_planning_2/merge_pieces_2.h>
#include <CGAL/Disassembly_planning_2/internal/Cell_escape_plan_2.h>
#include <CGAL/Disassembly_planning_2/internal/Exact_clipping_2.h>
#include <CGAL/Disassembly_planning_2/internal/Grid_plan_2.h>
#include <CGAL/Disassembly_planning_2/internal/Path_plan_2.h>
#include <CGAL/Disassembly_planning_2/planning_box_2.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>

#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <future>
#include <iterator>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

namespace internal {

// After a peel: the plan's sizes, the peels so far, and what is left of B
template <class K>
struct Stage_state
{
  std::size_t pieces = 0, moves = 0, peels = 0, peel_regions = 0, path_regions = 0, cell_regions = 0;
  std::vector<CGAL::Polygon_with_holes_2<K>> left;
};

// The directions of the peeling, each with its translation beyond the box and A's shadow along
// it within the box (made once, shared by the runs of peel_plan()). Throws Time_limit_reached
// once `deadline` has passed (asked per direction).
template <class K>
struct Peel_directions_2
{
  std::vector<typename K::Vector_2> ds, long_ds;
  std::vector<CGAL::Polygon_set_2<K>> shadows;
  Peel_directions_2(const CGAL::Polygon_2<K>& atomic, const std::vector<typename K::Vector_2>& directions, const CGAL::Iso_rectangle_2<K>& box,
                    std::chrono::steady_clock::time_point deadline)
  {
    for(const auto& d : directions) {
      if(d == CGAL::NULL_VECTOR) continue;
      check_deadline(deadline, "peeling (the shadows)");
      ds.push_back(d);
      long_ds.push_back(out_of_box<K>(d, box));
      shadows.push_back(box_shadow_2(atomic, d, box)); // (B lies in the box)
    }
  }
};

// the pieces of a merged copy of `u` (`merged()`), to compare plans as they will end
template <class K>
std::size_t merged_pieces(const Upper_bound_2<K>& u, const Upper_bound_options<K>& options)
{
  Upper_bound_2<K> m = u;
  merged(m, options);
  return m.pieces();
}

// The peels (directional peeling, greedy over the directions `pd`) of B, appended to `out.plan`;
// the state after each of them (and before the first). With `first`, the first peel is along
// direction `first` of `pd` (if it peels anything); with `ranking`, the directions whose first
// peel is not empty, the greedy's choice first, by its score. None once the peels have made
// `fewer_than` pieces or more (the run is cut short). Throws Time_limit_reached once `deadline`
// has passed (asked per direction).
template <class K>
std::optional<std::vector<Stage_state<K>>> peel_plan(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair, const Peel_directions_2<K>& pd,
                                                     Upper_bound_2<K>& out,
                                                     std::vector<std::pair<std::vector<CGAL::Polygon_with_holes_2<K>>, typename K::Vector_2>>* cleared = nullptr,
                                                     std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)(),
                                                     std::optional<std::size_t> first = std::nullopt,
                                                     std::size_t fewer_than = (std::numeric_limits<std::size_t>::max)(),
                                                     std::vector<std::size_t>* ranking = nullptr)
{
  typedef typename K::FT FT;
  const auto& ds = pd.ds;
  const auto& long_ds = pd.long_ds;
  const auto& shadows = pd.shadows;
  CGAL::Polygon_set_2<K> remaining(pair.divisible());
  std::vector<Stage_state<K>> steps{{0, 0, 0, 0, 0, 0, {pair.divisible()}}};
  // per direction: the area of its last peel, which no later one exceeds (what is left only
  // shrinks), so a direction whose last area is no more than the best score so far cannot win
  // (a score is at most the area); none left: the direction is done
  std::vector<std::optional<FT>> last_area(ds.size());
  std::vector<char> done(ds.size(), 0);
  std::vector<std::tuple<FT, FT, std::size_t>> ranked; // at the first peel: score, area, direction
  for(bool first_peel = true; !remaining.is_empty(); first_peel = false) {
    if(out.peel_regions >= fewer_than) return std::nullopt;
    std::size_t best = ds.size();
    Peel_2<K> chosen;
    for(std::size_t k = 0; k < ds.size(); ++k) {
      if(done[k] || (first_peel && first && k != *first)) continue;
      if(best != ds.size() && last_area[k] && *last_area[k] <= chosen.area / FT(static_cast<double>(chosen.regions.size()))) continue;
      check_deadline(deadline, "peeling");
      Peel_2<K> p = peel_2(remaining, shadows[k], ds[k], long_ds[k]);
      last_area[k] = p.area;
      if(p.regions.empty()) {
        done[k] = 1;
        continue;
      }
      // the most area per region (then the most area)
      const FT score = p.area / FT(static_cast<double>(p.regions.size()));
      if(first_peel && ranking) ranked.emplace_back(score, p.area, k);
      const FT chosen_score = best == ds.size() ? FT(0) : chosen.area / FT(static_cast<double>(chosen.regions.size()));
      if(best == ds.size() || score > chosen_score || (score == chosen_score && p.area > chosen.area)) {
        best = k;
        chosen = std::move(p);
      }
    }
    if(first_peel && ranking) {
      std::stable_sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) {
        return std::get<0>(x) > std::get<0>(y) || (std::get<0>(x) == std::get<0>(y) && std::get<1>(x) > std::get<1>(y));
      });
      ranking->clear();
      for(const auto& r : ranked) ranking->push_back(std::get<2>(r));
    }
    if(best == ds.size()) break;
    // one plan entry per group, moved once by L d
    for(std::size_t r = 0; r < chosen.regions.size();) {
      std::size_t e = r;
      Piece_2<K> piece{out.plan.pieces.size(), {}};
      while(e < chosen.regions.size() && chosen.group[e] == chosen.group[r]) {
        for(auto& t : triangles_of(chosen.regions[e])) piece.parts.push_back(std::move(t));
        ++e;
      }
      out.plan.moves.push_back({piece.id, chosen.translation});
      out.plan.pieces.push_back(std::move(piece));
      r = e;
    }
    out.peel_regions += chosen.regions.size();
    if(cleared) cleared->push_back({chosen.regions, chosen.translation});
    out.peels.push_back(chosen.direction);
    out.peel_region_counts.push_back(chosen.regions.size());
    remaining.intersection(shadows[best]);
    std::vector<CGAL::Polygon_with_holes_2<K>> left;
    remaining.polygons_with_holes(std::back_inserter(left));
    steps.push_back({out.plan.pieces.size(), out.plan.moves.size(), out.peels.size(), out.peel_regions, 0, 0, std::move(left)});
  }
  if(out.peel_regions >= fewer_than) return std::nullopt;
  return steps;
}

// The grid plan (`Grid_planner`) of `bs`, appended to `out`; empty, or why the grid is too fine
// for the options' limits
template <class K>
std::string grid_plan(const CGAL::Polygon_2<K>& atomic, const std::vector<CGAL::Polygon_with_holes_2<K>>& bs,
                      const Upper_bound_options<K>& options, Upper_bound_2<K>& out, bool single_grid = false)
{
  Grid_planner<K> planner(atomic, bs, options, out, single_grid);
  return planner.run() ? std::string() : planner.problem();
}

// Grouped cells (`grid_grouping_2()`) on the single grid of the grid plan of `material`, whose
// components not inside a moved cell follow as in that plan (less material present can only
// free their ways), appended to `out` (its peels, if any, already in): the paper's Algorithm 2
// with its fallback to Algorithm 1. Empty, or why the grid is too fine for the options' limits.
template <class K>
std::string grouped_grid_plan(const CGAL::Polygon_2<K>& atomic, const std::vector<CGAL::Polygon_with_holes_2<K>>& material,
                       const std::vector<std::pair<std::vector<CGAL::Polygon_with_holes_2<K>>, typename K::Vector_2>>& cleared,
                       Grid_grouping_rule rule, const Upper_bound_options<K>& options, Upper_bound_2<K>& out)
{
  typedef std::chrono::steady_clock Clock;
  typedef typename K::FT FT;
  Upper_bound_2<K> alg1;
  alg1.plan.box = out.plan.box;
  Upper_bound_options<K> limited = options; // more components than that: more cells than grouped
  limited.max_components = (std::min)(options.max_components, 2 * options.max_grid_cells);
  const std::string problem = grid_plan(atomic, material, limited, alg1, true);
  if(!problem.empty()) return problem;
  const auto t = Clock::now();
  // the cells' material in convex parts: the components in them
  const FT& w = alg1.grid.width;
  const CGAL::Iso_rectangle_2<K>& box = out.plan.box;
  const long n = internal::cells_across(box, w);
  std::vector<std::pair<long, long>> offset; // per polygon: its grid's cells in the single grid
  for(const auto& o : alg1.polygon_origin)
    offset.push_back({internal::floor_to_long((o.x() - box.xmin()) / w), internal::floor_to_long((o.y() - box.ymin()) / w)});
  auto cell_of = [&](std::size_t c) {
    const auto& o = offset[alg1.component_polygon[c]];
    return std::make_pair(alg1.component_cell[c].i + o.first, alg1.component_cell[c].j + o.second);
  };
  std::vector<std::vector<CGAL::Polygon_2<K>>> parts_by_cell;
  if(static_cast<double>(n) * static_cast<double>(n) > static_cast<double>(options.max_grid_cells) || !cell_grid_fits(box, w, options.max_grid_cells))
    return "the single grid has more than " + std::to_string(options.max_grid_cells) + " cells";
  {
    parts_by_cell.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
    for(std::size_t c = 0; c < alg1.components(); ++c) {
      const auto [i, j] = cell_of(c);
      if(i < 0 || j < 0 || i >= n || j >= n) throw std::logic_error("internal error: a component outside the grid");
      const auto& piece = alg1.plan.pieces[c].parts;
      auto& into = parts_by_cell[static_cast<std::size_t>(i) + static_cast<std::size_t>(n) * static_cast<std::size_t>(j)];
      into.insert(into.end(), piece.begin(), piece.end());
    }
  }
  const Grid_grouping_2<K> gg = grid_grouping_2(atomic, material, w, rule, out.plan, cleared, options.max_grid_cells,
                                                parts_by_cell.empty() ? nullptr : &parts_by_cell, options.grid_candidates, options.deadline,
                                                options.threads);
  out.truncated = out.truncated || gg.stopped;
  out.timings.grouping = std::chrono::duration<double>(Clock::now() - t).count();
  out.cell_width = gg.grid.w;
  out.grid_rounds = gg.rounds;
  out.grid_groups = gg.regions();
  out.grid_cells = gg.moved_cells.size();
  std::vector<unsigned char> moved(gg.grid.size(), 0);
  for(std::size_t c : gg.moved_cells) moved[c] = 1;
  // the components left, with their moves (each piece's moves are consecutive in the plan)
  out.first_component = out.plan.pieces.size();
  std::vector<std::size_t> new_id(alg1.plan.pieces.size(), static_cast<std::size_t>(-1));
  for(std::size_t c = 0; c < alg1.components(); ++c) {
    const std::size_t p = alg1.component_polygon[c];
    const auto [i, j] = cell_of(c);
    if(i >= 0 && j >= 0 && i < gg.grid.n && j < gg.grid.n && moved[gg.grid.index(i, j)]) continue;
    new_id[c] = out.plan.pieces.size();
    out.plan.pieces.push_back({new_id[c], alg1.plan.pieces[c].parts});
    out.component_polygon.push_back(p);
    out.component_cell.push_back(alg1.component_cell[c]);
  }
  for(const auto& m : alg1.plan.moves)
    if(new_id[m.piece] != static_cast<std::size_t>(-1)) out.plan.moves.push_back({new_id[m.piece], m.translation});
  out.decomposition = std::move(alg1.decomposition);
  out.transit_squares = std::move(alg1.transit_squares);
  out.grid = alg1.grid;
  out.parent_square = std::move(alg1.parent_square);
  out.polygon_width = std::move(alg1.polygon_width);
  out.polygon_origin = std::move(alg1.polygon_origin);
  out.polygon_order = std::move(alg1.polygon_order);
  const auto& s = alg1.timings;
  out.timings.decomposition = s.decomposition;
  out.timings.transit_squares = s.transit_squares;
  out.timings.grid = s.grid;
  out.timings.components = s.components;
  out.timings.plan = s.plan;
  return {};
}

// After the peels (`peel_plan()`): the plan so far, the state after each peel (and before the
// first) and the regions each peel cleared, with its translation; shared by `peel` and `paths`
template <class K>
struct Peeled_2
{
  Upper_bound_2<K> out;
  std::vector<Stage_state<K>> states;
  std::vector<std::pair<std::vector<CGAL::Polygon_with_holes_2<K>>, typename K::Vector_2>> cleared;
  // per state (after the peels): the grid plan of what it leaves, within the budget, once made,
  // or why there is none (`peel` and `paths` ask for the same ones)
  mutable std::map<std::size_t, std::pair<std::string, Upper_bound_2<K>>> grid_plans;
};

// the peels of `options` (default: `default_peel_directions()` of A) of B
template <class K>
Peeled_2<K> peeled_2(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair, const Upper_bound_options<K>& options)
{
  typedef std::chrono::steady_clock Clock;
  const auto t = Clock::now();
  Peeled_2<K> p;
  p.out.plan.atomic = pair.atomic();
  p.out.plan.divisible = pair.divisible();
  p.out.plan.box = planning_box_2(pair, options.margin);
  const Peel_directions_2<K> pd(pair.atomic(), options.peel_directions.empty() ? default_peel_directions(pair.atomic()) : options.peel_directions,
                                p.out.plan.box, options.deadline);
  const Upper_bound_2<K> blank = p.out;
  std::vector<std::size_t> ranking;
  p.states = *peel_plan(pair, pd, p.out, &p.cleared, options.deadline, std::nullopt, (std::numeric_limits<std::size_t>::max)(), &ranking);
  // where the peels take all of B: the greedy again from the next best first peels; a run that
  // takes all of B in fewer pieces (each run given up once it has made as many) is kept if it
  // has fewer after merging too (the deadline ends the runs, the one kept stands)
  if(p.states.back().left.empty()) try {
    std::optional<std::size_t> kept_merged; // the pieces of the run kept, after merging
    for(std::size_t r = 1; r < ranking.size() && r <= options.peel_restarts; ++r) {
      Upper_bound_2<K> out = blank;
      std::vector<std::pair<std::vector<CGAL::Polygon_with_holes_2<K>>, typename K::Vector_2>> cleared;
      std::optional<std::vector<Stage_state<K>>> st = peel_plan(pair, pd, out, &cleared, options.deadline, ranking[r], p.out.peel_regions);
      if(!st || !st->back().left.empty()) continue;
      if(!kept_merged) kept_merged = merged_pieces(p.out, options);
      const std::size_t m = merged_pieces(out, options);
      if(m >= *kept_merged) continue;
      kept_merged = m;
      p.out = std::move(out);
      p.states = std::move(*st);
      p.cleared = std::move(cleared);
    }
  } catch(const Time_limit_reached&) {
  }
  p.out.timings.peeling = std::chrono::duration<double>(Clock::now() - t).count();
  return p;
}

// the plan without grouping (`Grouping::none`), or grouped (`paper`, `peel`, `paths`; `none`:
// the plan without grouping, whose components are the budget of the grid plans after peeling,
// null if it could not be made; `peeled`: the peels, null to make them here); not verified
// yet. `problem` tells why there is no plan (the grid too fine for the options' limits): then
// the plan returned is incomplete. The total seconds leave out those of `peeled`.
template <class K>
Upper_bound_2<K> plan_with(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair, const Upper_bound_options<K>& options, Grouping mode,
                           const Upper_bound_2<K>* none, const Peeled_2<K>* peeled, std::string& problem)
{
  typedef std::chrono::steady_clock Clock;
  typedef CGAL::Polygon_with_holes_2<K> PWH;
  const auto start = Clock::now();
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Upper_bound_2<K> out;
  out.plan.atomic = pair.atomic();
  out.plan.divisible = pair.divisible();
  out.plan.box = planning_box_2(pair, options.margin);
  if(mode == Grouping::none) {
    problem = grid_plan(pair.atomic(), {pair.divisible()}, options, out);
  } else if(mode == Grouping::paper) {
    problem = grouped_grid_plan<K>(pair.atomic(), {pair.divisible()}, {}, Grid_grouping_rule::paper, options, out);
  } else {
    std::optional<Peeled_2<K>> own;
    if(!peeled) peeled = &own.emplace(peeled_2(pair, options));
    out = peeled->out;
    std::vector<Stage_state<K>> states = peeled->states;
    constexpr std::size_t unknown = (std::numeric_limits<std::size_t>::max)();
    std::size_t escape_pieces = unknown; // path pieces before the first along a chordal path
    std::size_t small_from = unknown;    // path pieces before they became smaller than the cells
    // the plan `all` as it was at state `st`
    auto truncated = [](const Upper_bound_2<K>& all, const Stage_state<K>& st) {
      Upper_bound_2<K> u = all;
      u.plan.pieces.resize(st.pieces);
      u.plan.moves.resize(st.moves);
      u.peels.resize(st.peels);
      u.peel_region_counts.resize(st.peels);
      u.peel_regions = st.peel_regions;
      u.path_regions = st.path_regions;
      u.cell_regions = st.cell_regions;
      u.first_component = u.plan.pieces.size();
      return u;
    };
    // a stage started at `t` ends after `options.path_seconds` (1e9 or more: never)
    auto stage_end_from = [&](Clock::time_point t) {
      return options.path_seconds < 1e9 ? t + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.path_seconds))
                                        : (Clock::time_point::max)();
    };
    if(mode == Grouping::paths && !states.back().left.empty()) {
      // pieces along escape paths for what the straight peels leave, as one more stage
      const auto tp = Clock::now();
      const auto stage_end = stage_end_from(tp);
      // the peels' narrow regions, for the bands beside them (at most 1/8 of the box side
      // across their translation)
      std::vector<std::pair<PWH, typename K::Vector_2>> beside;
      if(options.bands_beside_peels) {
        const CGAL::Iso_rectangle_2<K>& box = out.plan.box;
        const typename K::FT side = (CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin());
        for(const auto& [regions, d] : peeled->cleared)
          for(const PWH& r : regions)
            if(const auto across = extent_across(r, d)) {
              const typename K::FT w = across->second - across->first; // (times |d|)
              if(w * w * 64 <= side * side * (d * d)) beside.push_back({r, d});
            }
      }
      // (a state after each piece: the grid plan may need some of them undone)
      path_peel_plan<K>(pair.atomic(), states.back().left, options.max_path_pieces, options.path_probes, 3, options.deadline, out, stage_end,
                        [&](std::vector<PWH> left) {
                          states.push_back({out.plan.pieces.size(), out.plan.moves.size(), out.peels.size(), out.peel_regions, out.path_regions, 0, std::move(left)});
                        },
                        &escape_pieces, options.threads, &small_from, beside);
      out.timings.path_peeling = since(tp);
      if(small_from != unknown) out.path_small_from = small_from;
    }
    std::mutex grid_plans_lock; // (`finish` runs on two threads at once, see below)
    const std::size_t first_path_state = peeled->states.size(); // states from here on: after a path piece
    // `plan` with the stages up to the grid plan made, for what the path stage left in `sts`
    // (false: the grid is too fine even without peels; `plan` then incomplete, `why` says so)
    auto finish = [&](Upper_bound_2<K>& plan, std::vector<Stage_state<K>>& sts, std::size_t escapes, std::string& why) -> bool {
      if(mode == Grouping::paths && !sts.back().left.empty() && options.path_seconds > 0) {
        // the convex cells of what is left, halved until they have ways out, as one more state
        const auto tc = Clock::now();
        std::vector<PWH> left;
        cell_escape_plan<K>(pair.atomic(), sts.back().left, options.max_halvings, options.deadline, stage_end_from(tc), plan, left);
        if(plan.cell_regions > 0)
          sts.push_back({plan.plan.pieces.size(), plan.plan.moves.size(), plan.peels.size(), plan.peel_regions, plan.path_regions, plan.cell_regions, std::move(left)});
        plan.timings.cell_escapes = since(tc);
      }
      // the grid plan for what is left. Slivers left by the stages can make its grid finer than
      // the grid plan of the whole of B (its components: the budget), so states with stages undone
      // are tried too: of the path pieces, the states with the last 1, 2, 4, ... undone, counted
      // from the last piece and again from the last one along an escape path, and those after the
      // first 1, 2, 4, ..., each within the budget of the fewest pieces so far; the plan with the
      // fewest pieces is kept (as soon as one leaves nothing to the grid: that one). If none of
      // them fits, the peels with the last ones undone, down to none, as for `peel`.
      const std::size_t budget = none ? (std::min)(options.max_components, 4 * none->components() + 1000) // room for the estimate by polygon boxes
                                      : options.max_components;
      Upper_bound_options<K> limited = options;
      limited.max_components = budget;
      const Upper_bound_2<K> all_stages = plan;
      std::optional<Upper_bound_2<K>> kept;
      const std::size_t escape_state = escapes != unknown && escapes > 0 ? first_path_state + escapes - 1 : unknown;
      std::size_t kept_state = 0, undo = 1, origin = sts.size() - 1;
      for(std::size_t k = sts.size(); k-- > 0;) {
        const bool after_path_piece = k >= first_path_state;
        if(!after_path_piece && kept) break; // a grid plan after path pieces (the peels alone: the `peel` plan)
        if(k == escape_state) { // counted back from here again
          origin = k;
          undo = 1;
        } else if(after_path_piece && k < origin) {
          const std::size_t made = k - first_path_state + 1;
          if(origin - k >= undo) undo *= 2;
          else if((made & (made - 1)) != 0) continue;
        }
        if(k == 0 && !none) { // the plan without grouping, which could not be made
          if(!kept) why = "the grid is too fine for B even after " + std::to_string(sts.size() - 1) + " stages of peeling";
          break;
        }
        const Stage_state<K>& st = sts[k];
        Upper_bound_2<K> attempt = truncated(all_stages, st);
        // (the peels-only states come only while nothing is kept: their budget is the full one,
        // as in the `peel` plan, which shares their grid plans)
        Upper_bound_options<K> within = k == 0 ? options : limited;
        if(kept) within.max_components = (std::min)(within.max_components, kept->pieces());
        std::string p;
        const std::pair<std::string, Upper_bound_2<K>>* cached = nullptr; // (a map's elements stay where they are)
        if(!after_path_piece) {
          std::lock_guard<std::mutex> lock(grid_plans_lock);
          const auto c = peeled->grid_plans.find(k);
          if(c != peeled->grid_plans.end()) cached = &c->second;
        }
        if(cached) {
          p = cached->first;
          if(p.empty()) {
            attempt = cached->second;
            attempt.path_stopped = all_stages.path_stopped;
            attempt.timings.path_peeling = all_stages.timings.path_peeling;
          }
        } else if(!st.left.empty()) {
          p = grid_plan(pair.atomic(), st.left, within, attempt);
          if(!after_path_piece) {
            std::lock_guard<std::mutex> lock(grid_plans_lock);
            peeled->grid_plans.emplace(k, std::make_pair(p, p.empty() ? attempt : Upper_bound_2<K>()));
          }
        }
        if(!p.empty() && !kept) why = p;
        if(p.empty() && (!kept || attempt.pieces() < kept->pieces())) {
          kept = std::move(attempt);
          kept_state = k;
          why.clear();
        }
        // (without the plan without grouping, fewer peels are not tried: with less of B gone, the
        // grid is no coarser, and a failed grid plan at full resolution takes minutes)
        if(st.left.empty() || (!after_path_piece && (kept || !none))) break;
      }
      if(!kept) return false; // too fine even without peels
      plan = std::move(*kept);
      // after all the stages: grouped cells with multi-step paths (into the cleared space, then
      // on as what cleared it), on the single grid of what is left; kept if fewer pieces
      if(kept_state + 1 == sts.size()) { // (no stage undone)
        const std::vector<PWH>& left = sts.back().left;
        if(!left.empty() && plan.components() > 1) {
          Upper_bound_2<K> grouped = all_stages;
          grouped.first_component = grouped.plan.pieces.size();
          // (when the single grid is too fine, nothing is grouped)
          if(grouped_grid_plan<K>(pair.atomic(), left, peeled->cleared, Grid_grouping_rule::most_per_piece, limited, grouped).empty() &&
             grouped.pieces() < plan.pieces())
            plan = std::move(grouped);
        }
      }
      return true;
    };
    // where the path pieces became smaller than the cells (`small_from`): the stages from there
    // on made again without the later path pieces (cell escapes instead), on a second thread
    // beside the plan with them; the plan with fewer pieces is kept (where neither has twice the
    // other's: after merging both, which are then final; on a tie the one with the path pieces)
    const bool alternative = small_from != unknown && first_path_state + small_from < states.size();
    const bool two_threads = thread_count(options.threads) > 1;
    std::vector<Stage_state<K>> fewer;
    Upper_bound_2<K> alt;
    std::string alt_problem;
    if(alternative) {
      fewer.assign(states.begin(), states.begin() + static_cast<std::ptrdiff_t>(first_path_state + small_from));
      alt = truncated(out, fewer.back());
    }
    auto finish_alt = [&] { return finish(alt, fewer, escape_pieces <= small_from ? escape_pieces : unknown, alt_problem); };
    std::future<bool> alt_made;
    if(alternative && two_threads) alt_made = std::async(std::launch::async, finish_alt);
    const bool complete = finish(out, states, escape_pieces, problem);
    const bool alt_complete = alternative && (two_threads ? alt_made.get() : finish_alt());
    if(alt_complete) {
      bool take = !complete;
      if(complete && (alt.pieces() >= 2 * out.pieces() || out.pieces() >= 2 * alt.pieces())) {
        take = alt.pieces() < out.pieces();
      } else if(complete) {
        std::future<void> alt_merged;
        if(two_threads) alt_merged = std::async(std::launch::async, [&] { merged(alt, options); });
        else merged(alt, options);
        merged(out, options);
        if(alt_merged.valid()) alt_merged.get();
        take = alt.pieces() < out.pieces();
      }
      if(take) {
        out = std::move(alt);
        problem.clear();
      }
    } else if(!complete) {
      return out;
    }
  }
  out.grouping = mode;
  out.timings.total = since(start);
  return out;
}

} // namespace internal

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_STAGED_PLANS_2_H

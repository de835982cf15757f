// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_GRID_GROUPING_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_GRID_GROUPING_2_H

#include <CGAL/Disassembly_planning_2/Cell_grid_2.h>
#include <CGAL/Disassembly_planning_2/Peeling_2.h>
#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>
#include <CGAL/Disassembly_planning_2/internal/Threads_2.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <chrono>
#include <array>
#include <cstddef>
#include <deque>
#include <iterator>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
How `grid_grouping_2()` chooses among the candidate motions of a round: `paper` as the paper's
Section III-B says (the cardinal direction in which the whole cells that reach the exit form the
fewest 4-connected groups; when none reaches the exit, motions into the cleared cells), or
`most_per_piece` (every candidate motion competes, the most cells per group wins).
*/
enum class Grid_grouping_rule { paper, most_per_piece };

/*!
\ingroup PkgDisassemblyPlanning2Ref
One round of `grid_grouping_2()`: the motion and what it moved. `steps` is 0 for "straight
out of the box along `direction`", else the number of cells moved along `direction` into cells
cleared before, from where each group follows the moves of what cleared them.
*/
struct Grid_round_2
{
  int direction = 0;       ///< 0 +x, 1 +y, 2 -x, 3 -y
  long steps = 0;          ///< 0: out of the box; else cells moved into cleared cells
  std::size_t groups = 0;  ///< 4-connected groups of cells (one plan entry each, or one per cycle)
  std::size_t regions = 0; ///< connected regions of material in them: the pieces
  std::size_t cells = 0;   ///< cells moved
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
The result of `grid_grouping_2()`: the grid, the rounds, the cells moved (in moving order).
*/
template <class K>
struct Grid_grouping_2
{
  Cell_grid_2<K> grid;              ///< the cells, classified
  std::vector<Grid_round_2> rounds; ///< in order
  std::vector<std::size_t> moved_cells; ///< cell indices, in moving order
  bool stopped = false;             ///< the deadline ended the rounds (the moves made so far stand)
  /// the pieces made (connected regions of the moved material)
  std::size_t regions() const
  {
    std::size_t s = 0;
    for(const auto& r : rounds) s += r.regions;
    return s;
  }
};

namespace internal {

// grid_grouping_2(): the state of the rounds and their steps
template <class K>
class Grid_grouper
{
public:
  typedef typename K::FT FT;
  typedef typename K::Vector_2 Vector;
  typedef CGAL::Polygon_2<K> Polygon;
  typedef CGAL::Polygon_with_holes_2<K> PWH;
  typedef Cell_grid_2<K> G;
  typedef std::vector<std::pair<std::vector<PWH>, Vector>> Cleared;

  Grid_grouper(const CGAL::Polygon_2<K>& a, const std::vector<PWH>& material, const FT& w, Plan_2<K>& plan, const Cleared& cleared,
               std::size_t max_cells, const std::vector<std::vector<Polygon>>* parts_by_cell, std::size_t threads = 1)
    : m_plan(plan), m_threads(threads)
  {
    m_out.grid = cell_grid_2(a, material, plan.box, w, max_cells, threads);
    n = g().n;
    cells = g().size();
    present.assign(cells, 0);
    for(std::size_t c = 0; c < cells; ++c) present[c] = g().kind[c] != G::empty;
    find_parts(material, parts_by_cell);
    find_reach(a);
    find_owners(a, cleared, w, max_cells);
  }

  // rounds while anything moves, none started after `deadline`
  Grid_grouping_2<K> run(Grid_grouping_rule rule, std::size_t max_candidates, std::chrono::steady_clock::time_point deadline)
  {
    for(;;) {
      if(deadline != (std::chrono::steady_clock::time_point::max)() && std::chrono::steady_clock::now() >= deadline) {
        m_out.stopped = true;
        break;
      }
      Candidate best = best_motion(rule, max_candidates);
      if(best.cells.empty()) break;
      apply(best);
    }
    return std::move(m_out);
  }

private:
  struct Candidate
  {
    int d = 0;
    long k = 0; // 0: out of the box
    std::vector<std::size_t> cells;                // moving
    std::vector<std::vector<std::size_t>> groups;  // cells of each group
    std::vector<std::size_t> target;               // per group: the moves it follows (none: out)
    std::vector<std::vector<std::size_t>> entries; // groups moved together, in order
  };
  typedef std::array<std::vector<long>, 2> Runs;

  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  static constexpr long di[4] = {1, 0, -1, 0}, dj[4] = {0, 1, 0, -1};

  const G& g() const { return m_out.grid; }
  long at(long i, long j) const { return (i < 0 || j < 0 || i >= n || j >= n) ? -1 : static_cast<long>(g().index(i, j)); }
  long step_of(std::size_t c, int d, long k) const
  {
    return at(static_cast<long>(c % static_cast<std::size_t>(n)) + k * di[d], static_cast<long>(c / static_cast<std::size_t>(n)) + k * dj[d]);
  }
  Vector unit(int d, long k) const
  {
    const FT s = FT(static_cast<double>(k)) * g().w;
    return Vector(FT(di[d]) * s, FT(dj[d]) * s);
  }

  // the convex parts of the material of the cells that are not whole (given, or by Boolean
  // operations)
  void find_parts(const std::vector<PWH>& material, const std::vector<std::vector<Polygon>>* parts_by_cell)
  {
    CGAL::Polygon_set_2<K> all_material;
    if(!parts_by_cell) all_material.join(material.begin(), material.end());
    else if(parts_by_cell->size() != cells) throw std::invalid_argument("grid_grouping_2: parts_by_cell must have one entry per cell");
    parts.resize(cells);
    for(std::size_t c = 0; c < cells; ++c) {
      if(g().kind[c] != G::partial) continue;
      if(parts_by_cell) {
        parts[c] = (*parts_by_cell)[c];
        continue;
      }
      const FT i(static_cast<double>(c % static_cast<std::size_t>(n))), j(static_cast<double>(c / static_cast<std::size_t>(n)));
      CGAL::Polygon_set_2<K> s = all_material;
      s.intersection(rectangle_2<K>(g().x0 + i * g().w, g().y0 + j * g().w, g().x0 + (i + FT(1)) * g().w, g().y0 + (j + FT(1)) * g().w));
      std::vector<PWH> regions;
      s.polygons_with_holes(std::back_inserter(regions));
      for(const auto& r : regions)
        for(auto& tri : triangles_of(r)) parts[c].push_back(std::move(tri));
    }
  }

  // cells with A and material: how many cells their material can go along each direction
  // without meeting A (monotone in the distance: binary search); n + 1: out of the box
  void find_reach(const CGAL::Polygon_2<K>& a)
  {
    typedef Exact_kernel EK;
    reach.assign(cells, std::array<long, 4>{0, 0, 0, 0});
    CGAL::Cartesian_converter<K, EK> to_exact;
    const typename EK::FT ew = to_exact(g().w);
    Boxed<EK> a_triangles;
    const CGAL::Polygon_2<EK> ea = converted(a);
    for(auto& tri : odd_depth_triangles<EK>({Convex<EK>(ea.vertices_begin(), ea.vertices_end())})) a_triangles.add(std::move(tri));
    std::vector<std::size_t> with_a; // (each cell's reach on one thread)
    for(std::size_t c = 0; c < cells; ++c)
      if(!g().a_free[c] && g().kind[c] != G::empty) with_a.push_back(c);
    for_each_index(with_a.size(), m_threads, (std::chrono::steady_clock::time_point::max)(), "grid grouping", [&](std::size_t x, std::size_t) {
      const std::size_t c = with_a[x];
      std::vector<Convex<EK>> ps;
      for(const auto& p : parts[c]) {
        const auto q = converted(p);
        ps.push_back(Convex<EK>(q.vertices_begin(), q.vertices_end()));
      }
      auto free = [&](int d, long k) {
        const typename EK::FT s = typename EK::FT(static_cast<double>(k)) * ew;
        const typename EK::Vector_2 v(typename EK::FT(di[d]) * s, typename EK::FT(dj[d]) * s);
        for(const auto& p : ps)
          if(a_triangles.meets(swept_hull<EK>(p, v))) return false;
        return true;
      };
      const long i = static_cast<long>(c % static_cast<std::size_t>(n)), j = static_cast<long>(c / static_cast<std::size_t>(n));
      const long to_border[4] = {n - i, n - j, i + 1, j + 1};
      for(int d = 0; d < 4; ++d) {
        if(free(d, to_border[d])) {
          reach[c][d] = n + 1;
          continue;
        }
        long lo = 0, hi = to_border[d]; // free(lo), !free(hi)
        while(hi - lo > 1) {
          const long mid = lo + (hi - lo) / 2;
          (free(d, mid) ? lo : hi) = mid;
        }
        reach[c][d] = lo;
      }
    });
  }

  // one index per distinct sequence of moves (a group may land on the cells of several pieces
  // that made the same moves)
  std::size_t control_id(const std::vector<Vector>& m)
  {
    for(std::size_t k = 0; k < controls.size(); ++k)
      if(controls[k] == m) return k;
    controls.push_back(m);
    return controls.size() - 1;
  }

  // cleared cells: the moves of what left them
  void find_owners(const CGAL::Polygon_2<K>& a, const Cleared& cleared, const FT& w, std::size_t max_cells)
  {
    owner.assign(cells, none);
    for(const auto& c : cleared) {
      if(c.first.empty()) continue;
      const Cell_grid_2<K> left_by = cell_grid_2(a, c.first, m_plan.box, w, max_cells, m_threads);
      const std::size_t id = control_id({c.second});
      for(std::size_t x = 0; x < cells; ++x)
        if(left_by.kind[x] == G::whole && !present[x]) owner[x] = id;
    }
  }

  bool landing(long x) const { return x >= 0 && owner[static_cast<std::size_t>(x)] != none && !present[static_cast<std::size_t>(x)]; }

  // may a cell of `moving` go out of the box along d, its way free of material that stays?
  bool can_go_out(std::size_t c, int d, const Runs& runs) const
  {
    const bool whole_way = g().a_free[c] != 0;
    const long r = runs[whole_way ? 0 : 1][c], limit = whole_way ? n + 1 : reach[c][static_cast<std::size_t>(d)];
    return r == n + 1 && limit == n + 1;
  }

  // runs[0][c]: the cells after c along d free of A and of material that stays, runs[1][c]: free
  // of material that stays (n + 1: up to the border)
  Runs make_runs(int d, const std::vector<unsigned char>& moving) const
  {
    Runs runs{std::vector<long>(cells, 0), std::vector<long>(cells, 0)};
    for(std::size_t c0 = 0; c0 < cells; ++c0) {
      const long i = static_cast<long>(c0 % static_cast<std::size_t>(n)), j = static_cast<long>(c0 / static_cast<std::size_t>(n));
      const bool start = (d == 0 && i == n - 1) || (d == 2 && i == 0) || (d == 1 && j == n - 1) || (d == 3 && j == 0);
      if(!start) continue; // walk each line back from its far end
      long r[2] = {n + 1, n + 1};
      for(long x = static_cast<long>(c0); x >= 0; x = step_of(static_cast<std::size_t>(x), d, -1)) {
        const std::size_t y = static_cast<std::size_t>(x);
        runs[0][y] = r[0];
        runs[1][y] = r[1];
        const bool free_of_material = !present[y] || moving[y];
        r[1] = free_of_material ? (r[1] == n + 1 ? n + 1 : r[1] + 1) : 0;
        r[0] = free_of_material && g().a_free[y] ? (r[0] == n + 1 ? n + 1 : r[0] + 1) : 0;
      }
    }
    return runs;
  }

  // the 4-connected groups of the moving cells with the same target
  void find_groups(Candidate& cand, const std::vector<unsigned char>& moving, std::vector<std::size_t>& group_of) const
  {
    const int d = cand.d;
    const long k = cand.k;
    auto target_of = [&](std::size_t c) { return k == 0 ? none : owner[static_cast<std::size_t>(step_of(c, d, k))]; };
    group_of.assign(cells, none);
    cand.groups.clear();
    cand.target.clear();
    for(std::size_t s : cand.cells) {
      if(group_of[s] != none) continue;
      const std::size_t id = cand.groups.size(), t = target_of(s);
      cand.groups.emplace_back();
      cand.target.push_back(t);
      std::deque<std::size_t> queue{s};
      group_of[s] = id;
      while(!queue.empty()) {
        const std::size_t c = queue.front();
        queue.pop_front();
        cand.groups[id].push_back(c);
        for(int e = 0; e < 4; ++e) {
          const long x = step_of(c, e, 1);
          if(x < 0) continue;
          const std::size_t y = static_cast<std::size_t>(x);
          if(moving[y] && group_of[y] == none && target_of(y) == t) {
            group_of[y] = id;
            queue.push_back(y);
          }
        }
      }
    }
  }

  // the groups of the `moving` cells, their order, cycles together when they follow the same
  // moves; false if a cycle mixes targets (its groups are then taken out of `moving`)
  bool organise(Candidate& cand, std::vector<unsigned char>& moving) const
  {
    const int d = cand.d;
    const long k = cand.k;
    std::vector<std::size_t> group_of;
    find_groups(cand, moving, group_of);
    cand.entries.clear();
    // a group waits for the group of the first moving cell on the way of any of its cells
    // (that cell's own way carries the rest)
    std::vector<std::vector<std::size_t>> before(cand.groups.size());
    for(std::size_t c : cand.cells)
      for(long s = 1; k == 0 || s < k; ++s) {
        const long x = step_of(c, d, s);
        if(x < 0) break;
        if(moving[static_cast<std::size_t>(x)]) {
          const std::size_t o = group_of[static_cast<std::size_t>(x)];
          if(o != group_of[c]) before[group_of[c]].push_back(o);
          break;
        }
      }
    for(auto& b : before) {
      std::sort(b.begin(), b.end());
      b.erase(std::unique(b.begin(), b.end()), b.end());
    }
    const auto order = moving_order(before);
    for(std::size_t x : order.first) cand.entries.push_back({x});
    if(!order.second.empty()) {
      bool same = true;
      for(std::size_t x : order.second) same = same && cand.target[x] == cand.target[order.second.front()];
      if(!same) {
        for(std::size_t x : order.second)
          for(std::size_t c : cand.groups[x]) moving[c] = 0;
        return false;
      }
      cand.entries.push_back(order.second);
    }
    return true;
  }

  // may the cell c of `moving` go k > 0 cells along d, into the landing cell there, its way (walked
  // cell by cell) free of material that stays?
  bool can_land(std::size_t c, int d, long k, const std::vector<unsigned char>& moving) const
  {
    const bool whole_way = g().a_free[c] != 0;
    if(!whole_way && reach[c][static_cast<std::size_t>(d)] < k) return false;
    for(long s = 1; s <= k; ++s) {
      const long x = step_of(c, d, s);
      if(x < 0) return false;
      const std::size_t y = static_cast<std::size_t>(x);
      if((present[y] && !moving[y]) || (whole_way && !g().a_free[y])) return false;
    }
    return landing(step_of(c, d, k));
  }

  // the cells that can leave the box along d with all their ways free: the greatest fixed point
  // (motions into cleared cells: evaluate_landing())
  Candidate evaluate_out(int d) const
  {
    Candidate cand;
    cand.d = d;
    cand.k = 0;
    std::vector<unsigned char> moving(present);
    for(bool changed = true; changed;) {
      changed = false;
      const Runs runs = make_runs(d, moving);
      for(std::size_t c = 0; c < cells; ++c)
        if(moving[c] && !can_go_out(c, d, runs)) {
          moving[c] = 0;
          changed = true;
        }
      if(!changed) {
        cand.cells.clear();
        for(std::size_t c = 0; c < cells; ++c)
          if(moving[c]) cand.cells.push_back(c);
        if(!organise(cand, moving)) changed = true;
      }
    }
    return cand;
  }

  // the cells that can make a motion into cleared cells (k > 0): only the cells k cells before a landing
  // cell can make it, so the fixed point is sought among them alone, their ways walked (the
  // greatest fixed point is the same in any order of removal)
  // (`landing_cells`: the landing cells, in increasing order, from landing_cells())
  Candidate evaluate_landing(int d, long k, const std::vector<std::size_t>& landing_cells) const
  {
    Candidate cand;
    cand.d = d;
    cand.k = k;
    std::vector<std::size_t> alive;
    for(std::size_t x : landing_cells) {
      const long c = step_of(x, d, -k);
      if(c >= 0 && present[static_cast<std::size_t>(c)]) alive.push_back(static_cast<std::size_t>(c));
    }
    std::sort(alive.begin(), alive.end());
    std::vector<unsigned char> moving(cells, 0);
    for(std::size_t c : alive) moving[c] = 1;
    for(bool changed = true; changed;) {
      changed = false;
      for(bool removed = true; removed;) {
        removed = false;
        for(std::size_t c : alive)
          if(moving[c] && !can_land(c, d, k, moving)) {
            moving[c] = 0;
            removed = true;
          }
      }
      cand.cells.clear();
      for(std::size_t c : alive)
        if(moving[c]) cand.cells.push_back(c);
      if(!organise(cand, moving)) changed = true;
    }
    return cand;
  }

  // the landing cells, in increasing order (they change only in apply())
  std::vector<std::size_t> landing_cells() const
  {
    std::vector<std::size_t> out;
    for(std::size_t x = 0; x < cells; ++x)
      if(landing(static_cast<long>(x))) out.push_back(x);
    return out;
  }

  // x beats y: with `fewest_groups` (the paper) fewer groups, then more cells; else more cells
  // per group, then more cells
  static bool better(const Candidate& x, const Candidate& y, bool fewest_groups)
  {
    if(y.cells.empty()) return !x.cells.empty();
    if(x.cells.empty()) return false;
    if(fewest_groups && x.groups.size() != y.groups.size()) return x.groups.size() < y.groups.size();
    const double p = static_cast<double>(x.cells.size()) * static_cast<double>(y.groups.size());
    const double q = static_cast<double>(y.cells.size()) * static_cast<double>(x.groups.size());
    if(!fewest_groups && p != q) return p > q;
    return x.cells.size() > y.cells.size();
  }

  // the motions into cleared cells: per (d, k), the cells whose way of k cells is free (if
  // everything moved) and ends in a cleared cell, at least what the motion moves; most first
  std::vector<std::pair<std::size_t, std::pair<int, long>>> landing_counts() const
  {
    std::vector<std::pair<std::size_t, std::pair<int, long>>> counts;
    for(int d = 0; d < 4; ++d) {
      const Runs runs = make_runs(d, present);
      std::vector<std::size_t> count(static_cast<std::size_t>(n) + 2, 0);
      for(std::size_t c = 0; c < cells; ++c) {
        if(!present[c]) continue;
        const long r = runs[g().a_free[c] ? 0 : 1][c], limit = g().a_free[c] ? n + 1 : reach[c][static_cast<std::size_t>(d)];
        for(long s = 1; s <= (std::min)(r, limit) && s <= n; ++s)
          if(landing(step_of(c, d, s))) ++count[static_cast<std::size_t>(s)];
      }
      for(long s = 1; s <= n; ++s)
        if(count[static_cast<std::size_t>(s)] > 0) counts.push_back({count[static_cast<std::size_t>(s)], {d, s}});
    }
    std::stable_sort(counts.begin(), counts.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    return counts;
  }

  // the motion of the next round (no cells: none is left)
  // (the candidates are evaluated on the threads, a batch at a time, and compared in order: the
  // motion taken is the same on any number of threads)
  Candidate best_motion(Grid_grouping_rule rule, std::size_t max_candidates) const
  {
    const auto never = (std::chrono::steady_clock::time_point::max)();
    Candidate best;
    std::vector<Candidate> out(4);
    for_each_index(4, m_threads, never, "grid grouping", [&](std::size_t d, std::size_t) { out[d] = evaluate_out(static_cast<int>(d)); });
    for(Candidate& c : out)
      if(better(c, best, rule == Grid_grouping_rule::paper)) best = std::move(c);
    if(best.cells.empty() || rule == Grid_grouping_rule::most_per_piece) {
      const auto counts = landing_counts();
      const std::vector<std::size_t> landings = landing_cells();
      const std::size_t batch = thread_count(m_threads), last = (std::min)(counts.size(), max_candidates);
      // a motion moving at most c.first cells cannot have more cells per group than the best
      auto hopeless = [&](std::size_t e) {
        return !best.cells.empty() && static_cast<double>(counts[e].first) * static_cast<double>(best.groups.size()) <= static_cast<double>(best.cells.size());
      };
      for(std::size_t e0 = 0; e0 < last && !hopeless(e0); e0 += batch) {
        std::vector<Candidate> xs((std::min)(batch, last - e0));
        for_each_index(xs.size(), m_threads, never, "grid grouping", [&](std::size_t i, std::size_t) {
          xs[i] = evaluate_landing(counts[e0 + i].second.first, counts[e0 + i].second.second, landings);
        });
        for(std::size_t i = 0; i < xs.size(); ++i) {
          if(hopeless(e0 + i)) break; // (the counts fall: the rest too)
          if(better(xs[i], best, false)) best = std::move(xs[i]);
        }
      }
    }
    return best;
  }

  // the round of `best`: one plan entry per entry (the groups of a cycle together)
  void apply(const Candidate& best)
  {
    const Vector first = unit(best.d, best.k == 0 ? n : best.k);
    std::map<std::size_t, std::size_t> followed; // target -> the moves of the groups following it
    Grid_round_2 round{best.d, best.k, best.groups.size(), 0, best.cells.size()};
    for(const auto& entry : best.entries) {
      const std::size_t id = m_plan.pieces.size();
      m_plan.pieces.push_back({id, {}});
      auto& piece_parts = m_plan.pieces.back().parts;
      for(std::size_t x : entry) {
        std::vector<std::size_t> whole;
        std::vector<Polygon> other;
        for(std::size_t c : best.groups[x]) {
          if(g().kind[c] == G::whole) whole.push_back(c);
          else other.insert(other.end(), parts[c].begin(), parts[c].end());
        }
        std::vector<Polygon> rows = cell_rectangles(g(), whole);
        // connected regions: a group of whole cells is one; otherwise count them exactly
        if(other.empty()) round.regions += 1;
        else {
          CGAL::Polygon_set_2<K> u;
          u.join(rows.begin(), rows.end());
          u.join(other.begin(), other.end());
          round.regions += u.number_of_polygons_with_holes();
        }
        piece_parts.insert(piece_parts.end(), rows.begin(), rows.end());
        piece_parts.insert(piece_parts.end(), other.begin(), other.end());
      }
      std::vector<Vector> moves{first};
      const std::size_t t = best.target[entry.front()];
      if(t != none) moves.insert(moves.end(), controls[t].begin(), controls[t].end());
      for(const Vector& v : moves) m_plan.moves.push_back({id, v});
      auto f = followed.find(t);
      if(f == followed.end()) f = followed.emplace(t, control_id(moves)).first;
      for(std::size_t x : entry)
        for(std::size_t c : best.groups[x]) {
          if(g().kind[c] == G::whole) owner[c] = f->second; // a landing place only where the piece was whole
          present[c] = 0;
          m_out.moved_cells.push_back(c);
        }
    }
    m_out.rounds.push_back(round);
  }

  Plan_2<K>& m_plan;
  std::size_t m_threads;
  Grid_grouping_2<K> m_out;
  long n = 0;
  std::size_t cells = 0;
  std::vector<unsigned char> present;          // the material still present, by cells
  std::vector<std::vector<Polygon>> parts;     // per partial cell: the convex parts of its material
  std::vector<std::array<long, 4>> reach;      // per cell with A: see find_reach()
  std::vector<std::size_t> owner;              // per cleared cell: the moves of what left it
  std::vector<std::vector<Vector>> controls;   // the distinct sequences of moves
};

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
Grouped grid cells (the paper's Algorithm 2, Section III-B, made exact): the material moves
cell by cell, rigidly in 4-connected groups, by rounds; each round takes one motion for all
the cells that can make it:
- straight out along a cardinal direction d (the cells ahead along d free: no material but
  what moves too, and no A, where the moving cell is all material or free of A; for the
  material of a cell with A in it, the swept hulls of its convex parts are tested against A's
  triangles exactly);
- k cells along d into cells cleared before, then on with the moves of what cleared them: a
  group lands inside cells that were all material of pieces with one same sequence of moves (a
  group moved before, or a peel's regions, `cleared`), so its sweep from there is inside theirs,
  which missed everything still present then; paths of any number of translations arise.
Groups of a round move one after another, none before a group whose cells lie on its way
(groups blocking each other in a cycle move together when their moves are the same, else they
wait for a later round). `Grid_grouping_rule` says which motion a round takes; rounds go on
while anything moves. The moves are appended to `plan` (one entry per group; parts: the rows of
its whole cells, the triangles of the material of its other cells); the material left is for
the grid plan of Algorithm 1. A group's material counts as as many pieces as it has connected
regions. `parts_by_cell`, if given, holds per cell convex parts whose union is the cell's
material (as the components of the grid plan on the same grid are); else they are computed.
Of the motions into cleared cells, at most `max_candidates` per round are evaluated, those that
could move the most cells (an upper bound counted first) first. No round starts after
`deadline` (`Grid_grouping_2::stopped`; the moves made until then are valid as they stand).
On `threads` threads (0: the hardware's) the grids are classified and the candidate motions of
a round evaluated, a batch at a time; the rounds are the same on any number of threads.
\throws std::length_error if the grid would have more than `max_cells` cells.
*/
template <class K>
Grid_grouping_2<K> grid_grouping_2(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& material,
                                   const typename K::FT& w, Grid_grouping_rule rule, Plan_2<K>& plan,
                                   const std::vector<std::pair<std::vector<CGAL::Polygon_with_holes_2<K>>, typename K::Vector_2>>& cleared = {},
                                   std::size_t max_cells = 4000000,
                                   const std::vector<std::vector<CGAL::Polygon_2<K>>>* parts_by_cell = nullptr,
                                   std::size_t max_candidates = static_cast<std::size_t>(-1),
                                   std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)(),
                                   std::size_t threads = 1)
{
  return internal::Grid_grouper<K>(a, material, w, plan, cleared, max_cells, parts_by_cell, threads).run(rule, max_candidates, deadline);
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_GRID_GROUPING_2_H

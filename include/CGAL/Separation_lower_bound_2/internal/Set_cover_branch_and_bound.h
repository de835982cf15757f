// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SET_COVER_BRANCH_AND_BOUND_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SET_COVER_BRANCH_AND_BOUND_H

#include <CGAL/Separation_lower_bound_2/Bitset.h>
#include <CGAL/Separation_lower_bound_2/internal/Set_cover_lp_dual.h>
#include <CGAL/Separation_lower_bound_2/internal/bit_operations.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace Set_cover {
namespace internal {

// Branch and bound for minimum set cover.
class Branch_and_bound
{
public:
  // `seconds`: for the search, from the end of the set-up; nothing goes on past `hard_deadline` (a
  // set-up stopped by it leaves `run()` nothing to search: it returns false)
  Branch_and_bound(std::size_t n, const std::vector<Bitset>& sets, std::vector<std::size_t> incumbent,
                   std::size_t root_lower_bound, double seconds, const Integer_dual* dual = nullptr,
                   std::chrono::steady_clock::time_point hard_deadline = std::chrono::steady_clock::time_point::max())
    : m_n(n), m_sets(sets), m_best(std::move(incumbent)), m_root_lb(root_lower_bound), m_dual(dual)
  {
    CGAL_precondition(sets.size() < (std::size_t(1) << 32));
    // per element, the sets holding it: counted, then filled (word by word: the families can hold
    // hundreds of millions of memberships)
    std::vector<std::size_t> count(n, 0);
    std::vector<std::uint64_t> blocks;
    auto for_each_element = [&](const Bitset& b, auto f) {
      blocks.clear();
      boost::to_block_range(b, std::back_inserter(blocks));
      for_each_bit(blocks.data(), blocks.size(), f);
    };
    // (on the largest families this takes seconds: the time limit stops it too, and the search)
    auto out_of_time = [&](std::size_t s) {
      if((s & 4095) == 4095 && std::chrono::steady_clock::now() > hard_deadline) m_incomplete = true;
      return m_incomplete;
    };
    for(std::size_t s = 0; s < sets.size() && !out_of_time(s); ++s) for_each_element(sets[s], [&](std::size_t i) { ++count[i]; });
    m_containing.resize(n);
    for(std::size_t i = 0; i < n && !m_incomplete; ++i) m_containing[i].reserve(count[i]);
    for(std::size_t s = 0; s < sets.size() && !out_of_time(s); ++s)
      for_each_element(sets[s], [&](std::size_t i) { m_containing[i].push_back(static_cast<std::uint32_t>(s)); });
    if(m_incomplete) {
      m_containing.clear();
      m_deadline = hard_deadline;
      return;
    }
    m_excluded.assign(sets.size(), 0);
    m_cocoverable.resize(n); // built when first needed (only for elements tried as independent)
    m_rarest_first.resize(n);
    std::iota(m_rarest_first.begin(), m_rarest_first.end(), std::size_t(0));
    std::stable_sort(m_rarest_first.begin(), m_rarest_first.end(),
                     [&](std::size_t a, std::size_t b) { return m_containing[a].size() < m_containing[b].size(); });
    const auto now = std::chrono::steady_clock::now();
    m_deadline = (hard_deadline - now < std::chrono::duration<double>(seconds)) ? hard_deadline
               : now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  }

  // A new search on the same sets (their indexes are kept): a root bound, a time limit and a dual.
  void restart(std::size_t root_lower_bound, double seconds, const Integer_dual* dual)
  {
    m_root_lb = root_lower_bound;
    m_dual = dual;
    m_deadline = std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
    m_nodes = 0;
    m_timed_out = false;
    m_node_duals.clear(); // (found for another root bound and dual)
  }

  static constexpr std::size_t no_target = std::numeric_limits<std::size_t>::max();

  // With a dual (and GLPK): nodes with 1 to `depth` sets chosen solve the LP of what they leave
  // uncovered (`node_dual()`); 0: none.
  void set_node_lp_depth(std::size_t depth) { m_node_lp_depth = depth; }
  // LPs solved at nodes, over all searches since the construction
  std::size_t node_lps() const { return m_node_lps; }
  // earlier nodes' LP duals tried at a node, and those of them not feasible there (not used)
  std::size_t node_duals_tried() const { return m_node_duals_tried; }
  std::size_t node_duals_infeasible() const { return m_node_duals_infeasible; }

  // Returns true if the search finished: the incumbent is optimal, or, with a `target` below the
  // incumbent's size, the incumbent has at most `target` sets or there is no cover of `target`
  // sets or fewer (covers of more sets are then not searched).
  bool run(std::size_t target = no_target)
  {
    m_target = target < m_best.size() ? target : no_target;
    if(m_best.size() <= m_root_lb) return true;
    if(m_incomplete) { // the set-up ran out of time
      m_timed_out = true;
      return false;
    }
    Bitset uncovered(m_n);
    uncovered.set();
    std::vector<std::size_t> chosen;
    search(uncovered, chosen);
    return !m_timed_out;
  }

  const std::vector<std::size_t>& best() const { return m_best; }
  std::size_t nodes() const { return m_nodes; }
  // sets excluded by reduced-cost fixing (`fix()`), summed over the nodes, since the construction
  std::size_t fixed() const { return m_fixed; }
  bool timed_out() const { return m_timed_out; }

private:
  // y, feasible for the sets not excluded, restricted to u, raised element by element (rarest first)
  // by the least slack of those sets through it (dual ascent, in exact integers): still feasible
  // there. Returns the weight of y on u, or as soon as it exceeds `limit` (then y is not raised
  // further); `infeasible` when an element of u is in no set left. `m_load`: y's weight on each set.
  std::int64_t ascent(const Bitset& u, std::vector<std::int64_t>& y, std::int64_t limit)
  {
    const std::int64_t den = m_dual->den;
    std::int64_t total = weight_on(y, u);
    if(total > limit) return total;
    m_load.assign(m_sets.size(), 0);
    for(std::size_t i = u.find_first(); i != Bitset::npos; i = u.find_next(i))
      if(y[i] != 0)
        for(std::size_t s : m_containing[i]) m_load[s] += y[i];
    for(std::size_t i : m_rarest_first) {
      if(!u[i]) continue;
      std::int64_t slack = infeasible;
      for(std::size_t s : m_containing[i]) {
        if(m_excluded[s]) continue;
        slack = (std::min)(slack, den - m_load[s]);
        if(slack <= 0) break; // a tight set: i stays (most elements, after the parent's ascent)
      }
      if(slack == infeasible) return infeasible;
      if(slack <= 0) continue;
      y[i] += slack;
      total += slack;
      for(std::size_t s : m_containing[i]) m_load[s] += slack;
    }
    return total;
  }

  static constexpr std::int64_t infeasible = std::numeric_limits<std::int64_t>::max();

  // true iff m_load (of a dual on u, see ascent()) is at most den on every set not excluded
  bool loads_feasible() const
  {
    for(std::size_t s = 0; s < m_sets.size(); ++s)
      if(!m_excluded[s] && m_load[s] > m_dual->den) return false;
    return true;
  }

  // A node's own dual, stronger than the parent's raised by ascent(): deeper in the tree the
  // parent's optimum, restricted to fewer elements, is tight on most of them and ascent() cannot
  // raise it much. The LP
  // of u over the sets not excluded, by certified_lp_dual() warm-started from the sets tight
  // for y (m_load), made exact in units of den (rounded down: still feasible), in y, and raised by
  // ascent(). An LP is costly: the duals of the last `node_dual_pool` LPs at
  // nodes with as many sets chosen are tried first (`m_node_duals`, zero outside what their node
  // left uncovered; kept if still feasible, checked exactly), and the LP is solved only when each
  // falls short of what it had (siblings often share their LP optimum; a sibling's dual is always
  // feasible, as the later siblings exclude more sets, not so a cousin's, deeper than one set).
  // Returns the weight of y on u as ascent() does; `y` and `m_load` are the best dual's.
  std::int64_t node_dual(const Bitset& u, std::vector<std::int64_t>& y, std::int64_t weight, std::int64_t limit, std::size_t depth)
  {
#ifdef CGAL_USE_GLPK
    if(m_node_duals.size() <= depth) m_node_duals.resize(depth + 1);
    std::vector<Node_dual>& pool = m_node_duals[depth];
    auto take = [&](std::vector<std::int64_t>& z, std::int64_t w) {
      if(w == infeasible || w <= weight) return false; // (m_load is z's: restored by the caller)
      y.swap(z);
      weight = w;
      return true;
    };
    bool best_loads = true; // m_load holds the loads of y
    for(std::size_t k = pool.size(); k-- > 0;) { // the latest first
      ++m_node_duals_tried;
      std::vector<std::int64_t> z = pool[k].y;
      // (no limit: the loads are needed to check that z is feasible here, before its weight counts)
      const std::int64_t w = ascent(u, z, infeasible - 1);
      const bool usable = w != infeasible && loads_feasible();
      if(!usable) ++m_node_duals_infeasible;
      best_loads = usable && take(z, w);
      if(weight > limit) return weight;
      if(usable && w >= pool[k].weight - m_dual->den / 1000) {
        if(!best_loads) ascent(u, y, limit);
        return weight;
      }
    }
    std::vector<std::size_t> index, local(m_n, m_n); // u, numbered
    for(std::size_t i = u.find_first(); i != Bitset::npos; i = u.find_next(i)) { local[i] = index.size(); index.push_back(i); }
    if(!best_loads) ascent(u, y, limit);
    std::unordered_set<Bitset, Bitset_hash> seen;
    std::vector<Bitset> parts;
    std::vector<std::size_t> tight;
    for(std::size_t s = 0; s < m_sets.size(); ++s) {
      if(m_excluded[s]) continue;
      Bitset part = m_sets[s] & u;
      if(part.none() || !seen.insert(part).second) continue;
      if(m_load[s] >= m_dual->den - (m_dual->den >> 20)) tight.push_back(parts.size());
      Bitset b(index.size());
      for(std::size_t i = part.find_first(); i != Bitset::npos; i = part.find_next(i)) b.set(local[i]);
      parts.push_back(std::move(b));
    }
    Integer_dual d;
    if(!certified_lp_dual(index.size(), parts, d, m_deadline, nullptr, &tight)) return weight;
    ++m_node_lps;
    std::vector<std::int64_t> z(m_n, 0);
    for(std::size_t j = 0; j < index.size(); ++j)
      z[index[j]] = Separation_lower_bound_2::internal::product_quotient(d.num[j], m_dual->den, d.den);
    const std::int64_t w = ascent(u, z, limit);
    if(w != infeasible) {
      if(pool.size() == node_dual_pool) pool.erase(pool.begin());
      pool.push_back({z, w});
    }
    if(!take(z, w)) ascent(u, y, limit);
#else
    (void)u; (void)y; (void)limit; (void)depth;
#endif
    return weight;
  }

  static constexpr std::size_t node_dual_pool = 4;

  struct Node_dual
  {
    std::vector<std::int64_t> y; // zero outside the elements its node left uncovered
    std::int64_t weight = 0;
  };

  // Reduced-cost fixing. With y the node's dual, W its weight on u (> 0 sets left in the budget b),
  // a cover of u within the budget holding a set S covers u - S with at most b - 1 other sets, so
  // W - load(S) <= (b - 1) den: a set with less load than W - b den + den is in no such cover. Those
  // sets are excluded below this node (`fixed`, for the caller to restore): the children's duals
  // need not respect them, and then the element of u in the fewest sets left is the one to branch
  // on (`pick`). Returns false when an element of u is in no set left: no cover within the budget.
  bool fix(const Bitset& u, std::int64_t weight, std::int64_t allowed, std::size_t& pick, std::vector<std::uint32_t>& fixed)
  {
    const std::int64_t threshold = weight - allowed + m_dual->den;
    if(threshold <= 0) return true; // every set may still be in a cover within the budget
    for(std::size_t s = 0; s < m_sets.size(); ++s)
      if(!m_excluded[s] && m_load[s] < threshold) {
        ++m_excluded[s];
        fixed.push_back(static_cast<std::uint32_t>(s));
      }
    m_fixed += fixed.size();
    std::size_t fewest = std::numeric_limits<std::size_t>::max();
    for(std::size_t i : m_rarest_first) { // the rarest first: each count stops at the fewest so far
      if(!u[i]) continue;
      std::size_t count = 0;
      for(std::uint32_t s : m_containing[i])
        if(!m_excluded[s] && ++count >= fewest) break;
      if(count == 0) return false;
      if(count < fewest) {
        fewest = count;
        pick = i;
      }
    }
    return true;
  }

  // the sets a node excluded (by fixing, and its children's sets for their later siblings), usable
  // again when it returns
  struct Restore_excluded
  {
    std::vector<std::uint32_t>& excluded;
    std::vector<std::uint32_t> fixed;
    ~Restore_excluded() { for(std::uint32_t s : fixed) --excluded[s]; }
  };

  // A lower bound on the sets needed to cover `u`: elements no two of which share a set (tried
  // rarest first, where independent elements are likeliest).
  std::size_t independent(const Bitset& u)
  {
    Bitset blocked(m_n);
    std::size_t count = 0;
    for(std::size_t i : m_rarest_first) {
      if(!u[i] || blocked[i]) continue;
      ++count;
      blocked |= cocoverable(i);
    }
    return count;
  }

  // the elements sharing a set with i
  const Bitset& cocoverable(std::size_t i)
  {
    Bitset& b = m_cocoverable[i];
    if(b.empty()) {
      b.resize(m_n);
      for(std::uint32_t s : m_containing[i]) b |= m_sets[s];
    }
    return b;
  }

  // `parent`: the dual of the parent node (feasible here too: fewer elements), null without a dual
  void search(const Bitset& uncovered, std::vector<std::size_t>& chosen, const std::vector<std::int64_t>* parent = nullptr)
  {
    if(m_timed_out) return;
    ++m_nodes; // a node may take long on large families: the clock is read at every one
    if(std::chrono::steady_clock::now() > m_deadline) { m_timed_out = true; return; }
    if(uncovered.none()) {
      if(chosen.size() < m_best.size()) m_best = chosen;
      return;
    }
    // sets that may still be added for a better cover than the incumbent
    if(bar() <= chosen.size() + 1) return;
    const std::size_t budget = bar() - 1 - chosen.size();
    // branch on the uncovered element with the fewest sets containing it (at a node where the dual
    // fixes sets: the fewest sets left, chosen by `fix()`)
    std::size_t pick = m_n;
    for(std::size_t i : m_rarest_first)
      if(uncovered[i]) { pick = i; break; }
    if(budget == 1) { // one set must cover everything left, and it contains `pick`
      for(std::size_t s : m_containing[pick])
        if(uncovered.is_subset_of(m_sets[s])) {
          chosen.push_back(s);
          m_best = chosen;
          chosen.pop_back();
          return;
        }
      return;
    }
    if(independent(uncovered) > budget) return;
    // with a dual: its weight on what is uncovered, over den and rounded up, bounds the sets still
    // needed; the parent's dual is raised here first (a stronger bound, passed on to the children),
    // then the sets it shows to be in no cover within the budget are excluded below this node
    std::vector<std::int64_t> y;
    std::int64_t weight_left = 0;
    const std::int64_t allowed = m_dual ? static_cast<std::int64_t>(budget) * m_dual->den : 0; // weight > allowed: prune
    Restore_excluded restore{m_excluded, {}};
    if(m_dual) {
      y = parent ? *parent : m_dual->num;
      weight_left = ascent(uncovered, y, allowed);
      if(weight_left > allowed) return;
      if(!chosen.empty() && chosen.size() <= m_node_lp_depth) {
        weight_left = node_dual(uncovered, y, weight_left, allowed, chosen.size());
        if(weight_left > allowed) return;
      }
      if(!fix(uncovered, weight_left, allowed, pick, restore.fixed)) return;
    }
    // candidate sets, largest new coverage first (with a dual: most dual weight on `uncovered`
    // first, the sets an optimal LP solution uses, then most elements; a superset on `uncovered`
    // comes before its subsets either way), without duplicates on `uncovered` and, among the first
    // ones, without sets dominated there
    struct Candidate
    {
      std::int64_t weight;
      std::size_t count, set;
      Bitset part; // the set on `uncovered`
    };
    std::vector<Candidate> cands;
    for(std::size_t s : m_containing[pick]) {
      if(m_excluded[s]) continue;
      Bitset part = m_sets[s] & uncovered;
      const std::int64_t w = m_dual ? m_load[s] : 0; // the dual's weight on `part` (ascent())
      cands.push_back({w, part.count(), s, std::move(part)});
    }
    std::stable_sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
      return a.weight != b.weight ? a.weight > b.weight : a.count > b.count;
    });
    // (with a dual, a set leaving more weight uncovered than the budget after it allows is not
    // among them: `fix()` excluded it)
    std::vector<std::pair<std::size_t, Bitset>> kept;
    for(Candidate& c : cands) {
      std::pair<std::size_t, Bitset> c_set{c.set, std::move(c.part)};
      bool dominated = false;
      for(std::size_t k = 0; k < kept.size() && k < 64; ++k)
        if(c_set.second.is_subset_of(kept[k].second)) { dominated = true; break; }
      if(!dominated && kept.size() >= 64)
        for(std::size_t k = 64; k < kept.size(); ++k)
          if(c_set.second == kept[k].second) { dominated = true; break; }
      if(!dominated) kept.push_back(std::move(c_set));
    }
    // the children partition the covers searched here: the k-th child searches those holding its
    // set and none of the sets of the children before it (excluded below this node once their
    // search is done; a set dominated on `uncovered` is replaced by the kept one dominating it).
    // The later children's duals need not respect those sets either.
    for(const auto& k : kept) {
      chosen.push_back(k.first);
      search(uncovered - k.second, chosen, m_dual ? &y : nullptr);
      chosen.pop_back();
      ++m_excluded[k.first];
      restore.fixed.push_back(static_cast<std::uint32_t>(k.first));
      if(m_timed_out || m_best.size() <= m_root_lb || (m_target != no_target && m_best.size() <= m_target)) return;
      if(bar() <= chosen.size() + 1) return; // the incumbent improved to the point of pruning here
    }
  }

  // the covers searched have fewer sets than this
  std::size_t bar() const { return m_target < m_best.size() ? m_target + 1 : m_best.size(); }

  std::size_t m_n;
  const std::vector<Bitset>& m_sets;
  std::vector<std::vector<std::uint32_t>> m_containing; // per element, the sets holding it
  std::vector<Bitset> m_cocoverable; // per element, empty until `cocoverable()` builds it
  std::vector<std::size_t> m_rarest_first;
  std::vector<std::size_t> m_best;
  std::size_t m_root_lb;
  std::size_t m_target = no_target; // covers of more sets are not searched
  const Integer_dual* m_dual;
  std::vector<std::int64_t> m_load; // per set: the weight of the node's dual on its uncovered elements
  std::vector<std::uint32_t> m_excluded; // per set: by how many nodes on the path it is excluded (0: usable)
  std::chrono::steady_clock::time_point m_deadline;
  std::size_t m_nodes = 0;
  std::size_t m_fixed = 0;
  std::size_t m_node_lp_depth = 0;
  std::size_t m_node_lps = 0;
  std::size_t m_node_duals_tried = 0, m_node_duals_infeasible = 0;
  std::vector<std::vector<Node_dual>> m_node_duals; // per number of sets chosen: the last node LPs' duals
  bool m_timed_out = false;
  bool m_incomplete = false; // the set-up was stopped by the time limit: no search
};

} // namespace internal
} // namespace Set_cover
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SET_COVER_BRANCH_AND_BOUND_H

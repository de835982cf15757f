// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_SET_COVER_H
#define CGAL_SEPARATION_LOWER_BOUND_2_SET_COVER_H

#include <CGAL/Separation_lower_bound_2/Bitset.h>
#include <CGAL/Separation_lower_bound_2/Set_cover_reduction.h>
#include <CGAL/Separation_lower_bound_2/internal/Set_cover_branch_and_bound.h>
#include <CGAL/Separation_lower_bound_2/internal/Set_cover_lp_dual.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Fraction_traits.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref
The set-cover engine shared by both lower-bound methods: the minimum number of
sets of a family covering a universe {0, ..., n-1}, and proven lower bounds on
that minimum.
*/
namespace Set_cover {

/// Which answer is wanted.
enum class Solver {
  exact,  ///< branch and bound to a proven optimum within the time limit, else the best proven bound
  lp,     ///< greedy cover, certified LP bound, independent elements and greedy / H(d); no search
  greedy  ///< greedy cover, independent elements and greedy / H(d); no LP, no search
};

/// The name of the enumerator: `"exact"`, `"lp"` or `"greedy"`.
inline const char* to_string(Solver s) { return s == Solver::exact ? "exact" : (s == Solver::lp ? "lp" : "greedy"); }

/// Settings of `solve()`.
struct Options
{
  Solver solver = Solver::exact; ///< which answer is wanted
  /// For the search and the LP's rounds together (one GLPK solve is not interrupted: the limit is
  /// checked between rounds).
  double time_limit_seconds = 60;
  /// With `Solver::exact`, also solve the LP when the search alone proves the optimum (by default
  /// the LP is solved only when the quick search does not finish, or for `Solver::lp`).
  bool always_lp = false;
  /// With `Solver::exact`: seconds of search before the LP bound is brought in (then the search
  /// resumes for the rest of the time limit, every node bounded by the LP dual raised by dual ascent).
  double quick_search_seconds = 0.25;
  /// `Solver::exact`, when the quick search did not finish: seconds of the search level by level
  /// without a dual (covers of as many sets as the bound proven so far, then one more, ...) before
  /// the LP. A level it finishes without a cover raises the bound by one (`Result::search_bound`).
  double level_search_seconds = 1.0;
  /// The caller knows that no set lies inside another (a maximal family, as
  /// `compute_lower_bound_2()` gives): the reduction (`reduce()`) does not check the sets again
  /// when no element is dominated. Default false.
  bool sets_are_maximal = false;
  /// With `Solver::exact`, on families with more memberships than this (sum of the set sizes) the
  /// LP comes first, then the search: its set-up alone takes seconds there.
  std::size_t lp_first_memberships = std::size_t(1) << 26;
  /// The LP is not attempted on families larger than this (each round of the row generation scans
  /// every set); the independent-elements bound and greedy / H(d) remain.
  std::size_t lp_max_sets = 2000000;
  /// With `Solver::exact` and the LP: the search's nodes with 1 to this many sets chosen solve
  /// the LP of what they leave uncovered (warm-started, or a sibling's dual reused when it is as
  /// good), a far stronger bound there than the root's dual raised by ascent; 0: none (the
  /// manual, \ref secSLBSetCover).
  std::size_t node_lp_depth = 1;
  /// Reduce the instance first (`reduce()`: dominated elements and sets left out, to a fixpoint),
  /// then solve what is left: the same minimum on a smaller instance.
  bool reduce = true;
  /// With `Solver::exact`, families with more memberships than this are solved on a core of their
  /// elements (`solve()`): a few elements, the sets restricted to them, more elements added while
  /// the minimum cover there misses some; the bound then rests on the core alone.
  std::size_t core_memberships = std::size_t(1) << 26;
};

/*!
The answer. `lower_bound` is always proven: the optimum when `optimal`, else the
best of the certified LP bound, the independent elements, greedy / H(d) and the bound proven by the
search's finished levels (`search_bound`). `cover` is the best cover found (an optimum when `optimal`).
*/
struct Result
{
  std::vector<std::size_t> cover;     ///< indices into the family
  bool optimal = false;               ///< `cover` is proven minimum
  bool timed_out = false;             ///< the branch and bound hit the time limit
  std::size_t lower_bound = 0;        ///< proven lower bound on the minimum cover size
  std::size_t greedy_size = 0;        ///< size of the greedy cover
  std::size_t greedy_over_H = 0;      ///< ceil(greedy_size / H(d)), d = largest set size (Chvatal)
  std::size_t lp_bound = 0;           ///< ceil(sum of y): certified by `dual` (0 when no LP was solved)
  std::vector<std::size_t> independent; ///< elements no two of which share a set: a cover needs one set each
  bool has_lp = false;                ///< an LP was solved and certified
  /// the row generation converged: `dual` is an optimal LP solution (up to its 2^-40 rounding); else
  /// the time limit stopped it and `dual` is the best of its rounds' solutions, repaired to feasibility
  bool lp_converged = false;
  std::vector<CGAL::Exact_rational> dual; ///< exact y >= 0 with sum over every set <= 1 (when has_lp)
  /// proven by the search with the LP dual, level by level (see `solve()`): no cover of fewer sets
  /// exists (0 when no level ended). Like `optimal`, a result of the search, not a certificate.
  std::size_t search_bound = 0;
  std::size_t nodes = 0;              ///< branch-and-bound nodes
  std::string solver;                 ///< what produced the cover and the proof
  /// The elements the bound rests on, increasing: the elements `reduce()` kept, or the core (the
  /// dual's support, the independent elements and the search are on them); empty when the
  /// instance was solved whole (`Options::reduce` false, or nothing left out): all elements.
  std::vector<std::size_t> kernel;
  std::size_t reduced_sets = 0;       ///< sets left by `reduce()`, or distinct maximal sets on the core (0: neither)
  std::size_t reduction_rounds = 0;   ///< rounds of `reduce()` that left something out, or of the core
  /// Wall-clock seconds.
  struct Timings
  {
    double reduction = 0; ///< spent in `reduce()`
    double lp = 0;       ///< spent solving and certifying the LP
    double to_bound = 0; ///< from the start until `lower_bound` had its final value
  };
  Timings timings; ///< see `Timings`
};

/// ceil(x) for a nonnegative exact rational.
inline std::size_t ceil_of(const CGAL::Exact_rational& x)
{
  typedef CGAL::Fraction_traits<CGAL::Exact_rational> FT;
  typename FT::Numerator_type num;
  typename FT::Denominator_type den;
  typename FT::Decompose()(x, num, den);
  if(den < 0) { num = -num; den = -den; }
  if(!(num > 0)) return 0;
  typename FT::Numerator_type c = (num + den - 1) / den;
  return static_cast<std::size_t>(CGAL::to_double(c) + 0.5);
}

/// H(d) = 1 + 1/2 + ... + 1/d, exactly.
inline CGAL::Exact_rational harmonic(std::size_t d)
{
  CGAL::Exact_rational h(0);
  for(std::size_t k = 1; k <= d; ++k) h += CGAL::Exact_rational(1) / CGAL::Exact_rational(static_cast<int>(k));
  return h;
}

/// ceil(greedy_size / H(d)), d the largest set size (Chvatal): a lower bound on the minimum cover
/// when `greedy_size` is the size of the greedy cover of a family whose largest set has d
/// elements; 0 for d = 0.
inline std::size_t greedy_over_H(std::size_t greedy_size, std::size_t largest_set_size)
{
  return largest_set_size == 0 ? 0 : ceil_of(CGAL::Exact_rational(static_cast<int>(greedy_size)) / harmonic(largest_set_size));
}

/// The same, d counted on `sets`.
inline std::size_t greedy_over_H(std::size_t greedy_size, const std::vector<Bitset>& sets)
{
  std::size_t d = 0;
  for(const Bitset& s : sets) d = (std::max)(d, s.count());
  return greedy_over_H(greedy_size, d);
}

/// ceil(sum of y): the lower bound a dual-feasible y proves.
inline std::size_t dual_bound(const std::vector<CGAL::Exact_rational>& y)
{
  CGAL::Exact_rational total(0);
  for(const auto& v : y) total += v;
  return ceil_of(total);
}

/// True iff the sets with indices `chosen` cover {0, ..., n-1}.
inline bool is_cover(std::size_t n, const std::vector<Bitset>& sets, const std::vector<std::size_t>& chosen)
{
  Bitset u(n);
  for(std::size_t i : chosen) {
    if(i >= sets.size()) return false;
    u |= sets[i];
  }
  return u.count() == n;
}

/// True iff y >= 0 and the sum of y over every set is at most 1 (exactly): then every cover has
/// at least sum(y) sets (LP duality), so ceil(sum(y)) is a lower bound.
inline bool is_dual_feasible(const std::vector<Bitset>& sets, const std::vector<CGAL::Exact_rational>& y)
{
  std::vector<std::size_t> support; // the elements with y > 0: only they add to the sums
  for(std::size_t i = 0; i < y.size(); ++i) {
    if(y[i] < 0) return false;
    if(y[i] > 0) support.push_back(i);
  }
  for(const Bitset& s : sets) {
    if(s.size() > y.size() && (y.empty() ? s.find_first() : s.find_next(y.size() - 1)) != Bitset::npos)
      return false; // an element without y
    CGAL::Exact_rational t(0);
    for(std::size_t i : support)
      if(i < s.size() && s[i]) t += y[i];
    if(t > 1) return false;
  }
  return true;
}

/// Elements no two of which lie in a common set, chosen greedily (elements in fewest sets first).
/// Every cover needs a distinct set for each: y = 1 on them is an integral LP dual. When
/// `deadline` passes (checked every 4096 sets), the elements chosen until then are returned:
/// still independent, maybe fewer.
inline std::vector<std::size_t> independent_elements(std::size_t n, const std::vector<Bitset>& sets,
                                                     std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)())
{
  auto out_of_time = [&](std::size_t k) { return (k & 4095) == 4095 && std::chrono::steady_clock::now() >= deadline; };
  std::vector<std::size_t> in_sets(n, 0);
  for(std::size_t k = 0; k < sets.size(); ++k) {
    if(out_of_time(k)) return {};
    for(std::size_t i = sets[k].find_first(); i != Bitset::npos; i = sets[k].find_next(i)) ++in_sets[i];
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return in_sets[a] < in_sets[b]; });
  std::vector<std::size_t> chosen;
  Bitset blocked(n);
  bool stopped = false;
  for(std::size_t i : order) {
    if(blocked[i] || in_sets[i] == 0) continue;
    chosen.push_back(i); // independent of the earlier ones: their sets are all in `blocked`
    for(std::size_t k = 0; k < sets.size() && !stopped; ++k) {
      stopped = out_of_time(k);
      if(sets[k][i]) blocked |= sets[k];
    }
    if(stopped) break;
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

/// True iff no set contains two of `elements`.
inline bool are_independent(const std::vector<Bitset>& sets, const std::vector<std::size_t>& elements)
{
  for(const Bitset& s : sets) {
    int count = 0;
    for(std::size_t i : elements)
      if(i < s.size() && s[i] && ++count > 1) return false;
  }
  return true;
}

/// Greedy cover (Chvatal): repeatedly the set covering most uncovered elements (the first such
/// set on ties). Lazy: every set keeps its last computed gain, which can only have decreased
/// since; each pick first recomputes the gain of the set with the largest such bound, then
/// recomputes, in one pass, only the sets whose bound could still beat the best so far.
/// `sizes`: the sets' sizes, if known (else counted). Empty when the sets do not cover {0, ..., n-1},
/// or when `deadline` passes first (checked every 4096 gains; `*stopped` is then set).
inline std::vector<std::size_t> greedy_cover(std::size_t n, const std::vector<Bitset>& sets,
                                             std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)(),
                                             bool* stopped = nullptr, const std::vector<std::size_t>* sizes = nullptr)
{
  std::vector<std::size_t> chosen;
  Bitset uncovered(n), part(n);
  uncovered.set();
  std::vector<std::size_t> bound(sets.size()); // at least the set's gain
  for(std::size_t i = 0; i < sets.size(); ++i) bound[i] = sizes ? (*sizes)[i] : sets[i].count();
  std::size_t gains = 0;
  bool out_of_time = false;
  auto gain_of = [&](std::size_t i) {
    if((++gains & 4095) == 0 && std::chrono::steady_clock::now() >= deadline) out_of_time = true;
    part = sets[i];
    part &= uncovered;
    return bound[i] = part.count();
  };
  for(std::size_t left = n; left > 0;) {
    const std::size_t top = std::size_t(std::max_element(bound.begin(), bound.end()) - bound.begin()); // the first largest
    if(top == sets.size() || bound[top] == 0) return {}; // not coverable
    std::size_t best = top, most = gain_of(top);
    for(std::size_t i = 0; i < sets.size() && !out_of_time; ++i) // a set beats the best by more, or as much and coming first
      if(i != top && (bound[i] > most || (bound[i] == most && i < best))) {
        const std::size_t g = gain_of(i);
        if(g > most || (g == most && i < best)) { best = i; most = g; }
      }
    if(out_of_time) {
      if(stopped) *stopped = true;
      return {};
    }
    if(most == 0) return {}; // not coverable
    chosen.push_back(best);
    uncovered -= sets[best];
    bound[best] = 0;
    left -= most;
  }
  return chosen;
}

/// Whether the certified LP bound is available (GLPK found at build time: `CGAL_USE_GLPK`).
inline bool has_lp_solver()
{
#ifdef CGAL_USE_GLPK
  return true;
#else
  return false;
#endif
}

inline Result solve(std::size_t n, const std::vector<Bitset>& sets, const Options& options);

namespace internal {

// solve() from a cover of `sets` (`r.cover`) and a proven bound on its minimum (`r.lower_bound`)
template <class Time_point>
void solve_from(std::size_t n, const std::vector<Bitset>& sets, const Options& options, Time_point start, Time_point deadline, Result& r)
{
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  r.independent = independent_elements(n, sets, deadline);
  r.lower_bound = (std::max)(r.lower_bound, r.independent.size());
  r.timings.to_bound = elapsed();
  internal::Integer_dual dual;
  auto run_lp = [&] {
#ifdef CGAL_USE_GLPK
    const double t = elapsed();
    if(n > 0 && sets.size() <= options.lp_max_sets && internal::certified_lp_dual(n, sets, dual, deadline, &r.lp_converged)) {
      r.dual = dual.exact();
      r.has_lp = true;
      r.lp_bound = dual_bound(r.dual);
      if(r.lp_bound > r.lower_bound) {
        r.lower_bound = r.lp_bound;
        r.timings.to_bound = elapsed();
      }
    }
    r.timings.lp = elapsed() - t;
#endif
  };
  // on very large families the search's set-up alone takes seconds (its per-element lists hold
  // every membership): the LP comes first there
  std::size_t memberships = 0;
  for(const Bitset& s : sets) memberships += s.count();
  const bool large = memberships > options.lp_first_memberships;
  if(options.solver == Solver::lp || (options.solver == Solver::exact && (options.always_lp || large))) run_lp();
  if(r.has_lp) r.solver = "greedy+lp";
  if(r.lower_bound >= r.cover.size()) { // the bounds already prove the greedy cover optimal
    r.solver += r.has_lp && r.lp_bound >= r.cover.size() ? " (optimal by the LP dual)"
              : r.independent.size() >= r.cover.size()    ? " (optimal by independent contacts)"
                                                          : " (optimal by greedy / H(d))";
    r.lower_bound = r.cover.size();
    r.optimal = true;
    return;
  }
  if(options.solver == Solver::exact) {
    auto seconds_left = [&] { return options.time_limit_seconds - elapsed(); };
    if(seconds_left() <= 0) { // the LP used the time (very large families: the search's set-up costs seconds)
      r.timed_out = true;
      return;
    }
    // a short search first: most geometric covers are settled by it, without an LP
    const double quick = r.has_lp ? seconds_left() : (std::min)(options.quick_search_seconds, seconds_left());
    internal::Branch_and_bound bnb(n, sets, r.cover, r.lower_bound, quick, dual.empty() ? nullptr : &dual, deadline);
    bnb.set_node_lp_depth(options.node_lp_depth);
    auto collect = [&](bool finished) {
      r.cover = bnb.best();
      r.nodes += bnb.nodes();
      return finished;
    };
    // Level by level: level t searches only for covers of t sets or fewer, and one that ends
    // without finding any proves the bound t + 1; the levels stop at `levels_until` (seconds from
    // the start), found or not. Then, unless that proves the incumbent optimal, the search for a
    // better cover, to `until`. Returns true when the incumbent is proven optimal.
    auto levels_then_search = [&](const internal::Integer_dual* d, double levels_until, double until) {
      for(std::size_t t = r.lower_bound; t + 1 < r.cover.size(); ++t) {
        bnb.restart(r.lower_bound, levels_until - elapsed(), d);
        if(!collect(bnb.run(t))) break;
        if(r.cover.size() <= t) break; // found at level t: optimal, the levels below are done
        r.lower_bound = r.search_bound = t + 1;
        r.timings.to_bound = elapsed();
      }
      if(r.lower_bound >= r.cover.size()) return true;
      if(until - elapsed() <= 0) return false;
      bnb.restart(r.lower_bound, until - elapsed(), d);
      return collect(bnb.run());
    };
    // With the dual, the search goes level by level (the LP bound is often more than one below the
    // optimum; each lower level is searched far faster than the last, t = best - 1, the search for
    // a better cover). The lower levels have half the time left; a level stopped by it leaves the
    // rest to the search for a better cover.
    auto by_levels = [&] { return levels_then_search(&dual, elapsed() + seconds_left() / 2, options.time_limit_seconds); };
    bool finished = r.has_lp ? by_levels() : collect(bnb.run());
    // then the levels without a dual, briefly: a cover as small as the bound proven so far, or
    // the levels and the search for a better cover finished, end the search without the LP
    if(!finished && !r.has_lp) {
      const double until = elapsed() + (std::max)(0.0, (std::min)(options.level_search_seconds, seconds_left()));
      finished = levels_then_search(nullptr, until, until);
    }
    if(!finished && !r.has_lp) {
      // then the LP bound, and the search again with the dual bounding every node, for the time left
      run_lp();
      if(r.lower_bound >= r.cover.size()) {
        finished = true;
      } else if(!dual.empty()) {
        finished = by_levels(); // from the quick search's incumbent
      } else if(seconds_left() > 0) {
        bnb.restart(r.lower_bound, seconds_left(), nullptr);
        finished = collect(bnb.run());
      }
    }
    r.timed_out = !finished;
    if(finished) {
      r.optimal = true;
      r.lower_bound = r.cover.size();
      r.timings.to_bound = elapsed();
    }
    r.solver = std::string(r.nodes > 0 ? "branch-and-bound" : "greedy") + (r.has_lp ? "+lp" : "");
  }
}

// solve() on a core of the elements (internal/Set_cover_core.h)
template <class Time_point>
void solve_by_core(std::size_t n, const std::vector<Bitset>& sets, const Options& options, Time_point start, Time_point deadline, Result& r);

} // namespace internal

/*!
Solves minimum set cover over `sets` on the universe {0, ..., n-1}.

First the greedy cover and greedy / H(d). With `Solver::exact`, a family of more than
`Options::core_memberships` memberships is then solved on a core of its elements: the minimum
cover of the sets restricted to the core, the sets taken whole, the elements they miss added to
the core, again until they cover everything or the time is up (`Result::kernel`: the core the
bound rests on). Otherwise, with `Options::reduce`, the instance is reduced (`reduce()`) and the
rest is done on what is left, every answer mapped back to the family (`Result::kernel`: the
elements kept).

With `Solver::exact`: the independent elements; a short
branch and bound (`Options::quick_search_seconds`); if it does not finish, the same search level
by level without a dual, briefly (`Options::level_search_seconds`; the levels are described
below); if that does not finish either, the certified LP bound, then the branch and bound again, every node bounded by the LP dual raised by dual ascent
(the sets that dual shows to be in no cover within the node's budget are excluded below the node,
reduced-cost fixing, and the search branches on the element in the fewest sets left; the
children of a node partition its covers, and the nodes with up to `Options::node_lp_depth` sets
chosen solve the LP of what they leave uncovered, or reuse an earlier such LP's dual),
level by level: level t searches only for covers of at most t sets, from t = the proven lower
bound up; a level that ends without a cover proves the bound t + 1 (`Result::search_bound`), and
the last level, t = best - 1, is the search for a better cover. When the time limit stops a level,
the bound proven so far is returned. When it stops the greedy cover itself, there is no cover
(`Result::cover` empty, `lower_bound` 0, `timed_out`).
\pre every element is in some set.
*/
inline Result solve(std::size_t n, const std::vector<Bitset>& sets, const Options& options = Options())
{
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(options.time_limit_seconds));
  Result r;
  bool stopped = false;
  std::vector<std::size_t> sizes(sets.size());
  std::size_t memberships = 0, largest = 0;
  for(std::size_t i = 0; i < sets.size(); ++i) {
    sizes[i] = sets[i].count();
    memberships += sizes[i];
    largest = (std::max)(largest, sizes[i]);
  }
  r.cover = greedy_cover(n, sets, deadline, &stopped, &sizes);
  if(stopped) { // nothing proven, no cover
    r.timed_out = true;
    r.solver = "greedy (stopped)";
    return r;
  }
  CGAL_precondition(n == 0 || !r.cover.empty());
  r.greedy_size = r.cover.size();
  r.greedy_over_H = greedy_over_H(r.greedy_size, largest);
  r.lower_bound = r.greedy_over_H;
  r.solver = "greedy";
  if(n == 0 || r.lower_bound >= r.cover.size()) {
    internal::solve_from(n, sets, options, start, deadline, r);
    return r;
  }
  if(options.solver == Solver::exact) {
    if(memberships > options.core_memberships) {
      internal::solve_by_core(n, sets, options, start, deadline, r);
      return r;
    }
  }
  if(!options.reduce) {
    internal::solve_from(n, sets, options, start, deadline, r);
    return r;
  }
  const auto t = std::chrono::steady_clock::now();
  Reduction reduction = reduce(n, sets, deadline, std::size_t(1) << 22, options.sets_are_maximal);
  r.timings.reduction = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  if(reduction.rounds == 0) {
    internal::solve_from(n, sets, options, start, deadline, r);
    return r;
  }
  Result q; // on the reduced instance, from its own greedy cover and the family's greedy / H(d)
  q.cover = greedy_cover(reduction.elements.size(), reduction.restricted);
  q.lower_bound = r.lower_bound;
  q.solver = "greedy";
  internal::solve_from(reduction.elements.size(), reduction.restricted, options, start, deadline, q);
  if(q.cover.size() <= r.cover.size()) { // a cover of the kept elements by kept sets covers everything
    r.cover.clear();
    for(std::size_t i : q.cover) r.cover.push_back(reduction.sets[i]);
  }
  r.lower_bound = (std::min)(q.lower_bound, r.cover.size());
  r.optimal = r.lower_bound == r.cover.size();
  r.timed_out = q.timed_out && !r.optimal;
  r.independent.clear();
  for(std::size_t i : q.independent) r.independent.push_back(reduction.elements[i]);
  r.has_lp = q.has_lp;
  r.lp_converged = q.lp_converged;
  r.lp_bound = q.lp_bound;
  if(q.has_lp) {
    r.dual.assign(n, CGAL::Exact_rational(0));
    for(std::size_t k = 0; k < q.dual.size(); ++k) r.dual[reduction.elements[k]] = q.dual[k];
  }
  r.search_bound = q.search_bound;
  r.nodes = q.nodes;
  r.solver = q.solver + " (reduced)";
  r.timings.lp = q.timings.lp;
  r.timings.to_bound = q.timings.to_bound;
  r.kernel = std::move(reduction.elements);
  r.reduced_sets = reduction.sets.size();
  r.reduction_rounds = reduction.rounds;
  return r;
}

} // namespace Set_cover
} // namespace Separation_lower_bound_2
} // namespace CGAL

// the core strategy of solve(), in its own header
#include <CGAL/Separation_lower_bound_2/internal/Set_cover_core.h>

#endif // CGAL_SEPARATION_LOWER_BOUND_2_SET_COVER_H

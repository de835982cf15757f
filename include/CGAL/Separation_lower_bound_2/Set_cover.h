// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_SET_COVER_H
#define CGAL_SEPARATION_LOWER_BOUND_2_SET_COVER_H

#include <CGAL/Exact_rational.h>
#include <CGAL/Fraction_traits.h>
#include <CGAL/number_utils.h>

#ifdef CGAL_USE_GLPK
#include <CGAL/GLPK_mixed_integer_program_traits.h>
#endif

#include <boost/dynamic_bitset.hpp>
#include <boost/functional/hash.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/// A set of contact points (bit i: contact i).
typedef boost::dynamic_bitset<std::uint64_t> Bitset;

/// Hash of a bitset, for deduplication.
struct Bitset_hash
{
  std::size_t operator()(const Bitset& b) const { return boost::hash_value(b); }
};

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

inline const char* to_string(Solver s) { return s == Solver::exact ? "exact" : (s == Solver::lp ? "lp" : "greedy"); }

struct Options
{
  Solver solver = Solver::exact;
  /// For the search and the LP's rounds together (one GLPK solve is not interrupted: the limit is
  /// checked between rounds).
  double time_limit_seconds = 60;
  /// With `Solver::exact`, also solve the LP when the search alone proves the optimum (by default
  /// the LP is solved only when the quick search does not finish, or for `Solver::lp`).
  bool always_lp = false;
  /// With `Solver::exact`: seconds of search before the LP bound is brought in (then the search
  /// resumes for the rest of the time limit, every node bounded by the LP dual raised by dual ascent).
  double quick_search_seconds = 0.25;
  /// With `Solver::exact`, on families with more memberships than this (sum of the set sizes) the
  /// LP comes first, then the search: its set-up alone takes seconds there (the 456,650 sets of the
  /// 1024-edge random star hold 5 * 10^8 memberships).
  std::size_t lp_first_memberships = std::size_t(1) << 26;
  /// The LP is not attempted on families larger than this (each round of the row generation scans
  /// every set); the independent-elements bound and greedy / H(d) remain.
  std::size_t lp_max_sets = 2000000;
  /// With `Solver::exact` and the LP: the search's nodes with 1 to this many sets chosen solve
  /// the LP of what they leave uncovered (warm-started, or a sibling's dual reused when it is as
  /// good), a far stronger bound there than the root's dual raised by ascent; 0: none. (256-edge
  /// random star: the whole solve in 45,240 nodes with 6 LPs, where the level with no cover of
  /// 18 sets alone took 761,286 nodes without them; see the README.)
  std::size_t node_lp_depth = 1;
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
  double seconds_lp = 0;              ///< spent solving and certifying the LP
  double seconds_to_bound = 0;        ///< from the start until `lower_bound` had its final value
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
/// when `greedy_size` is the size of the greedy cover of `sets`; 0 for an empty family.
inline std::size_t greedy_over_H(std::size_t greedy_size, const std::vector<Bitset>& sets)
{
  std::size_t d = 0;
  for(const Bitset& s : sets) d = (std::max)(d, s.count());
  return d == 0 ? 0 : ceil_of(CGAL::Exact_rational(static_cast<int>(greedy_size)) / harmonic(d));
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
/// Every cover needs a distinct set for each: y = 1 on them is an integral LP dual.
inline std::vector<std::size_t> independent_elements(std::size_t n, const std::vector<Bitset>& sets)
{
  std::vector<std::size_t> in_sets(n, 0);
  for(const Bitset& s : sets)
    for(std::size_t i = s.find_first(); i != Bitset::npos; i = s.find_next(i)) ++in_sets[i];
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return in_sets[a] < in_sets[b]; });
  std::vector<std::size_t> chosen;
  Bitset blocked(n);
  for(std::size_t i : order) {
    if(blocked[i] || in_sets[i] == 0) continue;
    chosen.push_back(i);
    for(const Bitset& s : sets)
      if(s[i]) blocked |= s;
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
/// set on ties). Lazy: the sets wait in a heap under their last computed gain, which can only
/// have decreased since; a set whose gain, recomputed, still beats the heap's top is the one.
inline std::vector<std::size_t> greedy_cover(std::size_t n, const std::vector<Bitset>& sets)
{
  std::vector<std::size_t> chosen;
  Bitset uncovered(n);
  uncovered.set();
  typedef std::pair<std::size_t, std::size_t> Entry; // (gain, sets.size() - index): ties to the first set
  std::vector<Entry> heap;
  heap.reserve(sets.size());
  for(std::size_t i = 0; i < sets.size(); ++i)
    if(sets[i].any()) heap.push_back({sets[i].count(), sets.size() - i});
  std::make_heap(heap.begin(), heap.end());
  std::size_t left = n;
  while(left > 0) {
    if(heap.empty()) return {}; // not coverable
    std::pop_heap(heap.begin(), heap.end());
    Entry e = heap.back();
    heap.pop_back();
    const std::size_t i = sets.size() - e.second;
    e.first = (sets[i] & uncovered).count();
    if(e.first == 0) continue;
    if(!heap.empty() && e < heap.front()) { // stale: back in the heap under its true gain
      heap.push_back(e);
      std::push_heap(heap.begin(), heap.end());
      continue;
    }
    chosen.push_back(i);
    uncovered -= sets[i];
    left -= e.first;
  }
  return chosen;
}

namespace internal {

// f(i) for every bit i set in the W words at `words` (bit i: word i / 64, bit i % 64)
template <class F>
void for_each_bit(const std::uint64_t* words, std::size_t W, F f)
{
  for(std::size_t w = 0; w < W; ++w)
    for(std::uint64_t x = words[w]; x != 0; x &= x - 1) f(w * 64 + static_cast<std::size_t>(__builtin_ctzll(x)));
}

// A dual of the cover LP scaled to exact integers: y_i = num[i] / den, with sum_{i in S} num[i] <= den
// for every set S (checked exactly in integers), so every cover has at least sum(num) / den sets, and
// at least ceil(sum_{i in U} num[i] / den) sets to cover a subset U.
// Sum of w over the elements of u (w: per element; double or integer weights).
template <class T>
T weight_on(const std::vector<T>& w, const Bitset& u)
{
  T t = 0;
  for(std::size_t i = u.find_first(); i != Bitset::npos; i = u.find_next(i)) t += w[i];
  return t;
}

// The same sums over many sets, eight elements at a time: for every byte of the universe, the
// weights of its 256 subsets (for scans of a whole family).
template <class T>
class Byte_weights
{
public:
  explicit Byte_weights(const std::vector<T>& w) : m_table(((w.size() + 7) / 8) * 256, T(0))
  {
    for(std::size_t b = 0; b < m_table.size() / 256; ++b)
      for(unsigned v = 1; v < 256; ++v) {
        const std::size_t e = 8 * b + static_cast<std::size_t>(__builtin_ctz(v));
        m_table[256 * b + v] = m_table[256 * b + (v & (v - 1))] + (e < w.size() ? w[e] : T(0));
      }
  }

  T operator()(const Bitset& u) const
  {
    m_blocks.clear();
    boost::to_block_range(u, std::back_inserter(m_blocks));
    T t = 0;
    const T* row = m_table.data();
    for(std::uint64_t x : m_blocks) {
      for(int k = 0; k < 8 && row < m_table.data() + m_table.size(); ++k, row += 256) t += row[(x >> (8 * k)) & 0xff];
    }
    return t;
  }

private:
  std::vector<T> m_table;
  mutable std::vector<std::uint64_t> m_blocks;
};

struct Integer_dual
{
  std::vector<std::int64_t> num;
  std::int64_t den = 1;

  bool empty() const { return num.empty(); }
  // sum of num over the elements of u
  std::int64_t weight(const Bitset& u) const { return weight_on(num, u); }
  // ceil(weight(u) / den)
  std::size_t bound(const Bitset& u) const { return static_cast<std::size_t>((weight(u) + den - 1) / den); }
  std::vector<CGAL::Exact_rational> exact() const
  {
    auto big = [](std::int64_t x) -> CGAL::Exact_rational { // exact for any int64 >= 0: two parts below 2^53
      return CGAL::Exact_rational(static_cast<double>(x >> 26)) * CGAL::Exact_rational(static_cast<double>(1 << 26)) +
             CGAL::Exact_rational(static_cast<double>(x & ((std::int64_t(1) << 26) - 1)));
    };
    const CGAL::Exact_rational d = big(den);
    std::vector<CGAL::Exact_rational> y(num.size(), CGAL::Exact_rational(0));
    for(std::size_t i = 0; i < num.size(); ++i)
      if(num[i] > 0) y[i] = big(num[i]) / d;
    return y;
  }
};

// Any y >= 0 (floating point) made exactly feasible: num_i = floor(min(y_i, 1) * 2^40), den = max(2^40,
// the largest sum of num over a set). The sums fit in 64 bits for up to 2^23 elements.
inline Integer_dual scaled_dual(const std::vector<double>& y, const std::vector<Bitset>& sets)
{
  Integer_dual d;
  const std::int64_t unit = std::int64_t(1) << 40;
  d.num.assign(y.size(), 0);
  for(std::size_t i = 0; i < y.size(); ++i)
    if(y[i] > 0) d.num[i] = static_cast<std::int64_t>(std::floor(std::ldexp((std::min)(y[i], 1.0), 40)));
  d.den = unit;
  const Byte_weights<std::int64_t> weight(d.num);
  for(const Bitset& s : sets) d.den = (std::max)(d.den, weight(s));
  return d;
}

// y made feasible element by element: y_i divided by the largest load y(S) of a set S holding i (if
// above 1), so that every set's load is at most 1 (then `scaled_dual` makes it exact). Far better
// than dividing all of y by the largest load when only some sets are overloaded. `load`: y(S) per set.
// Empty if `deadline` passes first (checked every 4096 sets: the pass reads every membership of
// the overloaded sets, seconds on families of millions of sets).
inline std::vector<double> repaired_dual(const std::vector<double>& y, const std::vector<Bitset>& sets, const std::vector<double>& load,
                                         std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)())
{
  std::vector<double> worst(y.size(), 1.0);
  for(std::size_t s = 0; s < sets.size(); ++s) {
    if((s & 4095) == 4095 && std::chrono::steady_clock::now() >= deadline) return {};
    if(load[s] > 1)
      for(std::size_t i = sets[s].find_first(); i != Bitset::npos; i = sets[s].find_next(i)) worst[i] = (std::max)(worst[i], load[s]);
  }
  std::vector<double> r(y.size());
  for(std::size_t i = 0; i < y.size(); ++i) r[i] = y[i] / worst[i];
  return r;
}

#ifdef CGAL_USE_GLPK
// The fractional packing LP max sum y, sum_{i in S} y_i <= 1 (S in rows), 0 <= y <= 1, in floating point.
inline bool packing_lp(std::size_t n, const std::vector<Bitset>& sets, const std::vector<std::size_t>& rows, std::vector<double>& y)
{
  typedef CGAL::GLPK_mixed_integer_program_traits<double> LP;
  LP lp;
  std::vector<typename LP::Variable*> vars;
  for(std::size_t i = 0; i < n; ++i) vars.push_back(lp.create_variable(LP::Variable::CONTINUOUS, 0, 1));
  for(std::size_t r : rows) {
    typename LP::Linear_constraint* c = lp.create_constraint(-LP::Variable::infinity(), 1);
    for(std::size_t i = sets[r].find_first(); i != Bitset::npos; i = sets[r].find_next(i)) c->add_coefficient(vars[i], 1.0);
  }
  typename LP::Linear_objective* obj = lp.create_objective(LP::Linear_objective::MAXIMIZE);
  for(std::size_t i = 0; i < n; ++i) obj->add_coefficient(vars[i], 1.0);
  if(!lp.solve()) return false;
  y.resize(n);
  for(std::size_t i = 0; i < n; ++i) y[i] = vars[i]->solution_value();
  return true;
}

// The packing LP (the dual of the cover LP) by row generation: solved with GLPK on a few of the
// sets' constraints (for every element, a largest set holding it), then again with the most violated
// constraints added (and those with slack dropped), until none is violated; the solution is then
// made exactly feasible for every set (scaled_dual). A GLPK run over all the constraints at once is
// far slower (measured: 87 s against 1.9 s for the 27,833 sets on 647 contacts of the 256-edge random star).
// When the deadline passes between two rounds, the best of the solutions so far, each repaired to
// feasibility (`repaired_dual`), is returned: still a proven bound, maybe weaker. `initial`: rows
// to start from (a warm start: the sets tight for a dual close to the optimum).
inline bool certified_lp_dual(std::size_t n, const std::vector<Bitset>& sets, Integer_dual& dual,
                              std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max(),
                              bool* converged = nullptr, const std::vector<std::size_t>* initial = nullptr)
{
  if(converged) *converged = false;
  std::vector<std::size_t> rows;
  std::vector<char> in_rows(sets.size(), 0);
  if(initial)
    for(std::size_t r : *initial)
      if(!in_rows[r]) { in_rows[r] = 1; rows.push_back(r); }
  {
    std::vector<std::size_t> largest(n, sets.size()), size_of(n, 0);
    for(std::size_t s = 0; s < sets.size(); ++s) {
      if((s & 4095) == 4095 && std::chrono::steady_clock::now() >= deadline) return false;
      const std::size_t c = sets[s].count();
      for(std::size_t i = sets[s].find_first(); i != Bitset::npos; i = sets[s].find_next(i))
        if(c > size_of[i]) { size_of[i] = c; largest[i] = s; }
    }
    for(std::size_t i = 0; i < n; ++i)
      if(largest[i] < sets.size() && !in_rows[largest[i]]) { in_rows[largest[i]] = 1; rows.push_back(largest[i]); }
  }
  std::vector<double> y, load(sets.size());
  const std::size_t batch = (std::max)(n, std::size_t(100));
  bool have_dual = false;
  const Bitset all = Bitset(n).set();
  auto keep_if_better = [&](Integer_dual&& d) {
    if(!have_dual || static_cast<long double>(d.weight(all)) / d.den > static_cast<long double>(dual.weight(all)) / dual.den) dual = std::move(d);
    have_dual = true;
  };
  auto round_start = std::chrono::steady_clock::now();
  for(std::size_t round = 0;; ++round) {
    if(!packing_lp(n, sets, rows, y)) return have_dual;
    std::vector<std::pair<double, std::size_t>> violated;
    {
      const Byte_weights<double> weight(y);
      for(std::size_t s = 0; s < sets.size(); ++s) {
        load[s] = weight(sets[s]);
        if(!in_rows[s] && load[s] > 1 + 1e-9) violated.push_back({load[s], s});
      }
    }
    if(violated.empty()) break;
    // no new round when the last one would not fit in the time left (GLPK cannot be interrupted)
    const auto now = std::chrono::steady_clock::now();
    const bool last = now > deadline || deadline - now < now - round_start;
    if(last && have_dual && now > deadline) return true; // past the deadline: the certificate kept so far
    // not yet feasible: the solution repaired is a certificate, maybe the one returned at the deadline
    const std::vector<double> repaired = repaired_dual(y, sets, load, deadline);
    if(repaired.empty()) return have_dual; // the deadline passed during the repair
    keep_if_better(scaled_dual(repaired, sets));
    if(last) return true;
    round_start = now;
    if(violated.size() > batch) {
      std::nth_element(violated.begin(), violated.begin() + batch, violated.end(), std::greater<std::pair<double, std::size_t>>());
      violated.resize(batch);
    }
    // constraints with slack leave the LP (they may come back): y stays optimal without them
    // (complementary slackness), and GLPK's time grows quickly with the rows; not after 30 rounds,
    // so that the rounds cannot cycle, and never from a warm start (`initial`: the rows it gives
    // are most of those needed; dropping them made the search's LPs cycle for 30 rounds)
    if(!initial && round < 30 && rows.size() > 2 * n) {
      std::vector<std::size_t> binding;
      for(std::size_t r : rows) {
        if(load[r] > 1 - 1e-7) binding.push_back(r);
        else in_rows[r] = 0;
      }
      rows.swap(binding);
    }
    for(const auto& v : violated) { in_rows[v.second] = 1; rows.push_back(v.second); }
  }
  keep_if_better(scaled_dual(y, sets));
  if(converged) *converged = true;
  return true;
}
#endif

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
  // raise it (256-edge random star: 15.998 after the first set, where the LP has 16.528). The LP
  // of u over the sets not excluded, by certified_lp_dual() warm-started from the sets tight
  // for y (m_load), made exact in units of den (rounded down: still feasible), in y, and raised by
  // ascent(). An LP costs tenths of a second there: the duals of the last `node_dual_pool` LPs at
  // nodes with as many sets chosen are tried first (`m_node_duals`, zero outside what their node
  // left uncovered; kept if still feasible, checked exactly), and the LP is solved only when each
  // falls short of what it had (siblings often share their LP optimum: 6 LPs for the 177
  // children of the root there, 14 with only the last LP's dual tried; a sibling's dual is always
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
      z[index[j]] = static_cast<std::int64_t>((static_cast<__int128>(d.num[j]) * m_dual->den) / d.den);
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

/// Whether the certified LP bound is available (GLPK found at build time: `CGAL_USE_GLPK`).
inline bool has_lp_solver()
{
#ifdef CGAL_USE_GLPK
  return true;
#else
  return false;
#endif
}

/*!
Solves minimum set cover over `sets` on the universe {0, ..., n-1}.

With `Solver::exact`: the greedy cover, the independent elements and greedy / H(d); a short
branch and bound (`Options::quick_search_seconds`); if it does not finish, the certified LP
bound, then the branch and bound again, every node bounded by the LP dual raised by dual ascent
(the sets that dual shows to be in no cover within the node's budget are excluded below the node,
reduced-cost fixing, and the search branches on the element in the fewest sets left; the
children of a node partition its covers, and the nodes with up to `Options::node_lp_depth` sets
chosen solve the LP of what they leave uncovered, or reuse an earlier such LP's dual),
level by level: level t searches only for covers of at most t sets, from t = the proven lower
bound up; a level that ends without a cover proves the bound t + 1 (`Result::search_bound`), and
the last level, t = best - 1, is the search for a better cover. When the time limit stops a level,
the bound proven so far is returned.
\pre every element is in some set.
*/
inline Result solve(std::size_t n, const std::vector<Bitset>& sets, const Options& options = Options())
{
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  Result r;
  r.cover = greedy_cover(n, sets);
  CGAL_precondition(n == 0 || !r.cover.empty());
  r.greedy_size = r.cover.size();
  r.greedy_over_H = greedy_over_H(r.greedy_size, sets);
  r.lower_bound = r.greedy_over_H;
  r.solver = "greedy";
  r.independent = independent_elements(n, sets);
  r.lower_bound = (std::max)(r.lower_bound, r.independent.size());
  r.seconds_to_bound = elapsed();
  internal::Integer_dual dual;
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(options.time_limit_seconds));
  auto run_lp = [&] {
#ifdef CGAL_USE_GLPK
    const double t = elapsed();
    if(n > 0 && sets.size() <= options.lp_max_sets && internal::certified_lp_dual(n, sets, dual, deadline, &r.lp_converged)) {
      r.dual = dual.exact();
      r.has_lp = true;
      r.lp_bound = dual_bound(r.dual);
      if(r.lp_bound > r.lower_bound) {
        r.lower_bound = r.lp_bound;
        r.seconds_to_bound = elapsed();
      }
    }
    r.seconds_lp = elapsed() - t;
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
    return r;
  }
  if(options.solver == Solver::exact) {
    auto seconds_left = [&] { return options.time_limit_seconds - elapsed(); };
    if(seconds_left() <= 0) { // the LP used the time (very large families: the search's set-up costs seconds)
      r.timed_out = true;
      return r;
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
    // With the dual, the search goes level by level: level t searches only for covers of t sets
    // or fewer, and one that ends without finding any proves the bound t + 1 (the LP bound is
    // often more than one below the optimum; each lower level is searched far faster than the
    // last, t = best - 1, the search for a better cover). The lower levels have half the time
    // left; a level stopped by it leaves the rest to the search for a better cover.
    auto by_levels = [&] {
      const double levels_end = elapsed() + seconds_left() / 2; // seconds from the start
      for(std::size_t t = r.lower_bound; t + 1 < r.cover.size(); ++t) {
        bnb.restart(r.lower_bound, levels_end - elapsed(), &dual);
        if(!collect(bnb.run(t))) break;
        if(r.cover.size() <= t) return true; // found at level t: optimal, the levels below are done
        r.lower_bound = r.search_bound = t + 1;
        r.seconds_to_bound = elapsed();
      }
      if(r.lower_bound >= r.cover.size()) return true;
      if(seconds_left() <= 0) return false;
      bnb.restart(r.lower_bound, seconds_left(), &dual);
      return collect(bnb.run());
    };
    bool finished = r.has_lp ? by_levels() : collect(bnb.run());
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
      r.seconds_to_bound = elapsed();
    }
    r.solver = std::string(r.nodes > 0 ? "branch-and-bound" : "greedy") + (r.has_lp ? "+lp" : "");
  }
  return r;
}

} // namespace Set_cover
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_SET_COVER_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SET_COVER_LP_DUAL_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SET_COVER_LP_DUAL_H

// The dual of the set cover LP (the fractional packing LP), solved in floating point and made
// exactly feasible in integers: the certificate of the LP lower bound.

#include <CGAL/Separation_lower_bound_2/Bitset.h>
#include <CGAL/Separation_lower_bound_2/internal/bit_operations.h>

#include <CGAL/Exact_rational.h>

#ifdef CGAL_USE_GLPK
#include <CGAL/GLPK_mixed_integer_program_traits.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <utility>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace Set_cover {
namespace internal {

using Separation_lower_bound_2::internal::for_each_bit;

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
        const std::size_t e = 8 * b + static_cast<std::size_t>(Separation_lower_bound_2::internal::lowest_bit(v));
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
// far slower on large families.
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
    // are most of those needed, and dropping them lets the rounds cycle)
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
#endif // CGAL_USE_GLPK

} // namespace internal
} // namespace Set_cover
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SET_COVER_LP_DUAL_H

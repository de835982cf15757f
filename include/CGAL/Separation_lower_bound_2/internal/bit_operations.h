// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BIT_OPERATIONS_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BIT_OPERATIONS_H

// Bit counts and a 128-bit product, with the compiler's builtins where it has them (GCC, Clang)
// and portable code elsewhere; the sets of a family (word arrays) inside no other set.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#if !defined(__SIZEOF_INT128__)
#include <boost/multiprecision/cpp_int.hpp>
#endif

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace internal {

/// The index of the lowest set bit of `x`. \pre `x != 0`
inline int lowest_bit(std::uint64_t x)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_ctzll(x);
#else
  int i = 0;
  while((x & 1) == 0) { x >>= 1; ++i; }
  return i;
#endif
}

/// The number of bits set in `x`.
inline int bit_count(std::uint64_t x)
{
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_popcountll(x);
#else
  int c = 0;
  for(; x != 0; x &= x - 1) ++c;
  return c;
#endif
}

/// `floor(a * b / c)` for `a, b >= 0`, `c > 0`, the product taken in 128 bits; the quotient must fit
/// in 64 bits.
inline std::int64_t product_quotient(std::int64_t a, std::int64_t b, std::int64_t c)
{
#if defined(__SIZEOF_INT128__)
  return static_cast<std::int64_t>((static_cast<__int128>(a) * b) / c);
#else
  const boost::multiprecision::int128_t p = boost::multiprecision::int128_t(a) * b;
  return static_cast<std::int64_t>(p / c);
#endif
}

/// `f(i)` for every bit `i` set in the `W` words at `words` (bit `i`: word `i / 64`, bit `i % 64`).
template <class F>
void for_each_bit(const std::uint64_t* words, std::size_t W, F f)
{
  for(std::size_t w = 0; w < W; ++w)
    for(std::uint64_t x = words[w]; x != 0; x &= x - 1) f(w * 64 + static_cast<std::size_t>(lowest_bit(x)));
}

// 0, ..., count - 1 by decreasing number of bits in their `W` words (`words(i)`), ties in index
// order: the order in which undominated_in_order() visits a family.
template <class Words>
std::vector<std::size_t> by_decreasing_size(std::size_t count, std::size_t W, Words words)
{
  std::vector<std::size_t> size(count, 0), order(count);
  for(std::size_t i = 0; i < count; ++i) {
    const std::uint64_t* p = words(i);
    for(std::size_t w = 0; w < W; ++w) size[i] += static_cast<std::size_t>(bit_count(p[w]));
  }
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return size[a] > size[b]; });
  return order;
}

// Of sets given as `W` words each (`words(i)`, elements below `n`), visited in `order` (a set can
// only lie inside one at least as large: larger sets first), those not inside a set kept before;
// in the order kept. Equal sets: the first visited is kept. A superset of S contains every element
// of S: only the kept sets through S's rarest element are tried, their words compared in a copy of
// the kept sets (in the order kept: fewer cache misses). When the kept sets' columns fit in 64 MiB
// (per element, a bit per kept set holding it) and that list is long, the kept sets through S's
// few rarest elements are tried instead (the AND of their columns): the same sets kept, fewer
// compared. `stop(q)` is asked before the q-th set of `order`: true returns the sets kept so
// far, with `*stopped` set. With `dominator` (`order` a permutation of 0..m-1): `(*dominator)[i]`
// is set to a kept set holding set i (i itself when kept), and `hint(i)` names a set to try first
// for i (any index below m, or m for none): the kept set holding that one, if it was visited before.
struct Never_stop
{
  bool operator()(std::size_t) const { return false; }
};

struct No_hint
{
  std::size_t operator()(std::size_t) const { return ~std::size_t(0); }
};

template <class Words, class Stop = Never_stop, class Hint = No_hint>
std::vector<std::size_t> undominated_in_order(std::size_t n, std::size_t W, const std::vector<std::size_t>& order, Words words,
                                              Stop stop = Stop(), bool* stopped = nullptr, Hint hint = Hint(),
                                              std::vector<std::size_t>* dominator = nullptr)
{
  constexpr std::uint32_t none = ~std::uint32_t(0);
  std::vector<std::uint32_t> holder(dominator ? order.size() : 0, none); // the kept set holding set i (its rank in `kept`)
  std::vector<std::vector<std::uint32_t>> kept_with(n);
  std::vector<std::size_t> kept;
  std::vector<std::uint64_t> kept_words;
  const bool use_columns = n * ((order.size() + 63) / 64) <= (std::size_t(1) << 23);
  std::vector<std::vector<std::uint64_t>> column(use_columns ? n : 0); // bit k: kept set k holds the element
  constexpr std::size_t rarest = 6, long_list = 256;
  std::vector<std::uint64_t> through;
  auto inside = [&](const std::uint64_t* s, std::uint32_t k) {
    const std::uint64_t* t = kept_words.data() + std::size_t(k) * W;
    std::size_t w = 0;
    while(w < W && (s[w] & ~t[w]) == 0) ++w;
    return w == W;
  };
  for(std::size_t q = 0; q < order.size(); ++q) {
    if(stop(q)) {
      if(stopped) *stopped = true;
      return kept;
    }
    const std::size_t i = order[q];
    const std::uint64_t* s = words(i);
    std::size_t rare[rarest];
    std::size_t found = 0; // the `found` elements of s with the shortest lists, shortest first
    for_each_bit(s, W, [&](std::size_t e) {
      std::size_t j = found < rarest ? found++ : rarest;
      if(j == rarest && kept_with[e].size() >= kept_with[rare[rarest - 1]].size()) return;
      if(j == rarest) j = rarest - 1;
      while(j > 0 && kept_with[rare[j - 1]].size() > kept_with[e].size()) { rare[j] = rare[j - 1]; --j; }
      rare[j] = e;
    });
    bool dominated = found == 0 && !kept.empty(); // an empty set is inside any set
    std::uint32_t by = dominated ? 0 : none;
    if(dominator && found > 0) {
      const std::size_t h = hint(i);
      if(h < holder.size() && holder[h] != none && inside(s, holder[h])) {
        dominated = true;
        by = holder[h];
      }
    }
    if(!dominated && found > 0 && use_columns && kept_with[rare[0]].size() > long_list) {
      std::size_t words_through = column[rare[0]].size();
      for(std::size_t j = 1; j < found; ++j) words_through = (std::min)(words_through, column[rare[j]].size());
      through.assign(column[rare[0]].begin(), column[rare[0]].begin() + words_through);
      for(std::size_t j = 1; j < found; ++j)
        for(std::size_t w = 0; w < words_through; ++w) through[w] &= column[rare[j]][w];
      for(std::size_t w = 0; w < words_through && !dominated; ++w)
        for(std::uint64_t x = through[w]; x != 0 && !dominated; x &= x - 1) {
          by = static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(lowest_bit(x)));
          dominated = inside(s, by);
        }
    } else if(!dominated && found > 0) {
      for(std::uint32_t k : kept_with[rare[0]])
        if(inside(s, k)) { dominated = true; by = k; break; }
    }
    if(dominated) {
      if(dominator) holder[i] = by;
      continue;
    }
    const std::uint32_t k = static_cast<std::uint32_t>(kept.size());
    if(dominator) holder[i] = k;
    kept.push_back(i);
    kept_words.insert(kept_words.end(), s, s + W);
    for_each_bit(s, W, [&](std::size_t e) {
      kept_with[e].push_back(k);
      if(use_columns) {
        if(column[e].size() <= k / 64) column[e].resize(k / 64 + 1, 0);
        column[e][k / 64] |= std::uint64_t(1) << (k % 64);
      }
    });
  }
  if(dominator) {
    dominator->assign(order.size(), order.size());
    for(std::size_t i = 0; i < holder.size(); ++i)
      if(holder[i] != none) (*dominator)[i] = kept[holder[i]];
  }
  return kept;
}

} // namespace internal
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BIT_OPERATIONS_H

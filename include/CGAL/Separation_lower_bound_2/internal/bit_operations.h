// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BIT_OPERATIONS_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BIT_OPERATIONS_H

// Bit counts and a 128-bit product, with the compiler's builtins where it has them (GCC, Clang)
// and portable code elsewhere; the sets of a family (word arrays) inside no other set.

#include <cstddef>
#include <cstdint>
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

// Of sets given as `W` words each (`words(i)`, elements below `n`), visited in `order` (a set can
// only lie inside one at least as large: larger sets first), those not inside a set kept before;
// in the order kept. Equal sets: the first visited is kept. A superset of S contains every element
// of S: only the kept sets through S's rarest element are tried, their words compared in a copy of
// the kept sets (in the order kept: fewer cache misses). `stop(q)` is asked before the q-th set
// of `order`: true returns the sets kept so far, with `*stopped` set.
struct Never_stop
{
  bool operator()(std::size_t) const { return false; }
};

template <class Words, class Stop = Never_stop>
std::vector<std::size_t> undominated_in_order(std::size_t n, std::size_t W, const std::vector<std::size_t>& order, Words words,
                                              Stop stop = Stop(), bool* stopped = nullptr)
{
  std::vector<std::vector<std::uint32_t>> kept_with(n);
  std::vector<std::size_t> kept;
  std::vector<std::uint64_t> kept_words;
  for(std::size_t q = 0; q < order.size(); ++q) {
    if(stop(q)) {
      if(stopped) *stopped = true;
      return kept;
    }
    const std::size_t i = order[q];
    const std::uint64_t* s = words(i);
    std::size_t rare = n;
    for_each_bit(s, W, [&](std::size_t e) {
      if(rare == n || kept_with[e].size() < kept_with[rare].size()) rare = e;
    });
    bool dominated = rare == n && !kept.empty(); // an empty set is inside any set
    if(rare < n)
      for(std::uint32_t k : kept_with[rare]) {
        const std::uint64_t* t = kept_words.data() + std::size_t(k) * W;
        std::size_t w = 0;
        while(w < W && (s[w] & ~t[w]) == 0) ++w;
        if(w == W) { dominated = true; break; }
      }
    if(dominated) continue;
    const std::uint32_t k = static_cast<std::uint32_t>(kept.size());
    kept.push_back(i);
    kept_words.insert(kept_words.end(), s, s + W);
    for_each_bit(s, W, [&](std::size_t e) { kept_with[e].push_back(k); });
  }
  return kept;
}

} // namespace internal
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BIT_OPERATIONS_H

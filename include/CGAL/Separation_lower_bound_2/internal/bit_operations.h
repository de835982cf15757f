// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BIT_OPERATIONS_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BIT_OPERATIONS_H

// Bit counts and a 128-bit product, with the compiler's builtins where it has them (GCC, Clang)
// and portable code elsewhere.

#include <cstddef>
#include <cstdint>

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

} // namespace internal
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BIT_OPERATIONS_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_IO_EXACT_NUMBER_IO_H
#define CGAL_SEPARATION_LOWER_BOUND_2_IO_EXACT_NUMBER_IO_H

#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/internal/exact_value.h>

#include <CGAL/Fraction_traits.h>
#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/number_utils.h>

#include <cctype>
#include <cstddef>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref
Limits that protect the exact number reader against absurd input such as
`1e999999999`, which would otherwise make it build a gigantic integer.
*/
struct Number_limits
{
  /// Largest accepted magnitude of the decimal exponent of a number in exponent notation, after
  /// the digits of its fractional part are accounted for: `1e1000` and `1e-1000` are accepted,
  /// `1e1001` is refused. Numbers written out in full (digits, a point, `n/d`) have only the
  /// limit of `max_length`, so that every exact value divsep writes reads back.
  static constexpr long max_decimal_exponent = 1000;
  /// Largest accepted number of characters of one number token: far beyond what the values
  /// within `max_decimal_exponent` need written out in full (1e1000 is a 1001-digit integer;
  /// the exact rationals of a plan's constructed points are longer still), so that what divsep
  /// writes reads back; the work of reading a token is about linear in its length.
  static constexpr std::size_t max_length = 100000;
};

namespace internal {

template <class FT>
FT power_of_ten(long e) // e >= 0, by repeated squaring
{
  FT result(1), base(10);
  while(e > 0) {
    if(e & 1) result = result * base;
    e >>= 1;
    if(e > 0) base = base * base;
  }
  return result;
}

template <class FT>
FT integer_from_digits(std::string_view digits) // digits only, nonempty
{
  FT value(0);
  std::size_t i = 0;
  const std::size_t head = digits.size() % 9;
  auto chunk = [&](std::size_t len) {
    int c = 0;
    for(std::size_t k = 0; k < len; ++k) c = 10 * c + (digits[i + k] - '0');
    i += len;
    return c;
  };
  if(head != 0) value = FT(chunk(head));
  while(i < digits.size()) value = value * FT(1000000000) + FT(chunk(9));
  return value;
}

inline bool iequals(std::string_view a, std::string_view b)
{
  if(a.size() != b.size()) return false;
  for(std::size_t i = 0; i < a.size(); ++i)
    if(std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref

Parses one number exactly into the field type `FT`.

Accepted forms: a decimal `[+-]digits[.digits][(e|E)[+-]digits]` (also
`.5` and `5.`), and the exact rational `[+-]digits/digits` (an extension of
WKT used by `divsep generate` for coordinates that have no finite decimal
expansion). With an exact `FT` the value is exact: `"0.1"` is 1/10 and
`"-2.5E-3"` is -1/400. No `double` is involved.

\throws Invalid_input with a one-line message for an empty token, `nan`,
`inf`, a malformed token, a zero denominator, a token longer than
`Number_limits::max_length`, or an exponent beyond
`Number_limits::max_decimal_exponent`.
*/
template <class FT>
FT parse_exact_number(std::string_view s)
{
  const std::string shown = "'" + std::string(s.substr(0, 40)) + (s.size() > 40 ? "...'" : "'");
  if(s.empty()) throw Invalid_input("empty number");
  if(s.size() > Number_limits::max_length)
    throw Invalid_input("number " + shown + " is longer than " + std::to_string(Number_limits::max_length) + " characters");
  std::size_t i = 0;
  bool negative = false;
  if(s[i] == '+' || s[i] == '-') { negative = (s[i] == '-'); ++i; }
  {
    std::string_view rest = s.substr(i);
    for(std::string_view word : {"nan", "inf", "infinity"})
      if(internal::iequals(rest, word))
        throw Invalid_input("coordinate " + shown + " is not a finite number");
  }
  auto is_digit = [&](std::size_t k) { return k < s.size() && s[k] >= '0' && s[k] <= '9'; };
  const std::size_t int_begin = i;
  while(is_digit(i)) ++i;
  std::string_view int_digits = s.substr(int_begin, i - int_begin);

  if(i < s.size() && s[i] == '/') { // exact rational n/d
    const std::size_t den_begin = ++i;
    while(is_digit(i)) ++i;
    std::string_view den_digits = s.substr(den_begin, i - den_begin);
    if(int_digits.empty() || den_digits.empty() || i != s.size())
      throw Invalid_input("malformed number " + shown);
    if(den_digits.find_first_not_of('0') == std::string_view::npos)
      throw Invalid_input("number " + shown + " has a zero denominator");
    FT value = internal::integer_from_digits<FT>(int_digits) / internal::integer_from_digits<FT>(den_digits);
    return negative ? -value : value;
  }

  std::string_view frac_digits;
  if(i < s.size() && s[i] == '.') {
    const std::size_t frac_begin = ++i;
    while(is_digit(i)) ++i;
    frac_digits = s.substr(frac_begin, i - frac_begin);
  }
  if(int_digits.empty() && frac_digits.empty())
    throw Invalid_input("malformed number " + shown);
  long exponent = 0;
  const bool has_exponent = i < s.size() && (s[i] == 'e' || s[i] == 'E');
  if(has_exponent) {
    ++i;
    bool exp_negative = false;
    if(i < s.size() && (s[i] == '+' || s[i] == '-')) { exp_negative = (s[i] == '-'); ++i; }
    const std::size_t exp_begin = i;
    while(is_digit(i)) ++i;
    std::string_view exp_digits = s.substr(exp_begin, i - exp_begin);
    if(exp_digits.empty()) throw Invalid_input("malformed number " + shown + " (empty exponent)");
    std::size_t first = exp_digits.find_first_not_of('0');
    exp_digits = (first == std::string_view::npos) ? std::string_view("0") : exp_digits.substr(first);
    if(exp_digits.size() > 6)
      throw Invalid_input("number " + shown + " has an absurd exponent (limit: 10^" +
                          std::to_string(Number_limits::max_decimal_exponent) + ")");
    for(char c : exp_digits) exponent = 10 * exponent + (c - '0');
    if(exp_negative) exponent = -exponent;
  }
  if(i != s.size()) throw Invalid_input("malformed number " + shown);

  // value = digits * 10^(exponent - |frac_digits|), with leading zeros ignored.
  std::string digits = std::string(int_digits) + std::string(frac_digits);
  const std::size_t nz = digits.find_first_not_of('0');
  if(nz == std::string::npos) return FT(0);
  digits.erase(0, nz);
  long e = exponent - static_cast<long>(frac_digits.size());
  // drop trailing zeros into the exponent, so that 1000e-1003 is accepted like 1e-1000
  while(digits.size() > 1 && digits.back() == '0') { digits.pop_back(); ++e; }
  const long magnitude = e + static_cast<long>(digits.size()) - 1; // decimal magnitude of the value
  // (only an exponent can make a short token a huge number: digits written out cost their length)
  if(has_exponent && (magnitude > Number_limits::max_decimal_exponent || e < -Number_limits::max_decimal_exponent))
    throw Invalid_input("number " + shown + " is out of range (limit: 10^" +
                        std::to_string(Number_limits::max_decimal_exponent) + " in magnitude and resolution)");
  FT value = internal::integer_from_digits<FT>(digits);
  if(e > 0) value = value * internal::power_of_ten<FT>(e);
  else if(e < 0) value = value / internal::power_of_ten<FT>(-e);
  return negative ? -value : value;
}

/*!
\ingroup PkgSeparationLowerBound2Ref
The exact value of `x` as text: `"12"`, `"-3/7"` (lowest terms) for exact
rational number types; for an inexact type such as `double`, 17 significant
digits.
*/
template <class FT>
std::string to_exact_string(const FT& x)
{
  std::ostringstream os;
  using ET = internal::Exact_value_t<FT>;
  if constexpr(std::is_floating_point<ET>::value) {
    os.precision(17);
    os << x;
  } else {
    os << internal::exact_value(x);
  }
  return os.str();
}

/*!
\ingroup PkgSeparationLowerBound2Ref
The exact value of `x` as a finite decimal (`"-0.0025"`, `"12"`) when it has
one, that is when its denominator in lowest terms is of the form 2^a 5^b;
otherwise `std::nullopt`. For an inexact type such as `double`, the shortest
decimal text with 17 significant digits.
*/
template <class FT>
std::optional<std::string> to_decimal_string(const FT& x)
{
  using ET = internal::Exact_value_t<FT>;
  if constexpr(std::is_floating_point<ET>::value) {
    return to_exact_string(x);
  } else {
    using FTr = Fraction_traits<ET>;
    static_assert(std::is_same<typename FTr::Is_fraction, Tag_true>::value,
                  "to_decimal_string needs a field type whose exact values are fractions");
    typename FTr::Numerator_type num;
    typename FTr::Denominator_type den;
    typename FTr::Decompose()(internal::exact_value(x), num, den);
    if(den < 0) { den = -den; num = -num; }
    long twos = 0, fives = 0;
    while(den % 2 == 0) { den /= 2; ++twos; }
    while(den % 5 == 0) { den /= 5; ++fives; }
    if(!(den == 1)) return std::nullopt;
    const long k = (std::max)(twos, fives);
    for(long j = twos; j < k; ++j) num *= 2;
    for(long j = fives; j < k; ++j) num *= 5;
    std::ostringstream os;
    const bool negative = (num < 0);
    if(negative) num = -num;
    os << num;
    std::string digits = os.str();
    if(k == 0) return (negative ? "-" : "") + digits;
    if(digits.size() <= static_cast<std::size_t>(k)) digits.insert(0, static_cast<std::size_t>(k) + 1 - digits.size(), '0');
    digits.insert(digits.size() - static_cast<std::size_t>(k), ".");
    while(digits.back() == '0') digits.pop_back();
    if(digits.back() == '.') digits.pop_back();
    return (negative ? "-" : "") + digits;
  }
}

namespace internal {

// whether parse_exact_number() accepts a decimal written by to_decimal_string() (no exponent):
// within the length limit
inline bool readable_decimal(const std::string& d) { return d.size() <= Number_limits::max_length; }

} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref
`to_decimal_string(x)` when `x` has a finite decimal expansion of at most
`Number_limits::max_length` characters, else `to_exact_string(x)` (`"n/d"`): the text that
`parse_exact_number()` reads back to exactly `x` (up to `Number_limits::max_length` characters).
*/
template <class FT>
std::string to_wkt_number(const FT& x)
{
  if(std::optional<std::string> d = to_decimal_string(x))
    if(internal::readable_decimal(*d)) return *d;
  return to_exact_string(x);
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_IO_EXACT_NUMBER_IO_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_GENERATE_LEAVES_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_GENERATE_LEAVES_2_H

#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/IO/exact_number_io.h>
#include <CGAL/Separation_lower_bound_2/internal/ring_checks.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref
Parameters of `generate_leaves_2()`.
*/
struct Leaves_options
{
  /// Opening angle of each notch in degrees; 0 means the default, `180 / N`
  /// (half of the arc per notch). Must be below `360 / N` (Theorem 3).
  double opening_degrees = 0;
  /// Depth of a notch: distance from its tip (on the unit circle) to its mouth.
  double depth = 1.5;
};

namespace internal {

inline double leaves_pi() { return 3.14159265358979323846; }

// Text of x rounded to 6 decimals: an exact decimal that parse_exact_number() reads back.
inline std::string decimal6(double x)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", x);
  std::string s(buf);
  if(s == "-0.000000") s = "0";
  return s;
}

// A rational point of the unit circle near angle phi (radians): i^j * ((3+4i)/5)^m or its
// conjugate power, whose coordinates are finite decimals (denominator 5^|m|). Takes the
// smallest |m| within `tolerance` radians of phi, else the closest one with |m| <= 100.
template <class K>
typename K::Point_2 unit_circle_point_near(double phi, double tolerance)
{
  typedef typename K::FT FT;
  const double two_pi = 2 * leaves_pi();
  FT re(1), im(0);             // (3+4i)^m / 5^m, exactly
  FT best_x(1), best_y(0);
  double best_err = 1e9;
  for(int m = 0; m <= 100; ++m) {
    if(m > 0) {
      FT r = (FT(3) * re - FT(4) * im) / FT(5), i = (FT(4) * re + FT(3) * im) / FT(5);
      re = r; im = i;
    }
    for(int conj = 0; conj < (m == 0 ? 1 : 2); ++conj) {
      FT x = re, y = conj ? FT(-im) : im;
      for(int j = 0; j < 4; ++j) {
        double a = std::atan2(CGAL::to_double(y), CGAL::to_double(x));
        double err = std::fabs(std::remainder(a - phi, two_pi));
        if(err < best_err) { best_err = err; best_x = x; best_y = y; }
        FT t = -y; y = x; x = t; // times i
      }
    }
    if(best_err <= tolerance) break;
  }
  return typename K::Point_2(best_x, best_y);
}

} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref

The family of the paper's Theorem 3 (Fig. 6): an atomic polygon with `n`
narrow notches around the unit circle, the tip of notch i near angle
2&pi;i/n. Every tip is a concave vertex lying **exactly** on the unit circle
(a rational point with denominator a power of 5, so its coordinates are finite
decimals); the notch mouths and the petals between notches are points with 6
decimals. The opening of a notch is its angle at the tip, equal to
`options.opening_degrees` up to the rounding of the mouth points (< 1e-4 degree
for the default depth). Surrounded by material (B = box minus A), the divisible
part needs at least `n` pieces (Theorem 3).

\throws Invalid_input unless 2 <= n <= 1000 and 0 < opening < 360 / n.
*/
template <class K>
CGAL::Polygon_2<K> generate_leaves_2(int n, const Leaves_options& options = Leaves_options())
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point_2;
  if(n < 2 || n > 1000) throw Invalid_input("the number of leaves must be between 2 and 1000, got " + std::to_string(n));
  const double arc = 360.0 / n;
  const double opening = options.opening_degrees == 0 ? arc / 2 : options.opening_degrees;
  if(!(opening > 0) || !(opening < arc))
    throw Invalid_input("the notch opening must be in (0, 360/N) = (0, " + internal::decimal6(arc) +
                        ") degrees, got " + internal::decimal6(opening));
  if(!(options.depth > 0) || !(options.depth < 100)) throw Invalid_input("the notch depth must be in (0, 100)");
  const double pi = internal::leaves_pi(), rad = pi / 180;
  const double half = opening * rad / 2;
  // the tips may move off their ideal angle by at most an eighth of the free arc between notches
  const double tolerance = (std::min)(1.0 * rad, (arc - opening) * rad / 8);
  auto rounded = [](double x, double y) {
    return Point_2(parse_exact_number<FT>(internal::decimal6(x)), parse_exact_number<FT>(internal::decimal6(y)));
  };
  struct Notch { Point_2 tip; double mouth_before[2], mouth_after[2]; };
  std::vector<Notch> notches;
  for(int i = 0; i < n; ++i) {
    const Point_2 tip = internal::unit_circle_point_near<K>(2 * pi * i / n, tolerance);
    const double tx = CGAL::to_double(tip.x()), ty = CGAL::to_double(tip.y());
    const double c = std::cos(half), s = std::sin(half), d = options.depth;
    Notch k{tip, {tx + d * (c * tx + s * ty), ty + d * (-s * tx + c * ty)},
                 {tx + d * (c * tx - s * ty), ty + d * (s * tx + c * ty)}};
    notches.push_back(k);
  }
  CGAL::Polygon_2<K> p;
  for(int i = 0; i < n; ++i) {
    const Notch& k = notches[i];
    const Notch& next = notches[(i + 1) % n];
    p.push_back(rounded(k.mouth_before[0], k.mouth_before[1]));
    p.push_back(k.tip);
    p.push_back(rounded(k.mouth_after[0], k.mouth_after[1]));
    // the petal between this notch and the next: three points on a bulge
    const double a0 = std::atan2(k.mouth_after[1], k.mouth_after[0]);
    double a1 = std::atan2(next.mouth_before[1], next.mouth_before[0]);
    while(a1 <= a0) a1 += 2 * pi;
    const double r0 = std::hypot(k.mouth_after[0], k.mouth_after[1]);
    for(int j = 1; j <= 3; ++j) {
      const double a = a0 + (a1 - a0) * j / 4;
      const double r = r0 * (1 + 0.25 * std::sin(pi * j / 4)) ;
      p.push_back(rounded(r * std::cos(a), r * std::sin(a)));
    }
  }
  internal::Ring<K> ring(p.vertices_begin(), p.vertices_end());
  internal::check_simple_ring<K>(ring, "the generated leaves polygon (try fewer leaves or a smaller opening)");
  return p;
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_GENERATE_LEAVES_2_H

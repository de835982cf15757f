// SPDX-License-Identifier: GPL-3.0-or-later
// ADVERSARIAL INPUTS for the exactness benchmark: seeded families of exact polygons built so that
// the paper's floating-point method (float_pairwise in float_baselines.h) gets the bound itself
// wrong. Every vertex is exact (integers, or decimals read exactly); doubles only choose them.
//
//   concurrent_slits(seed)  "too high": a 12-gon with three thin slits arranged as a pinwheel about
//                           a point q with non-dyadic coordinates (denominator 49). One wall of
//                           each slit is exactly perpendicular to the segment from its tip to q, so
//                           the three tips' normal lines are exactly concurrent at q. A rotation
//                           about q frees the three tips at once, and no other centre does: each
//                           tip is freed by the centres of a thin wedge with q on its boundary, and
//                           the three wedges meet at q only (their sides positively span the
//                           plane there). No double is q; the float intersections of the three
//                           lines fall just outside one of the wedges, the three-tip set is lost
//                           and the float cover needs a third piece.
//   near_concurrent_slits(seed)
//                           "too low": the same polygon with its third slit moved along its
//                           outer wall by 1e-20 of the wall (exact decimals), so that its tip's
//                           normal line, perpendicular to that wall, passes beside q, on the side where no centre frees the three tips
//                           any more: the exact bound rises to 3 (unless another cover of 2
//                           exists without that set). Rounded to doubles the shift is gone;
//                           where the doubles found the three-tip set of the concurrent polygon,
//                           they find it here too, and the float bound stays 2.
//   parallel_notches(seed)  "too low" with the orientation form of the sign test (Float_sign in
//                           float_baselines.h): a square with two pairs of V-shaped notches, each pair
//                           point-symmetric (so the walls of opposite notches are exactly
//                           parallel), with coordinates in tenths. Rounded to doubles, the
//                           parallel normals stop being parallel: their lines cross far away and
//                           the float sign tests at those centres, all cancellation, accept sets
//                           that no rigid motion frees; the float cover uses them and comes out
//                           below the exact bound.
//
// concurrent_slits and parallel_notches draw their random numbers again until the polygon is
// simple, so every seed gives an input.

#ifndef DIVSEP_BENCHMARK_ADVERSARIAL_INPUTS_H
#define DIVSEP_BENCHMARK_ADVERSARIAL_INPUTS_H

#include <CGAL/Polygon_2.h>

#include <cmath>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

namespace divsep_baseline {

namespace adversarial_internal {

// a direction (x, y) of unit length turned by the angle (c, s) = (cos, sin)
inline std::pair<double, double> turned(std::pair<double, double> u, double c, double s)
{
  return {c * u.first - s * u.second, s * u.first + c * u.second};
}

inline long rounded(double x) { return static_cast<long>(std::floor(x + 0.5)); }

inline long modulo(long a, long m) { return ((a % m) + m) % m; }

} // namespace adversarial_internal

/// The `seed`-th member of the "too high" family (see the file comment): 12 vertices, integer
/// coordinates, counterclockwise; `centre` receives the concurrency point q (coordinates n / 49).
template <class K>
CGAL::Polygon_2<K> concurrent_slits(unsigned seed, typename K::Point_2* centre = nullptr)
{
  namespace I = adversarial_internal;
  typedef typename K::Point_2 Point;
  const long den = 49;
  const double tip_radius = 30, slit_length = 60, slit_width = 2, corner_radius = 110;
  const double c120 = -0.5, s120 = 0.8660254037844386, c10 = 0.984807753012208, s10 = -0.17364817766693033;
  std::mt19937 rng(seed);
  for(;;) {
    const long qx = static_cast<long>(rng() % (40 * den)) - 20 * den, qy = static_cast<long>(rng() % (40 * den)) - 20 * den;
    if(qx % 7 == 0 || qy % 7 == 0) continue; // q must not be dyadic
    const double ax = static_cast<double>(rng() % 2001) - 1000, ay = static_cast<double>(rng() % 2001) - 1000;
    const double an = std::sqrt(ax * ax + ay * ay);
    if(an < 100) continue;
    std::pair<double, double> u{ax / an, ay / an}; // from q towards the first tip
    const double x0 = double(qx) / den, y0 = double(qy) / den;
    CGAL::Polygon_2<K> a;
    bool found = true;
    for(int i = 0; i < 3 && found; ++i, u = I::turned(u, c120, s120)) {
      const auto cu = I::turned(u, c10, s10);
      a.push_back(Point(I::rounded(x0 + corner_radius * cu.first), I::rounded(y0 + corner_radius * cu.second)));
      // the tip p = q - m (da, db) / 49 with (da, db) short and primitive, pointing from p towards
      // q: p is an integer point iff qx b = qy a (mod 49) and m a = qx (mod 49)
      long da = 0, db = 0;
      double best = 2;
      for(long x = -20; x <= 20; ++x)
        for(long y = -20; y <= 20; ++y) {
          if(x * x + y * y < 25 || x % 7 == 0 || std::gcd(std::labs(x), std::labs(y)) != 1) continue;
          if(I::modulo(qx * y - qy * x, den) != 0) continue;
          const double c = (double(x) * u.first + double(y) * u.second) / std::sqrt(double(x * x + y * y));
          if(c < best) { best = c; da = x; db = y; }
        }
      if(best > -0.99) { found = false; break; } // no short direction close enough to -u for this q
      long m0 = 0;
      while(I::modulo(m0 * da - qx, den) != 0) ++m0;
      const double target = tip_radius * den / std::sqrt(double(da * da + db * db));
      const long m = m0 + den * I::rounded((target - double(m0)) / den);
      const long px = (qx - m * da) / den, py = (qy - m * db) / den;
      // the outer wall runs from the tip along perp(p - q), exactly perpendicular to q - p
      const long tx = db, ty = -da;
      const long k = (std::max)(1L, I::rounded(slit_length / std::sqrt(double(tx * tx + ty * ty))));
      const long mx = px + k * tx, my = py + k * ty;
      a.push_back(Point(mx, my));
      a.push_back(Point(px, py));
      a.push_back(Point(mx - I::rounded(slit_width * u.first), my - I::rounded(slit_width * u.second)));
    }
    if(!found || !a.is_simple() || a.orientation() != CGAL::COUNTERCLOCKWISE) continue;
    if(centre) *centre = Point(typename K::FT(qx) / typename K::FT(den), typename K::FT(qy) / typename K::FT(den));
    return a;
  }
}

/// The `seed`-th member of the "too low" slits (see the file comment): `concurrent_slits(seed)` with
/// its last three vertices (the third slit) moved by -1e-20 (mouth - tip), along the slit's wall.
template <class K>
CGAL::Polygon_2<K> near_concurrent_slits(unsigned seed)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  const CGAL::Polygon_2<K> a = concurrent_slits<K>(seed);
  FT delta(1);
  for(int i = 0; i < 20; ++i) delta /= 10;
  const typename K::Vector_2 shift = (a.vertex(10) - a.vertex(9)) * delta; // from the mouth towards the tip
  CGAL::Polygon_2<K> b;
  for(std::size_t i = 0; i < a.size(); ++i) b.push_back(i >= 9 ? Point(a.vertex(i) + shift) : a.vertex(i));
  return b;
}

/// The `seed`-th member of the "parallel notches" family (see the file comment): a square of side 6 with
/// two point-symmetric pairs of V-notches, coordinates multiples of 1/10 (exact), counterclockwise.
template <class K>
CGAL::Polygon_2<K> parallel_notches(unsigned seed)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  std::mt19937 rng(seed);
  auto tenth = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)); };
  for(;;) {
    // one notch per side, (offset of its centre, half width, depth) in tenths; sides 0 and 2, 1 and 3 symmetric
    int notch[2][3];
    for(auto& n : notch) { n[0] = tenth(-12, 12); n[1] = tenth(3, 9); n[2] = tenth(12, 25); }
    std::vector<std::pair<int, int>> pts; // in tenths, counterclockwise from (-30, -30)
    for(int side = 0; side < 4; ++side) {
      const int* n = notch[side % 2];
      // side s runs from corner c to the next; a point (t, d) on it: t along the side, d inwards
      auto at = [&](int t, int d) -> std::pair<int, int> {
        switch(side) {
          case 0: return {t, -30 + d};
          case 1: return {30 - d, t};
          case 2: return {-t, 30 - d};
          default: return {-30 + d, -t};
        }
      };
      pts.push_back(at(-30, 0));
      pts.push_back(at(n[0] - n[1], 0));
      pts.push_back(at(n[0], n[2]));
      pts.push_back(at(n[0] + n[1], 0));
    }
    CGAL::Polygon_2<K> a;
    for(const auto& p : pts) a.push_back(Point(FT(p.first) / 10, FT(p.second) / 10));
    if(!a.is_simple() || a.orientation() != CGAL::COUNTERCLOCKWISE) continue;
    return a;
  }
}

} // namespace divsep_baseline

#endif // DIVSEP_BENCHMARK_ADVERSARIAL_INPUTS_H

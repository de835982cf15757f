// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

// Exact helpers of the planners: integer floors, convex rings, Sutherland-Hodgman clipping.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_EXACT_CLIPPING_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_EXACT_CLIPPING_2_H

#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {
namespace internal {

// the largest integer <= x, exactly
template <class FT>
long floor_to_long(const FT& x)
{
  const double d = std::floor(CGAL::to_double(x));
  if(!(std::fabs(d) < 1e15)) throw std::length_error("a grid index does not fit");
  long g = static_cast<long>(d);
  while(FT(static_cast<double>(g)) > x) --g;
  while(FT(static_cast<double>(g + 1)) <= x) ++g;
  return g;
}

// a convex counter-clockwise ring without repeated or collinear vertices (empty if no area left)
template <class K>
std::vector<typename K::Point_2> cleaned(std::vector<typename K::Point_2> r)
{
  bool changed = true;
  while(changed && r.size() >= 3) {
    changed = false;
    for(std::size_t k = 0; k < r.size() && r.size() >= 3; ++k) {
      const auto& p = r[(k + r.size() - 1) % r.size()];
      const auto& q = r[(k + 1) % r.size()];
      if(r[k] == q || CGAL::orientation(p, r[k], q) == CGAL::COLLINEAR) {
        r.erase(r.begin() + static_cast<std::ptrdiff_t>(k));
        changed = true;
        --k;
      }
    }
  }
  if(r.size() < 3) r.clear();
  return r;
}

// the part of a convex ring in the closed half-plane left of a -> b (Sutherland-Hodgman), exact
template <class K>
std::vector<typename K::Point_2> clip_left(const std::vector<typename K::Point_2>& r, const typename K::Point_2& a,
                                           const typename K::Point_2& b)
{
  typedef typename K::FT FT;
  std::vector<typename K::Point_2> out;
  const typename K::Vector_2 d = b - a;
  for(std::size_t k = 0; k < r.size(); ++k) {
    const auto& p = r[k];
    const auto& q = r[(k + 1) % r.size()];
    const CGAL::Orientation op = CGAL::orientation(a, b, p), oq = CGAL::orientation(a, b, q);
    if(op != CGAL::RIGHT_TURN) out.push_back(p);
    if((op == CGAL::LEFT_TURN && oq == CGAL::RIGHT_TURN) || (op == CGAL::RIGHT_TURN && oq == CGAL::LEFT_TURN)) {
      const FT dp = CGAL::determinant(d, p - a), dq = CGAL::determinant(d, q - a);
      out.push_back(p + (q - p) * (dp / (dp - dq)));
    }
  }
  return out;
}

template <class K>
bool inside_convex(const std::vector<typename K::Point_2>& ccw, const typename K::Point_2& p)
{
  for(std::size_t k = 0; k < ccw.size(); ++k)
    if(CGAL::orientation(ccw[k], ccw[(k + 1) % ccw.size()], p) == CGAL::RIGHT_TURN) return false;
  return true;
}

template <class K>
bool all_inside_convex(const std::vector<typename K::Point_2>& ccw, const std::vector<typename K::Point_2>& ps)
{
  for(const auto& p : ps)
    if(!inside_convex<K>(ccw, p)) return false;
  return true;
}

} // namespace internal

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_EXACT_CLIPPING_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_MOTION_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_MOTION_2_H

#include <CGAL/Separation_lower_bound_2/Contact_points_2.h>

#include <CGAL/number_utils.h>

#include <cstddef>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref
An instantaneous planar rigid motion of a piece of B: a rotation about a centre
(counter-clockwise, `sign = +1`, or clockwise, `sign = -1`) or a translation in
a direction. Exact.
*/
template <class K>
struct Motion_2
{
  /// The kind of motion.
  enum class Type { rotation, translation };
  Type type;                      ///< rotation or translation
  typename K::Point_2 center;     ///< rotation centre (rotations)
  int sign;                       ///< +1 counter-clockwise, -1 clockwise (rotations)
  typename K::Vector_2 direction; ///< translation direction (translations)

  /// the rotation about `c`, counter-clockwise for `s = +1`, clockwise for `s = -1`
  static Motion_2 rotation(const typename K::Point_2& c, int s) { return Motion_2{Type::rotation, c, s, typename K::Vector_2(0, 0)}; }
  /// the translation along `d`
  static Motion_2 translation(const typename K::Vector_2& d) { return Motion_2{Type::translation, typename K::Point_2(0, 0), 0, d}; }
  bool is_rotation() const { return type == Type::rotation; } ///< a rotation (else a translation)
};

/*!
\ingroup PkgSeparationLowerBound2Ref
Sign of the first-order motion of point `p` along the normal `n` under `m`
(\ref secSLBMotions): for a rotation, `sign * sign(cross(p - c, n))`; for a
translation, `sign(n . d)`. The constraint (p, n) is satisfied iff it is >= 0.
This is the reference definition the certificate checker uses, evaluated by the
kernel's exact (filtered) predicates, independently of the arrangement code:
cross(p - c, n) has the sign of `orientation(c, p, ahead)` with `ahead = p + n`, and
n . d that of `angle(n, d)`. `ahead` may be passed in when many motions are
checked against the same constraint.
*/
template <class K>
int constraint_sign(const typename K::Point_2& p, const typename K::Vector_2& n, const Motion_2<K>& m,
                    const typename K::Point_2* ahead = nullptr)
{
  if(m.is_rotation())
    return m.sign * static_cast<int>(ahead ? CGAL::orientation(m.center, p, *ahead) : CGAL::orientation(m.center, p, p + n));
  const CGAL::Angle a = CGAL::angle(n, m.direction);
  return a == CGAL::ACUTE ? 1 : (a == CGAL::RIGHT ? 0 : -1);
}

/*!
\ingroup PkgSeparationLowerBound2Ref
True iff contact point `c` may move under `m` without entering A, to first
order: edge points need their constraint, convex points one of their two
constraints, concave points both. `ahead`, if given, holds `c.point + c.normals[k]`
for every normal k (see `constraint_sign()`).
*/
template <class K>
bool is_feasible(const Contact_point_2<K>& c, const Motion_2<K>& m, const typename K::Point_2* ahead = nullptr)
{
  const bool s0 = constraint_sign<K>(c.point, c.normals[0], m, ahead) >= 0;
  switch(c.kind) {
    case Contact_kind::edge: return s0;
    case Contact_kind::convex: return s0 || constraint_sign<K>(c.point, c.normals[1], m, ahead ? ahead + 1 : nullptr) >= 0;
    default: return s0 && constraint_sign<K>(c.point, c.normals[1], m, ahead ? ahead + 1 : nullptr) >= 0;
  }
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_MOTION_2_H

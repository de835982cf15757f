// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_EXACT_VALUE_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_EXACT_VALUE_H

#include <CGAL/Lazy_exact_nt.h>

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace internal {

// The exact value behind a number type: the exact type of a Lazy_exact_nt,
// the value itself otherwise.
template <class NT>
const NT& exact_value(const NT& x) { return x; }
template <class ET>
const ET& exact_value(const Lazy_exact_nt<ET>& x) { return x.exact(); }

template <class NT>
using Exact_value_t = std::decay_t<decltype(exact_value(std::declval<const NT&>()))>;

} // namespace internal
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_EXACT_VALUE_H

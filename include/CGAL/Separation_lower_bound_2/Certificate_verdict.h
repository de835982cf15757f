// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_CERTIFICATE_VERDICT_H
#define CGAL_SEPARATION_LOWER_BOUND_2_CERTIFICATE_VERDICT_H

#include <string>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref
What a certificate checker says, the common part of `Lower_bound_verdict` (of
`verify_lower_bound_2()`) and `Disassembly_planning_2::Plan_verdict` (of
`Disassembly_planning_2::verify_plan_2()`).
*/
struct Certificate_verdict
{
  bool valid = false;     ///< the certificate proves what it claims
  std::string problem;    ///< empty iff `valid`: the first violation found, or why the check stopped
  bool complete = false;  ///< every part of the certificate was checked
  bool stopped = false;   ///< a deadline stopped the check before it was complete
  /// Wall-clock seconds.
  struct Timings
  {
    double total = 0; ///< the whole check
  };
  Timings timings; ///< see `Timings`
};

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_CERTIFICATE_VERDICT_H

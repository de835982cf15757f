// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_TIME_LIMIT_REACHED_H
#define CGAL_DISASSEMBLY_PLANNING_2_TIME_LIMIT_REACHED_H

#include <chrono>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
Thrown by `upper_bound_2()` when `Upper_bound_options::deadline` passes before a plan is made
and verified: nothing is proven. `what()` names the stage it stopped.
*/
class Time_limit_reached : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

namespace internal {

// throws Time_limit_reached naming `stage` once `deadline` has passed
inline void check_deadline(std::chrono::steady_clock::time_point deadline, const char* stage)
{
  if(deadline != (std::chrono::steady_clock::time_point::max)() && std::chrono::steady_clock::now() >= deadline)
    throw Time_limit_reached(std::string("the time limit stopped the ") + stage);
}

} // namespace internal

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_TIME_LIMIT_REACHED_H

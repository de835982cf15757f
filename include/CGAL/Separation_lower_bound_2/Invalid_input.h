// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INVALID_INPUT_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INVALID_INPUT_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref

Thrown when user input (a file, a command-line value, a polygon handed to a
validating constructor) cannot be used. `what()` is a single line that names
the problem, suitable to be printed as it is by a command-line program.

Programming errors (violated preconditions of internal functions) are not
reported through this type but through `CGAL_precondition`.
*/
class Invalid_input : public std::runtime_error
{
public:
  /// `message`: one line naming the problem
  explicit Invalid_input(const std::string& message) : std::runtime_error(message) {}
};

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INVALID_INPUT_H

// SPDX-License-Identifier: GPL-3.0-or-later
// The verifier's word on a plan, for the tests of package 2: its problem ("" when valid), with the
// verdict's fields required to agree (and the check, which has no deadline, complete).
#ifndef DIVSEP_TEST_PLAN_VERDICT_H
#define DIVSEP_TEST_PLAN_VERDICT_H

#include <CGAL/Disassembly_planning_2/verify_plan_2.h>

#include <catch2/catch.hpp>

#include <string>

namespace divsep_test {

template <class K>
std::string problem(const CGAL::Disassembly_planning_2::Plan_2<K>& p)
{
  const CGAL::Disassembly_planning_2::Plan_verdict v = CGAL::Disassembly_planning_2::verify_plan_2(p);
  CHECK(v.valid == v.problem.empty());
  CHECK(v.complete);
  CHECK_FALSE(v.stopped);
  return v.problem;
}

} // namespace divsep_test

#endif // DIVSEP_TEST_PLAN_VERDICT_H

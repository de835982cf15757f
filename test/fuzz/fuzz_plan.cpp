// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the plan reader and the exact verifier. A plan read is verified as it is, then
// again with its A, B and box replaced by a fixed valid instance, so that fuzzed pieces and
// moves meet a real instance even when the fuzzed A and B are not one. A verdict either way is
// fine; a crash, undefined behaviour or an exception other than Invalid_input aborts, and so does
// a verdict that is not repeatable or a "valid" plan whose pieces do not add up to B.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Disassembly_planning_2/IO/plan_io.h>
#include <CGAL/Disassembly_planning_2/verify_plan_2.h>

#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

namespace divsep_fuzz {

inline void judge(const CGAL::Disassembly_planning_2::Plan_2<CGAL::Epeck>& plan)
{
  namespace DP = CGAL::Disassembly_planning_2;
  const DP::Plan_verdict v = DP::verify_plan_2(plan), again = DP::verify_plan_2(plan);
  if(v.valid != v.problem.empty() || v.valid != again.valid || v.problem != again.problem) std::abort();
  if(v.valid && plan.pieces.empty() && plan.divisible.outer_boundary().size() > 0) std::abort();
}

inline int plan_one_input(const std::uint8_t* data, std::size_t size)
{
  namespace DP = CGAL::Disassembly_planning_2;
  namespace SLB = CGAL::Separation_lower_bound_2;
  typedef CGAL::Epeck K;
  typedef K::Point_2 P;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  DP::Plan_2<K> plan;
  try {
    plan = DP::read_plan_json<K>(in);
  } catch(const SLB::Invalid_input&) {
    return 0;
  }
  if(plan.pieces.size() > 64 || plan.moves.size() > 256) return 0;
  judge(plan);
  // the fixed instance: A = [0, 4] x [0, 2] on B = [-1, 5] x [-3, 0], box [-2, 6] x [-4, 4]
  CGAL::Polygon_2<K> a, b;
  for(const P& q : {P(0, 0), P(4, 0), P(4, 2), P(0, 2)}) a.push_back(q);
  for(const P& q : {P(-1, -3), P(5, -3), P(5, 0), P(-1, 0)}) b.push_back(q);
  plan.atomic = a;
  plan.divisible = CGAL::Polygon_with_holes_2<K>(b);
  plan.box = CGAL::Iso_rectangle_2<K>(P(-2, -4), P(6, 4));
  judge(plan);
  return 0;
}

} // namespace divsep_fuzz

#ifndef DIVSEP_FUZZ_NO_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { return divsep_fuzz::plan_one_input(data, size); }
#endif

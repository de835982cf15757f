// SPDX-License-Identifier: GPL-3.0-or-later
// Goal: an upper bound on the mammoth (default) or the instance given: B cut into pieces with
// a complete disassembly plan (the paper's Algorithm 1, exactly, with the grouping that makes
// the fewest pieces: its Algorithm 2, directional peeling, path peeling, merging), checked by
// the verifier.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Disassembly_planning_2.h>
#include <CGAL/Separation_lower_bound_2.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
namespace SLB = CGAL::Separation_lower_bound_2;
namespace DP = CGAL::Disassembly_planning_2;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : DIVSEP_DATA_DIR "/mammoth.wkt";
  try {
    const SLB::Interlocked_pair_2<K> pair = SLB::read_interlocked_pair_wkt_file<K>(file);
    const DP::Upper_bound_2<K> ub = DP::upper_bound_2(pair); // plans, then verifies (throws if not valid)
    const DP::Plan_verdict check = DP::verify_plan_2(ub.plan); // the certificate alone, once more
    std::cout << file << ": ";
    if(ub.decomposition.cells.empty()) // (the peels and the path stages took all of B)
      std::cout << "no grid plan: the stages before it took all of B\n";
    else
      std::cout << ub.decomposition.cells.size() << " convex polygons, " << ub.transit_squares.size()
                << " transit squares, grid width " << SLB::to_exact_string(ub.grid.width) << "\n";
    std::cout << "grouping " << DP::to_string(ub.grouping) << " (" << ub.pieces_without_grouping << " pieces without)\n"
              << "upper bound " << ub.pieces() << " pieces, " << ub.moves() << " moves, valid: " << (check.valid ? "yes" : "no")
              << " (" << check.timings.total << " s)\n";
    return check.valid ? 0 : 1;
  } catch(const SLB::Invalid_input& e) {
    std::cerr << "invalid input: " << e.what() << "\n";
    return 1;
  }
}

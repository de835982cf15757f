// SPDX-License-Identifier: GPL-3.0-or-later
// Goal: the lower bound by the linear-algebraic method (paper Section II-B): the twist rows
// M = N J, their great circles on the sphere, the bound with its twists, checked exactly.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
namespace SLB = CGAL::Separation_lower_bound_2;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : DIVSEP_DATA_DIR "/four_notch.wkt";
  try {
    SLB::Interlocked_pair_2<K> pair = SLB::read_interlocked_pair_wkt_file<K>(file);
    SLB::Lower_bound_options options;
    options.engine = SLB::Candidate_engine::cone_arrangement;
    SLB::Lower_bound_2<K> lb = SLB::compute_lower_bound_2(pair, options);
    const std::string problem = SLB::verify_lower_bound_2(lb).problem;
    std::cout << file << ": " << SLB::twist_matrix(lb.contacts).size() << " rows, " << lb.lines << " great circles, "
              << lb.arrangement_vertices << " vertices on the sphere; B needs at least " << lb.lower_bound
              << " pieces, certificate " << (problem.empty() ? "valid" : "INVALID: " + problem) << "\n";
    for(std::size_t s : lb.cover.cover) {
      const K::Vector_3 u = SLB::twist_of(lb.maximal_motions[s]);  // (vx, vy, w), w > 0 counter-clockwise
      std::cout << "  " << lb.maximal_sets[s].count() << " contacts move with the twist (" << SLB::to_exact_string(u.x())
                << ", " << SLB::to_exact_string(u.y()) << ", " << SLB::to_exact_string(u.z()) << ")\n";
    }
    return problem.empty() ? 0 : 3;
  } catch(const SLB::Invalid_input& e) {
    std::cerr << "invalid input: " << e.what() << "\n";
    return 1;
  }
}

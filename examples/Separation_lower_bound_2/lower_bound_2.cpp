// SPDX-License-Identifier: GPL-3.0-or-later
// Goal: a proven lower bound on the number of pieces the ice must be cut into to free the
// mammoth (default) or the instance given, with its certificate checked exactly.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
namespace SLB = CGAL::Separation_lower_bound_2;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : DIVSEP_DATA_DIR "/mammoth.wkt";
  try {
    SLB::Interlocked_pair_2<K> pair = SLB::read_interlocked_pair_wkt_file<K>(file);
    SLB::Lower_bound_2<K> lb = SLB::compute_lower_bound_2(pair);  // strong model, K = 3, exact cover
    const std::string problem = SLB::verify_lower_bound_2(lb).problem;
    std::cout << file << ": B needs at least " << lb.lower_bound << " pieces ("
              << (lb.cover.optimal ? "exact minimum cover" : "proven bound") << ", "
              << lb.maximal_sets.size() << " maximal sets, certificate "
              << (problem.empty() ? "valid" : "INVALID: " + problem) << ")\n";
    for(std::size_t s : lb.cover.cover) {
      const SLB::Motion_2<K>& m = lb.maximal_motions[s];
      if(m.is_rotation())
        std::cout << "  " << lb.maximal_sets[s].count() << " contacts rotate " << (m.sign > 0 ? "ccw" : "cw")
                  << " about (" << SLB::to_exact_string(m.center.x()) << ", " << SLB::to_exact_string(m.center.y()) << ")\n";
      else
        std::cout << "  " << lb.maximal_sets[s].count() << " contacts translate along ("
                  << SLB::to_exact_string(m.direction.x()) << ", " << SLB::to_exact_string(m.direction.y()) << ")\n";
    }
    return problem.empty() ? 0 : 3;
  } catch(const SLB::Invalid_input& e) {
    std::cerr << "invalid input: " << e.what() << "\n";
    return 1;
  }
}

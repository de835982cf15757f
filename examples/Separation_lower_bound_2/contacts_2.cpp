// SPDX-License-Identifier: GPL-3.0-or-later
// Goal: read an interlocked pair (a mammoth frozen in ice by default), find where the
// divisible ice touches the atomic mammoth, and classify the sampled contact points.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
namespace SLB = CGAL::Separation_lower_bound_2;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : DIVSEP_DATA_DIR "/mammoth.wkt";
  try {
    SLB::Interlocked_pair_2<K> pair = SLB::read_interlocked_pair_wkt_file<K>(file);
    auto points = SLB::sample_contact_points(pair, 3, SLB::Vertex_model::strong);
    int kinds[3] = {0, 0, 0};
    for(const auto& c : points) ++kinds[static_cast<int>(c.kind)];
    std::cout << file << ": A has " << pair.atomic().size() << " vertices, "
              << pair.contacts().segments.size() << " contact segments, "
              << points.size() << " contact points (" << kinds[0] << " edge, "
              << kinds[1] << " convex, " << kinds[2] << " concave)\n";
  } catch(const SLB::Invalid_input& e) {
    std::cerr << "invalid input: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

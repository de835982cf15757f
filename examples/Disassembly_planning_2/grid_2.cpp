// SPDX-License-Identifier: GPL-3.0-or-later
// Goal: the first stages of the upper bound on the mammoth (default) or the instance given:
// box - A cut into convex cells, their transit squares, and the grid width, all exact.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Disassembly_planning_2.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/bounding_box.h>

#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
namespace SLB = CGAL::Separation_lower_bound_2;
namespace DP = CGAL::Disassembly_planning_2;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : DIVSEP_DATA_DIR "/mammoth.wkt";
  try {
    const SLB::Interlocked_pair_2<K> pair = SLB::read_interlocked_pair_wkt_file<K>(file);
    std::vector<K::Point_2> pts(pair.atomic().vertices_begin(), pair.atomic().vertices_end());
    pts.insert(pts.end(), pair.divisible().outer_boundary().vertices_begin(), pair.divisible().outer_boundary().vertices_end());
    const K::Iso_rectangle_2 box = CGAL::bounding_box(pts.begin(), pts.end()); // around A and B
    const DP::Convex_decomposition_2<K> cells = DP::convex_decomposition_2(pair, box);
    const auto squares = DP::transit_squares_2(cells, box);
    const auto grid = DP::grid_2<K>(cells.cells.size(), squares);
    std::cout << file << ": " << cells.cells.size() << " convex cells (from " << cells.triangles << " triangles), "
              << squares.size() << " transit squares, grid width "
              << (grid ? SLB::to_exact_string(grid->width) : std::string("none (a cell cannot reach the exit)")) << "\n";
    return grid ? 0 : 1;
  } catch(const SLB::Invalid_input& e) {
    std::cerr << "invalid input: " << e.what() << "\n";
    return 1;
  }
}

// SPDX-License-Identifier: GPL-3.0-or-later
// Goal: one piece, its configuration-space obstacles and its escape path. A is the bundled
// cavity shape; the piece is the wedge of its pocket under the left wall (the triangle between
// the pocket's lower left corner, the corner of the mouth above it, and the point below that
// corner): no move along an axis takes it out, a path of two moves does. The path is checked
// as a plan by the verifier.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Disassembly_planning_2.h>
#include <CGAL/Separation_lower_bound_2.h>

#include <iostream>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef K::Point_2 Point;
namespace SLB = CGAL::Separation_lower_bound_2;
namespace DP = CGAL::Disassembly_planning_2;

int main()
{
  const CGAL::Polygon_2<K> a = SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_DATA_DIR "/cavity.wkt").atomic();
  const Point wedge_points[] = {Point(2, 3), Point(3, 3), Point(3, 8)}; // the pocket's corner (2, 3), the mouth's corner (3, 8)
  const CGAL::Polygon_2<K> wedge(wedge_points, wedge_points + 3);
  const SLB::Interlocked_pair_2<K> pair(a, CGAL::Polygon_with_holes_2<K>(wedge));
  const CGAL::Iso_rectangle_2<K> box = DP::planning_box_2(pair);
  // the obstacles: A in triangles; the translations: beyond the frame the wedge is out of the box
  const DP::Translation_space_2<K> space({wedge}, DP::convex_parts_2(a), box);
  std::cout << space.forbidden().size() << " forbidden convex regions, " << space.free_triangles().size() << " free triangles\n";
  const auto path = space.escape_path();
  if(!path) return 1;
  DP::Plan_2<K> plan{a, pair.divisible(), box, {{0, {wedge}}}, {}};
  std::cout << "escape path:";
  for(const Point& t : *path) std::cout << " (" << t << ")";
  for(const K::Vector_2& m : DP::Translation_space_2<K>::moves_of(*path)) plan.moves.push_back({0, m});
  const DP::Plan_verdict v = DP::verify_plan_2(plan);
  std::cout << "\n" << plan.moves.size() << " moves, valid: " << (v.valid ? "yes" : "no: " + v.problem) << "\n";
  return v.valid && plan.moves.size() >= 2 ? 0 : 1;
}

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_IO_DECOMPOSITION_SVG_H
#define CGAL_DISASSEMBLY_PLANNING_2_IO_DECOMPOSITION_SVG_H

#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Disassembly_planning_2/Transit_square_2.h>
#include <CGAL/Separation_lower_bound_2/IO/SVG.h>

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
SVG figure in the spirit of the paper's Fig. 7-8: the convex cells of box - A (full ones
shaded), A, and the transit squares of the grid's spanning tree (each square in the cell it
enters, its mirror dashed), the tree's smallest square in red. The view holds the box and every
square shown (the exit squares reach beyond the box). Display only, in `double`.
*/
template <class K>
void write_decomposition_svg(std::ostream& os, const Separation_lower_bound_2::Interlocked_pair_2<K>& pair,
                             const CGAL::Iso_rectangle_2<K>& box, const Convex_decomposition_2<K>& d,
                             const std::vector<Transit_square_2<K>>& squares, const Grid_2<K>* grid,
                             const std::string& title, double width_px = 800)
{
  using Separation_lower_bound_2::internal::to_double_ring;
  typedef std::vector<std::pair<double, double>> Ring;
  std::vector<std::size_t> shown;
  if(grid) shown = grid->tree;
  // the view: the box and every square shown (exit squares lie outside the box)
  CGAL::Bbox_2 b = box.bbox();
  for(std::size_t k : shown)
    for(const auto* q : {&squares[k].square, &squares[k].mirror})
      for(const auto& p : *q) b += p.bbox();
  const double border = 0.03 * (std::max)(b.xmax() - b.xmin(), b.ymax() - b.ymin());
  Separation_lower_bound_2::Svg_canvas svg(b.xmin() - border, b.ymin() - border, b.xmax() + border, b.ymax() + border, width_px, 56);
  for(const auto& c : d.cells) svg.rings({to_double_ring(c.polygon)}, c.full ? "#dcebf7" : "#ffffff", "#6c9ec4", 0.8);
  svg.rings({to_double_ring(pair.atomic())}, "#9e9e9e", "#424242", 1.2);
  auto ring_of = [](const std::array<typename K::Point_2, 4>& q) {
    Ring r;
    for(const auto& p : q) r.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
    return r;
  };
  std::size_t smallest = shown.empty() ? 0 : shown.front();
  for(std::size_t k : shown)
    if(squares[k].axis_aligned_side < squares[smallest].axis_aligned_side) smallest = k;
  for(std::size_t k : shown) {
    const bool red = k == smallest;
    svg.rings({ring_of(squares[k].square)}, red ? "#ef9a9a" : "#c8e6c9", red ? "#c62828" : "#2e7d32", 0.9, "fill-opacity=\"0.7\"");
    svg.rings({ring_of(squares[k].mirror)}, "none", red ? "#c62828" : "#2e7d32", 0.7, "stroke-dasharray=\"3 2\"");
  }
  svg.label(16, 22, title, 14, "#111", "bold");
  std::string sub = std::to_string(d.cells.size()) + " convex cells (from " + std::to_string(d.triangles) + " triangles), " +
                    std::to_string(squares.size()) + " transit squares";
  if(grid) {
    char w[64];
    std::snprintf(w, sizeof w, "%.4g", CGAL::to_double(grid->width));
    sub += "; grid width ~" + std::string(w) + " (half the red square)";
  }
  svg.label(16, 40, sub, 12);
  svg.write(os);
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_IO_DECOMPOSITION_SVG_H

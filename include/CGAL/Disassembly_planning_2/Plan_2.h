// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_PLAN_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_PLAN_2_H

#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
A piece of B: the union of convex, counter-clockwise parts with pairwise disjoint
interiors. Pieces move rigidly by translations.
*/
template <class K>
struct Piece_2
{
  std::size_t id;                          ///< its name in the plan's moves
  std::vector<CGAL::Polygon_2<K>> parts;   ///< convex, counter-clockwise, exact
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
One step of a plan: `piece` is translated by `translation`, along the straight segment.
*/
template <class K>
struct Move_2
{
  std::size_t piece;
  typename K::Vector_2 translation;
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
A disassembly plan (DESIGN §6, "divsep-plan-1"): the atomic polygon A (fixed), the
divisible polygon B, the axis-aligned box, B cut into pieces, and the moves executed in
order. A piece is gone once all its parts lie in one closed half-plane beyond a side of
the box. `verify_plan_2()` decides whether a plan is valid.
*/
template <class K>
struct Plan_2
{
  CGAL::Polygon_2<K> atomic;
  CGAL::Polygon_with_holes_2<K> divisible;
  CGAL::Iso_rectangle_2<K> box;
  std::vector<Piece_2<K>> pieces;
  std::vector<Move_2<K>> moves;
};

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_PLAN_2_H

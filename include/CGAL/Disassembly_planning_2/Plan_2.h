// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_PLAN_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_PLAN_2_H

#include <CGAL/Separation_lower_bound_2/Certificate_verdict.h>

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
  std::size_t piece;                ///< the id of the piece that moves
  typename K::Vector_2 translation; ///< where it moves
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
A disassembly plan (\ref secDPPlanSemantics; its file format "divsep-plan-1",
\ref secDPFormat): the atomic polygon A (fixed), the divisible polygon B, the axis-aligned box, B cut into pieces, and the moves executed in
order. A piece is gone once all its parts lie in one closed half-plane beyond a side of
the box. `verify_plan_2()` decides whether a plan is valid.
*/
template <class K>
struct Plan_2
{
  CGAL::Polygon_2<K> atomic;               ///< A, fixed
  CGAL::Polygon_with_holes_2<K> divisible; ///< B
  CGAL::Iso_rectangle_2<K> box;            ///< pieces beyond its sides are gone
  std::vector<Piece_2<K>> pieces;          ///< B cut into pieces
  std::vector<Move_2<K>> moves;            ///< executed in order
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
The verdict of `verify_plan_2()`: `valid`, or the first violation found, in words. Without a
deadline `complete` is true and `stopped` false once it returns; a check stopped by its deadline
is `stopped`, neither `complete` nor `valid`.
*/
struct Plan_verdict : Separation_lower_bound_2::Certificate_verdict
{
  std::size_t pieces = 0; ///< pieces of the plan
  std::size_t parts = 0;  ///< convex parts read (up to the first violation)
  std::size_t moves = 0;  ///< moves of the plan
};

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_PLAN_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_H

/*!
\file Disassembly_planning_2.h
Includes the whole of package 2, `Disassembly_planning_2` (it includes package 1,
`Separation_lower_bound_2`, never the reverse): the plan and its exact verifier, the planner
`upper_bound_2()` and its stages (the planning box, the convex decomposition of box - A, the
transit squares and the grid, the cell grid and grouped cells, directional peeling, the
translation space of a piece and path peeling, merging),
the "divsep-plan-1" JSON and the figures.
*/

#include <CGAL/Disassembly_planning_2/Cell_grid_2.h>
#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Disassembly_planning_2/Grid_grouping_2.h>
#include <CGAL/Disassembly_planning_2/Outer_simplification_2.h>
#include <CGAL/Disassembly_planning_2/Path_peeling_2.h>
#include <CGAL/Disassembly_planning_2/Peeling_2.h>
#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Disassembly_planning_2/Transit_square_2.h>
#include <CGAL/Disassembly_planning_2/Translation_space_2.h>
#include <CGAL/Disassembly_planning_2/Upper_bound_result_2.h>
#include <CGAL/Disassembly_planning_2/merge_pieces_2.h>
#include <CGAL/Disassembly_planning_2/planning_box_2.h>
#include <CGAL/Disassembly_planning_2/upper_bound_2.h>
#include <CGAL/Disassembly_planning_2/verify_plan_2.h>
#include <CGAL/Disassembly_planning_2/IO/decomposition_svg.h>
#include <CGAL/Disassembly_planning_2/IO/plan_io.h>
#include <CGAL/Disassembly_planning_2/IO/plan_svg.h>

#endif // CGAL_DISASSEMBLY_PLANNING_2_H

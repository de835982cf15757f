// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.
//
// Package 2, Disassembly_planning_2 (namespace CGAL::Disassembly_planning_2): the upper bound.
// It includes package 1 (Separation_lower_bound_2), never the reverse: the planner
// (upper_bound_2.h), the plan (Plan_2.h), its exact verifier (verify_plan_2.h), the
// "divsep-plan-1" JSON (IO/plan_io.h), the convex decomposition of box - A
// (Convex_decomposition_2.h), its transit squares and grid (Transit_square_2.h), and figures
// (IO/decomposition_svg.h, IO/plan_svg.h).

#ifndef CGAL_DISASSEMBLY_PLANNING_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_H

#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Disassembly_planning_2/Transit_square_2.h>
#include <CGAL/Disassembly_planning_2/upper_bound_2.h>
#include <CGAL/Disassembly_planning_2/verify_plan_2.h>
#include <CGAL/Disassembly_planning_2/IO/decomposition_svg.h>
#include <CGAL/Disassembly_planning_2/IO/plan_io.h>
#include <CGAL/Disassembly_planning_2/IO/plan_svg.h>

#endif // CGAL_DISASSEMBLY_PLANNING_2_H

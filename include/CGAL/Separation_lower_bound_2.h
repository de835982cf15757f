// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_H

/*!
\file Separation_lower_bound_2.h
Includes the whole of package 1, `Separation_lower_bound_2`: the exact input model (an atomic
polygon interlocked with a divisible one), contacts and contact points, motions, the two
lower-bound methods (the normal-line walk and arrangement, the twist-cone arrangement), the
set cover, `compute_lower_bound_2()` with its checker, exact WKT and JSON input and output,
the Theorem 3 shape generator and the SVG figures.
*/

#include <CGAL/Separation_lower_bound_2/Bitset.h>
#include <CGAL/Separation_lower_bound_2/Candidate_motions_2.h>
#include <CGAL/Separation_lower_bound_2/Certificate_verdict.h>
#include <CGAL/Separation_lower_bound_2/Contact_points_2.h>
#include <CGAL/Separation_lower_bound_2/Contacts_2.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/Maximal_family_2.h>
#include <CGAL/Separation_lower_bound_2/Motion_2.h>
#include <CGAL/Separation_lower_bound_2/Normal_line_arrangement_2.h>
#include <CGAL/Separation_lower_bound_2/Normal_line_walk_2.h>
#include <CGAL/Separation_lower_bound_2/Set_cover.h>
#include <CGAL/Separation_lower_bound_2/Set_cover_reduction.h>
#include <CGAL/Separation_lower_bound_2/Twist_cone_arrangement_2.h>
#include <CGAL/Separation_lower_bound_2/generate_leaves_2.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/verify_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/IO/JSON.h>
#include <CGAL/Separation_lower_bound_2/IO/SVG.h>
#include <CGAL/Separation_lower_bound_2/IO/WKT.h>
#include <CGAL/Separation_lower_bound_2/IO/exact_number_io.h>
#include <CGAL/Separation_lower_bound_2/IO/lower_bound_io.h>

#endif // CGAL_SEPARATION_LOWER_BOUND_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_H

/*!
\file Separation_lower_bound_2.h
Includes the whole of package 1, `Separation_lower_bound_2`: the exact input
model (an atomic polygon interlocked with a divisible one), exact WKT reading
and writing, contacts and their classification, the Theorem 3 shape generator
and the SVG figures.
*/

#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/exact_number_io.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Contacts_2.h>
#include <CGAL/Separation_lower_bound_2/Contact_points_2.h>
#include <CGAL/Separation_lower_bound_2/generate_leaves_2.h>
#include <CGAL/Separation_lower_bound_2/IO/WKT.h>
#include <CGAL/Separation_lower_bound_2/IO/SVG.h>

#endif // CGAL_SEPARATION_LOWER_BOUND_2_H

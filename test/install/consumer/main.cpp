// SPDX-License-Identifier: GPL-3.0-or-later
// Uses the installed headers: prints 1/10, read exactly from "0.1".
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2/IO/exact_number_io.h>
#include <iostream>
int main() { std::cout << CGAL::Separation_lower_bound_2::to_exact_string(CGAL::Separation_lower_bound_2::parse_exact_number<CGAL::Epeck::FT>("0.1")) << "\n"; }

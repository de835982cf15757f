// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_IO_PLAN_IO_H
#define CGAL_DISASSEMBLY_PLANNING_2_IO_PLAN_IO_H

#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Separation_lower_bound_2/IO/JSON.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/IO/exact_number_io.h>

// Boost 1.74's property_tree includes the deprecated <boost/bind.hpp>, which prints a
// #pragma message unless the old global placeholders are asked for explicitly: asked for here,
// for that include only (the macro does not outlive it)
#if !defined(BOOST_BIND_HPP_INCLUDED) && !defined(BOOST_BIND_GLOBAL_PLACEHOLDERS)
#define BOOST_BIND_GLOBAL_PLACEHOLDERS
#define CGAL_DISASSEMBLY_PLANNING_2_BIND_PLACEHOLDERS_ASKED
#endif
#include <boost/property_tree/json_parser.hpp>
#ifdef CGAL_DISASSEMBLY_PLANNING_2_BIND_PLACEHOLDERS_ASKED
#undef BOOST_BIND_GLOBAL_PLACEHOLDERS
#undef CGAL_DISASSEMBLY_PLANNING_2_BIND_PLACEHOLDERS_ASKED
#endif
#include <boost/property_tree/ptree.hpp>

#include <charconv>
#include <cstddef>
#include <system_error>
#include <fstream>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

namespace internal {

namespace pt = boost::property_tree;
using Separation_lower_bound_2::Invalid_input;

inline const pt::ptree& child(const pt::ptree& t, const std::string& key, const std::string& where)
{
  const auto c = t.get_child_optional(key);
  if(!c) throw Invalid_input("plan: " + where + " has no \"" + key + "\"");
  return *c;
}

template <class K>
typename K::Point_2 point(const pt::ptree& t, const std::string& where)
{
  std::vector<typename K::FT> xy;
  for(const auto& c : t) {
    if(!c.first.empty() || !c.second.empty()) throw Invalid_input("plan: " + where + " is not a pair of numbers");
    try {
      xy.push_back(Separation_lower_bound_2::parse_exact_number<typename K::FT>(c.second.data()));
    } catch(const Invalid_input& e) {
      throw Invalid_input("plan: " + where + ": " + e.what());
    }
  }
  if(xy.size() != 2) throw Invalid_input("plan: " + where + " is not a pair of numbers");
  return typename K::Point_2(xy[0], xy[1]);
}

template <class K>
CGAL::Polygon_2<K> ring(const pt::ptree& t, const std::string& where)
{
  CGAL::Polygon_2<K> p;
  std::size_t i = 0;
  for(const auto& c : t) p.push_back(point<K>(c.second, where + ", point " + std::to_string(i++)));
  if(p.size() == 0) throw Invalid_input("plan: " + where + " is not a list of points");
  return p;
}

inline std::size_t index_of(const pt::ptree& t, const std::string& key, const std::string& where)
{
  const std::string s = child(t, key, where).data();
  unsigned long long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v); // digits only, no sign, no overflow
  if(s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size()) throw Invalid_input("plan: " + where + ": \"" + key + "\" is not a non-negative integer");
  return static_cast<std::size_t>(v);
}

template <class K>
void write_ring(std::ostream& os, const CGAL::Polygon_2<K>& p)
{
  os << "[";
  for(auto v = p.vertices_begin(); v != p.vertices_end(); ++v) os << (v == p.vertices_begin() ? "" : ",") << Separation_lower_bound_2::JSON::pair(*v);
  os << "]";
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
Reads a plan in the format "divsep-plan-1" (\ref secDPFormat). Numbers may be JSON strings
("12", "-3/7", "0.1") or JSON numbers; both are read exactly.

\throws Separation_lower_bound_2::Invalid_input naming the first problem: malformed JSON,
another format, a missing field, a point that is not a pair of exact numbers.
*/
template <class K>
Plan_2<K> read_plan_json(std::istream& is)
{
  namespace pt = boost::property_tree;
  pt::ptree t;
  try {
    pt::read_json(is, t);
  } catch(const pt::json_parser_error& e) {
    throw Separation_lower_bound_2::Invalid_input("plan: not JSON: " + e.message() + " at line " + std::to_string(e.line()));
  }
  const std::string format = t.get<std::string>("format", "");
  if(format != "divsep-plan-1") throw Separation_lower_bound_2::Invalid_input("plan: the format is \"" + format + "\", not \"divsep-plan-1\"");
  Plan_2<K> plan;
  plan.atomic = internal::ring<K>(internal::child(t, "atomic", "the plan"), "atomic");
  const auto& b = internal::child(t, "divisible", "the plan");
  plan.divisible = CGAL::Polygon_with_holes_2<K>(internal::ring<K>(internal::child(b, "outer", "divisible"), "divisible outer ring"));
  if(const auto holes = b.get_child_optional("holes")) {
    std::size_t h = 0;
    for(const auto& c : *holes) plan.divisible.add_hole(internal::ring<K>(c.second, "divisible hole " + std::to_string(h++)));
  }
  std::vector<typename K::Point_2> corners;
  for(const auto& c : internal::child(t, "box", "the plan")) corners.push_back(internal::point<K>(c.second, "a box corner"));
  if(corners.size() != 2) throw Separation_lower_bound_2::Invalid_input("plan: \"box\" must be [[xmin, ymin], [xmax, ymax]]");
  plan.box = CGAL::Iso_rectangle_2<K>(corners[0], corners[1]);
  std::size_t i = 0;
  for(const auto& c : internal::child(t, "pieces", "the plan")) {
    const std::string where = "piece " + std::to_string(i++);
    Piece_2<K> piece{internal::index_of(c.second, "id", where), {}};
    std::size_t j = 0;
    for(const auto& part : internal::child(c.second, "parts", where))
      piece.parts.push_back(internal::ring<K>(part.second, where + ", part " + std::to_string(j++)));
    plan.pieces.push_back(std::move(piece));
  }
  i = 0;
  for(const auto& c : internal::child(t, "moves", "the plan")) {
    const std::string where = "move " + std::to_string(i++);
    const typename K::Point_2 d = internal::point<K>(internal::child(c.second, "translation", where), where + ", translation");
    plan.moves.push_back({internal::index_of(c.second, "piece", where), d - CGAL::ORIGIN});
  }
  return plan;
}

/// Reads the file `path` with `read_plan_json()`.
template <class K>
Plan_2<K> read_plan_json_file(const std::string& path)
{
  std::ifstream in(path);
  if(!in) throw Separation_lower_bound_2::Invalid_input("cannot open '" + path + "'");
  return read_plan_json<K>(in);
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
Writes a plan in the format "divsep-plan-1", every number an exact rational string.
*/
template <class K>
void write_plan_json(std::ostream& os, const Plan_2<K>& plan)
{
  using Separation_lower_bound_2::JSON::pair;
  os << "{\n  \"format\": \"divsep-plan-1\",\n  \"atomic\": ";
  internal::write_ring(os, plan.atomic);
  os << ",\n  \"divisible\": {\"outer\": ";
  internal::write_ring(os, plan.divisible.outer_boundary());
  os << ", \"holes\": [";
  for(auto h = plan.divisible.holes_begin(); h != plan.divisible.holes_end(); ++h) {
    os << (h == plan.divisible.holes_begin() ? "" : ",");
    internal::write_ring(os, *h);
  }
  os << "]},\n  \"box\": [" << pair(plan.box.min()) << "," << pair(plan.box.max()) << "],\n  \"pieces\": [";
  for(std::size_t i = 0; i < plan.pieces.size(); ++i) {
    os << (i ? "," : "") << "\n    {\"id\": " << plan.pieces[i].id << ", \"parts\": [";
    for(std::size_t j = 0; j < plan.pieces[i].parts.size(); ++j) {
      os << (j ? "," : "");
      internal::write_ring(os, plan.pieces[i].parts[j]);
    }
    os << "]}";
  }
  os << "\n  ],\n  \"moves\": [";
  for(std::size_t m = 0; m < plan.moves.size(); ++m)
    os << (m ? "," : "") << "\n    {\"piece\": " << plan.moves[m].piece << ", \"translation\": " << pair(plan.moves[m].translation) << "}";
  os << "\n  ]\n}\n";
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_IO_PLAN_IO_H

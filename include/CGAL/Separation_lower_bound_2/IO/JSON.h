// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_IO_JSON_H
#define CGAL_SEPARATION_LOWER_BOUND_2_IO_JSON_H

#include <CGAL/Separation_lower_bound_2/Contact_points_2.h>
#include <CGAL/Separation_lower_bound_2/IO/exact_number_io.h>

#include <CGAL/Polygon_2.h>

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/// \ingroup PkgSeparationLowerBound2Ref
/// JSON helpers for the stable divsep formats (\ref secSLBFormat, \ref secDPFormat): rationals are JSON strings `"n/d"`.
namespace JSON {

/// `s` as a JSON string literal.
inline std::string quote(const std::string& s)
{
  std::string r = "\"";
  for(char c : s) {
    switch(c) {
      case '"': r += "\\\""; break;
      case '\\': r += "\\\\"; break;
      case '\n': r += "\\n"; break;
      case '\t': r += "\\t"; break;
      default:
        if(static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(c));
          r += buf;
        } else {
          r += c;
        }
    }
  }
  return r + "\"";
}

/// An exact number as a JSON string: `"12"`, `"-3/7"`.
template <class FT>
std::string number(const FT& x) { return quote(to_exact_string(x)); }

/// A point or vector as `["x","y"]`.
template <class P>
std::string pair(const P& p) { return "[" + number(p.x()) + "," + number(p.y()) + "]"; }

/// A ring as `[["x","y"],...]` (not closed).
template <class Range>
std::string ring(const Range& points)
{
  std::string r = "[";
  bool first = true;
  for(const auto& p : points) {
    if(!first) r += ",";
    first = false;
    r += pair(p);
  }
  return r + "]";
}

/// One contact point as in "divsep-lower-bound-1": `{"id","point","kind","normals"}`.
template <class K>
std::string contact(const Contact_point_2<K>& c)
{
  std::string r = "{\"id\":" + std::to_string(c.id) + ",\"point\":" + pair(c.point) + ",\"kind\":" +
                  quote(to_string(c.kind)) + ",\"normals\":[";
  for(std::size_t i = 0; i < c.normals.size(); ++i) r += (i ? "," : "") + pair(c.normals[i]);
  return r + "]}";
}

/// All contact points, one per line, as a JSON array.
template <class K>
void write_contacts(std::ostream& os, const std::vector<Contact_point_2<K>>& points, const std::string& indent = "  ")
{
  os << "[";
  for(std::size_t i = 0; i < points.size(); ++i) os << (i ? "," : "") << "\n" << indent << "  " << contact(points[i]);
  os << "\n" << indent << "]";
}

} // namespace JSON
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_IO_JSON_H

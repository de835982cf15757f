// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_IO_WKT_H
#define CGAL_SEPARATION_LOWER_BOUND_2_IO_WKT_H

#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/IO/exact_number_io.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <cctype>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace internal {

// A small recursive-descent WKT reader whose numbers go through parse_exact_number()
// (CGAL's own WKT reader rounds through double).
template <class K>
class Wkt_parser
{
public:
  typedef typename K::Point_2 Point_2;
  typedef std::vector<Point_2> Ring;
  typedef std::vector<Ring> Polygon_rings;

  explicit Wkt_parser(const std::string& text) : m_text(text) {}

  std::vector<Polygon_rings> parse()
  {
    check_is_text();
    skip_space();
    if(m_pos == m_text.size()) throw Invalid_input("empty input: expected a POLYGON or MULTIPOLYGON in WKT");
    const std::size_t word_pos = m_pos;
    const std::string word = read_word();
    if(word.empty()) fail_at(word_pos, "expected POLYGON or MULTIPOLYGON");
    std::vector<Polygon_rings> result;
    skip_space();
    const std::string next = peek_word();
    if(iequals(next, "EMPTY")) fail_at(m_pos, "the geometry is EMPTY");
    if(iequals(next, "Z") || iequals(next, "M") || iequals(next, "ZM"))
      fail_at(m_pos, "3-D or measured coordinates (" + next + ") are not supported; give x y pairs");
    if(iequals(word, "POLYGON")) {
      result.push_back(polygon());
    } else if(iequals(word, "MULTIPOLYGON")) {
      expect('(');
      result.push_back(polygon());
      while(accept(',')) result.push_back(polygon());
      expect(')');
    } else {
      fail_at(word_pos, "expected POLYGON or MULTIPOLYGON, found '" + word + "'");
    }
    skip_space();
    accept(';');
    skip_space();
    if(m_pos != m_text.size()) fail_at(m_pos, "unexpected text after the geometry");
    return result;
  }

private:
  [[noreturn]] void fail_at(std::size_t pos, const std::string& what) const
  {
    std::size_t line = 1, col = 1;
    for(std::size_t i = 0; i < pos && i < m_text.size(); ++i) {
      if(m_text[i] == '\n') { ++line; col = 1; } else ++col;
    }
    throw Invalid_input("WKT error at line " + std::to_string(line) + ", column " + std::to_string(col) + ": " + what);
  }

  void check_is_text()
  {
    if(m_text.compare(0, 3, "\xEF\xBB\xBF") == 0) m_pos = 3; // UTF-8 byte order mark
    for(std::size_t i = m_pos; i < m_text.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(m_text[i]);
      if((c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c >= 0x7F) {
        std::ostringstream os;
        os << "input is not WKT text: byte 0x" << std::hex << static_cast<int>(c) << std::dec << " at offset " << i;
        throw Invalid_input(os.str());
      }
    }
  }

  void skip_space()
  {
    while(m_pos < m_text.size() && std::isspace(static_cast<unsigned char>(m_text[m_pos]))) ++m_pos;
  }

  std::string read_word()
  {
    const std::size_t b = m_pos;
    while(m_pos < m_text.size() && std::isalpha(static_cast<unsigned char>(m_text[m_pos]))) ++m_pos;
    return m_text.substr(b, m_pos - b);
  }

  std::string peek_word()
  {
    const std::size_t b = m_pos;
    std::string w = read_word();
    m_pos = b;
    return w;
  }

  std::string describe_here() const
  {
    if(m_pos >= m_text.size()) return "the end of the input (truncated?)";
    return "'" + std::string(1, m_text[m_pos]) + "'";
  }

  bool accept(char c)
  {
    skip_space();
    if(m_pos < m_text.size() && m_text[m_pos] == c) { ++m_pos; return true; }
    return false;
  }

  void expect(char c)
  {
    if(!accept(c)) fail_at(m_pos, std::string("expected '") + c + "' but found " + describe_here());
  }

  typename K::FT number()
  {
    skip_space();
    const std::size_t b = m_pos;
    while(m_pos < m_text.size()) {
      const char c = m_text[m_pos];
      if(std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == '(' || c == ')') break;
      ++m_pos;
    }
    if(b == m_pos) fail_at(b, "expected a number but found " + describe_here());
    try {
      return parse_exact_number<typename K::FT>(std::string_view(m_text).substr(b, m_pos - b));
    } catch(const Invalid_input& e) {
      fail_at(b, e.what());
    }
  }

  Ring ring()
  {
    expect('(');
    Ring r;
    do {
      const typename K::FT x = number();
      const typename K::FT y = number();
      r.push_back(Point_2(x, y));
      skip_space();
      if(m_pos < m_text.size() && m_text[m_pos] != ',' && m_text[m_pos] != ')')
        fail_at(m_pos, "expected ',' or ')' after the point (x y), found " + describe_here());
    } while(accept(','));
    expect(')');
    return r;
  }

  Polygon_rings polygon()
  {
    skip_space();
    if(iequals(peek_word(), "EMPTY")) fail_at(m_pos, "the polygon is EMPTY");
    expect('(');
    Polygon_rings rings;
    rings.push_back(ring());
    while(accept(',')) rings.push_back(ring());
    expect(')');
    return rings;
  }

  const std::string& m_text;
  std::size_t m_pos = 0;
};

} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref

Reads an interlocked pair from WKT text, exactly (\ref secSLBInput):
- `POLYGON((...))`: the atomic polygon A; B is the square box around A minus A
  (see `Interlocked_pair_2(const Polygon_2&, const FT&)` for `margin`);
- `MULTIPOLYGON(((A)), ((B outer), (B hole), ...))`: A, then B with its holes.

Rings may be closed (last point = first, as WKT requires) or not. Coordinates
are read exactly by `parse_exact_number()`, which also accepts `n/d`.

\throws Invalid_input with a one-line message (line and column for syntax errors)
for malformed, truncated, empty or binary input, non-finite or absurd numbers,
a polygon A with holes, more than two polygons, and every validation failure of
`Interlocked_pair_2`.
*/
template <class K>
Interlocked_pair_2<K> read_interlocked_pair_wkt(const std::string& text,
                                                const typename K::FT& margin = Interlocked_pair_2<K>::default_margin())
{
  internal::Wkt_parser<K> parser(text);
  const auto polygons = parser.parse();
  if(polygons.size() > 2)
    throw Invalid_input("the MULTIPOLYGON has " + std::to_string(polygons.size()) +
                        " polygons; expected 1 (A) or 2 (A, then B)");
  if(polygons[0].size() > 1)
    throw Invalid_input("the atomic polygon A has holes, which are not supported: A must be a simple polygon");
  CGAL::Polygon_2<K> a(polygons[0][0].begin(), polygons[0][0].end());
  if(polygons.size() == 1) return Interlocked_pair_2<K>(a, margin);
  CGAL::Polygon_with_holes_2<K> b(CGAL::Polygon_2<K>(polygons[1][0].begin(), polygons[1][0].end()));
  for(std::size_t i = 1; i < polygons[1].size(); ++i)
    b.add_hole(CGAL::Polygon_2<K>(polygons[1][i].begin(), polygons[1][i].end()));
  return Interlocked_pair_2<K>(a, b);
}

/*!
\ingroup PkgSeparationLowerBound2Ref
Reads the file `path` with `read_interlocked_pair_wkt()`.
\throws Invalid_input also when the file cannot be read.
*/
template <class K>
Interlocked_pair_2<K> read_interlocked_pair_wkt_file(const std::string& path,
                                                     const typename K::FT& margin = Interlocked_pair_2<K>::default_margin())
{
  std::ifstream in(path, std::ios::binary);
  if(!in) throw Invalid_input("cannot open '" + path + "'");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(in.bad()) throw Invalid_input("cannot read '" + path + "'");
  return read_interlocked_pair_wkt<K>(text, margin);
}

namespace internal {
template <class K, class Range>
void write_wkt_ring(std::ostream& os, const Range& points)
{
  os << "(";
  bool first = true;
  for(const auto& p : points) {
    if(!first) os << ", ";
    first = false;
    os << to_wkt_number(p.x()) << " " << to_wkt_number(p.y());
  }
  if(!first) os << ", " << to_wkt_number(points.begin()->x()) << " " << to_wkt_number(points.begin()->y());
  os << ")";
}
} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref
Writes `POLYGON((...))` with exact coordinates (finite decimals where they
exist, `n/d` otherwise) and the closing point repeated.
*/
template <class K>
void write_polygon_wkt(std::ostream& os, const CGAL::Polygon_2<K>& p)
{
  os << "POLYGON(";
  internal::write_wkt_ring<K>(os, p.container());
  os << ")";
}

/*!
\ingroup PkgSeparationLowerBound2Ref
Writes `MULTIPOLYGON(((A)), ((B outer), (B hole), ...))` exactly; reading it back
gives the same pair.
*/
template <class K>
void write_interlocked_pair_wkt(std::ostream& os, const Interlocked_pair_2<K>& pair)
{
  os << "MULTIPOLYGON((";
  internal::write_wkt_ring<K>(os, pair.atomic().container());
  os << "), (";
  internal::write_wkt_ring<K>(os, pair.divisible().outer_boundary().container());
  for(auto h = pair.divisible().holes_begin(); h != pair.divisible().holes_end(); ++h) {
    os << ", ";
    internal::write_wkt_ring<K>(os, h->container());
  }
  os << "))";
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_IO_WKT_H

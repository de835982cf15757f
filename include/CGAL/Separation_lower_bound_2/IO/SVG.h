// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_IO_SVG_H
#define CGAL_SEPARATION_LOWER_BOUND_2_IO_SVG_H

#include <CGAL/Separation_lower_bound_2/Contact_points_2.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref

A minimal SVG canvas in world coordinates (y up), used by all divsep figures.
Coordinates are converted to `double` for drawing only; nothing computed
from them flows back into the exact code.
*/
class Svg_canvas
{
public:
  /// A canvas showing the world rectangle [xmin, xmax] x [ymin, ymax], `width_px` wide,
  /// with `legend_px` pixels at the top for a title and a legend.
  Svg_canvas(double xmin, double ymin, double xmax, double ymax, double width_px = 800, double legend_px = 60)
    : m_xmin(xmin), m_ymax(ymax), m_legend(legend_px)
  {
    const double w = (std::max)(xmax - xmin, 1e-300), h = (std::max)(ymax - ymin, 1e-300);
    m_pad = 16;
    m_scale = (width_px - 2 * m_pad) / w;
    m_width = width_px;
    m_height = h * m_scale + 2 * m_pad + m_legend;
  }

  double px(double x) const { return m_pad + (x - m_xmin) * m_scale; } ///< the pixel column of world x
  double py(double y) const { return m_legend + m_pad + (m_ymax - y) * m_scale; } ///< the pixel row of world y
  /// Pixels per world unit.
  double scale() const { return m_scale; }

  /// Rings as one path (even-odd fill), so that holes show.
  void rings(const std::vector<std::vector<std::pair<double, double>>>& rs, const std::string& fill,
             const std::string& stroke, double stroke_px, const std::string& extra = "")
  {
    m_body << "<path fill-rule=\"evenodd\" fill=\"" << fill << "\" stroke=\"" << stroke << "\" stroke-width=\""
           << stroke_px << "\" stroke-linejoin=\"round\" " << extra << " d=\"";
    for(const auto& r : rs) {
      for(std::size_t i = 0; i < r.size(); ++i)
        m_body << (i == 0 ? "M" : "L") << fmt(px(r[i].first)) << " " << fmt(py(r[i].second)) << " ";
      m_body << "Z ";
    }
    m_body << "\"/>\n";
  }

  /// A segment in world coordinates; `extra`: more SVG attributes.
  void line(double x0, double y0, double x1, double y1, const std::string& stroke, double stroke_px,
            const std::string& extra = "")
  {
    m_body << "<line x1=\"" << fmt(px(x0)) << "\" y1=\"" << fmt(py(y0)) << "\" x2=\"" << fmt(px(x1)) << "\" y2=\""
           << fmt(py(y1)) << "\" stroke=\"" << stroke << "\" stroke-width=\"" << stroke_px
           << "\" stroke-linecap=\"round\" " << extra << "/>\n";
  }

  /// An open polyline through `pts`.
  void polyline(const std::vector<std::pair<double, double>>& pts, const std::string& stroke, double stroke_px,
                const std::string& extra = "")
  {
    if(pts.size() < 2) return;
    m_body << "<path fill=\"none\" stroke=\"" << stroke << "\" stroke-width=\"" << stroke_px
           << "\" stroke-linejoin=\"round\" " << extra << " d=\"";
    for(std::size_t i = 0; i < pts.size(); ++i)
      m_body << (i == 0 ? "M" : "L") << fmt(px(pts[i].first)) << " " << fmt(py(pts[i].second)) << " ";
    m_body << "\"/>\n";
  }

  /// An arrow from (x0, y0) of `length_px` pixels in direction (dx, dy).
  void arrow(double x0, double y0, double dx, double dy, double length_px, const std::string& stroke, double stroke_px)
  {
    const double n = std::hypot(dx, dy);
    if(n == 0) return;
    const double ux = dx / n, uy = -dy / n; // pixel space, y down
    const double sx = px(x0), sy = py(y0), ex = sx + ux * length_px, ey = sy + uy * length_px;
    const double head = (std::min)(6.0, length_px * 0.4);
    m_body << "<path fill=\"none\" stroke=\"" << stroke << "\" stroke-width=\"" << stroke_px
           << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\" d=\"M" << fmt(sx) << " " << fmt(sy) << " L"
           << fmt(ex) << " " << fmt(ey) << " M" << fmt(ex - head * (ux + 0.5 * uy)) << " "
           << fmt(ey - head * (uy - 0.5 * ux)) << " L" << fmt(ex) << " " << fmt(ey) << " L"
           << fmt(ex - head * (ux - 0.5 * uy)) << " " << fmt(ey - head * (uy + 0.5 * ux)) << "\"/>\n";
  }

  /// A disc at world (x, y), its radius in pixels; `title`: a tooltip.
  void circle(double x, double y, double r_px, const std::string& fill, const std::string& stroke = "none",
              const std::string& title = "")
  {
    m_body << "<circle cx=\"" << fmt(px(x)) << "\" cy=\"" << fmt(py(y)) << "\" r=\"" << r_px << "\" fill=\"" << fill
           << "\" stroke=\"" << stroke << "\" stroke-width=\"1\">";
    if(!title.empty()) m_body << "<title>" << escape(title) << "</title>";
    m_body << "</circle>\n";
  }

  /// Text at pixel position (x_px, y_px) (not world coordinates), for titles and legends.
  void label(double x_px, double y_px, const std::string& text, double size_px = 13, const std::string& fill = "#222",
             const std::string& weight = "normal")
  {
    m_body << "<text x=\"" << fmt(x_px) << "\" y=\"" << fmt(y_px) << "\" font-family=\"Helvetica, Arial, sans-serif\" "
           << "font-size=\"" << size_px << "\" font-weight=\"" << weight << "\" fill=\"" << fill << "\">"
           << escape(text) << "</text>\n";
  }

  /// A legend entry: a coloured swatch and its text, at pixel position (x_px, y_px); returns the next x.
  double legend_entry(double x_px, double y_px, const std::string& color, const std::string& text, bool dot = false)
  {
    if(dot)
      m_body << "<circle cx=\"" << fmt(x_px + 6) << "\" cy=\"" << fmt(y_px - 4) << "\" r=\"5\" fill=\"" << color << "\"/>\n";
    else
      m_body << "<rect x=\"" << fmt(x_px) << "\" y=\"" << fmt(y_px - 10) << "\" width=\"12\" height=\"12\" fill=\""
             << color << "\" stroke=\"#555\" stroke-width=\"0.5\"/>\n";
    label(x_px + 17, y_px, text, 12);
    return x_px + 17 + 7.0 * static_cast<double>(text.size()) + 18;
  }

  /// Raw SVG markup appended to the body.
  std::ostream& raw() { return m_body; }

  /// The whole SVG document.
  void write(std::ostream& os) const
  {
    os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(m_width) << "\" height=\"" << fmt(m_height)
       << "\" viewBox=\"0 0 " << fmt(m_width) << " " << fmt(m_height) << "\">\n"
       << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
       << m_body.str() << "</svg>\n";
  }

  /// A coordinate with two decimals.
  static std::string fmt(double v)
  {
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(2);
    os << v;
    return os.str();
  }

  /// `s` with the XML special characters escaped.
  static std::string escape(const std::string& s)
  {
    std::string r;
    for(char c : s) {
      switch(c) {
        case '<': r += "&lt;"; break;
        case '>': r += "&gt;"; break;
        case '&': r += "&amp;"; break;
        case '"': r += "&quot;"; break;
        default: r += c;
      }
    }
    return r;
  }

private:
  double m_xmin, m_ymax, m_legend, m_pad, m_scale, m_width, m_height;
  std::ostringstream m_body;
};

namespace internal {

template <class K>
std::vector<std::pair<double, double>> to_double_ring(const CGAL::Polygon_2<K>& p)
{
  std::vector<std::pair<double, double>> r;
  for(const auto& v : p.vertices()) r.push_back({CGAL::to_double(v.x()), CGAL::to_double(v.y())});
  return r;
}

// A canvas framing B (which contains or surrounds A) with a small border.
template <class K>
Svg_canvas canvas_for(const Interlocked_pair_2<K>& pair, double width_px, double legend_px)
{
  CGAL::Bbox_2 b = pair.divisible().outer_boundary().bbox() + pair.atomic().bbox();
  const double border = 0.03 * (std::max)(b.xmax() - b.xmin(), b.ymax() - b.ymin());
  return Svg_canvas(b.xmin() - border, b.ymin() - border, b.xmax() + border, b.ymax() + border, width_px, legend_px);
}

// Draws B and A.
template <class K>
void draw_pair(Svg_canvas& svg, const Interlocked_pair_2<K>& pair)
{
  std::vector<std::vector<std::pair<double, double>>> b{to_double_ring(pair.divisible().outer_boundary())};
  for(auto h = pair.divisible().holes_begin(); h != pair.divisible().holes_end(); ++h) b.push_back(to_double_ring(*h));
  svg.rings(b, "#dcebf7", "#6c9ec4", 1);
  svg.rings({to_double_ring(pair.atomic())}, "#9e9e9e", "#424242", 1.2);
}

inline const char* kind_color(Contact_kind k)
{
  switch(k) {
    case Contact_kind::edge: return "#2e7d32";
    case Contact_kind::convex: return "#ef6c00";
    default: return "#c62828";
  }
}

} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref
Writes an SVG figure of an instance: B (light blue), A (grey), the contact
segments (dark blue), the sampled contact points coloured by kind (edge green,
convex orange, concave red; hover for the exact coordinates) and their normals.
*/
template <class K>
void write_instance_svg(std::ostream& os, const Interlocked_pair_2<K>& pair,
                        const std::vector<Contact_point_2<K>>& points, const std::string& title,
                        double width_px = 800)
{
  Svg_canvas svg = internal::canvas_for(pair, width_px, 56);
  internal::draw_pair(svg, pair);
  for(const auto& s : pair.contacts().segments)
    svg.line(CGAL::to_double(s.segment.source().x()), CGAL::to_double(s.segment.source().y()),
             CGAL::to_double(s.segment.target().x()), CGAL::to_double(s.segment.target().y()), "#0d47a1", 3.5,
             "opacity=\"0.85\"");
  const double normal_px = 16;
  std::size_t counts[3] = {0, 0, 0};
  for(const auto& c : points) {
    const double x = CGAL::to_double(c.point.x()), y = CGAL::to_double(c.point.y());
    for(const auto& n : c.normals)
      svg.arrow(x, y, CGAL::to_double(n.x()), CGAL::to_double(n.y()), normal_px, internal::kind_color(c.kind), 1.3);
  }
  for(const auto& c : points) {
    ++counts[static_cast<int>(c.kind)];
    const double x = CGAL::to_double(c.point.x()), y = CGAL::to_double(c.point.y());
    svg.circle(x, y, 3.2, internal::kind_color(c.kind), "white",
               "#" + std::to_string(c.id) + " " + to_string(c.kind) + " (" + to_exact_string(c.point.x()) + ", " +
                 to_exact_string(c.point.y()) + ")");
  }
  for(const auto& c : pair.contacts().points)
    svg.circle(CGAL::to_double(c.point.x()), CGAL::to_double(c.point.y()), 6, "none", "#0d47a1");
  svg.label(16, 22, title, 15, "#111", "bold");
  double x = 16;
  x = svg.legend_entry(x, 44, "#9e9e9e", "atomic A");
  x = svg.legend_entry(x, 44, "#dcebf7", "divisible B");
  x = svg.legend_entry(x, 44, "#0d47a1", "contact");
  x = svg.legend_entry(x, 44, internal::kind_color(Contact_kind::edge), "edge point (" + std::to_string(counts[0]) + ")", true);
  x = svg.legend_entry(x, 44, internal::kind_color(Contact_kind::convex), "convex (" + std::to_string(counts[1]) + ")", true);
  svg.legend_entry(x, 44, internal::kind_color(Contact_kind::concave), "concave (" + std::to_string(counts[2]) + ")", true);
  svg.write(os);
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_IO_SVG_H

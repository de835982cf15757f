// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_IO_LOWER_BOUND_IO_H
#define CGAL_SEPARATION_LOWER_BOUND_2_IO_LOWER_BOUND_IO_H

#include <CGAL/Separation_lower_bound_2/IO/JSON.h>
#include <CGAL/Separation_lower_bound_2/IO/SVG.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

namespace JSON {

/// A motion as in "divsep-lower-bound-1", with its twist (vx, vy, w) (`twist_of()`) as `"twist"`.
template <class K>
std::string motion(const Motion_2<K>& m)
{
  const typename K::Vector_3 u = twist_of(m);
  const std::string twist = ",\"twist\":[" + number(u.x()) + "," + number(u.y()) + "," + number(u.z()) + "]}";
  if(m.is_rotation())
    return "{\"type\":\"rotation\",\"center\":" + pair(m.center) + ",\"direction\":" + quote(m.sign > 0 ? "ccw" : "cw") + twist;
  return "{\"type\":\"translation\",\"direction\":" + pair(m.direction) + twist;
}

/// A list of ids as `[1,2,3]`.
inline std::string ids(const std::vector<std::size_t>& v)
{
  std::string out = "[";
  for(std::size_t j = 0; j < v.size(); ++j) out += (j ? "," : "") + std::to_string(v[j]);
  return out + "]";
}

/// Maximal set `s` of a lower bound as `{"motion": M, "contacts": [ids]}`.
template <class K>
std::string motion_set(const Lower_bound_2<K>& r, std::size_t s)
{
  return "{\"motion\": " + motion(r.maximal_motions[s]) + ", \"contacts\": " + ids(r.ids(s)) + "}";
}

} // namespace JSON

namespace internal {

// the word of "divsep-lower-bound-1" for an engine (its "engine" field)
inline const char* format_name(Candidate_engine e)
{
  switch(e) {
    case Candidate_engine::line_walk: return "lines";
    case Candidate_engine::arrangement: return "arrangement";
    case Candidate_engine::cone_arrangement: return "cones";
    default: return "pairs";
  }
}

} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref
Writes a lower bound in the stable format "divsep-lower-bound-1" (\ref secSLBFormat),
with `"lp_dual_certificate"` (the exact dual y, one rational per contact) when an
LP was solved, and, when `with_maximal_sets`, every maximal set with its motion.
With `check` (the verdict of `verify_lower_bound_2()`) stopped before it was complete,
`"certificate_check": {"complete": false, "contacts_checked": N}` says so.
*/
template <class K>
void write_lower_bound_json(std::ostream& os, const Lower_bound_2<K>& r, bool with_maximal_sets = false,
                            const Lower_bound_verdict* check = nullptr)
{
  using namespace JSON;
  os << "{\n  \"format\": \"divsep-lower-bound-1\",\n  \"method\": " << quote(r.method)
     << ",\n  \"engine\": " << quote(internal::format_name(r.engine))
     << ",\n  \"vertex_model\": " << quote(to_string(r.vertex_model)) << ",\n  \"points_per_edge\": " << r.points_per_edge
     << ",\n  \"contacts\": ";
  write_contacts(os, r.contacts);
  os << ",\n  \"contact_subset\": ";
  if(r.sampled_ids.empty()) os << "null";
  else
    os << "{\"sampled\": " << r.contacts_sampled << ", \"used\": " << r.contacts.size() << ", \"rounds\": " << r.contact_rounds
       << ", \"frees_all_sampled\": " << (r.frees_all_sampled ? "true" : "false")
       << ", \"grown_automatically\": " << (r.grown_automatically ? "true" : "false") << ", \"sampled_ids\": " << ids(r.sampled_ids) << "}";
  os << ",\n  \"normal_lines\": " << r.lines << ",\n  \"arrangement_vertices\": " << r.arrangement_vertices
     << ",\n  \"candidate_motions\": " << r.candidate_motions << ",\n  \"distinct_sets\": " << r.distinct_sets
     << ",\n  \"maximal_sets\": " << r.maximal_sets.size() << ",\n  \"cover\": {\n    \"solver\": " << quote(r.cover.solver)
     << ",\n    \"optimal\": " << (r.cover.optimal ? "true" : "false") << ",\n    \"timed_out\": "
     << (r.cover.timed_out ? "true" : "false") << ",\n    \"size\": " << r.cover.cover.size() << ",\n    \"sets\": [";
  for(std::size_t i = 0; i < r.cover.cover.size(); ++i)
    os << (i ? "," : "") << "\n      " << motion_set(r, r.cover.cover[i]);
  os << "\n    ]\n  },\n  \"lower_bound\": " << r.lower_bound << ",\n  \"bounds\": {\"exact\": "
     << (r.cover.optimal ? std::to_string(r.cover.cover.size()) : "null") << ", \"lp_dual\": "
     << (r.cover.has_lp ? std::to_string(r.cover.lp_bound) : "null") << ", \"search\": "
     << (r.cover.search_bound ? std::to_string(r.cover.search_bound) : "null") << ", \"greedy_over_H\": " << r.cover.greedy_over_H
     << ", \"independent_contacts\": " << r.cover.independent.size() << ", \"greedy_cover\": " << r.cover.greedy_size << "}";
  os << ",\n  \"independent_contacts\": " << ids(r.cover.independent);
  if(!r.cover.kernel.empty())
    os << ",\n  \"reduced\": {\"contacts\": " << r.cover.kernel.size() << ", \"sets\": " << r.cover.reduced_sets
       << ", \"rounds\": " << r.cover.reduction_rounds << ", \"contact_ids\": " << ids(r.cover.kernel) << "}";
  if(check && !check->complete)
    os << ",\n  \"certificate_check\": {\"complete\": false, \"contacts_checked\": " << check->contacts_checked << "}";
  if(r.cover.has_lp) {
    os << ",\n  \"lp_dual_certificate\": [";
    for(std::size_t i = 0; i < r.cover.dual.size(); ++i) os << (i ? "," : "") << quote(to_exact_string(r.cover.dual[i]));
    os << "]";
  }
  if(with_maximal_sets) {
    os << ",\n  \"all_maximal_sets\": [";
    for(std::size_t s = 0; s < r.maximal_sets.size(); ++s) os << (s ? "," : "") << "\n    " << motion_set(r, s);
    os << "\n  ]";
  }
  os << ",\n  \"timing_s\": {\"contacts\": " << r.timings.contacts << ", \"arrangement\": " << r.timings.arrangement
     << ", \"candidates\": " << r.timings.candidates << ", \"cover\": " << r.timings.cover << ", \"reduction\": " << r.cover.timings.reduction << ", \"total\": "
     << r.timings.total << "}\n}\n";
}

namespace internal {

inline const char* cover_color(std::size_t i)
{
  static const char* palette[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd",
                                  "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
  return palette[i % 10];
}

} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref
SVG figure of a lower bound in the spirit of the paper's Fig. 1(b) and Fig. 4:
A and B, the contact points and the pieces of contact between consecutive points
coloured by the cover set that frees them, each set's rotation centre marked with
its sense (a centre outside the view is drawn at the border, with its
coordinates), a translation as an arrow.
*/
template <class K>
void write_lower_bound_svg(std::ostream& os, const Interlocked_pair_2<K>& pair, const Lower_bound_2<K>& r,
                           const std::string& title, double width_px = 800)
{
  Svg_canvas svg = internal::canvas_for(pair, width_px, 58 + 18 * static_cast<double>(r.cover.cover.size()));
  internal::draw_pair(svg, pair);
  const CGAL::Bbox_2 view = pair.divisible().outer_boundary().bbox() + pair.atomic().bbox();
  const std::size_t n = r.contacts.size();
  std::vector<int> owner(n, -1);
  for(std::size_t i = 0; i < r.cover.cover.size(); ++i)
    for(std::size_t c : r.ids(r.cover.cover[i]))
      if(owner[c] < 0) owner[c] = static_cast<int>(i);
  auto xd = [](const typename K::Point_2& p) { return CGAL::to_double(p.x()); };
  auto yd = [](const typename K::Point_2& p) { return CGAL::to_double(p.y()); };
  // contact between consecutive sample points of one segment, coloured when both share a set
  for(std::size_t c = 0; c + 1 < n; ++c) {
    const auto& a = r.contacts[c];
    const auto& b = r.contacts[c + 1];
    if(a.point == b.point || a.edge != b.edge) continue;
    std::string color = "#999";
    for(std::size_t i = 0; i < r.cover.cover.size(); ++i) {
      const Bitset& s = r.maximal_sets[r.cover.cover[i]];
      if(s[c] && s[c + 1]) { color = internal::cover_color(i); break; }
    }
    svg.line(xd(a.point), yd(a.point), xd(b.point), yd(b.point), color, 4);
  }
  for(std::size_t c = 0; c < n; ++c)
    svg.circle(xd(r.contacts[c].point), yd(r.contacts[c].point), 3.5,
               owner[c] < 0 ? "#000" : internal::cover_color(static_cast<std::size_t>(owner[c])), "white",
               "#" + std::to_string(c) + " " + to_string(r.contacts[c].kind));
  for(std::size_t i = 0; i < r.cover.cover.size(); ++i) {
    const Motion_2<K>& m = r.maximal_motions[r.cover.cover[i]];
    const std::string color = internal::cover_color(i);
    std::string text;
    if(m.is_rotation()) {
      double x = xd(m.center), y = yd(m.center);
      const bool inside = x >= view.xmin() && x <= view.xmax() && y >= view.ymin() && y <= view.ymax();
      text = std::string(m.sign > 0 ? "ccw" : "cw") + " about (" + to_exact_string(m.center.x()) + ", " +
             to_exact_string(m.center.y()) + ")";
      if(text.size() > 60) {
        std::ostringstream approx;
        approx.precision(6);
        approx << (m.sign > 0 ? "ccw" : "cw") << " about (" << x << ", " << y << ")";
        text = approx.str();
      }
      if(!inside) { x = (std::min)((std::max)(x, view.xmin()), view.xmax()); y = (std::min)((std::max)(y, view.ymin()), view.ymax()); }
      const double px = svg.px(x), py = svg.py(y);
      svg.raw() << "<g stroke=\"" << color << "\" fill=\"none\" stroke-width=\"2\"><circle cx=\"" << Svg_canvas::fmt(px)
                << "\" cy=\"" << Svg_canvas::fmt(py) << "\" r=\"" << (inside ? 9 : 6) << "\""
                << (inside ? "" : " stroke-dasharray=\"3,2\"") << "/>"
                << "<path d=\"M" << Svg_canvas::fmt(px - 4) << " " << Svg_canvas::fmt(py) << " L" << Svg_canvas::fmt(px + 4) << " "
                << Svg_canvas::fmt(py) << " M" << Svg_canvas::fmt(px) << " " << Svg_canvas::fmt(py - 4) << " L" << Svg_canvas::fmt(px)
                << " " << Svg_canvas::fmt(py + 4) << "\"/></g>\n";
      svg.label(px + 11, py - 8, m.sign > 0 ? "\u21BA" : "\u21BB", 16, color, "bold");
    } else {
      // from the centroid of the set's points
      double cx = 0, cy = 0;
      const auto ids = r.ids(r.cover.cover[i]);
      for(std::size_t c : ids) { cx += xd(r.contacts[c].point); cy += yd(r.contacts[c].point); }
      cx /= static_cast<double>(ids.size());
      cy /= static_cast<double>(ids.size());
      svg.arrow(cx, cy, CGAL::to_double(m.direction.x()), CGAL::to_double(m.direction.y()), 60, color, 3);
      text = "translate (" + to_exact_string(m.direction.x()) + ", " + to_exact_string(m.direction.y()) + ")";
    }
    svg.legend_entry(16, 64 + 18 * static_cast<double>(i), color, "set " + std::to_string(i + 1) + ": " + text, true);
  }
  svg.label(16, 22, title, 15, "#111", "bold");
  svg.label(16, 42,
            "lower bound " + std::to_string(r.lower_bound) + (r.cover.optimal ? " (exact minimum cover)" : " (proven bound)") +
              ", " + std::to_string(r.contacts.size()) + " contact points" +
              (r.sampled_ids.empty() ? std::string() : " (a subset of the " + std::to_string(r.contacts_sampled) + " sampled)") +
              ", " + std::to_string(r.maximal_sets.size()) +
              " maximal sets, " + to_string(r.vertex_model) + " vertex model, K = " + std::to_string(r.points_per_edge),
            12, "#333");
  svg.write(os);
}

/*!
\ingroup PkgSeparationLowerBound2Ref
SVG figure of the normal-line arrangement (the paper's Fig. 2(b)): A, the contact
points and their normal lines clipped to a window around the instance (the box
of B enlarged by `zoom_out` on every side), and the arrangement vertices inside it.
*/
template <class K>
void write_arrangement_svg(std::ostream& os, const Interlocked_pair_2<K>& pair, const Normal_line_arrangement_2<K>& arr,
                           const std::vector<Contact_point_2<K>>& contacts, const std::string& title,
                           double zoom_out = 0.25, double width_px = 800)
{
  CGAL::Bbox_2 b = pair.divisible().outer_boundary().bbox() + pair.atomic().bbox();
  const double m = zoom_out * (std::max)(b.xmax() - b.xmin(), b.ymax() - b.ymin());
  const double x0 = b.xmin() - m, x1 = b.xmax() + m, y0 = b.ymin() - m, y1 = b.ymax() + m;
  Svg_canvas svg(x0, y0, x1, y1, width_px, 40);
  svg.rings({internal::to_double_ring(pair.atomic())}, "#9e9e9e", "#424242", 1.2);
  for(const auto& c : arr.constraints()) {
    // clip the line p + t n to the window (display only)
    const double px = CGAL::to_double(c.point.x()), py = CGAL::to_double(c.point.y());
    const double nx = CGAL::to_double(c.normal.x()), ny = CGAL::to_double(c.normal.y());
    double lo = -1e300, hi = 1e300;
    auto clip = [&](double p, double d, double a, double z) {
      if(d == 0) { if(p < a || p > z) { lo = 1; hi = 0; } return; }
      double t0 = (a - p) / d, t1 = (z - p) / d;
      if(t0 > t1) std::swap(t0, t1);
      lo = (std::max)(lo, t0);
      hi = (std::min)(hi, t1);
    };
    clip(px, nx, x0, x1);
    clip(py, ny, y0, y1);
    if(lo < hi) svg.line(px + lo * nx, py + lo * ny, px + hi * nx, py + hi * ny, "#5c6bc0", 0.6, "opacity=\"0.7\"");
  }
  std::size_t shown = 0;
  for(const auto& v : arr.vertex_points()) {
    const double x = CGAL::to_double(v.x()), y = CGAL::to_double(v.y());
    if(x < x0 || x > x1 || y < y0 || y > y1) continue;
    ++shown;
    svg.circle(x, y, 1.3, "#283593");
  }
  for(const auto& c : contacts)
    svg.circle(CGAL::to_double(c.point.x()), CGAL::to_double(c.point.y()), 2.5, internal::kind_color(c.kind));
  svg.label(16, 24, title + ": " + std::to_string(arr.number_of_lines()) + " normal lines, " +
                      std::to_string(arr.number_of_vertices()) + " vertices (" + std::to_string(shown) + " in view)",
            14, "#111", "bold");
  svg.write(os);
}

/*!
\ingroup PkgSeparationLowerBound2Ref
SVG figure of the cone arrangement of the linear-algebraic method: the sphere of
twist directions as two disks, the hemisphere w > 0 (counter-clockwise rotations)
and w < 0 (clockwise), both in orthographic projection along the w axis and seen
from w > 0, so that the rim of each disk is the equator w = 0 of translations, the
rim point at angle phi being the translation along (cos phi, sin phi). Every
distinct constraint circle m . u = 0 is drawn, the twist of every maximal set as a
grey dot and the cover's twists as numbered coloured dots.

For readability the twists are expressed in a frame centred at the centre of A's
bounding box with unit half its larger side (a rotation about a point of A then
lies near a pole): u = (vx, vy, w) becomes ((vx - w o.y) / s, (vy + w o.x) / s, w).
Display only, in `double`; nothing flows back into the exact code.
*/
template <class K>
void write_sphere_svg(std::ostream& os, const Interlocked_pair_2<K>& pair, const Lower_bound_2<K>& r,
                      const std::string& title, double width_px = 900)
{
  const CGAL::Bbox_2 a = pair.atomic().bbox();
  const double ox = 0.5 * (a.xmin() + a.xmax()), oy = 0.5 * (a.ymin() + a.ymax());
  const double sc = (std::max)(0.5 * (std::max)(a.xmax() - a.xmin(), a.ymax() - a.ymin()), 1e-300);
  const double gap = 1.2; // disk centres at -gap and +gap
  Svg_canvas svg(-gap - 1.05, -1.05, gap + 1.05, 1.05, width_px, 64 + 18 * static_cast<double>((r.cover.cover.size() + 5) / 6));
  // unit twist in the display frame
  auto display = [&](double vx, double vy, double w) {
    std::array<double, 3> u{(vx - w * oy) / sc, (vy + w * ox) / sc, w};
    const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for(double& x : u) x /= n;
    return u;
  };
  auto centre_of = [&](double w) { return w >= 0 ? -gap : gap; };
  for(double c : {-gap, gap}) {
    std::vector<std::pair<double, double>> rim;
    for(int i = 0; i <= 180; ++i) rim.push_back({c + std::cos(i * CGAL_PI / 90), std::sin(i * CGAL_PI / 90)});
    svg.rings({rim}, "#fafafa", "#424242", 1.4);
  }
  // the distinct constraint circles, each sampled and cut where it crosses the equator
  const internal::Twist_rows<K> rows(r.contacts);
  for(std::size_t c = 0; c < rows.representative.size(); ++c) {
    const auto& m = rows.rows[rows.representative[c]];
    // the plane's normal in the display frame: m' = (n.x, n.y, (m.z - cross(o, n)) / s)
    const double nx = CGAL::to_double(m[0]), ny = CGAL::to_double(m[1]);
    std::array<double, 3> q{nx, ny, (CGAL::to_double(m[2]) - (ox * ny - oy * nx)) / sc};
    const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    for(double& x : q) x /= qn;
    // an orthonormal basis e1, e2 of the plane (e1 horizontal: q is never along the w axis)
    const double h = std::hypot(q[0], q[1]);
    const std::array<double, 3> e1{-q[1] / h, q[0] / h, 0};
    const std::array<double, 3> e2{q[1] * e1[2] - q[2] * e1[1], q[2] * e1[0] - q[0] * e1[2], q[0] * e1[1] - q[1] * e1[0]};
    // e1 is on the equator: t in [0, pi] is one hemisphere, [pi, 2 pi] the other
    for(int half = 0; half < 2; ++half) {
      std::vector<std::pair<double, double>> arc;
      double w_mid = 0;
      for(int i = 0; i <= 90; ++i) {
        const double t = CGAL_PI * (half + i / 90.0);
        const double x = std::cos(t) * e1[0] + std::sin(t) * e2[0], y = std::cos(t) * e1[1] + std::sin(t) * e2[1];
        if(i == 45) w_mid = std::sin(t) * e2[2];
        arc.push_back({x, y});
      }
      const double cx = centre_of(w_mid);
      for(auto& p : arc) p.first += cx;
      svg.polyline(arc, "#5c6bc0", 0.5, "opacity=\"0.6\"");
    }
  }
  auto twist_dot = [&](const Motion_2<K>& mo, double radius, const std::string& color, const std::string& tip) {
    const typename K::Vector_3 t = twist_of(mo);
    const auto u = display(CGAL::to_double(t.x()), CGAL::to_double(t.y()), CGAL::to_double(t.z()));
    std::vector<double> centres;
    if(mo.is_rotation()) centres.push_back(centre_of(u[2]));
    else centres = {-gap, gap}; // a translation is on both rims
    for(double c : centres) svg.circle(c + u[0], u[1], radius, color, color == "#9e9e9e" ? "none" : "#111", tip);
    return std::make_pair(centres.front() + u[0], u[1]);
  };
  for(const auto& m : r.maximal_motions) twist_dot(m, 1.4, "#9e9e9e", "");
  for(std::size_t i = 0; i < r.cover.cover.size(); ++i) {
    const std::size_t s = r.cover.cover[i];
    const auto at = twist_dot(r.maximal_motions[s], 5, internal::cover_color(i),
                              "set " + std::to_string(i + 1) + ": " + std::to_string(r.maximal_sets[s].count()) + " contacts");
    svg.label(svg.px(at.first) + 6, svg.py(at.second) - 6, std::to_string(i + 1), 12, "#111", "bold");
  }
  svg.label(16, 22, title + " (" + std::to_string(rows.representative.size()) + " great circles m.u = 0)", 14, "#111", "bold");
  svg.label(16, 40, "left: w > 0 (ccw), right: w < 0 (cw), both seen from w > 0; rims: translations; grey: twists of the " +
                    std::to_string(r.maximal_sets.size()) + " maximal sets", 12);
  double x = 16;
  for(std::size_t i = 0; i < r.cover.cover.size(); ++i) {
    if(i > 0 && i % 6 == 0) x = 16;
    x = svg.legend_entry(x, 58 + 18 * static_cast<double>(i / 6), internal::cover_color(i),
                         "set " + std::to_string(i + 1) + " (" + std::to_string(r.maximal_sets[r.cover.cover[i]].count()) + ")", true);
  }
  svg.write(os);
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_IO_LOWER_BOUND_IO_H

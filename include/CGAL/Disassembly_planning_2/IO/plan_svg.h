// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_IO_PLAN_SVG_H
#define CGAL_DISASSEMBLY_PLANNING_2_IO_PLAN_SVG_H

#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Separation_lower_bound_2/IO/SVG.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

namespace internal {

// piece k's hue: golden angles, so that neighbours differ
inline double piece_hue(std::size_t k) { return std::fmod(static_cast<double>(k) * 137.508, 360.0); }

// a colour per piece
inline std::string piece_color(std::size_t k)
{
  const double h = piece_hue(k);
  char c[48];
  std::snprintf(c, sizeof c, "hsl(%.0f,62%%,%s)", h, k % 2 ? "62%" : "72%");
  return c;
}

// the view: the box and, around it, room for the pieces once they are out
template <class K>
CGAL::Bbox_2 plan_view(const Plan_2<K>& plan, double border_fraction)
{
  const CGAL::Bbox_2 b = plan.box.bbox();
  const double border = border_fraction * (std::max)(b.xmax() - b.xmin(), b.ymax() - b.ymin());
  return CGAL::Bbox_2(b.xmin() - border, b.ymin() - border, b.xmax() + border, b.ymax() + border);
}

template <class K>
Separation_lower_bound_2::Svg_canvas plan_canvas(const Plan_2<K>& plan, double border_fraction, double width_px)
{
  const CGAL::Bbox_2 v = plan_view(plan, border_fraction);
  return Separation_lower_bound_2::Svg_canvas(v.xmin(), v.ymin(), v.xmax(), v.ymax(), width_px, 56);
}

// A piece as one shape: its parts filled (their seams in the fill's own colour), then its
// outline: the edges of its parts that no other part of it has the other way round (compared
// exactly; an edge that meets a neighbour's only in part is drawn).
template <class K>
void draw_piece_path(Separation_lower_bound_2::Svg_canvas& svg, const Piece_2<K>& piece, const std::string& fill, const std::string& extra)
{
  typedef typename K::Point_2 Point;
  std::vector<std::vector<std::pair<double, double>>> rings;
  for(const auto& part : piece.parts) rings.push_back(Separation_lower_bound_2::internal::to_double_ring(part));
  svg.rings(rings, fill, fill, 0.6, extra);
  auto less = [](const std::pair<Point, Point>& a, const std::pair<Point, Point>& b) {
    const CGAL::Comparison_result c = CGAL::compare_xy(a.first, b.first);
    return c == CGAL::SMALLER || (c == CGAL::EQUAL && CGAL::compare_xy(a.second, b.second) == CGAL::SMALLER);
  };
  std::set<std::pair<Point, Point>, decltype(less)> edges(less);
  for(const auto& part : piece.parts)
    for(std::size_t i = 0; i < part.size(); ++i) edges.insert({part[i], part[(i + 1) % part.size()]});
  std::ostringstream d;
  for(const auto& e : edges)
    if(!edges.count({e.second, e.first}))
      d << "M" << svg.fmt(svg.px(CGAL::to_double(e.first.x()))) << " " << svg.fmt(svg.py(CGAL::to_double(e.first.y()))) << " L"
        << svg.fmt(svg.px(CGAL::to_double(e.second.x()))) << " " << svg.fmt(svg.py(CGAL::to_double(e.second.y()))) << " ";
  if(!d.str().empty())
    svg.raw() << "<path fill=\"none\" stroke=\"#37474f\" stroke-width=\"0.5\" stroke-linecap=\"round\" " << extra << " d=\"" << d.str() << "\"/>\n";
}

// per piece id, the piece's index in `plan.pieces` (pieces.size() for ids no piece has)
template <class K>
std::vector<std::size_t> index_by_id(const Plan_2<K>& plan)
{
  std::vector<std::size_t> index_of_id;
  for(std::size_t k = 0; k < plan.pieces.size(); ++k) {
    if(plan.pieces[k].id >= index_of_id.size()) index_of_id.resize(plan.pieces[k].id + 1, plan.pieces.size());
    index_of_id[plan.pieces[k].id] = k;
  }
  return index_of_id;
}

// The paths of the pieces that leave in more than one move, at most `max_paths` of them (the
// largest first): a polyline per piece from the centroid of its largest part through the
// translations after each of its moves, up to where it leaves `view`, a dot where it starts, in
// a darker shade of its colour.
template <class K>
void draw_paths(Separation_lower_bound_2::Svg_canvas& svg, const Plan_2<K>& plan, const CGAL::Bbox_2& view, std::size_t max_paths)
{
  const std::vector<std::size_t> index_of_id = index_by_id(plan);
  std::vector<std::vector<std::pair<double, double>>> offsets(plan.pieces.size()); // after each move, in units
  for(const auto& mv : plan.moves) {
    if(mv.piece >= index_of_id.size() || index_of_id[mv.piece] == plan.pieces.size()) continue;
    auto& o = offsets[index_of_id[mv.piece]];
    const std::pair<double, double> last = o.empty() ? std::make_pair(0.0, 0.0) : o.back();
    o.push_back({last.first + CGAL::to_double(mv.translation.x()), last.second + CGAL::to_double(mv.translation.y())});
  }
  std::vector<std::pair<double, std::size_t>> chosen; // (area, piece) of the pieces with several moves
  std::vector<std::pair<double, double>> start(plan.pieces.size());
  for(std::size_t k = 0; k < plan.pieces.size(); ++k) {
    if(offsets[k].size() < 2) continue;
    double area = 0, largest = -1;
    for(const auto& part : plan.pieces[k].parts) {
      const double a = std::abs(CGAL::to_double(part.area()));
      area += a;
      if(a > largest && part.size() > 0) {
        largest = a;
        double x = 0, y = 0;
        for(const auto& q : part.vertices()) {
          x += CGAL::to_double(q.x());
          y += CGAL::to_double(q.y());
        }
        start[k] = {x / static_cast<double>(part.size()), y / static_cast<double>(part.size())};
      }
    }
    if(largest >= 0) chosen.push_back({area, k});
  }
  std::stable_sort(chosen.begin(), chosen.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if(chosen.size() > max_paths) chosen.resize(max_paths);
  for(const auto& c : chosen) {
    const std::size_t k = c.second;
    char color[40];
    std::snprintf(color, sizeof color, "hsl(%.0f,70%%,30%%)", piece_hue(k));
    const auto [x0, y0] = start[k];
    std::ostringstream d;
    d << "M" << svg.fmt(svg.px(x0)) << " " << svg.fmt(svg.py(y0));
    double ax = x0, ay = y0; // inside the view
    for(const auto& o : offsets[k]) {
      const double bx = x0 + o.first, by = y0 + o.second;
      // the part of the segment a-b up to where it leaves the view
      double t = 1;
      auto limit = [&](double from, double delta, double lo, double hi) {
        if(delta > 0 && from + t * delta > hi) t = (hi - from) / delta;
        if(delta < 0 && from + t * delta < lo) t = (lo - from) / delta;
      };
      limit(ax, bx - ax, view.xmin(), view.xmax());
      limit(ay, by - ay, view.ymin(), view.ymax());
      t = (std::max)(t, 0.0);
      d << " L" << svg.fmt(svg.px(ax + t * (bx - ax))) << " " << svg.fmt(svg.py(ay + t * (by - ay)));
      if(t < 1) break;
      ax = bx;
      ay = by;
    }
    svg.raw() << "<path class=\"path\" fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.2\" stroke-linejoin=\"round\" d=\"" << d.str()
              << "\"/>\n<circle cx=\"" << svg.fmt(svg.px(x0)) << "\" cy=\"" << svg.fmt(svg.py(y0)) << "\" r=\"2\" fill=\"" << color << "\"/>\n";
  }
}

template <class K>
void draw_frame(Separation_lower_bound_2::Svg_canvas& svg, const Plan_2<K>& plan)
{
  const CGAL::Bbox_2 b = plan.box.bbox();
  svg.rings({{{b.xmin(), b.ymin()}, {b.xmax(), b.ymin()}, {b.xmax(), b.ymax()}, {b.xmin(), b.ymax()}}}, "none", "#9e9e9e", 0.8,
            "stroke-dasharray=\"4 3\"");
  svg.rings({Separation_lower_bound_2::internal::to_double_ring(plan.atomic)}, "#9e9e9e", "#424242", 1.2);
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
SVG figure of a plan's pieces in place, each in its own colour (the paper's Fig. 10), with A
and the box (dashed). A piece is drawn as one shape: its convex parts filled, and one outline
around them (the edges two of its parts share are left out). The pieces that leave in more than
one move have their path drawn over them, at most `max_paths` of them (the largest by area; 0:
none): a polyline in a darker shade of the piece's colour, from a dot at the centroid of its
largest part through where that point is after each move (the last move, out of the box, runs
off the figure). Display only, in `double`.
*/
template <class K>
void write_pieces_svg(std::ostream& os, const Plan_2<K>& plan, const std::string& title, const std::string& subtitle = "",
                      double width_px = 800, std::size_t max_paths = 100)
{
  Separation_lower_bound_2::Svg_canvas svg = internal::plan_canvas(plan, 0.03, width_px);
  for(std::size_t k = 0; k < plan.pieces.size(); ++k) internal::draw_piece_path(svg, plan.pieces[k], internal::piece_color(k), "");
  internal::draw_frame(svg, plan);
  internal::draw_paths(svg, plan, internal::plan_view(plan, 0.03), max_paths);
  svg.label(16, 22, title, 14, "#111", "bold");
  if(!subtitle.empty()) svg.label(16, 40, subtitle, 12);
  svg.write(os);
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
SVG animation (SMIL, plays in a web browser) of a plan: the moves one after another, each
`seconds_per_move` long (shortened so that the whole plan lasts at most `max_seconds`); a
piece fades once it has left the box. Display only, in `double`.
*/
template <class K>
void write_plan_animation_svg(std::ostream& os, const Plan_2<K>& plan, const std::string& title, double seconds_per_move = 0.3,
                              double max_seconds = 60, double width_px = 800)
{
  Separation_lower_bound_2::Svg_canvas svg = internal::plan_canvas(plan, 0.25, width_px);
  const double dt = plan.moves.empty() ? seconds_per_move
                                       : (std::min)(seconds_per_move, max_seconds / static_cast<double>(plan.moves.size()));
  // each piece's moves: when they start and the offsets (pixels) after each
  const std::vector<std::size_t> index_of_id = internal::index_by_id(plan);
  struct Track { std::vector<double> times; std::vector<std::pair<double, double>> at; };
  std::vector<Track> tracks(plan.pieces.size());
  for(std::size_t m = 0; m < plan.moves.size(); ++m) {
    const auto& mv = plan.moves[m];
    if(mv.piece >= index_of_id.size() || index_of_id[mv.piece] == plan.pieces.size()) continue;
    Track& t = tracks[index_of_id[mv.piece]];
    if(t.times.empty()) {
      t.times.push_back(static_cast<double>(m) * dt);
      t.at.push_back({0, 0});
    }
    const auto last = t.at.back();
    t.times.push_back(static_cast<double>(m + 1) * dt);
    t.at.push_back({last.first + CGAL::to_double(mv.translation.x()) * svg.scale(), last.second - CGAL::to_double(mv.translation.y()) * svg.scale()});
  }
  using Separation_lower_bound_2::Svg_canvas;
  for(std::size_t k = 0; k < plan.pieces.size(); ++k) {
    const Track& t = tracks[k];
    svg.raw() << "<g>";
    if(t.times.size() >= 2) {
      const double begin = t.times.front(), dur = t.times.back() - begin;
      std::string values, key_times;
      for(std::size_t s = 0; s < t.times.size(); ++s) {
        values += (s ? ";" : "") + Svg_canvas::fmt(t.at[s].first) + " " + Svg_canvas::fmt(t.at[s].second);
        char kt[32];
        std::snprintf(kt, sizeof kt, "%s%.6f", s ? ";" : "", dur > 0 ? (t.times[s] - begin) / dur : 0.0);
        key_times += kt;
      }
      svg.raw() << "<animateTransform attributeName=\"transform\" type=\"translate\" begin=\"" << begin << "s\" dur=\"" << dur
                << "s\" values=\"" << values << "\" keyTimes=\"" << key_times << "\" fill=\"freeze\"/>"
                << "<set attributeName=\"opacity\" to=\"0.15\" begin=\"" << t.times.back() << "s\" fill=\"freeze\"/>";
    }
    svg.raw() << "\n";
    internal::draw_piece_path(svg, plan.pieces[k], internal::piece_color(k), "");
    svg.raw() << "</g>\n";
  }
  internal::draw_frame(svg, plan);
  svg.label(16, 22, title, 14, "#111", "bold");
  char sub[160];
  std::snprintf(sub, sizeof sub, "%zu pieces, %zu moves, %.3g s per move (reload to replay)", plan.pieces.size(), plan.moves.size(), dt);
  svg.label(16, 40, sub, 12);
  svg.write(os);
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_IO_PLAN_SVG_H

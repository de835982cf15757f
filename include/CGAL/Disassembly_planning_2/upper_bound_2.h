// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_UPPER_BOUND_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_UPPER_BOUND_2_H

#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Disassembly_planning_2/Grid_grouping_2.h>
#include <CGAL/Disassembly_planning_2/internal/Exact_clipping_2.h>
#include <CGAL/Disassembly_planning_2/Peeling_2.h>
#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Disassembly_planning_2/Transit_square_2.h>
#include <CGAL/Disassembly_planning_2/verify_plan_2.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>

#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
The box of the plan (DESIGN §4.1): the axis-aligned square centred on the bounding box of A
and B, its side `(1 + 2 * margin)` times the larger side of that bounding box. With B not
given (the square block around A) and margin 0 it is B's outer ring. Exact.
\throws Invalid_input if `margin < 0`.
*/
template <class K>
CGAL::Iso_rectangle_2<K> planning_box_2(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair,
                                        const typename K::FT& margin = typename K::FT(0))
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  if(margin < 0) throw Separation_lower_bound_2::Invalid_input("the box margin must not be negative");
  std::vector<Point> all(pair.atomic().vertices_begin(), pair.atomic().vertices_end());
  all.insert(all.end(), pair.divisible().outer_boundary().vertices_begin(), pair.divisible().outer_boundary().vertices_end());
  const internal::Exact_box<K> b(all);
  const FT half = (CGAL::max)(b.x1 - b.x0, b.y1 - b.y0) * (FT(1) + FT(2) * margin) / FT(2);
  const FT cx = (b.x0 + b.x1) / FT(2), cy = (b.y0 + b.y1) / FT(2);
  return CGAL::Iso_rectangle_2<K>(Point(cx - half, cy - half), Point(cx + half, cy + half));
}

/// The largest coordinate magnitude the planner accepts, 2^500 (about 3.3e150): CGAL 5.5's
/// Boolean set operations, which the planner uses, crash on Epeck coordinates whose squares
/// overflow a double (seen from about 1e160 on). The reader and the verifier have no such limit.
inline double max_planning_coordinate() { return std::ldexp(1.0, 500); }

/*!
\ingroup PkgDisassemblyPlanning2Ref
Refuses a planning box (`planning_box_2()`) that reaches beyond `max_planning_coordinate()`.
\throws Invalid_input with a one-line message saying how far it reaches.
*/
template <class K>
void check_planning_range_2(const CGAL::Iso_rectangle_2<K>& box)
{
  const typename K::FT limit(max_planning_coordinate());
  for(const typename K::FT& c : {box.xmin(), box.ymin(), box.xmax(), box.ymax()})
    if(CGAL::abs(c) > limit) {
      std::ostringstream reach;
      const double d = CGAL::to_double(CGAL::abs(c));
      if(std::isfinite(d)) reach << "about " << std::setprecision(3) << d;
      else reach << "beyond 1.8e308";
      throw Separation_lower_bound_2::Invalid_input("the planner supports coordinates up to 2^500 (about 3.3e150) in magnitude, its box included; this instance's box reaches " +
                                                   reach.str());
    }
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
How components are grouped into fewer pieces: `none` (the paper's Algorithm 1: one piece per
grid component), `paper` (the paper's Algorithm 2: grouped whole cells of the paper's grid,
`grid_grouping_2()` with `Grid_grouping_rule::paper`, Algorithm 1 for what is left), `peel`
(directional peeling first, then grouped grid cells with multi-step paths for what is left, then
Algorithm 1), `best` (all three, the plan with the fewest pieces).
*/
enum class Grouping { none, paper, peel, best };

inline const char* to_string(Grouping g)
{
  switch(g) {
    case Grouping::none: return "none";
    case Grouping::paper: return "paper";
    case Grouping::peel: return "peel";
    default: return "best";
  }
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
The directions tried by the peeling when none are given: the four cardinal ones, the four
diagonal ones and the eight (2, 1)-like ones between them, then for the edges of A their two
senses and their two normals (at most `max_from_edges` of these, taken evenly along A: the
cost of peeling grows with the number of directions); each direction once (parallel vectors of
the same sense are the same direction, compared exactly).
*/
template <class K>
std::vector<typename K::Vector_2> default_peel_directions(const CGAL::Polygon_2<K>& a, std::size_t max_from_edges = 64)
{
  typedef typename K::Vector_2 Vector;
  const int d[16][2] = {{1, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 1}, {-1, 2}, {-1, 1}, {-2, 1},
                        {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2}, {0, -1}, {1, -2}, {1, -1}, {2, -1}};
  std::vector<Vector> ds;
  auto add = [&](const Vector& v) {
    if(v == CGAL::NULL_VECTOR) return;
    for(const Vector& u : ds)
      if(CGAL::determinant(u, v) == 0 && u * v > 0) return;
    ds.push_back(v);
  };
  for(const auto& v : d) add(Vector(v[0], v[1]));
  std::vector<Vector> from_edges;
  for(std::size_t i = 0; i < a.size(); ++i) {
    const Vector e = a.vertex(static_cast<int>((i + 1) % a.size())) - a.vertex(static_cast<int>(i));
    for(const Vector& v : {e, -e, Vector(-e.y(), e.x()), Vector(e.y(), -e.x())}) from_edges.push_back(v);
  }
  // at most `max_from_edges` of them, evenly along A
  const std::size_t step = (from_edges.size() + max_from_edges - 1) / (std::max)(std::size_t(1), max_from_edges);
  for(std::size_t k = 0; k < from_edges.size(); k += (std::max)(std::size_t(1), step)) add(from_edges[k]);
  return ds;
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
Options of `upper_bound_2()`.
*/
template <class K>
struct Upper_bound_options
{
  Grouping grouping = Grouping::best;  ///< see `Grouping`
  std::vector<typename K::Vector_2> peel_directions; ///< empty: `default_peel_directions()` of A
  typename K::FT margin = 0;           ///< of the box, see `planning_box_2()`
  bool merge = true;                   ///< merge the triangles into larger convex polygons (Hertel-Mehlhorn)
  bool verify = true;                  ///< run `verify_plan_2()` on the plan before returning it
  std::size_t max_components = 400000;  ///< refuse a finer grid: about 7 KB each (camel: 20,908 components, 141 MiB peak)
  std::size_t max_merge_pieces = 300;  ///< merge adjacent pieces (`merge_pieces_2()`) in plans of at most this many pieces (0: never)
  std::size_t max_grid_cells = 250000;  ///< grouped cells (`grid_grouping_2()`) only on grids of at most this many cells (each round scans them all)
  std::size_t grid_candidates = static_cast<std::size_t>(-1); ///< motions into cleared cells evaluated per round of `grid_grouping_2()` (the most promising first; all by default)
  /// With `Grouping::best`, no further grouping is tried after this time (the plan without
  /// grouping is always made; `Upper_bound_2::skipped` lists the groupings left out). Default: none.
  std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)();
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
A grid cell: the square `[o.x + i w, o.x + (i + 1) w] x [o.y + j w, o.y + (j + 1) w]` of a
grid of width w and origin o (each convex polygon of the plan has its own).
*/
struct Grid_cell_2
{
  long i = 0, j = 0;
  bool operator==(const Grid_cell_2& o) const { return i == o.i && j == o.j; }
  bool operator!=(const Grid_cell_2& o) const { return !(*this == o); }
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
The upper bound of `upper_bound_2()`, with everything that led to it: the peels (if any), the
decomposition, the transit squares, the grids and the components of the grid plan, the plan
(the peels' entries first, then one entry per component), and the verifier's verdict.
*/
template <class K>
struct Upper_bound_2
{
  Plan_2<K> plan;                              ///< the certificate: pieces and moves ("divsep-plan-1")
  Convex_decomposition_2<K> decomposition;     ///< box - A in convex polygons, full or empty
  std::vector<Transit_square_2<K>> transit_squares; ///< of every adjacent pair, both ways, and to the exit
  Grid_2<K> grid;                              ///< spanning tree and width
  std::vector<std::size_t> parent_square;      ///< per polygon: its transit square towards the exit (tree edge)
  std::vector<typename K::FT> polygon_width;   ///< per polygon: the width of its grid (at least 2 `grid.width`)
  std::vector<typename K::Point_2> polygon_origin; ///< per polygon: the origin of its grid (cell (0, 0) lies in its transit square)
  std::vector<std::size_t> polygon_order;      ///< the polygons, breadth first from the exit (the order they are emptied)
  std::vector<std::size_t> component_polygon;  ///< per component (plan piece `first_component` + k): the convex polygon it was cut from
  std::vector<Grid_cell_2> component_cell;     ///< per component: its grid cell
  std::size_t components_in_squares = 0;       ///< components inside their polygon's transit square (moved first; 0 with grouped cells)
  Grouping grouping = Grouping::none;          ///< how the plan was made (`none`, `paper` or `peel`)
  std::vector<typename K::Vector_2> peels;     ///< the directions of the peels, in order
  std::vector<std::size_t> peel_region_counts; ///< per peel: its connected regions (pieces)
  std::size_t peel_regions = 0;                ///< pieces made by peeling (connected regions)
  typename K::FT cell_width = 0;               ///< the width of the grouped grid cells (0: no grid grouping)
  std::vector<Grid_round_2> grid_rounds;       ///< the rounds of `grid_grouping_2()` kept
  std::size_t grid_groups = 0;                 ///< pieces made of grouped grid cells
  std::size_t grid_cells = 0;                  ///< grid cells they consist of
  std::size_t first_component = 0;             ///< the plan's pieces from here on are the grid components
  std::size_t pieces_without_grouping = 0;     ///< with grouping: the pieces of the plan without grouping
  std::vector<std::pair<Grouping, std::size_t>> tried; ///< with grouping: the pieces of each plan made (`none` first), after merging
  std::vector<Grouping> skipped; ///< groupings of `best` not tried because `Upper_bound_options::deadline` had passed
  std::size_t merges = 0;                      ///< pieces merged into an earlier adjacent one (`merge_pieces_2()`)
  std::size_t merged_regions = 0;              ///< connected regions fewer by merging than the stages' counts say (beyond the merged grid components)
  Plan_verification verification;              ///< of `plan` (not run when the options say so)
  struct Seconds { double peeling = 0, grouping = 0, merging = 0, decomposition = 0, transit_squares = 0, grid = 0, components = 0, plan = 0, verification = 0, total = 0; } seconds;

  /// the smallest and the largest of the polygons' grid widths (0, 0 without polygons)
  std::pair<typename K::FT, typename K::FT> width_range() const
  {
    if(polygon_width.empty()) return {0, 0};
    const auto mm = std::minmax_element(polygon_width.begin(), polygon_width.end());
    return {*mm.first, *mm.second};
  }
  /// the grid components (pieces of the plan from `first_component` on)
  std::size_t components() const { return component_cell.size(); }
  /// the pieces B is cut into: every connected region a piece (a plan entry of a peel may move several at once)
  std::size_t pieces() const { return peel_regions + grid_groups + components() - merged_regions; }
  std::size_t moves() const { return plan.moves.size(); }
};


namespace internal {

// The paper's Algorithm 1 made exact (see upper_bound_2()) for the material bs (polygons with
// holes, disjoint interiors) in `out.plan.box`: fills the decomposition, squares, grid and
// components of `out` and appends the pieces and moves to `out.plan`.
template <class K>
void grid_plan(const CGAL::Polygon_2<K>& atomic, const std::vector<CGAL::Polygon_with_holes_2<K>>& bs,
               const Upper_bound_options<K>& options, Upper_bound_2<K>& out, bool single_grid = false)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  typedef typename K::Vector_2 Vector;
  typedef std::vector<Point> Ring;
  typedef Transit_square_2<K> Square;
  const std::size_t none = static_cast<std::size_t>(-1), exit = Square::exit;
  typedef std::chrono::steady_clock Clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const CGAL::Iso_rectangle_2<K> box = out.plan.box;
  auto t = Clock::now();
  out.decomposition = convex_decomposition_2(atomic, bs, box, options.merge);
  out.seconds.decomposition = since(t);
  const auto& polys = out.decomposition.cells;
  const std::size_t n = polys.size();
  t = Clock::now();
  out.transit_squares = transit_squares_2(out.decomposition, box);
  out.seconds.transit_squares = since(t);
  const auto& ts = out.transit_squares;

  // the grid and its tree, rooted at the exit
  t = Clock::now();
  const auto grid = grid_2<K>(n, ts);
  if(!grid) throw Separation_lower_bound_2::Invalid_input("a region of the box outside A cannot reach the box's sides (a void of A)");
  out.grid = *grid;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> square_of; // (from, to) -> index
  for(std::size_t k = 0; k < ts.size(); ++k) square_of.emplace(std::make_pair(ts[k].from, ts[k].to), k);
  std::vector<std::vector<std::size_t>> neighbours(n + 1); // node n: the exit
  auto node = [&](std::size_t c) { return c == exit ? n : c; };
  for(std::size_t k : grid->tree) {
    neighbours[node(ts[k].from)].push_back(ts[k].to);
    neighbours[node(ts[k].to)].push_back(ts[k].from);
  }
  out.parent_square.assign(n, none);
  {
    std::deque<std::size_t> queue{exit};
    std::vector<bool> seen(n + 1, false);
    seen[n] = true;
    while(!queue.empty()) {
      const std::size_t x = queue.front();
      queue.pop_front();
      for(std::size_t y : neighbours[node(x)]) {
        if(seen[node(y)]) continue;
        seen[node(y)] = true;
        out.parent_square[y] = square_of.at(std::make_pair(y, x));
        out.polygon_order.push_back(y);
        queue.push_back(y);
      }
    }
  }
  // each polygon's grid: its width is the smallest axis-aligned transit square on its way to
  // the exit (the tree maximises that bottleneck for every polygon at once), at least 2 w; its
  // origin the lower left corner of the axis-aligned square inscribed in its own transit square
  // S_P, so that the cell (0, 0) lies in S_P. Grid lines and steps are shared numbers (one
  // exact value each).
  struct Frame
  {
    FT w, ox, oy;
    std::map<long, FT> xs, ys, steps;
  };
  // the lower left corner of the axis-aligned square (side a) inscribed in a transit square
  auto inscribed_corner = [](const std::array<Point, 4>& q, const FT& a) {
    const FT cx = (q[0].x() + q[1].x() + q[2].x() + q[3].x()) / FT(4), cy = (q[0].y() + q[1].y() + q[2].y() + q[3].y()) / FT(4);
    return Point(cx - a / FT(2), cy - a / FT(2));
  };
  std::vector<FT> bottleneck(n, FT(0));
  std::vector<Frame> frames(n);
  out.polygon_width.assign(n, FT(0));
  out.polygon_origin.assign(n, Point(0, 0));
  for(std::size_t p : out.polygon_order) {
    const Square& up = ts[out.parent_square[p]];
    bottleneck[p] = up.axis_aligned_side;
    if(up.to != exit) bottleneck[p] = (CGAL::min)(bottleneck[p], bottleneck[up.to]);
    Point o = inscribed_corner(up.mirror, up.axis_aligned_side);
    if(single_grid) {
      // the paper's single grid (width w, lines through the box's corner): the grid cell at or
      // right above o lies in the inscribed square (its side is at least 2 w)
      bottleneck[p] = grid->width;
      const FT& w = grid->width;
      o = Point(box.xmin() - FT(static_cast<double>(internal::floor_to_long((box.xmin() - o.x()) / w))) * w,
                box.ymin() - FT(static_cast<double>(internal::floor_to_long((box.ymin() - o.y()) / w))) * w);
    }
    frames[p].w = out.polygon_width[p] = bottleneck[p];
    frames[p].ox = o.x();
    frames[p].oy = o.y();
    out.polygon_origin[p] = o;
  }
  auto cached = [](std::map<long, FT>& m, long i, const FT& o, const FT& step) -> const FT& {
    auto it = m.find(i);
    if(it == m.end()) it = m.emplace(i, o + FT(static_cast<double>(i)) * step).first;
    return it->second;
  };
  auto square_ring = [&](Frame& f, const Grid_cell_2& c) {
    const FT &x0 = cached(f.xs, c.i, f.ox, f.w), &x1 = cached(f.xs, c.i + 1, f.ox, f.w);
    const FT &y0 = cached(f.ys, c.j, f.oy, f.w), &y1 = cached(f.ys, c.j + 1, f.oy, f.w);
    return Ring{Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)};
  };
  // a square of side s with lower left corner c inside the convex ring q (exactly)
  auto check_inside = [&](const std::array<Point, 4>& q, const Point& c, const FT& side) {
    const Ring r{c, c + Vector(side, 0), c + Vector(side, side), c + Vector(0, side)};
    if(!internal::all_inside_convex<K>(Ring(q.begin(), q.end()), r))
      throw std::logic_error("internal error: a grid cell is not inside its transit square");
  };
  out.seconds.grid = since(t);
  if(single_grid) {
    const double cells = std::ceil(CGAL::to_double((CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin()) / grid->width));
    if(cells * cells > static_cast<double>(options.max_grid_cells))
      throw std::length_error("the single grid would have more than " + std::to_string(options.max_grid_cells) + " cells");
  }

  // the components of every full polygon
  t = Clock::now();
  struct Component { Ring ring; Grid_cell_2 cell; bool in_square; };
  std::vector<std::vector<Component>> components(n);
  std::size_t total = 0;
  for(std::size_t p = 0; p < n; ++p) {
    if(!polys[p].full) continue;
    Frame& f = frames[p];
    const Ring poly = internal::cleaned<K>(Ring(polys[p].polygon.vertices_begin(), polys[p].polygon.vertices_end()));
    const Square& up = ts[out.parent_square[p]];
    const Ring sp(up.mirror.begin(), up.mirror.end());
    const internal::Exact_box<K> bb(poly);
    const long i0 = internal::floor_to_long((bb.x0 - f.ox) / f.w), i1 = -internal::floor_to_long((f.ox - bb.x1) / f.w); // floor, ceil
    const long j0 = internal::floor_to_long((bb.y0 - f.oy) / f.w), j1 = -internal::floor_to_long((f.oy - bb.y1) / f.w);
    if(static_cast<double>(i1 - i0) * static_cast<double>(j1 - j0) + static_cast<double>(total) > static_cast<double>(options.max_components))
      throw std::length_error("the grid is too fine: more than " + std::to_string(options.max_components) + " components");
    for(long i = i0; i < i1; ++i)
      for(long j = j0; j < j1; ++j) {
        const Grid_cell_2 c{i, j};
        const Ring g = square_ring(f, c);
        Ring piece;
        if(internal::all_inside_convex<K>(poly, g)) piece = g;
        else {
          piece = g;
          for(std::size_t e = 0; e < poly.size() && !piece.empty(); ++e) piece = internal::clip_left<K>(piece, poly[e], poly[(e + 1) % poly.size()]);
          piece = internal::cleaned<K>(std::move(piece));
          if(piece.empty()) continue;
        }
        // cut along the border of S_P
        if(internal::all_inside_convex<K>(sp, piece)) components[p].push_back({std::move(piece), c, true});
        else if(internal::interiors_disjoint<K>(sp, piece)) components[p].push_back({std::move(piece), c, false});
        else {
          Ring inside = piece;
          for(std::size_t e = 0; e < 4; ++e) inside = internal::clip_left<K>(inside, sp[e], sp[(e + 1) % 4]);
          inside = internal::cleaned<K>(std::move(inside));
          if(!inside.empty()) components[p].push_back({std::move(inside), c, true});
          Ring rest = piece; // beyond edge e, inside the edges before it
          for(std::size_t e = 0; e < 4 && !rest.empty(); ++e) {
            Ring beyond = internal::cleaned<K>(internal::clip_left<K>(rest, sp[(e + 1) % 4], sp[e]));
            if(!beyond.empty()) components[p].push_back({std::move(beyond), c, false});
            rest = internal::cleaned<K>(internal::clip_left<K>(rest, sp[e], sp[(e + 1) % 4]));
          }
        }
      }
    total += components[p].size();
  }
  out.seconds.components = since(t);

  // the plan
  t = Clock::now();
  for(std::size_t p : out.polygon_order) {
    auto& cs = components[p];
    if(cs.empty()) continue;
    Frame& f = frames[p];
    const FT& w = f.w;
    const Square& up = ts[out.parent_square[p]];
    check_inside(up.mirror, Point(f.ox, f.oy), w); // the target cell (0, 0) of phase 2
    // crossing a transit square: the translation taking the mirror onto the square
    auto across = [](const Square& s) { return s.square[0] - s.mirror[0]; };
    // the way out from the crossing into the parent: in each ancestor Q, to a square of side w
    // at the corner of the square inscribed in Q's own transit square, then across it; the
    // moves are the same for every piece of P (shared numbers) but for the first, which depends
    // on where the piece crossed
    const Point crossed = Point(f.ox, f.oy) + across(up); // where the target cell lands in S_Q
    std::vector<Point> stops;      // the corners of the ancestors' squares
    std::vector<Vector> crossings; // across each ancestor's transit square
    for(std::size_t q = up.to; q != exit; q = ts[out.parent_square[q]].to) {
      const Square& s = ts[out.parent_square[q]];
      stops.push_back(inscribed_corner(s.mirror, s.axis_aligned_side));
      check_inside(s.mirror, stops.back(), w);
      crossings.push_back(across(s));
    }
    std::vector<Vector> onward; // from stop k, crossed, to stop k + 1
    for(std::size_t k = 0; k + 1 < stops.size(); ++k) onward.push_back(stops[k + 1] - (stops[k] + crossings[k]));
    const Vector into_parent = across(up);
    const Vector from_target = stops.empty() ? Vector(0, 0) : stops[0] - crossed;
    auto emit = [&](Component& c, const std::vector<Vector>& first) {
      const std::size_t id = out.plan.pieces.size();
      out.plan.pieces.push_back({id, {CGAL::Polygon_2<K>(c.ring.begin(), c.ring.end())}});
      out.component_polygon.push_back(p);
      out.component_cell.push_back(c.cell);
      auto go = [&](const Vector& v) {
        if(v != CGAL::NULL_VECTOR) out.plan.moves.push_back({id, v});
      };
      for(const Vector& v : first) go(v);
      for(std::size_t k = 0; k < stops.size(); ++k) {
        if(k > 0) go(onward[k - 1]);
        go(crossings[k]);
      }
    };
    auto step = [&](long d) -> const FT& { return cached(f.steps, d, FT(0), w); };
    // phase 1: the components inside S_P cross into the (empty) S_Q by the same translation,
    // the foremost along it first: a sweep only enters grid cells further along (exact keys)
    std::vector<std::size_t> first, second;
    for(std::size_t c = 0; c < cs.size(); ++c) (cs[c].in_square ? first : second).push_back(c);
    {
      std::vector<FT> key(cs.size(), FT(0));
      for(std::size_t c : first) key[c] = FT(static_cast<double>(cs[c].cell.i)) * into_parent.x() + FT(static_cast<double>(cs[c].cell.j)) * into_parent.y();
      std::sort(first.begin(), first.end(), [&](std::size_t a, std::size_t b) {
        if(key[a] != key[b]) return key[a] > key[b];
        if(cs[a].cell.i != cs[b].cell.i) return cs[a].cell.i < cs[b].cell.i;
        return cs[a].cell.j < cs[b].cell.j;
      });
    }
    for(std::size_t c : first) {
      out.components_in_squares++;
      // after crossing, its cell's corner is at corner + into_parent; from there to the first stop
      const Point corner(cached(f.xs, cs[c].cell.i, f.ox, w), cached(f.ys, cs[c].cell.j, f.oy, w));
      emit(cs[c], {into_parent, stops.empty() ? Vector(0, 0) : stops[0] - (corner + into_parent)});
    }
    // phase 2: the rest, nearest to the target cell (0, 0) in the now empty S_P first (a sweep
    // only enters cells strictly nearer); the parts of one grid cell in an order where no
    // part's sweep meets a part still waiting
    auto distance2 = [](const Grid_cell_2& a) {
      return static_cast<double>(a.i) * static_cast<double>(a.i) + static_cast<double>(a.j) * static_cast<double>(a.j); // exact
    };
    std::sort(second.begin(), second.end(), [&](std::size_t a, std::size_t b) {
      const double da = distance2(cs[a].cell), db = distance2(cs[b].cell);
      if(da != db) return da < db;
      if(cs[a].cell.i != cs[b].cell.i) return cs[a].cell.i < cs[b].cell.i;
      if(cs[a].cell.j != cs[b].cell.j) return cs[a].cell.j < cs[b].cell.j;
      return a < b;
    });
    for(std::size_t s = 0; s < second.size();) {
      std::size_t e = s + 1;
      while(e < second.size() && cs[second[e]].cell == cs[second[s]].cell) ++e;
      std::vector<std::size_t> group(second.begin() + static_cast<std::ptrdiff_t>(s), second.begin() + static_cast<std::ptrdiff_t>(e));
      const Grid_cell_2 g = cs[group[0]].cell;
      const Vector to_target(step(-g.i), step(-g.j));
      if(group.size() > 1) {
        std::vector<std::size_t> ordered;
        while(!group.empty()) {
          bool moved = false;
          for(std::size_t a = 0; a < group.size() && !moved; ++a) {
            const Ring sw = internal::swept_hull<K>(cs[group[a]].ring, to_target);
            bool free = true;
            for(std::size_t b = 0; b < group.size() && free; ++b)
              if(b != a && !internal::interiors_disjoint<K>(sw, cs[group[b]].ring)) free = false;
            if(free) {
              ordered.push_back(group[a]);
              group.erase(group.begin() + static_cast<std::ptrdiff_t>(a));
              moved = true;
            }
          }
          if(!moved) throw std::logic_error("internal error: the parts of a grid cell block each other");
        }
        group = std::move(ordered);
      }
      for(std::size_t c : group) emit(cs[c], {to_target, into_parent, from_target});
      s = e;
    }
  }
  out.seconds.plan = since(t);
}

// After a peel: the plan's sizes, the peels so far, and what is left of B
template <class K>
struct Stage_state
{
  std::size_t pieces = 0, moves = 0, peels = 0, peel_regions = 0;
  std::vector<CGAL::Polygon_with_holes_2<K>> left;
};

// The peels (directional peeling, greedy over `directions`) of B, appended to `out.plan`; the
// state after each of them (and before the first)
template <class K>
std::vector<Stage_state<K>> peel_plan(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair,
                                      const std::vector<typename K::Vector_2>& directions, Upper_bound_2<K>& out,
                                      std::vector<std::pair<std::vector<CGAL::Polygon_with_holes_2<K>>, typename K::Vector_2>>* cleared = nullptr)
{
  typedef typename K::FT FT;
  typedef typename K::Vector_2 Vector;
  const auto& box = out.plan.box;
  const FT side = (CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin());
  std::vector<Vector> ds, long_ds;
  std::vector<CGAL::Polygon_set_2<K>> shadows;
  for(const Vector& d : directions) {
    const FT m = (CGAL::max)(CGAL::abs(d.x()), CGAL::abs(d.y()));
    if(m == 0) continue;
    ds.push_back(d);
    long_ds.push_back(d * (FT(2) * side / m)); // at least twice the side in x or y: out of the box
    shadows.push_back(shadow_2(pair.atomic(), long_ds.back()));
  }
  CGAL::Polygon_set_2<K> remaining(pair.divisible());
  std::vector<Stage_state<K>> steps{{0, 0, 0, 0, {pair.divisible()}}};
  while(!remaining.is_empty()) {
    std::size_t best = ds.size();
    Peel_2<K> chosen;
    for(std::size_t k = 0; k < ds.size(); ++k) {
      Peel_2<K> p = peel_2(remaining, shadows[k], ds[k], long_ds[k]);
      if(p.regions.empty()) continue;
      // the most area per region (then the most area)
      const FT score = p.area / FT(static_cast<double>(p.regions.size()));
      const FT chosen_score = best == ds.size() ? FT(0) : chosen.area / FT(static_cast<double>(chosen.regions.size()));
      if(best == ds.size() || score > chosen_score || (score == chosen_score && p.area > chosen.area)) {
        best = k;
        chosen = std::move(p);
      }
    }
    if(best == ds.size()) break;
    // one plan entry per group, moved once by L d
    for(std::size_t r = 0; r < chosen.regions.size();) {
      std::size_t e = r;
      Piece_2<K> piece{out.plan.pieces.size(), {}};
      while(e < chosen.regions.size() && chosen.group[e] == chosen.group[r]) {
        for(auto& t : triangles_of(chosen.regions[e])) piece.parts.push_back(std::move(t));
        ++e;
      }
      out.plan.moves.push_back({piece.id, chosen.translation});
      out.plan.pieces.push_back(std::move(piece));
      r = e;
    }
    out.peel_regions += chosen.regions.size();
    if(cleared) cleared->push_back({chosen.regions, chosen.translation});
    out.peels.push_back(chosen.direction);
    out.peel_region_counts.push_back(chosen.regions.size());
    remaining.intersection(shadows[best]);
    std::vector<CGAL::Polygon_with_holes_2<K>> left;
    remaining.polygons_with_holes(std::back_inserter(left));
    steps.push_back({out.plan.pieces.size(), out.plan.moves.size(), out.peels.size(), out.peel_regions, std::move(left)});
  }
  return steps;
}

// Grouped cells (`grid_grouping_2()`) on the single grid of the grid plan of `material`, whose
// components not inside a moved cell follow as in that plan (less material present can only
// free their ways), appended to `out` (its peels, if any, already in): the paper's Algorithm 2
// with its fallback to Algorithm 1
template <class K>
void grouped_grid_plan(const CGAL::Polygon_2<K>& atomic, const std::vector<CGAL::Polygon_with_holes_2<K>>& material,
                       const std::vector<std::pair<std::vector<CGAL::Polygon_with_holes_2<K>>, typename K::Vector_2>>& cleared,
                       Grid_grouping_rule rule, const Upper_bound_options<K>& options, Upper_bound_2<K>& out)
{
  typedef std::chrono::steady_clock Clock;
  typedef typename K::FT FT;
  Upper_bound_2<K> alg1;
  alg1.plan.box = out.plan.box;
  Upper_bound_options<K> limited = options; // more components than that: more cells than grouped
  limited.max_components = (std::min)(options.max_components, 2 * options.max_grid_cells);
  grid_plan(atomic, material, limited, alg1, true);
  const auto t = Clock::now();
  // the cells' material in convex parts: the components in them
  const FT& w = alg1.grid.width;
  const CGAL::Iso_rectangle_2<K>& box = out.plan.box;
  const long n = internal::cells_across(box, w);
  std::vector<std::pair<long, long>> offset; // per polygon: its grid's cells in the single grid
  for(const auto& o : alg1.polygon_origin)
    offset.push_back({internal::floor_to_long((o.x() - box.xmin()) / w), internal::floor_to_long((o.y() - box.ymin()) / w)});
  auto cell_of = [&](std::size_t c) {
    const auto& o = offset[alg1.component_polygon[c]];
    return std::make_pair(alg1.component_cell[c].i + o.first, alg1.component_cell[c].j + o.second);
  };
  std::vector<std::vector<CGAL::Polygon_2<K>>> parts_by_cell;
  if(static_cast<double>(n) * static_cast<double>(n) > static_cast<double>(options.max_grid_cells))
    throw std::length_error("the single grid has more than " + std::to_string(options.max_grid_cells) + " cells");
  {
    parts_by_cell.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
    for(std::size_t c = 0; c < alg1.components(); ++c) {
      const auto [i, j] = cell_of(c);
      if(i < 0 || j < 0 || i >= n || j >= n) throw std::logic_error("internal error: a component outside the grid");
      const auto& piece = alg1.plan.pieces[c].parts;
      auto& into = parts_by_cell[static_cast<std::size_t>(i) + static_cast<std::size_t>(n) * static_cast<std::size_t>(j)];
      into.insert(into.end(), piece.begin(), piece.end());
    }
  }
  const Grid_grouping_2<K> gg = grid_grouping_2(atomic, material, w, rule, out.plan, cleared, options.max_grid_cells, parts_by_cell.empty() ? nullptr : &parts_by_cell, options.grid_candidates);
  out.seconds.grouping = std::chrono::duration<double>(Clock::now() - t).count();
  out.cell_width = gg.grid.w;
  out.grid_rounds = gg.rounds;
  out.grid_groups = gg.regions();
  out.grid_cells = gg.moved_cells.size();
  std::vector<unsigned char> moved(gg.grid.size(), 0);
  for(std::size_t c : gg.moved_cells) moved[c] = 1;
  // the components left, with their moves (each piece's moves are consecutive in the plan)
  out.first_component = out.plan.pieces.size();
  std::vector<std::size_t> new_id(alg1.plan.pieces.size(), static_cast<std::size_t>(-1));
  for(std::size_t c = 0; c < alg1.components(); ++c) {
    const std::size_t p = alg1.component_polygon[c];
    const auto [i, j] = cell_of(c);
    if(i >= 0 && j >= 0 && i < gg.grid.n && j < gg.grid.n && moved[gg.grid.index(i, j)]) continue;
    new_id[c] = out.plan.pieces.size();
    out.plan.pieces.push_back({new_id[c], alg1.plan.pieces[c].parts});
    out.component_polygon.push_back(p);
    out.component_cell.push_back(alg1.component_cell[c]);
  }
  for(const auto& m : alg1.plan.moves)
    if(new_id[m.piece] != static_cast<std::size_t>(-1)) out.plan.moves.push_back({new_id[m.piece], m.translation});
  out.decomposition = std::move(alg1.decomposition);
  out.transit_squares = std::move(alg1.transit_squares);
  out.grid = alg1.grid;
  out.parent_square = std::move(alg1.parent_square);
  out.polygon_width = std::move(alg1.polygon_width);
  out.polygon_origin = std::move(alg1.polygon_origin);
  out.polygon_order = std::move(alg1.polygon_order);
  const auto& s = alg1.seconds;
  out.seconds.decomposition = s.decomposition;
  out.seconds.transit_squares = s.transit_squares;
  out.seconds.grid = s.grid;
  out.seconds.components = s.components;
  out.seconds.plan = s.plan;
}

// the plan without grouping (`none` null), or grouped (`paper`, `peel`; `none`: the plan
// without grouping, whose components are the budget of the grid plans after peeling); not
// verified yet
template <class K>
Upper_bound_2<K> plan_with(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair, const Upper_bound_options<K>& options, Grouping mode,
                           const Upper_bound_2<K>* none = nullptr)
{
  typedef std::chrono::steady_clock Clock;
  typedef CGAL::Polygon_with_holes_2<K> PWH;
  const auto start = Clock::now();
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  Upper_bound_2<K> out;
  out.plan.atomic = pair.atomic();
  out.plan.divisible = pair.divisible();
  out.plan.box = planning_box_2(pair, options.margin);
  if(mode == Grouping::none || none == nullptr) {
    grid_plan(pair.atomic(), {pair.divisible()}, options, out);
    mode = Grouping::none;
  } else if(mode == Grouping::paper) {
    grouped_grid_plan<K>(pair.atomic(), {pair.divisible()}, {}, Grid_grouping_rule::paper, options, out);
  } else {
    const auto t = Clock::now();
    std::vector<std::pair<std::vector<PWH>, typename K::Vector_2>> cleared;
    const std::vector<Stage_state<K>> states =
      peel_plan(pair, options.peel_directions.empty() ? default_peel_directions(pair.atomic()) : options.peel_directions, out, &cleared);
    out.seconds.peeling = since(t);
    // the grid plan for what is left; where slivers left by the peels make its grid finer than
    // the grid plan of the whole of B (its components: the budget), with fewer peels (the last
    // ones undone), down to none
    const std::size_t budget = (std::min)(options.max_components, 4 * none->components() + 1000); // room for the estimate by polygon boxes
    Upper_bound_options<K> limited = options;
    limited.max_components = budget;
    const Upper_bound_2<K> peeled = out;
    for(std::size_t k = states.size(); k-- > 0;) {
      const Stage_state<K>& st = states[k];
      out = peeled;
      out.plan.pieces.resize(st.pieces);
      out.plan.moves.resize(st.moves);
      out.peels.resize(st.peels);
      out.peel_region_counts.resize(st.peels);
      out.peel_regions = st.peel_regions;
      out.first_component = out.plan.pieces.size();
      try {
        if(!st.left.empty()) grid_plan(pair.atomic(), st.left, k == 0 ? options : limited, out);
        break;
      } catch(const std::length_error&) {
        if(k == 0) throw;
      }
    }
    // after all the peels: grouped cells with multi-step paths (into the cleared space, then
    // on as what cleared it), on the single grid of what is left; kept if fewer pieces
    if(out.peels.size() == peeled.peels.size()) {
      const std::vector<PWH>& left = states.back().left;
      if(!left.empty() && out.components() > 1) {
        Upper_bound_2<K> grouped = peeled;
        grouped.first_component = grouped.plan.pieces.size();
        try {
          grouped_grid_plan<K>(pair.atomic(), left, cleared, Grid_grouping_rule::most_per_piece, limited, grouped);
          if(grouped.pieces() < out.pieces()) {
            grouped.seconds.peeling = out.seconds.peeling;
            out = std::move(grouped);
          }
        } catch(const std::length_error&) {
          // the single grid too fine: not grouped
        }
      }
    }
  }
  out.grouping = mode;
  out.seconds.total = since(start);
  return out;
}

// do two convex polygons have edges overlapping in a segment of positive length? Exact.
template <class K>
bool share_a_segment(const Convex<K>& a, const Convex<K>& b)
{
  for(std::size_t i = 0; i < a.size(); ++i) {
    const auto& p = a[i];
    const auto& q = a[(i + 1) % a.size()];
    const auto lo = (CGAL::min)(p, q), hi = (CGAL::max)(p, q); // lexicographic: the order along the line
    for(std::size_t j = 0; j < b.size(); ++j) {
      const auto& r = b[j];
      const auto& s = b[(j + 1) % b.size()];
      if(CGAL::orientation(p, q, r) != CGAL::COLLINEAR || CGAL::orientation(p, q, s) != CGAL::COLLINEAR) continue;
      if((CGAL::max)(lo, (CGAL::min)(r, s)) < (CGAL::min)(hi, (CGAL::max)(r, s))) return true;
    }
  }
  return false;
}

// the connected regions of a piece's parts
template <class K>
std::size_t regions_of(const std::vector<CGAL::Polygon_2<K>>& parts)
{
  CGAL::Polygon_set_2<K> u;
  u.join(parts.begin(), parts.end());
  return u.number_of_polygons_with_holes();
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
Merges pieces of `plan` (issue 7, "merging"): a piece Q is merged into an earlier piece P it
touches along a boundary of positive length (their union has fewer connected regions than the
two) when Q can make P's moves with P, at P's time: the sweeps of Q's parts along P's moves miss
A and every piece still present then (the later ones, at their places). That is what the
verifier checks for the merged piece; the other pieces only lose an obstacle (Q leaves earlier).
Greedy, in plan order. Requires each piece's moves to be consecutive in the plan, in the order
of the pieces (as the planners make them); otherwise nothing is merged. Returns, per piece of
the merged plan, the pieces of the input it is made of (the first one giving its moves); adds
to `regions_fewer`, if given, how many connected regions of material the merges joined.
*/
template <class K>
std::vector<std::vector<std::size_t>> merge_pieces_2(Plan_2<K>& plan, std::size_t* regions_fewer = nullptr)
{
  typedef internal::Verification_kernel EK; // the sweeps in eager exact rationals
  typedef typename EK::Vector_2 Vector;
  typedef internal::Convex<EK> Convex;
  CGAL::Cartesian_converter<K, EK> to_exact;
  const std::size_t n = plan.pieces.size();
  std::vector<std::vector<std::size_t>> made_of(n);
  for(std::size_t k = 0; k < n; ++k) made_of[k] = {k};
  // each piece's moves, consecutive and in the pieces' order
  std::vector<std::vector<Vector>> moves(n);
  std::vector<std::size_t> index(n, n);
  for(std::size_t k = 0; k < n; ++k)
    if(plan.pieces[k].id < n) index[plan.pieces[k].id] = k; else return made_of;
  std::size_t last = 0;
  for(const auto& m : plan.moves) {
    if(m.piece >= n || index[m.piece] == n || index[m.piece] < last) return made_of;
    last = index[m.piece];
    moves[last].push_back(to_exact(m.translation));
  }
  std::vector<std::vector<Convex>> parts(n);
  std::vector<std::vector<CGAL::Bbox_2>> boxes(n);
  std::vector<CGAL::Bbox_2> piece_box(n);
  for(std::size_t k = 0; k < n; ++k) {
    for(const auto& p : plan.pieces[k].parts) {
      const CGAL::Polygon_2<EK> e = internal::converted(p);
      parts[k].push_back(Convex(e.vertices_begin(), e.vertices_end()));
      boxes[k].push_back(internal::bbox_of<EK>(parts[k].back()));
      piece_box[k] += boxes[k].back();
    }
  }
  internal::Boxed<EK> a_triangles;
  const CGAL::Polygon_2<EK> ea = internal::converted(plan.atomic);
  for(auto& t : internal::odd_depth_triangles<EK>({Convex(ea.vertices_begin(), ea.vertices_end())})) a_triangles.add(std::move(t));
  std::vector<std::size_t> regions(n);
  for(std::size_t k = 0; k < n; ++k) regions[k] = internal::regions_of(plan.pieces[k].parts);
  std::vector<bool> gone(n, false);
  std::vector<Vector> total(n, CGAL::NULL_VECTOR);
  for(std::size_t k = 0; k < n; ++k)
    for(const Vector& v : moves[k]) total[k] = total[k] + v;
  // may q make p's moves at p's time (and end beyond a side of the box with p)?
  auto can_follow = [&](std::size_t p, std::size_t q) {
    Vector offset = CGAL::NULL_VECTOR;
    for(const Vector& v : moves[p]) {
      for(const Convex& part : parts[q]) {
        Convex at = part;
        for(auto& x : at) x = x + offset;
        const Convex sweep = internal::swept_hull<EK>(at, v);
        if(a_triangles.first_overlap(sweep) != static_cast<std::size_t>(-1)) return false;
        const CGAL::Bbox_2 b = internal::bbox_of<EK>(sweep);
        for(std::size_t r = p + 1; r < n; ++r) {
          if(r == q || gone[r] || !CGAL::do_overlap(b, piece_box[r])) continue;
          for(std::size_t j = 0; j < parts[r].size(); ++j)
            if(CGAL::do_overlap(b, boxes[r][j]) && !internal::interiors_disjoint<EK>(sweep, parts[r][j])) return false;
        }
      }
      offset = offset + v;
    }
    // and it ends beyond the side of the box p ends beyond
    const CGAL::Iso_rectangle_2<EK> box(to_exact(plan.box.min()), to_exact(plan.box.max()));
    bool sides[4] = {true, true, true, true}; // x <= xmin, x >= xmax, y <= ymin, y >= ymax
    for(std::size_t k : {p, q})
      for(const Convex& part : parts[k])
        for(const auto& x : part) {
          const auto y = x + (k == q ? offset : CGAL::NULL_VECTOR) + (k == p ? total[p] : CGAL::NULL_VECTOR);
          sides[0] = sides[0] && y.x() <= box.xmin();
          sides[1] = sides[1] && y.x() >= box.xmax();
          sides[2] = sides[2] && y.y() <= box.ymin();
          sides[3] = sides[3] && y.y() >= box.ymax();
        }
    return sides[0] || sides[1] || sides[2] || sides[3];
  };
  // do p and q touch along a segment of positive length (two of their convex parts share one)?
  auto touch = [&](std::size_t p, std::size_t q) {
    for(std::size_t i = 0; i < parts[p].size(); ++i)
      for(std::size_t j = 0; j < parts[q].size(); ++j)
        if(CGAL::do_overlap(boxes[p][i], boxes[q][j]) && internal::share_a_segment<EK>(parts[p][i], parts[q][j])) return true;
    return false;
  };
  for(std::size_t p = 0; p < n; ++p) {
    if(gone[p]) continue;
    for(bool grew = true; grew;) {
      grew = false;
      for(std::size_t q = p + 1; q < n; ++q) {
        if(gone[q] || !CGAL::do_overlap(piece_box[p], piece_box[q])) continue;
        if(!touch(p, q) || !can_follow(p, q)) continue;
        std::vector<CGAL::Polygon_2<K>> both = plan.pieces[p].parts;
        both.insert(both.end(), plan.pieces[q].parts.begin(), plan.pieces[q].parts.end());
        const std::size_t together = internal::regions_of(both);
        if(regions_fewer) *regions_fewer += regions[p] + regions[q] - together;
        plan.pieces[p].parts = std::move(both);
        for(std::size_t j = 0; j < parts[q].size(); ++j) {
          parts[p].push_back(parts[q][j]);
          boxes[p].push_back(boxes[q][j]);
        }
        piece_box[p] += piece_box[q];
        regions[p] = together;
        made_of[p].insert(made_of[p].end(), made_of[q].begin(), made_of[q].end());
        gone[q] = true;
        grew = true;
      }
    }
  }
  // the merged plan
  std::vector<Piece_2<K>> pieces;
  std::vector<std::vector<std::size_t>> out_made_of;
  std::vector<std::size_t> new_id(n, n);
  for(std::size_t k = 0; k < n; ++k) {
    if(gone[k]) continue;
    new_id[k] = pieces.size();
    pieces.push_back({pieces.size(), std::move(plan.pieces[k].parts)});
    out_made_of.push_back(made_of[k]);
  }
  std::vector<Move_2<K>> kept;
  for(const auto& m : plan.moves)
    if(!gone[index[m.piece]]) kept.push_back({new_id[index[m.piece]], m.translation});
  plan.pieces = std::move(pieces);
  plan.moves = std::move(kept);
  return out_made_of;
}

namespace internal {

// merging on a plan of the planner (if small enough), its counts kept exact: the merged grid
// components leave the component lists, the regions fewer beyond them go to `merged_regions`
template <class K>
void merged(Upper_bound_2<K>& out, const Upper_bound_options<K>& options)
{
  if(out.plan.pieces.size() > options.max_merge_pieces || out.plan.pieces.size() < 2) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<bool> merged_away(out.plan.pieces.size(), false);
  std::size_t fewer = 0;
  const auto made_of = merge_pieces_2(out.plan, &fewer);
  for(const auto& m : made_of)
    for(std::size_t k = 1; k < m.size(); ++k) {
      merged_away[m[k]] = true;
      ++out.merges;
    }
  out.merged_regions += fewer;
  // grid components merged into an earlier piece: out of the component lists (their one region
  // each counted there already)
  std::vector<std::size_t> polygon;
  std::vector<Grid_cell_2> cell;
  std::size_t first = out.first_component;
  for(std::size_t k = 0; k < out.first_component; ++k)
    if(merged_away[k]) --first;
  for(std::size_t c = 0; c < out.component_cell.size(); ++c) {
    if(merged_away[out.first_component + c]) {
      out.merged_regions -= 1;
      continue;
    }
    polygon.push_back(out.component_polygon[c]);
    cell.push_back(out.component_cell[c]);
  }
  out.component_polygon = std::move(polygon);
  out.component_cell = std::move(cell);
  out.first_component = first;
  out.seconds.merging = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.seconds.total += out.seconds.merging;
}

// the plan kept, verified if asked (the verification's seconds added to the total)
template <class K>
Upper_bound_2<K> verified(Upper_bound_2<K> out, const Upper_bound_options<K>& options)
{
  if(options.verify) {
    typedef std::chrono::steady_clock Clock;
    const auto t = Clock::now();
    out.verification = verify_plan_2(out.plan);
    out.seconds.verification = std::chrono::duration<double>(Clock::now() - t).count();
    out.seconds.total += out.seconds.verification;
    if(!out.verification.valid) throw std::logic_error("internal error: the plan does not verify: " + out.verification.problem);
  }
  return out;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref

Computes an upper bound on the number of pieces B must be cut into, with its certificate: a
complete translational disassembly plan (DESIGN §4, the paper's Theorem 4 and Algorithm 1
made rigorous). Exact throughout:

1. box - A is cut into convex polygons respecting the boundary of B (`convex_decomposition_2()`);
2. each adjacent pair, and each polygon on a box side with the exit, gets its transit square
   (`transit_squares_2()`); `grid_2()` finds the spanning tree rooted at the exit that
   maximises its smallest axis-aligned transit square (the paper's grid width w is half of that
   one). Each polygon P gets its own grid: its width w_P is the smallest axis-aligned transit
   square a on P's way to the exit (the maximum spanning tree maximises this bottleneck for every
   polygon at once; w_P >= 2 w), its origin the lower left corner of the axis-aligned square
   inscribed in P's transit square S_P towards its parent, so that the cell (0, 0) lies in S_P;
3. the components are P's grid cells intersected with the full polygon P, those crossing the
   border of S_P cut along it; each component is one convex piece;
4. the polygons are emptied breadth first from the exit (parents before children). In P with
   parent Q: first the components inside S_P cross into the square S_Q (in the emptied Q) by
   the translation taking S_P onto S_Q, the foremost along it first (a sweep inside the
   rectangle S_P + S_Q only enters grid cells further along, and nothing of P outside S_P);
   then the others move, nearest first, into the cell (0, 0) of the emptied S_P (inside the
   convex P every grid cell such a sweep enters is strictly nearer to the target than the
   piece's own, hence empty already; parts of one cell go in an order where none blocks another)
   and cross into S_Q. Every piece goes on at once through the emptied ancestors: in each, to a
   square of side w_P inside its transit square, then across it, and finally into the exit
   square beyond a side of the box.

With `options.grouping` `paper`, the grid is the paper's single grid (width w, through the
box's corner; each polygon's target cell a cell of it inside its transit square) and its
cells are grouped first (`grid_grouping_2()` with `Grid_grouping_rule::paper`, the paper's
Algorithm 2): cells move in 4-connected groups, straight out of the box or into cells cleared
before and on with the moves of what cleared them; the components of the cells that never moved
then follow the grid plan (with less material present, their ways stay free).

With `peel`, directional peeling comes first (issue 7): for a direction d, every point of the
remaining material whose segment along d to beyond the box misses the interior of A leaves at
once (any point on that segment has the same property, so nothing left behind is hit): the
remaining material minus the shadow of A (`shadow_2()`, `peel_2()`), one piece per connected
region, moved one after another in an order where none blocks a later one (regions blocking each
other in a cycle move together). The direction peeling the most area per region is taken,
greedily, until no direction peels anything. What is left gets the grid plan above, or, if that
makes fewer pieces, grouped cells on its single grid (`Grid_grouping_rule::most_per_piece`, the
peels' regions a landing place too) and the grid plan for the rest. `best` makes the plans
without grouping, `paper` and `peel`, and keeps the one with the fewest pieces. Every connected
region counts as a piece (`pieces()`), whether or not it shares a plan entry.

Unless `options.verify` is false, the plan is checked by `verify_plan_2()` before it is returned.

\throws Invalid_input if some region of box - A cannot reach the exit, the margin is negative,
or the box reaches beyond `max_planning_coordinate()`.
\throws std::length_error if the grid would have more than `options.max_components` cells.
\throws std::logic_error if the plan does not verify (a bug: please report it).
*/
template <class K>
Upper_bound_2<K> upper_bound_2(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair,
                               const Upper_bound_options<K>& options = Upper_bound_options<K>())
{
  check_planning_range_2(planning_box_2(pair, options.margin));
  // the plan without grouping first: its grid gives the grouped cells' width, its components
  // the grouped plans' budget (they fall back to no grouping at all where the grid gets too
  // fine, so they exist whenever it does); only the plan kept is verified
  Upper_bound_2<K> none = internal::plan_with(pair, options, Grouping::none);
  if(options.grouping == Grouping::none) return internal::verified(std::move(none), options);
  std::vector<Upper_bound_2<K>> plans;
  std::vector<std::pair<Grouping, std::size_t>> tried{{Grouping::none, none.pieces()}};
  std::vector<Grouping> skipped;
  for(Grouping g : {Grouping::paper, Grouping::peel})
    if(options.grouping == g || options.grouping == Grouping::best) {
      if(options.grouping == Grouping::best && std::chrono::steady_clock::now() >= options.deadline) {
        skipped.push_back(g);
        continue;
      }
      try {
        plans.push_back(internal::plan_with(pair, options, g, &none));
        internal::merged(plans.back(), options);
        tried.push_back({g, plans.back().pieces()});
      } catch(const std::length_error&) {
        if(options.grouping != Grouping::best) throw; // the paper's single grid too fine
      }
    }
  internal::merged(none, options); // after the others took its components as their budget
  tried.front().second = none.pieces();
  if(plans.empty()) {
    none.tried = tried;
    none.skipped = skipped;
    none.pieces_without_grouping = none.pieces();
    return internal::verified(std::move(none), options);
  }
  double seconds = none.seconds.total;
  std::size_t best = 0;
  for(std::size_t k = 0; k < plans.size(); ++k) {
    seconds += plans[k].seconds.total;
    if(plans[k].pieces() < plans[best].pieces()) best = k;
  }
  const std::size_t without = none.pieces();
  Upper_bound_2<K> kept = plans[best].pieces() <= without || options.grouping != Grouping::best ? std::move(plans[best]) : std::move(none);
  kept.pieces_without_grouping = without;
  kept.tried = std::move(tried);
  kept.skipped = std::move(skipped);
  kept.seconds.total = seconds;
  return internal::verified(std::move(kept), options);
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_UPPER_BOUND_2_H

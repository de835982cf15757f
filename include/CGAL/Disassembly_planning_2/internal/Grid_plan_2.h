// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_GRID_PLAN_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_GRID_PLAN_2_H

// The paper's Algorithm 1 made exact (see upper_bound_2() and the manual, \ref secDPGridPlan).

#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Disassembly_planning_2/Transit_square_2.h>
#include <CGAL/Disassembly_planning_2/Upper_bound_result_2.h>
#include <CGAL/Disassembly_planning_2/internal/Exact_clipping_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>

#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {
namespace internal {

// The grid plan of the material `bs` (polygons with holes, disjoint interiors) in
// `out.plan.box`: `run()` fills the decomposition, squares, grid and components of `out` and
// appends the pieces and moves to `out.plan`, or returns false when the grid would be too fine
// for the options' limits (`problem()` says how; `out` is then incomplete).
template <class K>
class Grid_planner
{
public:
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  typedef typename K::Vector_2 Vector;
  typedef std::vector<Point> Ring;
  typedef Transit_square_2<K> Square;

  Grid_planner(const CGAL::Polygon_2<K>& atomic, const std::vector<CGAL::Polygon_with_holes_2<K>>& bs,
               const Upper_bound_options<K>& options, Upper_bound_2<K>& out, bool single_grid)
    : m_atomic(atomic), m_bs(bs), m_options(options), m_out(out), m_single_grid(single_grid), m_box(out.plan.box)
  {}

  // (throws Time_limit_reached once the options' deadline has passed, between stages and polygons)
  bool run()
  {
    auto t = Clock::now();
    m_out.decomposition = convex_decomposition_2(m_atomic, m_bs, m_box, m_options.merge, m_options.lattice);
    m_out.timings.decomposition = since(t);
    check_deadline(m_options.deadline, "grid plan (after the convex decomposition)");
    t = Clock::now();
    m_out.transit_squares = transit_squares_2(m_out.decomposition, m_box);
    m_out.timings.transit_squares = since(t);
    check_deadline(m_options.deadline, "grid plan (after the transit squares)");
    t = Clock::now();
    build_tree();
    const bool fits = build_frames();
    m_out.timings.grid = since(t);
    if(!fits) return false;
    t = Clock::now();
    if(!cut_components()) return false;
    m_out.timings.components = since(t);
    t = Clock::now();
    for(std::size_t p : m_out.polygon_order) {
      check_deadline(m_options.deadline, "grid plan (its moves)");
      plan_polygon(p);
      if(m_out.plan.moves.size() > m_options.max_moves) {
        m_problem = "the grid plan would have more than " + std::to_string(m_options.max_moves) + " moves";
        return false;
      }
    }
    m_out.timings.plan = since(t);
    return true;
  }

  const std::string& problem() const { return m_problem; }

private:
  typedef std::chrono::steady_clock Clock;
  static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  static constexpr std::size_t none = static_cast<std::size_t>(-1);
  static constexpr std::size_t exit = Square::exit;

  // A polygon's grid: width, origin, and its grid lines and steps as shared numbers (one exact
  // value each).
  struct Frame
  {
    FT w, ox, oy;
    std::map<long, FT> xs, ys, steps;
  };
  struct Component
  {
    Ring ring;
    Grid_cell_2 cell;
    bool in_square;
  };

  std::size_t polygons() const { return m_out.decomposition.cells.size(); }
  const std::vector<Square>& squares() const { return m_out.transit_squares; }

  // the grid and its tree, rooted at the exit: each polygon's square towards its parent, and
  // the polygons breadth first from the exit
  void build_tree()
  {
    const std::size_t n = polygons();
    const auto& ts = squares();
    const auto grid = grid_2<K>(n, ts);
    if(!grid) throw Separation_lower_bound_2::Invalid_input("a region of the box outside A cannot reach the box's sides (a void of A)");
    m_out.grid = *grid;
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> square_of; // (from, to) -> index
    for(std::size_t k = 0; k < ts.size(); ++k) square_of.emplace(std::make_pair(ts[k].from, ts[k].to), k);
    std::vector<std::vector<std::size_t>> neighbours(n + 1); // node n: the exit
    auto node = [&](std::size_t c) { return c == exit ? n : c; };
    for(std::size_t k : grid->tree) {
      neighbours[node(ts[k].from)].push_back(ts[k].to);
      neighbours[node(ts[k].to)].push_back(ts[k].from);
    }
    m_out.parent_square.assign(n, none);
    std::deque<std::size_t> queue{exit};
    std::vector<bool> seen(n + 1, false);
    seen[n] = true;
    while(!queue.empty()) {
      const std::size_t x = queue.front();
      queue.pop_front();
      for(std::size_t y : neighbours[node(x)]) {
        if(seen[node(y)]) continue;
        seen[node(y)] = true;
        m_out.parent_square[y] = square_of.at(std::make_pair(y, x));
        m_out.polygon_order.push_back(y);
        queue.push_back(y);
      }
    }
  }

  // the lower left corner of the axis-aligned square (side a) inscribed in a transit square
  static Point inscribed_corner(const std::array<Point, 4>& q, const FT& a)
  {
    const FT cx = (q[0].x() + q[1].x() + q[2].x() + q[3].x()) / FT(4), cy = (q[0].y() + q[1].y() + q[2].y() + q[3].y()) / FT(4);
    return Point(cx - a / FT(2), cy - a / FT(2));
  }

  // each polygon's grid: its width is the smallest axis-aligned transit square on its way to
  // the exit (the tree maximises that bottleneck for every polygon at once), at least 2 w; its
  // origin the lower left corner of the axis-aligned square inscribed in its own transit square
  // S_P, so that the cell (0, 0) lies in S_P. False if a grid is too fine for integer indices,
  // or the single grid has more than `max_grid_cells` cells.
  bool build_frames()
  {
    const std::size_t n = polygons();
    const auto& ts = squares();
    const FT side = (CGAL::max)(m_box.xmax() - m_box.xmin(), m_box.ymax() - m_box.ymin());
    std::vector<FT> bottleneck(n, FT(0));
    m_frames.assign(n, Frame());
    m_out.polygon_width.assign(n, FT(0));
    m_out.polygon_origin.assign(n, Point(0, 0));
    for(std::size_t p : m_out.polygon_order) {
      const Square& up = ts[m_out.parent_square[p]];
      bottleneck[p] = up.axis_aligned_side;
      if(up.to != exit) bottleneck[p] = (CGAL::min)(bottleneck[p], bottleneck[up.to]);
      if(!(CGAL::to_double(side / (m_single_grid ? m_out.grid.width : bottleneck[p])) < max_cells_across)) return too_fine();
      Point o = inscribed_corner(up.mirror, up.axis_aligned_side);
      if(m_single_grid) {
        // the paper's single grid (width w, lines through the box's corner): the grid cell at or
        // right above o lies in the inscribed square (its side is at least 2 w)
        bottleneck[p] = m_out.grid.width;
        const FT& w = m_out.grid.width;
        o = Point(m_box.xmin() - FT(static_cast<double>(floor_to_long((m_box.xmin() - o.x()) / w))) * w,
                  m_box.ymin() - FT(static_cast<double>(floor_to_long((m_box.ymin() - o.y()) / w))) * w);
      }
      m_frames[p].w = m_out.polygon_width[p] = bottleneck[p];
      m_frames[p].ox = o.x();
      m_frames[p].oy = o.y();
      m_out.polygon_origin[p] = o;
    }
    if(m_single_grid) {
      const double cells = std::ceil(CGAL::to_double(side / m_out.grid.width));
      if(cells * cells > static_cast<double>(m_options.max_grid_cells)) {
        m_problem = "the single grid would have more than " + std::to_string(m_options.max_grid_cells) + " cells";
        return false;
      }
    }
    return true;
  }

  bool too_fine()
  {
    m_problem = "the grid is too fine: more than " + std::to_string(m_options.max_components) + " components";
    return false;
  }

  static const FT& cached(std::map<long, FT>& m, long i, const FT& o, const FT& step)
  {
    auto it = m.find(i);
    if(it == m.end()) it = m.emplace(i, o + FT(static_cast<double>(i)) * step).first;
    return it->second;
  }

  static Ring square_ring(Frame& f, const Grid_cell_2& c)
  {
    const FT &x0 = cached(f.xs, c.i, f.ox, f.w), &x1 = cached(f.xs, c.i + 1, f.ox, f.w);
    const FT &y0 = cached(f.ys, c.j, f.oy, f.w), &y1 = cached(f.ys, c.j + 1, f.oy, f.w);
    return Ring{Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)};
  }

  // a square of side s with lower left corner c inside the convex ring q (exactly)
  static void check_inside(const std::array<Point, 4>& q, const Point& c, const FT& side)
  {
    const Ring r{c, c + Vector(side, 0), c + Vector(side, side), c + Vector(0, side)};
    if(!all_inside_convex<K>(Ring(q.begin(), q.end()), r)) throw std::logic_error("internal error: a grid cell is not inside its transit square");
  }

  // the pieces of `piece` (a grid cell clipped to P) cut along the border of S_P
  static void cut_along(const Ring& sp, Ring piece, const Grid_cell_2& c, std::vector<Component>& into)
  {
    if(all_inside_convex<K>(sp, piece)) into.push_back({std::move(piece), c, true});
    else if(interiors_disjoint<K>(sp, piece)) into.push_back({std::move(piece), c, false});
    else {
      Ring inside = piece;
      for(std::size_t e = 0; e < 4; ++e) inside = clip_left<K>(inside, sp[e], sp[(e + 1) % 4]);
      inside = cleaned<K>(std::move(inside));
      if(!inside.empty()) into.push_back({std::move(inside), c, true});
      Ring rest = piece; // beyond edge e, inside the edges before it
      for(std::size_t e = 0; e < 4 && !rest.empty(); ++e) {
        Ring beyond = cleaned<K>(clip_left<K>(rest, sp[(e + 1) % 4], sp[e]));
        if(!beyond.empty()) into.push_back({std::move(beyond), c, false});
        rest = cleaned<K>(clip_left<K>(rest, sp[e], sp[(e + 1) % 4]));
      }
    }
  }

  // the components of every full polygon: its grid cells clipped to it, cut along S_P; false
  // if there would be more than `max_components`. Where the polygons' grid boxes hold at most
  // that many cells together, the polygons are cut on the threads, each on one.
  bool cut_components()
  {
    const auto& polys = m_out.decomposition.cells;
    m_components.assign(polys.size(), {});
    struct Span { Ring poly; long i0, i1, j0, j1; double cells; }; // cells: of its grid box
    std::vector<Span> spans(polys.size());
    std::vector<std::size_t> full;
    double bound = 0; // cells of the grid boxes
    for(std::size_t p = 0; p < polys.size(); ++p) {
      if(!polys[p].full) continue;
      const Frame& f = m_frames[p];
      Span& s = spans[p];
      s.poly = cleaned<K>(Ring(polys[p].polygon.vertices_begin(), polys[p].polygon.vertices_end()));
      const Exact_box<K> bb(s.poly);
      s.i0 = floor_to_long((bb.x0 - f.ox) / f.w), s.i1 = -floor_to_long((f.ox - bb.x1) / f.w); // floor, ceil
      s.j0 = floor_to_long((bb.y0 - f.oy) / f.w), s.j1 = -floor_to_long((f.oy - bb.y1) / f.w);
      s.cells = static_cast<double>(s.i1 - s.i0) * static_cast<double>(s.j1 - s.j0);
      bound += s.cells;
      full.push_back(p);
    }
    // polygon p's components (its frame's grid lines cached in its own frame)
    auto cut = [&](std::size_t p) {
      const Span& s = spans[p];
      Frame& f = m_frames[p];
      const Square& up = squares()[m_out.parent_square[p]];
      const Ring sp(up.mirror.begin(), up.mirror.end());
      for(long i = s.i0; i < s.i1; ++i)
        for(long j = s.j0; j < s.j1; ++j) {
          const Grid_cell_2 c{i, j};
          const Ring g = square_ring(f, c);
          Ring piece = g;
          if(!all_inside_convex<K>(s.poly, g)) {
            for(std::size_t e = 0; e < s.poly.size() && !piece.empty(); ++e) piece = clip_left<K>(piece, s.poly[e], s.poly[(e + 1) % s.poly.size()]);
            piece = cleaned<K>(std::move(piece));
            if(piece.empty()) continue;
          }
          cut_along(sp, std::move(piece), c, m_components[p]);
        }
    };
    if(bound <= static_cast<double>(m_options.max_components)) {
      for_each_index(full.size(), m_options.threads, m_options.deadline, "grid plan (its components)", [&](std::size_t k, std::size_t) { cut(full[k]); });
      return true;
    }
    std::size_t total = 0;
    for(std::size_t p : full) {
      check_deadline(m_options.deadline, "grid plan (its components)");
      if(spans[p].cells + static_cast<double>(total) > static_cast<double>(m_options.max_components)) return too_fine();
      cut(p);
      total += m_components[p].size();
    }
    return true;
  }

  // The moves out of polygon p for its pieces: into its parent Q across S_P, then in each
  // ancestor to a square of side w at the corner of the square inscribed in the ancestor's own
  // transit square, then across it. The same for every piece of P (shared numbers) but for
  // the first, which depends on where the piece crossed.
  struct Way_out
  {
    Vector into_parent, from_target;
    std::vector<Point> stops;      // the corners of the ancestors' squares
    std::vector<Vector> crossings; // across each ancestor's transit square
    std::vector<Vector> onward;    // from stop k, crossed, to stop k + 1
  };

  // crossing a transit square: the translation taking the mirror onto the square
  static Vector across(const Square& s) { return s.square[0] - s.mirror[0]; }

  Way_out way_out(std::size_t p) const
  {
    const auto& ts = squares();
    const Frame& f = m_frames[p];
    const Square& up = ts[m_out.parent_square[p]];
    Way_out way;
    check_inside(up.mirror, Point(f.ox, f.oy), f.w); // the target cell (0, 0) of phase 2
    const Point crossed = Point(f.ox, f.oy) + across(up); // where the target cell lands in S_Q
    for(std::size_t q = up.to; q != exit; q = ts[m_out.parent_square[q]].to) {
      const Square& s = ts[m_out.parent_square[q]];
      way.stops.push_back(inscribed_corner(s.mirror, s.axis_aligned_side));
      check_inside(s.mirror, way.stops.back(), f.w);
      way.crossings.push_back(across(s));
    }
    for(std::size_t k = 0; k + 1 < way.stops.size(); ++k) way.onward.push_back(way.stops[k + 1] - (way.stops[k] + way.crossings[k]));
    way.into_parent = across(up);
    way.from_target = way.stops.empty() ? Vector(0, 0) : way.stops[0] - crossed;
    return way;
  }

  // a component becomes a piece with its first moves, then the way out
  void emit(std::size_t p, const Component& c, const std::vector<Vector>& first, const Way_out& way)
  {
    const std::size_t id = m_out.plan.pieces.size();
    m_out.plan.pieces.push_back({id, {CGAL::Polygon_2<K>(c.ring.begin(), c.ring.end())}});
    m_out.component_polygon.push_back(p);
    m_out.component_cell.push_back(c.cell);
    auto go = [&](const Vector& v) {
      if(v != CGAL::NULL_VECTOR) m_out.plan.moves.push_back({id, v});
    };
    for(const Vector& v : first) go(v);
    for(std::size_t k = 0; k < way.stops.size(); ++k) {
      if(k > 0) go(way.onward[k - 1]);
      go(way.crossings[k]);
    }
  }

  // phase 1: the components inside S_P cross into the (empty) S_Q by the same translation, the
  // foremost along it first: a sweep only enters grid cells further along (exact keys)
  void cross_first(std::size_t p, std::vector<std::size_t> first, const Way_out& way)
  {
    auto& cs = m_components[p];
    Frame& f = m_frames[p];
    std::vector<FT> key(cs.size(), FT(0));
    for(std::size_t c : first) key[c] = FT(static_cast<double>(cs[c].cell.i)) * way.into_parent.x() + FT(static_cast<double>(cs[c].cell.j)) * way.into_parent.y();
    std::sort(first.begin(), first.end(), [&](std::size_t a, std::size_t b) {
      if(key[a] != key[b]) return key[a] > key[b];
      if(cs[a].cell.i != cs[b].cell.i) return cs[a].cell.i < cs[b].cell.i;
      return cs[a].cell.j < cs[b].cell.j;
    });
    for(std::size_t c : first) {
      m_out.components_in_squares++;
      // after crossing, its cell's corner is at corner + into_parent; from there to the first stop
      const Point corner(cached(f.xs, cs[c].cell.i, f.ox, f.w), cached(f.ys, cs[c].cell.j, f.oy, f.w));
      emit(p, cs[c], {way.into_parent, way.stops.empty() ? Vector(0, 0) : way.stops[0] - (corner + way.into_parent)}, way);
    }
  }

  // the parts of one grid cell in an order where no part's sweep by `to_target` meets a part
  // still waiting
  std::vector<std::size_t> unblocked_order(std::size_t p, std::vector<std::size_t> group, const Vector& to_target) const
  {
    const auto& cs = m_components[p];
    std::vector<std::size_t> ordered;
    while(!group.empty()) {
      bool moved = false;
      for(std::size_t a = 0; a < group.size() && !moved; ++a) {
        const Ring sw = swept_hull<K>(cs[group[a]].ring, to_target);
        bool free = true;
        for(std::size_t b = 0; b < group.size() && free; ++b)
          if(b != a && !interiors_disjoint<K>(sw, cs[group[b]].ring)) free = false;
        if(free) {
          ordered.push_back(group[a]);
          group.erase(group.begin() + static_cast<std::ptrdiff_t>(a));
          moved = true;
        }
      }
      if(!moved) throw std::logic_error("internal error: the parts of a grid cell block each other");
    }
    return ordered;
  }

  // phase 2: the rest, nearest to the target cell (0, 0) in the now empty S_P first (a sweep
  // only enters cells strictly nearer)
  void move_rest(std::size_t p, std::vector<std::size_t> second, const Way_out& way)
  {
    auto& cs = m_components[p];
    Frame& f = m_frames[p];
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
      const Vector to_target(cached(f.steps, -g.i, FT(0), f.w), cached(f.steps, -g.j, FT(0), f.w));
      if(group.size() > 1) group = unblocked_order(p, std::move(group), to_target);
      for(std::size_t c : group) emit(p, cs[c], {to_target, way.into_parent, way.from_target}, way);
      s = e;
    }
  }

  void plan_polygon(std::size_t p)
  {
    const auto& cs = m_components[p];
    if(cs.empty()) return;
    const Way_out way = way_out(p);
    std::vector<std::size_t> first, second;
    for(std::size_t c = 0; c < cs.size(); ++c) (cs[c].in_square ? first : second).push_back(c);
    cross_first(p, std::move(first), way);
    move_rest(p, std::move(second), way);
  }

  // grids finer than this many cells across the box are refused before any index is computed
  // (far beyond any `max_components`; the indices stay exact in doubles and in long)
  static constexpr double max_cells_across = 1e14;

  const CGAL::Polygon_2<K>& m_atomic;
  const std::vector<CGAL::Polygon_with_holes_2<K>>& m_bs;
  const Upper_bound_options<K>& m_options;
  Upper_bound_2<K>& m_out;
  const bool m_single_grid;
  const CGAL::Iso_rectangle_2<K> m_box;
  std::vector<Frame> m_frames;
  std::vector<std::vector<Component>> m_components;
  std::string m_problem;
};

} // namespace internal
} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_GRID_PLAN_2_H

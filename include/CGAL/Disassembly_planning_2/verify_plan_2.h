// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_VERIFY_PLAN_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_VERIFY_PLAN_2_H

#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/exact_number_io.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Filtered_kernel.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <cstddef>
#include <limits>
#include <list>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
The verdict of `verify_plan_2()`: `valid`, or the first violation found, in words.
*/
struct Plan_verification
{
  bool valid = false;
  std::string problem;     ///< empty iff valid
  std::size_t pieces = 0, parts = 0, moves = 0;
  double seconds = 0;
};

namespace internal {

template <class K>
using Convex = std::vector<typename K::Point_2>; // counter-clockwise

// Convex polygons with disjoint interiors have a separating line through an edge of one of
// them: the other lies in the closed outer side of that edge. Exact (orientation only).
template <class K>
bool separated_by_an_edge_of(const Convex<K>& p, const Convex<K>& q)
{
  for(std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    bool outside = true;
    for(const auto& v : q)
      if(CGAL::orientation(a, b, v) == CGAL::LEFT_TURN) { outside = false; break; }
    if(outside) return true;
  }
  return false;
}

template <class K>
bool interiors_disjoint(const Convex<K>& p, const Convex<K>& q)
{
  return separated_by_an_edge_of<K>(p, q) || separated_by_an_edge_of<K>(q, p);
}

template <class K>
CGAL::Bbox_2 bbox_of(const Convex<K>& p)
{
  CGAL::Bbox_2 b = p.front().bbox();
  for(const auto& v : p) b += v.bbox();
  return b;
}

// The swept region of a convex polygon translated by v: the convex hull of it and its translate.
template <class K>
Convex<K> swept_hull(const Convex<K>& r, const typename K::Vector_2& v)
{
  Convex<K> both(r), hull;
  for(const auto& p : r) both.push_back(p + v);
  CGAL::convex_hull_2(both.begin(), both.end(), std::back_inserter(hull));
  return hull;
}

// The exact bounding box of points (a convex polygon): two polygons whose boxes' interiors are
// disjoint have disjoint interiors (the cheap exact answer for pieces side by side on a grid)
template <class K>
struct Exact_box
{
  typename K::FT x0, y0, x1, y1;

  explicit Exact_box(const Convex<K>& p)
    : x0(p.front().x()), y0(p.front().y()), x1(x0), y1(y0)
  {
    for(const auto& q : p) {
      if(q.x() < x0) x0 = q.x();
      if(x1 < q.x()) x1 = q.x();
      if(q.y() < y0) y0 = q.y();
      if(y1 < q.y()) y1 = q.y();
    }
  }

  bool interiors_overlap(const Exact_box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// An enclosure of the x-extent of a convex polygon (counter-clockwise corners given as
// enclosing intervals) between the heights ylo and yhi, by interval arithmetic: the corners in
// that range and the edges' crossings of its two lines. Empty (first > second) if none.
inline std::pair<double, double> x_extent(const std::vector<std::array<CGAL::Interval_nt<false>, 2>>& p, double ylo, double yhi)
{
  typedef CGAL::Interval_nt<false> I;
  CGAL::Protect_FPU_rounding<true> guard;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto add = [&](double a, double b) {
    lo = (std::min)(lo, a);
    hi = (std::max)(hi, b);
  };
  for(std::size_t k = 0; k < p.size(); ++k) {
    const auto& a = p[k];
    const auto& b = p[(k + 1) % p.size()];
    if(a[1].sup() >= ylo && a[1].inf() <= yhi) add(a[0].inf(), a[0].sup());
    const double ex0 = (std::min)(a[0].inf(), b[0].inf()), ex1 = (std::max)(a[0].sup(), b[0].sup());
    const double ey0 = (std::min)(a[1].inf(), b[1].inf()), ey1 = (std::max)(a[1].sup(), b[1].sup());
    for(double y : {ylo, yhi}) {
      if(y < ey0 || y > ey1) continue;
      const I d = b[1] - a[1];
      if(d.inf() > 0 || d.sup() < 0) {
        const I x = a[0] + (b[0] - a[0]) * (I(y) - a[1]) / d;
        const double x0 = (std::max)(x.inf(), ex0), x1 = (std::min)(x.sup(), ex1);
        if(x0 <= x1) add(x0, x1);
        else add(ex0, ex1);
      } else {
        add(ex0, ex1);
      }
    }
  }
  return {lo, hi};
}

// The triangles of the region at odd nesting depth of a set of disjoint rings: the interior
// of A for {A}; the complement of B inside the frame for {frame, B's outer ring, B's holes}.
template <class K>
std::vector<Convex<K>> odd_depth_triangles(const std::vector<std::vector<typename K::Point_2>>& rings)
{
  struct Depth { int level = -1; };
  typedef CGAL::Triangulation_vertex_base_2<K> Vb;
  typedef CGAL::Triangulation_face_base_with_info_2<Depth, K> Fbi;
  typedef CGAL::Constrained_triangulation_face_base_2<K, Fbi> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef CGAL::Constrained_triangulation_2<K, Tds> CT;
  CT ct;
  for(const auto& r : rings)
    for(std::size_t i = 0; i < r.size(); ++i) ct.insert_constraint(r[i], r[(i + 1) % r.size()]);
  // flood the faces, the depth growing by one across each constrained edge
  std::list<typename CT::Edge> border;
  auto flood = [&](typename CT::Face_handle start, int level) {
    if(start->info().level != -1) return;
    std::list<typename CT::Face_handle> queue{start};
    while(!queue.empty()) {
      auto f = queue.front();
      queue.pop_front();
      if(f->info().level != -1) continue;
      f->info().level = level;
      for(int i = 0; i < 3; ++i) {
        auto n = f->neighbor(i);
        if(n->info().level != -1) continue;
        if(ct.is_constrained(typename CT::Edge(f, i))) border.push_back(typename CT::Edge(f, i));
        else queue.push_back(n);
      }
    }
  };
  flood(ct.infinite_face(), 0);
  while(!border.empty()) {
    const auto e = border.front();
    border.pop_front();
    auto n = e.first->neighbor(e.second);
    if(n->info().level == -1) flood(n, e.first->info().level + 1);
  }
  std::vector<Convex<K>> out;
  for(auto f = ct.finite_faces_begin(); f != ct.finite_faces_end(); ++f)
    if(f->info().level % 2 == 1) out.push_back({f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()});
  return out;
}

// Convex polygons with their boxes, and the indices of those whose box meets a query box.
template <class K>
struct Boxed
{
  std::vector<Convex<K>> polygons;
  std::vector<CGAL::Bbox_2> boxes;

  void add(Convex<K> p)
  {
    boxes.push_back(bbox_of<K>(p));
    polygons.push_back(std::move(p));
  }

  // the first polygon whose interior meets q's, or npos
  std::size_t first_overlap(const Convex<K>& q) const
  {
    const CGAL::Bbox_2 b = bbox_of<K>(q);
    for(std::size_t i = 0; i < polygons.size(); ++i)
      if(CGAL::do_overlap(b, boxes[i]) && !interiors_disjoint<K>(polygons[i], q)) return i;
    return static_cast<std::size_t>(-1);
  }
};

// A uniform grid of cells over a region, each holding the ids of the items whose box meets
// it (boxes beyond the region are clamped to its border cells): the candidates for a query
// box, each reported once.
class Box_grid
{
public:
  // A region that is not finite, or too thin for the rounding argument of the filtered rows
  // (extents below 1e-250), gets a single cell: every query then meets every item.
  Box_grid(const CGAL::Bbox_2& region, std::size_t items)
    : m_region(region)
  {
    std::size_t side = (std::max)(std::size_t(1), (std::min)(std::size_t(1024), static_cast<std::size_t>(std::sqrt(double(items)))));
    if(!well_conditioned(region.xmin(), region.xmax()) || !well_conditioned(region.ymin(), region.ymax())) side = 1;
    m_nx = m_ny = side;
    m_cells.resize(m_nx * m_ny);
  }

  void insert(std::size_t id, const CGAL::Bbox_2& b)
  {
    for_cells(b, [&](std::vector<std::size_t>& cell) { cell.push_back(id); });
  }

  void erase(std::size_t id, const CGAL::Bbox_2& b)
  {
    for_cells(b, [&](std::vector<std::size_t>& cell) {
      for(std::size_t k = 0; k < cell.size(); ++k)
        if(cell[k] == id) { cell[k] = cell.back(); cell.pop_back(); break; }
    });
  }

  template <class F>
  void for_each_candidate(const CGAL::Bbox_2& b, F f)
  {
    for_each_candidate(b, f, [&](double, double) { return std::make_pair(b.xmin(), b.xmax()); });
  }

  // only where a convex region may be: `x_range(y0, y1)` encloses the x-extent of the region
  // between the heights y0 and y1 (asked for every row of cells, the row slightly enlarged, a
  // margin far above the rounding of `cell_of`; the border rows, which also hold everything
  // beyond the region, use the whole box)
  template <class F, class X_range>
  void for_each_candidate(const CGAL::Bbox_2& b, F f, X_range x_range)
  {
    ++m_now;
    const std::size_t x0 = cell_of(b.xmin(), m_region.xmin(), m_region.xmax(), m_nx), x1 = cell_of(b.xmax(), m_region.xmin(), m_region.xmax(), m_nx);
    const std::size_t y0 = cell_of(b.ymin(), m_region.ymin(), m_region.ymax(), m_ny), y1 = cell_of(b.ymax(), m_region.ymin(), m_region.ymax(), m_ny);
    const double ch = (m_region.ymax() - m_region.ymin()) / static_cast<double>(m_ny);
    const double margin = 1e-6 * ch + 1e-12 * (std::max)(std::fabs(m_region.ymin()), std::fabs(m_region.ymax()));
    for(std::size_t y = y0; y <= y1; ++y) {
      std::size_t lo = x0, hi = x1;
      if(y != 0 && y + 1 != m_ny && x1 > x0) {
        const auto r = x_range(m_region.ymin() + static_cast<double>(y) * ch - margin, m_region.ymin() + static_cast<double>(y + 1) * ch + margin);
        if(r.first > r.second) continue; // empty; a NaN end (never expected) keeps the whole row
        if(!std::isnan(r.first)) lo = (std::max)(lo, cell_of(r.first, m_region.xmin(), m_region.xmax(), m_nx));
        if(!std::isnan(r.second)) hi = (std::min)(hi, cell_of(r.second, m_region.xmin(), m_region.xmax(), m_nx));
      }
      for(std::size_t x = lo; x <= hi; ++x)
        for(std::size_t id : m_cells[x * m_ny + y]) {
          if(id >= m_stamp.size()) m_stamp.resize(id + 1, 0);
          if(m_stamp[id] == m_now) continue;
          m_stamp[id] = m_now;
          f(id);
        }
    }
  }

private:
  static bool well_conditioned(double lo, double hi)
  {
    const double big = (std::numeric_limits<double>::max)() / 4;
    return lo > -big && hi < big && hi - lo >= 1e-250;
  }

  // monotone in v (each rounded operation is), clamped to [0, n - 1] before any conversion
  std::size_t cell_of(double v, double lo, double hi, std::size_t n) const
  {
    if(n == 1 || !(hi > lo)) return 0;
    const double t = (v - lo) / (hi - lo) * static_cast<double>(n);
    if(!(t > 0)) return 0;
    if(!(t < static_cast<double>(n))) return n - 1;
    return (std::min)(n - 1, static_cast<std::size_t>(t));
  }

  template <class F>
  void for_cells(const CGAL::Bbox_2& b, F f)
  {
    const std::size_t x0 = cell_of(b.xmin(), m_region.xmin(), m_region.xmax(), m_nx), x1 = cell_of(b.xmax(), m_region.xmin(), m_region.xmax(), m_nx);
    const std::size_t y0 = cell_of(b.ymin(), m_region.ymin(), m_region.ymax(), m_ny), y1 = cell_of(b.ymax(), m_region.ymin(), m_region.ymax(), m_ny);
    for(std::size_t x = x0; x <= x1; ++x)
      for(std::size_t y = y0; y <= y1; ++y) f(m_cells[x * m_ny + y]);
  }

  CGAL::Bbox_2 m_region;
  std::size_t m_nx = 1, m_ny = 1;
  std::vector<std::vector<std::size_t>> m_cells;
  std::vector<unsigned> m_stamp;
  unsigned m_now = 0;
};

template <class K>
std::string text(const typename K::Vector_2& v)
{
  return "(" + Separation_lower_bound_2::to_exact_string(v.x()) + ", " + Separation_lower_bound_2::to_exact_string(v.y()) + ")";
}

} // namespace internal

namespace internal {

// verify_plan_2() in a kernel with eager exact constructions (no lazy evaluation: the
// predicates here are degenerate all the time, pieces touching each other and their sweeps)
template <class K>
Plan_verification verify_plan_exact(const Plan_2<K>& plan)
{
  typedef typename K::Point_2 Point;
  typedef internal::Convex<K> Convex;
  const auto t0 = std::chrono::steady_clock::now();
  Plan_verification v;
  v.pieces = plan.pieces.size();
  v.moves = plan.moves.size();
  auto fail = [&](std::string why) {
    v.valid = false;
    v.problem = std::move(why);
    v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return v;
  };
  // the instance
  try {
    Separation_lower_bound_2::Interlocked_pair_2<K> pair(plan.atomic, plan.divisible);
  } catch(const Separation_lower_bound_2::Invalid_input& e) {
    return fail(std::string("the plan's A and B are not a valid instance: ") + e.what());
  }
  const auto& box = plan.box;
  if(!(box.xmin() < box.xmax() && box.ymin() < box.ymax())) return fail("the box is empty");
  auto in_box = [&](const CGAL::Polygon_2<K>& p) {
    for(const Point& q : p.vertices())
      if(box.has_on_unbounded_side(q)) return false;
    return true;
  };
  if(!in_box(plan.atomic) || !in_box(plan.divisible.outer_boundary())) return fail("A and B do not lie in the box");
  // the parts
  std::map<std::size_t, std::size_t> index; // piece id -> position
  std::vector<std::vector<Convex>> parts(plan.pieces.size());
  typename K::FT parts_area = 0;
  for(std::size_t i = 0; i < plan.pieces.size(); ++i) {
    const auto& piece = plan.pieces[i];
    const std::string name = "piece " + std::to_string(piece.id);
    if(!index.emplace(piece.id, i).second) return fail("two pieces are called " + std::to_string(piece.id));
    if(piece.parts.empty()) return fail(name + " has no parts");
    for(std::size_t j = 0; j < piece.parts.size(); ++j) {
      const CGAL::Polygon_2<K>& p = piece.parts[j];
      const std::string part = name + ", part " + std::to_string(j);
      if(p.size() < 3) return fail(part + " has fewer than 3 vertices");
      if(!p.is_simple()) return fail(part + " is not simple");
      if(!p.is_convex()) return fail(part + " is not convex");
      if(p.orientation() != CGAL::COUNTERCLOCKWISE) return fail(part + " is not counter-clockwise (or has no area)");
      parts_area += p.area();
      parts[i].push_back(Convex(p.vertices_begin(), p.vertices_end()));
      ++v.parts;
    }
  }
  // every part, numbered: its piece and index, its current position and box
  std::vector<std::pair<std::size_t, std::size_t>> owner;
  std::vector<std::vector<std::size_t>> ids(parts.size());
  std::vector<CGAL::Bbox_2> boxes;
  std::vector<internal::Exact_box<K>> exact_boxes;
  CGAL::Bbox_2 region = box.bbox();
  for(std::size_t i = 0; i < parts.size(); ++i)
    for(std::size_t j = 0; j < parts[i].size(); ++j) {
      ids[i].push_back(owner.size());
      owner.push_back({i, j});
      boxes.push_back(internal::bbox_of<K>(parts[i][j]));
      exact_boxes.emplace_back(parts[i][j]);
      region += boxes.back();
    }
  auto part_name = [&](std::size_t g) {
    return "piece " + std::to_string(plan.pieces[owner[g].first].id) + ", part " + std::to_string(owner[g].second);
  };
  internal::Box_grid grid(region, owner.size());
  // tiling: pairwise interior-disjoint, inside B, and as large as B
  {
    for(std::size_t g = 0; g < owner.size(); ++g) {
      const Convex& p = parts[owner[g].first][owner[g].second];
      std::size_t hit = static_cast<std::size_t>(-1);
      grid.for_each_candidate(boxes[g], [&](std::size_t h) {
        if(hit == static_cast<std::size_t>(-1) && CGAL::do_overlap(boxes[g], boxes[h]) &&
           !internal::interiors_disjoint<K>(parts[owner[h].first][owner[h].second], p))
          hit = h;
      });
      if(hit != static_cast<std::size_t>(-1)) return fail(part_name(g) + " overlaps " + part_name(hit));
      grid.insert(g, boxes[g]);
    }
    // the complement of B inside a frame around everything: the box, B and the parts, one unit
    // beyond their exact extremes
    typename K::FT x0 = box.xmin(), y0 = box.ymin(), x1 = box.xmax(), y1 = box.ymax();
    auto extend = [&](const Point& q) {
      if(q.x() < x0) x0 = q.x();
      if(x1 < q.x()) x1 = q.x();
      if(q.y() < y0) y0 = q.y();
      if(y1 < q.y()) y1 = q.y();
    };
    for(const Point& q : plan.divisible.outer_boundary().vertices()) extend(q);
    for(const auto& piece_parts : parts)
      for(const Convex& p : piece_parts)
        for(const Point& q : p) extend(q);
    x0 -= 1;
    y0 -= 1;
    x1 += 1;
    y1 += 1;
    std::vector<std::vector<Point>> rings{{Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)},
                                          {plan.divisible.outer_boundary().vertices_begin(), plan.divisible.outer_boundary().vertices_end()}};
    for(auto h = plan.divisible.holes_begin(); h != plan.divisible.holes_end(); ++h) rings.push_back({h->vertices_begin(), h->vertices_end()});
    internal::Boxed<K> outside_b;
    for(auto& t : internal::odd_depth_triangles<K>(rings)) outside_b.add(std::move(t));
    for(std::size_t g = 0; g < owner.size(); ++g)
      if(outside_b.first_overlap(parts[owner[g].first][owner[g].second]) != static_cast<std::size_t>(-1))
        return fail(part_name(g) + " is not inside B");
    typename K::FT b_area = CGAL::abs(plan.divisible.outer_boundary().area());
    for(auto h = plan.divisible.holes_begin(); h != plan.divisible.holes_end(); ++h) b_area -= CGAL::abs(h->area());
    if(parts_area != b_area)
      return fail("the pieces do not tile B: their area is " + Separation_lower_bound_2::to_exact_string(parts_area) + ", B's is " +
                  Separation_lower_bound_2::to_exact_string(b_area) + " (a gap)");
  }
  // the moves
  internal::Boxed<K> a_triangles;
  for(auto& t : internal::odd_depth_triangles<K>({{plan.atomic.vertices_begin(), plan.atomic.vertices_end()}})) a_triangles.add(std::move(t));
  std::vector<bool> gone(parts.size(), false);
  auto beyond_a_side = [&](const std::vector<Convex>& ps) {
    bool left = true, right = true, below = true, above = true;
    for(const auto& p : ps)
      for(const Point& q : p) {
        left = left && q.x() <= box.xmin();
        right = right && q.x() >= box.xmax();
        below = below && q.y() <= box.ymin();
        above = above && q.y() >= box.ymax();
      }
    return left || right || below || above;
  };
  for(std::size_t m = 0; m < plan.moves.size(); ++m) {
    const auto& mv = plan.moves[m];
    const auto it = index.find(mv.piece);
    auto name = [&]() {
      return "move " + std::to_string(m) + " (piece " + std::to_string(mv.piece) + " by " + internal::text<K>(mv.translation) + ")";
    };
    if(it == index.end()) return fail(name() + ": there is no such piece");
    const std::size_t i = it->second;
    if(gone[i]) continue; // out of the box already: nothing left to hit
    for(std::size_t j = 0; j < parts[i].size(); ++j) {
      const Convex swept = internal::swept_hull<K>(parts[i][j], mv.translation);
      if(a_triangles.first_overlap(swept) != static_cast<std::size_t>(-1)) return fail(name() + ": part " + std::to_string(j) + " sweeps through A");
      // the parts still present (gone pieces are no longer in the grid), in the grid cells the
      // sweep may meet (an interval test against its edges), whose exact boxes overlap its own
      const CGAL::Bbox_2 sb = internal::bbox_of<K>(swept);
      const internal::Exact_box<K> sx(swept);
      typedef CGAL::Interval_nt<false> I;
      std::vector<std::array<I, 2>> hull;
      for(const Point& q : swept) hull.push_back({I(CGAL::to_interval(q.x())), I(CGAL::to_interval(q.y()))});
      auto x_range = [&](double ylo, double yhi) { return internal::x_extent(hull, ylo, yhi); };
      std::size_t hit = static_cast<std::size_t>(-1);
      grid.for_each_candidate(sb, [&](std::size_t h) {
        if(hit == static_cast<std::size_t>(-1) && owner[h].first != i && CGAL::do_overlap(sb, boxes[h]) && sx.interiors_overlap(exact_boxes[h]) &&
           !internal::interiors_disjoint<K>(swept, parts[owner[h].first][owner[h].second]))
          hit = h;
      }, x_range);
      if(hit != static_cast<std::size_t>(-1)) return fail(name() + ": part " + std::to_string(j) + " sweeps through " + part_name(hit));
    }
    for(std::size_t j = 0; j < parts[i].size(); ++j) {
      const std::size_t g = ids[i][j];
      grid.erase(g, boxes[g]);
      for(Point& q : parts[i][j]) q = q + mv.translation;
      boxes[g] = internal::bbox_of<K>(parts[i][j]);
      exact_boxes[g] = internal::Exact_box<K>(parts[i][j]);
    }
    gone[i] = beyond_a_side(parts[i]);
    if(!gone[i])
      for(std::size_t g : ids[i]) grid.insert(g, boxes[g]);
  }
  for(std::size_t i = 0; i < parts.size(); ++i)
    if(!gone[i]) return fail("piece " + std::to_string(plan.pieces[i].id) + " never leaves the box");
  v.valid = true;
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return v;
}

typedef CGAL::Filtered_kernel<CGAL::Simple_cartesian<CGAL::Exact_rational>> Verification_kernel;

template <class K>
CGAL::Polygon_2<Verification_kernel> converted(const CGAL::Polygon_2<K>& p)
{
  CGAL::Cartesian_converter<K, Verification_kernel> c;
  CGAL::Polygon_2<Verification_kernel> out;
  for(const auto& q : p.vertices()) out.push_back(c(q));
  return out;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref

Verifies a plan exactly, independently of how it was made, and reports the first violation
(DESIGN §4.8 and §6). It reads only A, B, the box, the pieces and the moves, and checks:
- A and B form a valid interlocked pair and lie in the box;
- every part is a simple, convex, counter-clockwise polygon of positive area;
- the pieces tile B: no two parts overlap (interiors), every part lies in B, and their areas
  add up to B's (so that no gap is left);
- every move sweeps each part of the moving piece (the convex hull of the part and its
  translate) without meeting the interior of A or of any part of a piece still present;
- every piece is gone in the end: all its parts in one closed half-plane beyond a box side.

Only orientation predicates and exact sums of areas are used, on the plan's coordinates
converted to exact rationals (`CGAL::Exact_rational`, any kernel: a plan in doubles is
verified exactly too); boxes filter the pairs, and a sweep is only compared with the parts
near the sweep itself, not with everything in its bounding box.
*/
template <class K>
Plan_verification verify_plan_2(const Plan_2<K>& plan)
{
  typedef internal::Verification_kernel EK;
  if constexpr(std::is_same<K, EK>::value) {
    return internal::verify_plan_exact(plan);
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    CGAL::Cartesian_converter<K, EK> c;
    Plan_2<EK> e;
    e.atomic = internal::converted(plan.atomic);
    e.divisible = CGAL::Polygon_with_holes_2<EK>(internal::converted(plan.divisible.outer_boundary()));
    for(auto h = plan.divisible.holes_begin(); h != plan.divisible.holes_end(); ++h) e.divisible.add_hole(internal::converted(*h));
    e.box = CGAL::Iso_rectangle_2<EK>(c(plan.box.min()), c(plan.box.max()));
    e.pieces.reserve(plan.pieces.size());
    for(const auto& p : plan.pieces) {
      Piece_2<EK> q{p.id, {}};
      for(const auto& part : p.parts) q.parts.push_back(internal::converted(part));
      e.pieces.push_back(std::move(q));
    }
    e.moves.reserve(plan.moves.size());
    for(const auto& m : plan.moves) e.moves.push_back({m.piece, c(m.translation)});
    Plan_verification v = internal::verify_plan_exact(e);
    v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return v;
  }
}

namespace internal {

// the same cyclic sequence of vertices, in either direction
template <class K>
bool same_ring(const CGAL::Polygon_2<K>& a, const CGAL::Polygon_2<K>& b)
{
  const std::size_t n = a.size();
  if(b.size() != n) return false;
  for(std::size_t s = 0; s < n; ++s)
    for(bool forward : {true, false}) {
      bool same = true;
      for(std::size_t i = 0; i < n && same; ++i)
        same = a.vertex(static_cast<int>(i)) == b.vertex(static_cast<int>(forward ? (s + i) % n : (s + n - i) % n));
      if(same) return true;
    }
  return false;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
True iff the plan's A and B are those of `pair`: the same rings (up to the first vertex and
the orientation), B's holes in any order.
*/
template <class K>
bool is_plan_for(const Plan_2<K>& plan, const Separation_lower_bound_2::Interlocked_pair_2<K>& pair)
{
  if(!internal::same_ring(plan.atomic, pair.atomic())) return false;
  if(!internal::same_ring(plan.divisible.outer_boundary(), pair.divisible().outer_boundary())) return false;
  if(plan.divisible.number_of_holes() != pair.divisible().number_of_holes()) return false;
  for(auto h = plan.divisible.holes_begin(); h != plan.divisible.holes_end(); ++h) {
    bool found = false;
    for(auto g = pair.divisible().holes_begin(); g != pair.divisible().holes_end() && !found; ++g) found = internal::same_ring(*h, *g);
    if(!found) return false;
  }
  return true;
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_VERIFY_PLAN_2_H

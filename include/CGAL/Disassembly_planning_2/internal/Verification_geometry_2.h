// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_VERIFICATION_GEOMETRY_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_VERIFICATION_GEOMETRY_2_H

// The geometry of verify_plan_2(), and of nothing else: the planners have their own
// (Planning_geometry_2.h), so that one wrong helper cannot make a planner and its checker agree
// on a wrong plan. Orientation predicates of the kernel and exact comparisons only; doubles
// only filter (boxes, grid cells), with an exact test deciding.

#include <CGAL/Separation_lower_bound_2/IO/exact_number_io.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Filtered_kernel.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <list>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {
namespace internal {
namespace verification {

/// The kernel the verifier works in: eager exact rationals (its predicates are degenerate all
/// the time, pieces touching each other and their sweeps).
typedef CGAL::Filtered_kernel<CGAL::Simple_cartesian<CGAL::Exact_rational>> Kernel;

template <class K>
CGAL::Polygon_2<Kernel> converted(const CGAL::Polygon_2<K>& p)
{
  CGAL::Cartesian_converter<K, Kernel> c;
  CGAL::Polygon_2<Kernel> out;
  for(const auto& q : p.vertices()) out.push_back(c(q));
  return out;
}

template <class K>
using Convex = std::vector<typename K::Point_2>; // counter-clockwise

/// Interval enclosures of a point's coordinates: orientation tests filter on them (converting an
/// exact rational to an interval costs far more than the interval arithmetic).
typedef std::array<CGAL::Interval_nt<false>, 2> Enclosure;

template <class K>
std::vector<Enclosure> enclosures(const Convex<K>& p)
{
  std::vector<Enclosure> out;
  out.reserve(p.size());
  for(const auto& v : p) out.push_back({CGAL::Interval_nt<false>(CGAL::to_interval(v.x())), CGAL::Interval_nt<false>(CGAL::to_interval(v.y()))});
  return out;
}

// the orientation of (a, b, c): by interval arithmetic on their enclosures where that decides,
// exactly otherwise
template <class K>
CGAL::Orientation orientation(const typename K::Point_2& a, const typename K::Point_2& b, const typename K::Point_2& c,
                              const Enclosure& ea, const Enclosure& eb, const Enclosure& ec)
{
  {
    CGAL::Protect_FPU_rounding<true> upward;
    const CGAL::Uncertain<CGAL::Orientation> o = CGAL::orientationC2(ea[0], ea[1], eb[0], eb[1], ec[0], ec[1]);
    if(CGAL::is_certain(o)) return CGAL::get_certain(o);
  }
  return CGAL::orientation(a, b, c);
}

// Convex polygons with disjoint interiors have a separating line through an edge of one of
// them: the other lies in the closed outer side of that edge. Exact (orientation only; `ep`
// and `eq` enclose the vertices of p and q).
template <class K>
bool separated_by_an_edge_of(const Convex<K>& p, const std::vector<Enclosure>& ep, const Convex<K>& q, const std::vector<Enclosure>& eq)
{
  for(std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t j = (i + 1) % p.size();
    bool outside = true;
    for(std::size_t k = 0; k < q.size() && outside; ++k)
      outside = orientation<K>(p[i], p[j], q[k], ep[i], ep[j], eq[k]) != CGAL::LEFT_TURN;
    if(outside) return true;
  }
  return false;
}

template <class K>
bool interiors_disjoint(const Convex<K>& p, const std::vector<Enclosure>& ep, const Convex<K>& q, const std::vector<Enclosure>& eq)
{
  return separated_by_an_edge_of<K>(p, ep, q, eq) || separated_by_an_edge_of<K>(q, eq, p, ep);
}

template <class K>
bool interiors_disjoint(const Convex<K>& p, const Convex<K>& q)
{
  return interiors_disjoint<K>(p, enclosures<K>(p), q, enclosures<K>(q));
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
  std::vector<std::vector<Enclosure>> enclosed; // per polygon, its vertices' enclosures
  std::vector<CGAL::Bbox_2> boxes;

  void add(Convex<K> p)
  {
    boxes.push_back(bbox_of<K>(p));
    enclosed.push_back(enclosures<K>(p));
    polygons.push_back(std::move(p));
  }

  // the first polygon whose interior meets q's (its vertices enclosed by `eq`), or npos
  std::size_t first_overlap(const Convex<K>& q, const std::vector<Enclosure>& eq) const
  {
    const CGAL::Bbox_2 b = bbox_of<K>(q);
    for(std::size_t i = 0; i < polygons.size(); ++i)
      if(CGAL::do_overlap(b, boxes[i]) && !interiors_disjoint<K>(polygons[i], enclosed[i], q, eq)) return i;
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

} // namespace verification
} // namespace internal
} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_VERIFICATION_GEOMETRY_2_H

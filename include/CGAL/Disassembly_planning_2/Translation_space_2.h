// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_TRANSLATION_SPACE_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_TRANSLATION_SPACE_2_H

#include <CGAL/Disassembly_planning_2/Upper_bound_result_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Constrained_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/ch_graham_andrew.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
A polygon with holes (or a simple polygon) in triangles, counter-clockwise: the convex parts
that `Translation_space_2` takes for a piece or an obstacle such as A. Exact (a constrained
triangulation of the rings, the triangles at odd nesting depth).
*/
template <class K>
std::vector<CGAL::Polygon_2<K>> convex_parts_2(const CGAL::Polygon_with_holes_2<K>& p)
{
  return internal::triangles_of(p);
}

/// \ingroup PkgDisassemblyPlanning2Ref
/// `convex_parts_2()` of a simple polygon.
template <class K>
std::vector<CGAL::Polygon_2<K>> convex_parts_2(const CGAL::Polygon_2<K>& p)
{
  return internal::triangles_of(CGAL::Polygon_with_holes_2<K>(p));
}

/*!
\ingroup PkgDisassemblyPlanning2Ref

The translations of a piece P among fixed obstacles, exactly (\ref secDPTranslationSpace). P and
the obstacles are given as convex parts (P_i, O_j). A translation t is forbidden when P + t
overlaps an obstacle, that is when t lies in the interior of some O_j + (-P_i) (the Minkowski
sum, convex: the convex hull of the sums of their vertices); touching is allowed. A move of P
along a segment of translations is free when the segment meets no such interior: then every part
of P sweeps past every obstacle without overlapping it, which is what `verify_plan_2()` checks
for a move.

The free space, the translations in no sum's interior, is found in a constrained triangulation
of the sums' edges and of a frame (`frame()`: translations that take P beyond the box),
intersections computed exactly: every vertex, edge and triangle of it lies inside or outside each
sum's interior, so the free space is exactly the union of the free ones (`free_triangles()` and
edges or vertices where sums touch). `escape_path()` searches them breadth first, from P's
placement to the frame's boundary, two of them neighbours when one lies on the other's boundary,
and returns a polyline of translations through their points (vertices, midpoints, centroids),
shortened by straight shortcuts that `is_free_segment()` accepts. So a way out is found exactly
when one exists, passages exactly as wide as P included (P then slides along both walls), and
every segment returned is free.

\tparam K a CGAL kernel; the computation runs on `CGAL::Exact_predicates_exact_constructions_kernel` whatever K is.
*/
template <class K>
class Translation_space_2
{
public:
  typedef typename K::FT FT;             ///< the kernel's field type
  typedef typename K::Point_2 Point_2;   ///< a translation, as the point it takes the origin to
  typedef typename K::Vector_2 Vector_2; ///< a move
  typedef CGAL::Polygon_2<K> Polygon_2;  ///< a convex part

  /*!
  Builds the space of the translations of the piece with parts `piece` among the obstacles
  `obstacles` (both convex polygons, either orientation), for the box `box` (the region P leaves).
  \throws Separation_lower_bound_2::Invalid_input if a part or an obstacle is not a convex polygon of positive area, or the piece has no part.
  \throws Time_limit_reached once `deadline` has passed (asked per sum inserted into the triangulation).
  */
  Translation_space_2(const std::vector<Polygon_2>& piece, const std::vector<Polygon_2>& obstacles, const CGAL::Iso_rectangle_2<K>& box,
                      std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)())
  {
    CGAL::Cartesian_converter<K, EK> to_exact;
    if(piece.empty()) throw Separation_lower_bound_2::Invalid_input("the piece has no part");
    for(const Polygon_2& p : piece) m_piece.push_back(convex_part(p, "a part of the piece"));
    for(const Polygon_2& o : obstacles) {
      m_obstacle_parts.push_back(convex_part(o, "an obstacle"));
      m_obstacles.add(m_obstacle_parts.back());
    }
    // the frame: beyond it in x (or y), P + t lies one unit beyond the box and beyond every obstacle
    EFT px0 = m_piece[0][0].x(), px1 = px0, py0 = m_piece[0][0].y(), py1 = py0;
    for(const auto& part : m_piece)
      for(const EP& q : part) {
        px0 = (CGAL::min)(px0, q.x()); px1 = (CGAL::max)(px1, q.x());
        py0 = (CGAL::min)(py0, q.y()); py1 = (CGAL::max)(py1, q.y());
      }
    EFT bx0 = to_exact(box.xmin()), bx1 = to_exact(box.xmax()), by0 = to_exact(box.ymin()), by1 = to_exact(box.ymax());
    for(const auto& o : m_obstacle_parts)
      for(const EP& q : o) {
        bx0 = (CGAL::min)(bx0, q.x()); bx1 = (CGAL::max)(bx1, q.x());
        by0 = (CGAL::min)(by0, q.y()); by1 = (CGAL::max)(by1, q.y());
      }
    m_frame = {bx0 - px1 - 1, by0 - py1 - 1, bx1 - px0 + 1, by1 - py0 + 1};
    // the forbidden sums O_j + (-P_i)
    for(const auto& o : m_obstacle_parts)
      for(const auto& p : m_piece) {
        std::vector<EP> sums;
        sums.reserve(o.size() * p.size());
        for(const EP& a : o)
          for(const EP& b : p) sums.push_back(EP(a.x() - b.x(), a.y() - b.y()));
        Convex hull;
        CGAL::ch_graham_andrew(sums.begin(), sums.end(), std::back_inserter(hull));
        m_forbidden.push_back(std::move(hull));
      }
    triangulate(deadline);
  }

  /// The forbidden sums O_j + (-P_i), counter-clockwise (the configuration-space obstacles).
  std::vector<Polygon_2> forbidden() const
  {
    std::vector<Polygon_2> out;
    for(const Convex& c : m_forbidden) out.push_back(back(c));
    return out;
  }

  /// The translations considered: on the frame's boundary and beyond, P lies at least one unit
  /// beyond a side of the box and of every obstacle, so that it is gone.
  CGAL::Iso_rectangle_2<K> frame() const
  {
    CGAL::Cartesian_converter<EK, K> from_exact;
    return CGAL::Iso_rectangle_2<K>(from_exact(EP(m_frame[0], m_frame[1])), from_exact(EP(m_frame[2], m_frame[3])));
  }

  /// The free triangles of the frame (their union: the free space, up to the edges where sums touch).
  std::vector<Polygon_2> free_triangles() const
  {
    std::vector<Polygon_2> out;
    for(auto f = m_ct.finite_faces_begin(); f != m_ct.finite_faces_end(); ++f)
      if(f->info() == free_face) out.push_back(back(Convex{f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()}));
    return out;
  }

  /// Is the move of P (placed at translation `from`) by `to - from` free: does the sweep of every
  /// part miss the interior of every obstacle? Exact.
  bool is_free_segment(const Point_2& from, const Point_2& to) const
  {
    CGAL::Cartesian_converter<K, EK> to_exact;
    return free_segment(to_exact(from), to_exact(to));
  }

  /*!
  A way out for P from its placement translated by `from` (default: where it is): translations
  t_0 = `from`, t_1, ..., t_k with t_k on the frame's boundary (P beyond a side of the box) and
  every segment t_(i-1) t_i free (`is_free_segment()`); no value when no way of translations
  leads from `from` to beyond the box (or `from` itself is forbidden). Each segment is one move,
  by t_i - t_(i-1); `from` alone when P lies beyond the frame already.
  */
  std::optional<std::vector<Point_2>> escape_path(const Point_2& from = Point_2(0, 0)) const
  {
    CGAL::Cartesian_converter<K, EK> to_exact;
    CGAL::Cartesian_converter<EK, K> from_exact;
    const std::optional<std::vector<EP>> path = search(to_exact(from));
    if(!path) return std::nullopt;
    std::vector<Point_2> out;
    for(const EP& p : *path) out.push_back(from_exact(p));
    return out;
  }

  /// The moves of a path: the differences of its consecutive translations.
  static std::vector<Vector_2> moves_of(const std::vector<Point_2>& path)
  {
    std::vector<Vector_2> out;
    for(std::size_t i = 1; i < path.size(); ++i) out.push_back(path[i] - path[i - 1]);
    return out;
  }

private:
  // lazy exact numbers: the triangulation's points are intersections of the sums' edges, whose
  // predicates interval filters decide almost always without the exact rationals
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  typedef EK::FT EFT;
  typedef EK::Point_2 EP;
  typedef internal::Convex<EK> Convex;
  static constexpr int free_face = 1, forbidden_face = 0;
  typedef CGAL::Triangulation_vertex_base_2<EK> Vb;
  typedef CGAL::Triangulation_face_base_with_info_2<int, EK> Fbi;
  typedef CGAL::Constrained_triangulation_face_base_2<EK, Fbi> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef CGAL::Constrained_triangulation_2<EK, Tds, CGAL::Exact_intersections_tag> CT;
  typedef typename CT::Face_handle Face_handle;
  typedef typename CT::Vertex_handle Vertex_handle;

  static Convex convex_part(const Polygon_2& p, const char* what)
  {
    CGAL::Cartesian_converter<K, EK> to_exact;
    CGAL::Polygon_2<EK> e;
    for(const Point_2& q : p.vertices()) e.push_back(to_exact(q));
    if(e.size() < 3 || !e.is_simple() || !e.is_convex() || e.area() == 0)
      throw Separation_lower_bound_2::Invalid_input(std::string(what) + " is not a convex polygon of positive area");
    return internal::ccw_convex<EK>(e);
  }

  static Polygon_2 back(const Convex& c)
  {
    CGAL::Cartesian_converter<EK, K> from_exact;
    Polygon_2 p;
    for(const EP& q : c) p.push_back(from_exact(q));
    return p;
  }

  bool on_frame(const EP& q) const { return q.x() == m_frame[0] || q.y() == m_frame[1] || q.x() == m_frame[2] || q.y() == m_frame[3]; }

  // strictly inside a counter-clockwise convex polygon
  static bool inside(const Convex& c, const EP& q)
  {
    for(std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++)
      if(!CGAL::left_turn(c[j], c[i], q)) return false;
    return true;
  }

  // the sums' edges and the frame, constrained; every finite face free or forbidden (its
  // centroid in no sum's interior)
  void triangulate(std::chrono::steady_clock::time_point deadline)
  {
    const EP corners[4] = {EP(m_frame[0], m_frame[1]), EP(m_frame[2], m_frame[1]), EP(m_frame[2], m_frame[3]), EP(m_frame[0], m_frame[3])};
    for(int k = 0; k < 4; ++k) m_ct.insert_constraint(corners[k], corners[(k + 1) % 4]);
    for(const Convex& c : m_forbidden) {
      internal::check_deadline(deadline, "translation space");
      for(std::size_t i = 0; i < c.size(); ++i) m_ct.insert_constraint(c[i], c[(i + 1) % c.size()]);
    }
    // the sums in a grid of buckets over the frame, by their boxes
    m_grid = CGAL::Bbox_2(CGAL::to_double(m_frame[0]), CGAL::to_double(m_frame[1]), CGAL::to_double(m_frame[2]), CGAL::to_double(m_frame[3]));
    m_n = (std::max)(std::size_t(1), static_cast<std::size_t>(std::sqrt(static_cast<double>(m_forbidden.size()))));
    m_bucket.assign(m_n * m_n, {});
    for(std::size_t s = 0; s < m_forbidden.size(); ++s) {
      const CGAL::Bbox_2 b = internal::bbox_of<EK>(m_forbidden[s]);
      for(std::size_t i = column(b.xmin()); i <= column(b.xmax()); ++i)
        for(std::size_t j = row(b.ymin()); j <= row(b.ymax()); ++j) m_bucket[i + m_n * j].push_back(s);
    }
    for(auto f = m_ct.all_faces_begin(); f != m_ct.all_faces_end(); ++f) f->info() = forbidden_face;
    for(auto f = m_ct.finite_faces_begin(); f != m_ct.finite_faces_end(); ++f)
      if(!in_a_sum(centroid(f))) f->info() = free_face;
  }

  std::size_t column(double x) const
  {
    const double w = (m_grid.xmax() - m_grid.xmin()) / static_cast<double>(m_n);
    return static_cast<std::size_t>((std::min)(static_cast<double>(m_n - 1), (std::max)(0.0, std::floor((x - m_grid.xmin()) / w))));
  }
  std::size_t row(double y) const
  {
    const double w = (m_grid.ymax() - m_grid.ymin()) / static_cast<double>(m_n);
    return static_cast<std::size_t>((std::min)(static_cast<double>(m_n - 1), (std::max)(0.0, std::floor((y - m_grid.ymin()) / w))));
  }

  // in the interior of some sum (the buckets filter: those of both ends of q's intervals)
  bool in_a_sum(const EP& q) const
  {
    const std::pair<double, double> qx = CGAL::to_interval(q.x()), qy = CGAL::to_interval(q.y());
    for(std::size_t i = column(qx.first); i <= column(qx.second); ++i)
      for(std::size_t j = row(qy.first); j <= row(qy.second); ++j)
        for(std::size_t s : m_bucket[i + m_n * j])
          if(inside(m_forbidden[s], q)) return true;
    return false;
  }

  static EP centroid(Face_handle f)
  {
    const EP &a = f->vertex(0)->point(), &b = f->vertex(1)->point(), &c = f->vertex(2)->point();
    return EP((a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3);
  }

  bool free_segment(const EP& from, const EP& to) const
  {
    const EK::Vector_2 d = to - from, at = from - CGAL::ORIGIN;
    for(const Convex& part : m_piece) {
      Convex placed = part;
      for(EP& q : placed) q = q + at;
      if(m_obstacles.meets(internal::swept_hull<EK>(placed, d))) return false;
    }
    return true;
  }

  // the straight ways out along the axes from q, to the frame's sides
  std::optional<EP> straight_exit(const EP& q) const
  {
    const EP ends[4] = {EP(m_frame[2], q.y()), EP(q.x(), m_frame[3]), EP(m_frame[0], q.y()), EP(q.x(), m_frame[1])};
    for(const EP& e : ends)
      if(e != q && free_segment(q, e)) return e;
    return std::nullopt;
  }

  // A cell of the triangulation: a vertex, an edge (a face and the index of the vertex opposite
  // it) or a face; its representative point: the vertex, the edge's midpoint, the centroid.
  struct Cell
  {
    int dim = 0;
    Face_handle face;
    int index = 0;
    Vertex_handle vertex;
  };
  typedef std::pair<const void*, const void*> Cell_key;

  static Cell_key key(const Cell& c)
  {
    if(c.dim == 0) return {&*c.vertex, nullptr};
    if(c.dim == 2) return {&*c.face, &*c.face};
    const void* a = &*c.face->vertex(CT::cw(c.index));
    const void* b = &*c.face->vertex(CT::ccw(c.index));
    return a < b ? Cell_key(a, b) : Cell_key(b, a);
  }

  static EP point_of(const Cell& c)
  {
    if(c.dim == 0) return c.vertex->point();
    if(c.dim == 2) return centroid(c.face);
    return CGAL::midpoint(c.face->vertex(CT::cw(c.index))->point(), c.face->vertex(CT::ccw(c.index))->point());
  }

  bool face_free(Face_handle f) const { return !m_ct.is_infinite(f) && f->info() == free_face; }

  // in no sum's interior: a cell on the boundary of a free face is, else its point decides
  bool is_free(const Cell& c) const
  {
    if(c.dim == 2) return face_free(c.face);
    if(c.dim == 1) {
      if(m_ct.is_infinite(c.face, c.index)) return false;
      return face_free(c.face) || face_free(c.face->neighbor(c.index)) || !in_a_sum(point_of(c));
    }
    if(m_ct.is_infinite(c.vertex)) return false;
    auto f = m_ct.incident_faces(c.vertex), done = f;
    do
      if(face_free(f)) return true;
    while(++f != done);
    return !in_a_sum(c.vertex->point());
  }

  // the cells on the boundary of c, and those c lies on the boundary of
  template <class F>
  void for_each_neighbour(const Cell& c, F f) const
  {
    if(c.dim == 2) {
      for(int i = 0; i < 3; ++i) {
        f(Cell{1, c.face, i, {}});
        f(Cell{0, {}, 0, c.face->vertex(i)});
      }
    } else if(c.dim == 1) {
      f(Cell{2, c.face, 0, {}});
      f(Cell{2, c.face->neighbor(c.index), 0, {}});
      f(Cell{0, {}, 0, c.face->vertex(CT::cw(c.index))});
      f(Cell{0, {}, 0, c.face->vertex(CT::ccw(c.index))});
    } else {
      auto g = m_ct.incident_faces(c.vertex), done = g;
      do {
        f(Cell{2, g, 0, {}});
        const int i = g->index(c.vertex);
        f(Cell{1, g, CT::cw(i), {}}); // the edges at the vertex: each face gives one
      } while(++g != done);
    }
  }

  // Breadth first over the free cells (the free space is their union: every cell lies inside or
  // outside each sum's interior, all the sums' edges being constraints), from the cell holding
  // `from` to a vertex on the frame. Two cells are neighbours when one lies on the boundary of the
  // other: the segment between their points lies in the closure of the larger one, free. So the
  // way found runs in the free space exactly, through zero-width passages too (sums touching).
  std::optional<std::vector<EP>> search(const EP& from) const
  {
    if(!(m_frame[0] < from.x() && from.x() < m_frame[2] && m_frame[1] < from.y() && from.y() < m_frame[3])) return std::vector<EP>{from}; // gone
    if(in_a_sum(from)) return std::nullopt;
    if(const std::optional<EP> e = straight_exit(from)) return std::vector<EP>{from, *e};
    typename CT::Locate_type lt;
    int li;
    const Face_handle at = m_ct.locate(from, lt, li);
    Cell first;
    if(lt == CT::VERTEX) first = Cell{0, {}, 0, at->vertex(li)};
    else if(lt == CT::EDGE) first = Cell{1, at, li, {}};
    else first = Cell{2, at, 0, {}};
    std::vector<Cell> cells{first};
    std::vector<std::size_t> parent{0};
    std::map<Cell_key, std::size_t> seen{{key(first), 0}};
    std::size_t reached = static_cast<std::size_t>(-1);
    for(std::size_t k = 0; k < cells.size() && reached == static_cast<std::size_t>(-1); ++k) {
      const Cell c = cells[k];
      if(c.dim == 0 && on_frame(c.vertex->point())) {
        reached = k;
        break;
      }
      for_each_neighbour(c, [&](const Cell& d) {
        if(!seen.emplace(key(d), cells.size()).second || !is_free(d)) return;
        cells.push_back(d);
        parent.push_back(k);
      });
    }
    if(reached == static_cast<std::size_t>(-1)) return std::nullopt;
    std::vector<EP> way;
    for(std::size_t k = reached;; k = parent[k]) {
      way.push_back(point_of(cells[k]));
      if(k == 0) break;
    }
    way.push_back(from);
    std::reverse(way.begin(), way.end());
    way.erase(std::unique(way.begin(), way.end()), way.end());
    return shortened(way);
  }

  // from each point, a straight way out along an axis if free, else the farthest later point of
  // the way that a free segment reaches (at most 64 tried; the next one is always reached)
  std::optional<std::vector<EP>> shortened(const std::vector<EP>& way) const
  {
    std::vector<EP> out{way.front()};
    for(std::size_t i = 0; i + 1 < way.size();) {
      if(const std::optional<EP> e = straight_exit(way[i])) {
        out.push_back(*e);
        return out;
      }
      std::size_t next = i + 1;
      for(std::size_t j = way.size() - 1, tried = 0; j > i + 1 && tried < 64; --j, ++tried)
        if(free_segment(way[i], way[j])) {
          next = j;
          break;
        }
      if(next == i + 1 && !free_segment(way[i], way[next])) return std::nullopt; // (never: each step lies in a free face)
      out.push_back(way[next]);
      i = next;
    }
    return out;
  }

  std::vector<Convex> m_piece;         // P's parts, counter-clockwise
  std::vector<Convex> m_obstacle_parts; // the obstacles, counter-clockwise
  internal::Boxed<EK> m_obstacles;      // the same, with their boxes
  std::array<EFT, 4> m_frame;           // x0, y0, x1, y1
  std::vector<Convex> m_forbidden;      // O_j + (-P_i)
  CT m_ct;
  CGAL::Bbox_2 m_grid;                  // the frame, in doubles, and the sums by buckets of it
  std::size_t m_n = 1;
  std::vector<std::vector<std::size_t>> m_bucket;
};

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_TRANSLATION_SPACE_2_H

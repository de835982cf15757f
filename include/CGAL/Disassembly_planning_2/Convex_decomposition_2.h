// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_CONVEX_DECOMPOSITION_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_CONVEX_DECOMPOSITION_2_H

#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <optional>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
A convex polygon of the decomposition of box - A: *full* if it lies in B, *empty* otherwise.
*/
template <class K>
struct Convex_cell_2
{
  CGAL::Polygon_2<K> polygon; ///< convex, counter-clockwise (collinear vertices possible where cells meet)
  bool full;                  ///< inside B
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
The result of `convex_decomposition_2()`.
*/
template <class K>
struct Convex_decomposition_2
{
  std::vector<Convex_cell_2<K>> cells; ///< the convex polygons of box - A, full or empty
  std::size_t triangles = 0; ///< triangles of the constrained triangulation, before merging
};

namespace internal {

// The position of the edge x -> y in the cycle c, or c.size()
template <class V>
std::size_t cycle_position(const std::vector<V>& c, const V& x, const V& y)
{
  for(std::size_t k = 0; k < c.size(); ++k)
    if(c[k] == x && c[(k + 1) % c.size()] == y) return k;
  return c.size();
}

// The Hertel-Mehlhorn step: the counter-clockwise cycles P and Q (of vertices whose points are
// `point(v)`) share the edge u -> v of P (v -> u in Q); their union as one cycle, if it is
// convex at u and at v (collinear allowed), else none (none too if the edge is not in both).
template <class V, class Point_of>
std::optional<std::vector<V>> merged_if_convex(const std::vector<V>& P, const std::vector<V>& Q, const V& u, const V& v, const Point_of& point)
{
  const std::size_t pu = cycle_position(P, u, v), qv = cycle_position(Q, v, u);
  if(pu == P.size() || qv == Q.size()) return std::nullopt;
  // merged: u, Q after u up to v, then P after v up to u
  std::vector<V> m;
  for(std::size_t k = 0; k + 1 < Q.size(); ++k) m.push_back(Q[(qv + 1 + k) % Q.size()]); // u ... (before v)
  for(std::size_t k = 0; k + 1 < P.size(); ++k) m.push_back(P[(pu + 1 + k) % P.size()]); // v ... (before u)
  for(std::size_t k = 0; k < m.size(); ++k) {
    if(!(m[k] == u) && !(m[k] == v)) continue;
    if(CGAL::orientation(point(m[(k + m.size() - 1) % m.size()]), point(m[k]), point(m[(k + 1) % m.size()])) == CGAL::RIGHT_TURN) return std::nullopt;
  }
  return m;
}

// The triangulation of convex_decomposition_2(): each face with its polygon (none inside A or
// infinite), the polygons as cycles of vertices, full or empty, merged by union-find.
template <class K>
struct Decomposition_triangulation
{
  struct Info { std::size_t index = static_cast<std::size_t>(-1); };
  typedef CGAL::Triangulation_vertex_base_2<K> Vb;
  typedef CGAL::Triangulation_face_base_with_info_2<Info, K> Fbi;
  typedef CGAL::Constrained_triangulation_face_base_2<K, Fbi> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_intersections_tag> CDT;
  typedef typename CDT::Face_handle Face_handle;
  typedef typename CDT::Vertex_handle Vertex_handle;
  typedef typename K::Point_2 Point;
  static constexpr std::size_t none = static_cast<std::size_t>(-1);

  CDT cdt;
  std::vector<Face_handle> faces;                  // outside A, in the box
  std::vector<std::vector<Vertex_handle>> cycles;  // per polygon, counter-clockwise
  std::vector<bool> full;                          // per polygon: inside B
  std::vector<std::size_t> parent;                 // union-find over the polygons

  void constrain(const CGAL::Polygon_2<K>& ring)
  {
    for(std::size_t i = 0; i < ring.size(); ++i)
      cdt.insert_constraint(ring.vertex(static_cast<int>(i)), ring.vertex(static_cast<int>((i + 1) % ring.size())));
  }

  // the constraints: the box, A, B's rings
  void insert(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& bs, const CGAL::Iso_rectangle_2<K>& box)
  {
    CGAL::Polygon_2<K> frame;
    for(int i = 0; i < 4; ++i) frame.push_back(box.vertex(i));
    constrain(frame);
    constrain(a);
    for(const auto& b : bs) {
      constrain(b.outer_boundary());
      for(auto h = b.holes_begin(); h != b.holes_end(); ++h) constrain(*h);
    }
  }

  // the faces outside A, each a polygon to begin with, full when its centroid lies in B (a point
  // on no ring: the centroid of a constrained triangle)
  void classify(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& bs)
  {
    auto in_b = [&](const Point& c) {
      for(const auto& b : bs) {
        if(b.outer_boundary().bounded_side(c) != CGAL::ON_BOUNDED_SIDE) continue;
        bool in_hole = false;
        for(auto h = b.holes_begin(); h != b.holes_end() && !in_hole; ++h) in_hole = h->bounded_side(c) != CGAL::ON_UNBOUNDED_SIDE;
        if(!in_hole) return true;
      }
      return false;
    };
    for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      const Point c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      if(a.bounded_side(c) == CGAL::ON_BOUNDED_SIDE) continue;
      f->info().index = faces.size();
      faces.push_back(f);
      cycles.push_back({f->vertex(0), f->vertex(1), f->vertex(2)}); // counter-clockwise
      full.push_back(in_b(c));
    }
    parent.resize(faces.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
  }

  std::size_t find(std::size_t x)
  {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }

  // the unconstrained diagonals, longest first (ties by their endpoints): a deterministic order,
  // whatever the triangulation's memory layout
  std::vector<typename CDT::Edge> diagonals() const
  {
    std::vector<typename CDT::Edge> out;
    for(auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e)
      if(!cdt.is_constrained(*e)) out.push_back(*e); // the boundaries of A, B and the box stay
    auto ends = [](const typename CDT::Edge& e) {
      Point p = e.first->vertex(CDT::ccw(e.second))->point(), q = e.first->vertex(CDT::cw(e.second))->point();
      if(CGAL::compare_xy(q, p) == CGAL::SMALLER) std::swap(p, q);
      return std::make_pair(p, q);
    };
    std::sort(out.begin(), out.end(), [&](const typename CDT::Edge& x, const typename CDT::Edge& y) {
      const auto ex = ends(x), ey = ends(y);
      const auto lx = CGAL::squared_distance(ex.first, ex.second), ly = CGAL::squared_distance(ey.first, ey.second);
      if(lx != ly) return lx > ly;
      if(ex.first != ey.first) return CGAL::compare_xy(ex.first, ey.first) == CGAL::SMALLER;
      return CGAL::compare_xy(ex.second, ey.second) == CGAL::SMALLER;
    });
    return out;
  }

  // removes the diagonal between the polygons of its two faces if they are of the same kind
  // and their union stays convex
  void try_remove(const typename CDT::Edge& diagonal)
  {
    const Face_handle f = diagonal.first, g = f->neighbor(diagonal.second);
    const std::size_t fi = f->info().index, gi = g->info().index;
    if(fi == none || gi == none || full[fi] != full[gi]) return;
    const std::size_t p = find(fi), q = find(gi);
    if(p == q) return;
    // the diagonal u -> v as it runs in f (counter-clockwise), hence v -> u in g
    const Vertex_handle u = f->vertex(CDT::ccw(diagonal.second)), v = f->vertex(CDT::cw(diagonal.second));
    auto m = merged_if_convex(cycles[p], cycles[q], u, v, [](const Vertex_handle& h) -> const Point& { return h->point(); });
    if(!m) return;
    parent[q] = p;
    cycles[p] = std::move(*m);
    cycles[q].clear();
  }

  // the polygons, each from its lexicographically smallest vertex, in the order of their first
  // vertices (then of their second): deterministic too
  std::vector<Convex_cell_2<K>> cells()
  {
    std::vector<Convex_cell_2<K>> out;
    for(std::size_t k = 0; k < faces.size(); ++k) {
      if(find(k) != k) continue;
      std::size_t first = 0;
      for(std::size_t v = 1; v < cycles[k].size(); ++v)
        if(CGAL::compare_xy(cycles[k][v]->point(), cycles[k][first]->point()) == CGAL::SMALLER) first = v;
      CGAL::Polygon_2<K> poly;
      for(std::size_t v = 0; v < cycles[k].size(); ++v) poly.push_back(cycles[k][(first + v) % cycles[k].size()]->point());
      out.push_back({std::move(poly), full[k]});
    }
    std::sort(out.begin(), out.end(), [](const Convex_cell_2<K>& x, const Convex_cell_2<K>& y) {
      for(int i = 0; i < 2; ++i) {
        const CGAL::Comparison_result c = CGAL::compare_xy(x.polygon.vertex(i), y.polygon.vertex(i));
        if(c != CGAL::EQUAL) return c == CGAL::SMALLER;
      }
      return false;
    });
    return out;
  }
};

// The convex parts of a polygon with holes, counter-clockwise: its triangles (`triangles_of()`)
// merged across the edges they share, longest first, wherever the union stays convex (the
// Hertel-Mehlhorn merge, as in convex_decomposition_2(): at most four times the fewest convex
// parts; collinear vertices possible where parts meet). Fewer parts than triangles make a
// piece's sweeps fewer.
template <class K>
std::vector<CGAL::Polygon_2<K>> convex_parts_of(const CGAL::Polygon_with_holes_2<K>& p)
{
  typedef typename K::Point_2 Point;
  std::vector<std::vector<Point>> cycles;
  for(const auto& t : triangles_of(p)) cycles.emplace_back(t.vertices_begin(), t.vertices_end());
  std::vector<std::size_t> parent(cycles.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto less = [](const Point& a, const Point& b) { return CGAL::compare_xy(a, b) == CGAL::SMALLER; };
  // the triangles' edges, each from its smaller end; an edge two triangles share is a diagonal
  struct Side { Point a, b; std::size_t t; };
  std::vector<Side> sides;
  for(std::size_t t = 0; t < cycles.size(); ++t)
    for(std::size_t i = 0; i < 3; ++i) {
      const Point& x = cycles[t][i];
      const Point& y = cycles[t][(i + 1) % 3];
      sides.push_back(less(y, x) ? Side{y, x, t} : Side{x, y, t});
    }
  std::sort(sides.begin(), sides.end(), [&](const Side& x, const Side& y) {
    if(x.a != y.a) return less(x.a, y.a);
    if(x.b != y.b) return less(x.b, y.b);
    return x.t < y.t;
  });
  std::vector<std::size_t> shared; // the first of each pair of equal sides
  for(std::size_t k = 0; k + 1 < sides.size(); ++k)
    if(sides[k].a == sides[k + 1].a && sides[k].b == sides[k + 1].b) shared.push_back(k);
  std::stable_sort(shared.begin(), shared.end(), [&](std::size_t x, std::size_t y) {
    return CGAL::squared_distance(sides[x].a, sides[x].b) > CGAL::squared_distance(sides[y].a, sides[y].b);
  });
  auto same = [](const Point& q) -> const Point& { return q; };
  for(std::size_t k : shared) {
    const std::size_t pi = find(sides[k].t), qi = find(sides[k + 1].t);
    if(pi == qi) continue;
    // the edge runs a -> b in one of the two cycles (counter-clockwise), b -> a in the other
    auto m = merged_if_convex(cycles[pi], cycles[qi], sides[k].a, sides[k].b, same);
    if(!m) m = merged_if_convex(cycles[pi], cycles[qi], sides[k].b, sides[k].a, same);
    if(!m) continue;
    parent[qi] = pi;
    cycles[pi] = std::move(*m);
    cycles[qi].clear();
  }
  std::vector<CGAL::Polygon_2<K>> out;
  for(std::size_t k = 0; k < cycles.size(); ++k)
    if(find(k) == k) out.emplace_back(cycles[k].begin(), cycles[k].end());
  return out;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref

Decomposes box - A into convex polygons that respect the boundary of B, given as polygons
with holes with disjoint interiors (one for an instance; several for what is left of B after
some pieces have gone) (\ref secDPDecomposition),
exactly: a constrained Delaunay triangulation of the box, of A and of B's rings (with exact
intersections: A's and B's boundaries share their contact segments), each triangle classified
by the position of its centroid (inside A: dropped; inside B: full; otherwise empty), then,
when `merge`, the Hertel-Mehlhorn merge: every unconstrained diagonal between two polygons of
the same kind is removed when the union stays convex (at most four times the minimum number
of convex pieces of each region).

\throws Invalid_input if the box does not contain A and B.
*/
template <class K>
Convex_decomposition_2<K> convex_decomposition_2(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& bs,
                                                 const CGAL::Iso_rectangle_2<K>& box, bool merge = true)
{
  for(const auto& q : a.vertices())
    if(box.has_on_unbounded_side(q)) throw Separation_lower_bound_2::Invalid_input("the box does not contain A and B");
  for(const auto& b : bs)
    for(const auto& q : b.outer_boundary().vertices())
      if(box.has_on_unbounded_side(q)) throw Separation_lower_bound_2::Invalid_input("the box does not contain A and B");
  internal::Decomposition_triangulation<K> t;
  t.insert(a, bs, box);
  t.classify(a, bs);
  Convex_decomposition_2<K> out;
  out.triangles = t.faces.size();
  if(merge)
    for(const auto& diagonal : t.diagonals()) t.try_remove(diagonal);
  out.cells = t.cells();
  return out;
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
The same for an interlocked pair: A and its B.
\throws Invalid_input if the box does not contain A and B.
*/
template <class K>
Convex_decomposition_2<K> convex_decomposition_2(const Separation_lower_bound_2::Interlocked_pair_2<K>& pair,
                                                 const CGAL::Iso_rectangle_2<K>& box, bool merge = true)
{
  return convex_decomposition_2(pair.atomic(), std::vector<CGAL::Polygon_with_holes_2<K>>{pair.divisible()}, box, merge);
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_CONVEX_DECOMPOSITION_2_H

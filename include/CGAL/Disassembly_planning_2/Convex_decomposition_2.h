// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_CONVEX_DECOMPOSITION_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_CONVEX_DECOMPOSITION_2_H

#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/internal/exact_value.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Intersections_2/Iso_rectangle_2_Segment_2.h>
#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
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

// Whether the segment u v lies on one side of the box
template <class K>
bool on_box_side(const typename K::Point_2& u, const typename K::Point_2& v, const CGAL::Iso_rectangle_2<K>& box)
{
  return (u.x() == box.xmin() && v.x() == box.xmin()) || (u.x() == box.xmax() && v.x() == box.xmax()) ||
         (u.y() == box.ymin() && v.y() == box.ymin()) || (u.y() == box.ymax() && v.y() == box.ymax());
}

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
// convex at u and at v (straight on allowed, not back: where P and Q share more than that edge
// the cycle would turn back at u or v), else none (none too if the edge is not in both).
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
    const auto& before = point(m[(k + m.size() - 1) % m.size()]);
    const auto& after = point(m[(k + 1) % m.size()]);
    const CGAL::Orientation o = CGAL::orientation(before, point(m[k]), after);
    if(o == CGAL::RIGHT_TURN || (o == CGAL::COLLINEAR && !CGAL::collinear_are_strictly_ordered_along_line(before, point(m[k]), after))) return std::nullopt;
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

  // f on A's ring and on every ring of B
  template <class F>
  static void for_each_ring(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& bs, const F& f)
  {
    f(a);
    for(const auto& b : bs) {
      f(b.outer_boundary());
      for(auto h = b.holes_begin(); h != b.holes_end(); ++h) f(*h);
    }
  }

  // the constraints: the box, A, B's rings
  void insert(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& bs, const CGAL::Iso_rectangle_2<K>& box)
  {
    CGAL::Polygon_2<K> frame;
    for(int i = 0; i < 4; ++i) frame.push_back(box.vertex(i));
    constrain(frame);
    for_each_ring(a, bs, [&](const CGAL::Polygon_2<K>& ring) { constrain(ring); });
  }

  // Steiner points: the points of a square lattice, `across` cells along the box's longer side
  // from its lower left corner, that lie outside A and are corners only of lattice cells that
  // no ring of A or B meets (so at distance at least a cell's side from every ring); on the
  // box's sides too (ring edges on them do not count). Without them every triangle has its corners on the rings and the box, and
  // a long ring seen from a box corner becomes a fan of thin triangles.
  void insert_lattice(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& bs,
                      const CGAL::Iso_rectangle_2<K>& box, std::size_t across)
  {
    typedef typename K::FT FT;
    if(across == 0) return;
    const FT side = (CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin());
    const FT h = side / FT(static_cast<double>(across));
    // cells along x and y; the last may reach beyond the box
    const long nx = static_cast<long>(std::ceil(CGAL::to_double((box.xmax() - box.xmin()) / h)));
    const long ny = static_cast<long>(std::ceil(CGAL::to_double((box.ymax() - box.ymin()) / h)));
    std::vector<char> met(static_cast<std::size_t>(nx * ny), 0);
    auto point = [&](long i, long j) { return Point(box.xmin() + h * FT(i), box.ymin() + h * FT(j)); };
    auto cell = [&](long i, long j) { return CGAL::Iso_rectangle_2<K>(point(i, j), point(i + 1, j + 1)); };
    const double x0 = CGAL::to_double(box.xmin()), y0 = CGAL::to_double(box.ymin()), hd = CGAL::to_double(h);
    // the cells a ring's edge meets, exactly, among those its box (widened by a cell) covers
    auto mark = [&](const CGAL::Polygon_2<K>& ring) {
      for(auto e = ring.edges_begin(); e != ring.edges_end(); ++e) {
        if(on_box_side(e->source(), e->target(), box)) continue;
        const CGAL::Bbox_2 bb = e->bbox();
        const long i0 = (std::max)(0L, static_cast<long>(std::floor((bb.xmin() - x0) / hd)) - 1);
        const long i1 = (std::min)(nx - 1, static_cast<long>(std::floor((bb.xmax() - x0) / hd)) + 1);
        const long j0 = (std::max)(0L, static_cast<long>(std::floor((bb.ymin() - y0) / hd)) - 1);
        const long j1 = (std::min)(ny - 1, static_cast<long>(std::floor((bb.ymax() - y0) / hd)) + 1);
        for(long i = i0; i <= i1; ++i)
          for(long j = j0; j <= j1; ++j) {
            char& m = met[static_cast<std::size_t>(i * ny + j)];
            if(!m && CGAL::do_intersect(*e, cell(i, j))) m = 1;
          }
      }
    };
    for_each_ring(a, bs, mark);
    auto is_met = [&](long i, long j) { return i >= 0 && j >= 0 && i < nx && j < ny && met[static_cast<std::size_t>(i * ny + j)]; };
    // the free lattice points (no ring meets their cells), in the box; two free neighbours are
    // joined by a segment no ring crosses, so each 4-connected set of them lies outside A or
    // inside it: one point-in-polygon test per set
    const long px = nx + 1, py = ny + 1;
    std::vector<signed char> state(static_cast<std::size_t>(px * py), 0); // 0 not free, 1 free, 2 taken, -1 in A
    for(long i = 0; i < px; ++i)
      for(long j = 0; j < py; ++j) {
        if(is_met(i - 1, j - 1) || is_met(i, j - 1) || is_met(i - 1, j) || is_met(i, j)) continue;
        const Point q = point(i, j);
        if(q.x() <= box.xmax() && q.y() <= box.ymax()) state[static_cast<std::size_t>(i * py + j)] = 1;
      }
    std::vector<Point> points;
    std::vector<std::pair<long, long>> stack;
    for(long i = 0; i < px; ++i)
      for(long j = 0; j < py; ++j) {
        if(state[static_cast<std::size_t>(i * py + j)] != 1) continue;
        const signed char mark_as = a.bounded_side(point(i, j)) == CGAL::ON_UNBOUNDED_SIDE ? 2 : -1;
        state[static_cast<std::size_t>(i * py + j)] = mark_as;
        stack.assign(1, {i, j});
        while(!stack.empty()) {
          const auto [x, y] = stack.back();
          stack.pop_back();
          if(mark_as == 2) points.push_back(point(x, y));
          const std::pair<long, long> next[4] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
          for(const auto& [u, v] : next)
            if(u >= 0 && v >= 0 && u < px && v < py && state[static_cast<std::size_t>(u * py + v)] == 1) {
              state[static_cast<std::size_t>(u * py + v)] = mark_as;
              stack.push_back({u, v});
            }
        }
      }
    cdt.insert(points.begin(), points.end());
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
    // faces joined by an unconstrained edge lie on the same side of every ring: one test per
    // set of faces so joined (its first face's centroid), found breadth first
    constexpr int unknown = -1, in_a = 0, empty = 1, in_full = 2;
    std::map<Face_handle, int> kind;
    for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) kind.emplace(f, unknown);
    for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      if(kind[f] != unknown) continue;
      const Point c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      const int k = a.bounded_side(c) == CGAL::ON_BOUNDED_SIDE ? in_a : in_b(c) ? in_full : empty;
      std::vector<Face_handle> stack{f};
      kind[f] = k;
      while(!stack.empty()) {
        const Face_handle g = stack.back();
        stack.pop_back();
        for(int i = 0; i < 3; ++i) {
          const Face_handle h = g->neighbor(i);
          if(cdt.is_infinite(h) || cdt.is_constrained(typename CDT::Edge(g, i))) continue;
          int& hk = kind[h];
          if(hk != unknown) continue;
          hk = k;
          stack.push_back(h);
        }
      }
    }
    for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
      const int k = kind[f];
      if(k == in_a) continue;
      f->info().index = faces.size();
      faces.push_back(f);
      cycles.push_back({f->vertex(0), f->vertex(1), f->vertex(2)}); // counter-clockwise
      full.push_back(k == in_full);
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
    // the keys once: the exact squared lengths, the ends
    typedef Separation_lower_bound_2::internal::Exact_value_t<typename K::FT> ET;
    struct Key { ET length; Point p, q; std::size_t edge; };
    std::vector<Key> keys;
    keys.reserve(out.size());
    for(std::size_t k = 0; k < out.size(); ++k) {
      const auto e = ends(out[k]);
      keys.push_back({ET(Separation_lower_bound_2::internal::exact_value(CGAL::squared_distance(e.first, e.second))), e.first, e.second, k});
    }
    std::sort(keys.begin(), keys.end(), [&](const Key& x, const Key& y) {
      if(x.length != y.length) return x.length > y.length;
      if(x.p != y.p) return CGAL::compare_xy(x.p, y.p) == CGAL::SMALLER;
      return CGAL::compare_xy(x.q, y.q) == CGAL::SMALLER;
    });
    std::vector<typename CDT::Edge> sorted;
    sorted.reserve(out.size());
    for(const Key& k : keys) sorted.push_back(out[k.edge]);
    return sorted;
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
of convex pieces of each region). With `lattice` = n > 0, Steiner points join the triangulation
first: the points of a square lattice of n cells along the box's longer side (from its lower left
corner) that lie outside A and whose four lattice cells no ring of A or B meets. They break up
the fans of thin triangles a box corner makes with a long ring (whose narrow transit squares make
the grid fine).

\throws Invalid_input if the box does not contain A and B.
*/
template <class K>
Convex_decomposition_2<K> convex_decomposition_2(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& bs,
                                                 const CGAL::Iso_rectangle_2<K>& box, bool merge = true, std::size_t lattice = 0)
{
  for(const auto& q : a.vertices())
    if(box.has_on_unbounded_side(q)) throw Separation_lower_bound_2::Invalid_input("the box does not contain A and B");
  for(const auto& b : bs)
    for(const auto& q : b.outer_boundary().vertices())
      if(box.has_on_unbounded_side(q)) throw Separation_lower_bound_2::Invalid_input("the box does not contain A and B");
  internal::Decomposition_triangulation<K> t;
  t.insert(a, bs, box);
  t.insert_lattice(a, bs, box, lattice);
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
                                                 const CGAL::Iso_rectangle_2<K>& box, bool merge = true, std::size_t lattice = 0)
{
  return convex_decomposition_2(pair.atomic(), std::vector<CGAL::Polygon_with_holes_2<K>>{pair.divisible()}, box, merge, lattice);
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_CONVEX_DECOMPOSITION_2_H

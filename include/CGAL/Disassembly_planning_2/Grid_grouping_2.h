// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_GRID_GROUPING_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_GRID_GROUPING_2_H

#include <CGAL/Disassembly_planning_2/Peeling_2.h>
#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Disassembly_planning_2/internal/Exact_clipping_2.h>

#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
A square grid over the box (the paper's Section III-B works on such cells): the cell (i, j),
0 <= i, j < n, is `[x0 + i w, x0 + (i + 1) w] x [y0 + j w, y0 + (j + 1) w]`, and n w is at
least the box side, so leaving the index range means leaving the box. Each cell knows whether
its interior misses the interior of A, and how the material lies in it: `empty` (no area of
it), `whole` (the cell is all material) or `partial`. Exact.
*/
template <class K>
struct Cell_grid_2
{
  enum Kind : unsigned char { empty = 0, whole = 1, partial = 2 };
  typename K::FT x0 = 0, y0 = 0, w = 1;
  long n = 0;
  std::vector<unsigned char> kind;   ///< per cell `i + n j`
  std::vector<unsigned char> a_free; ///< per cell: 1 if its interior misses the interior of A
  std::size_t index(long i, long j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(n) * static_cast<std::size_t>(j); }
  std::size_t size() const { return kind.size(); }
};

namespace internal {

template <class K>
typename K::FT signed_area_of(const std::vector<typename K::Point_2>& r)
{
  typename K::FT s = 0;
  for(std::size_t k = 0; k < r.size(); ++k) s += CGAL::determinant(r[k] - CGAL::ORIGIN, r[(k + 1) % r.size()] - CGAL::ORIGIN);
  return s / typename K::FT(2);
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
Classifies the cells of width `w` over `box` against A and the material (polygons with holes
inside the box). Cells met by no edge are classified by flood fill and one point location per
connected set; the others by their exact areas of intersection (Sutherland-Hodgman clipping of
each ring to the cell's row, then to the cell: the signed area of the clipped ring is the area
of the intersection, even for non-convex rings).
\throws std::length_error if there would be more than `max_cells` cells.
*/
namespace internal {

// the cells of width w across the (square) box: at least its side
template <class K>
long cells_across(const CGAL::Iso_rectangle_2<K>& box, const typename K::FT& w)
{
  typedef typename K::FT FT;
  const FT side = (CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin());
  return (std::max)(1L, -floor_to_long<FT>(-(side / w))); // ceil
}

template <class K>
Cell_grid_2<K> cell_grid_exact(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& material,
                               const CGAL::Iso_rectangle_2<K>& box, const typename K::FT& w, std::size_t max_cells)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  typedef std::vector<Point> Ring;
  Cell_grid_2<K> g;
  if(!(w > 0)) throw std::invalid_argument("cell_grid_2: the width must be positive");
  g.x0 = box.xmin();
  g.y0 = box.ymin();
  g.w = w;
  const FT side = (CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin());
  const double nd = std::ceil(CGAL::to_double(side / w)) + 1;
  if(!(nd * nd <= static_cast<double>(max_cells))) throw std::length_error("the cell grid would have more than " + std::to_string(max_cells) + " cells");
  const long n = internal::cells_across(box, w);
  g.n = n;
  std::vector<FT> xs, ys;
  for(long i = 0; i <= n; ++i) {
    xs.push_back(g.x0 + FT(static_cast<double>(i)) * w);
    ys.push_back(g.y0 + FT(static_cast<double>(i)) * w);
  }
  const std::size_t cells = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  g.kind.assign(cells, Cell_grid_2<K>::empty);
  g.a_free.assign(cells, 1);
  // the rings: A (sign +1, kind 0) and the material's (outer +1, holes -1, kind 1)
  struct Tagged { Ring ring; int sign; int of; CGAL::Bbox_2 box; };
  std::vector<Tagged> rings;
  auto add_ring = [&](const CGAL::Polygon_2<K>& p, int sign, int of) {
    Ring r(p.vertices_begin(), p.vertices_end());
    rings.push_back({r, p.orientation() == CGAL::COUNTERCLOCKWISE ? sign : -sign, of, p.bbox()});
  };
  add_ring(a, 1, 0);
  for(const auto& m : material) {
    add_ring(m.outer_boundary(), 1, 1);
    for(auto h = m.holes_begin(); h != m.holes_end(); ++h) add_ring(*h, -1, 1);
  }
  // the cells whose closed square meets an edge
  std::vector<unsigned char> touched(cells, 0);
  auto lower = [&](const FT& v, const FT& o, const std::vector<FT>& lines) { // the first cell whose closed span contains v
    long k = internal::floor_to_long<FT>((v - o) / w);
    if(k >= 0 && k <= n && lines[static_cast<std::size_t>(k)] == v) --k;
    return (std::max)(0L, k);
  };
  auto upper = [&](const FT& v, const FT& o) { return (std::min)(n - 1, internal::floor_to_long<FT>((v - o) / w)); };
  for(const auto& t : rings)
    for(std::size_t e = 0; e < t.ring.size(); ++e) {
      const Point& p = t.ring[e];
      const Point& q = t.ring[(e + 1) % t.ring.size()];
      const FT ymin = (CGAL::min)(p.y(), q.y()), ymax = (CGAL::max)(p.y(), q.y());
      for(long j = lower(ymin, g.y0, ys), j1 = upper(ymax, g.y0); j <= j1; ++j) {
        const FT& yb = ys[static_cast<std::size_t>(j)];
        const FT& yt = ys[static_cast<std::size_t>(j + 1)];
        const FT lo = (CGAL::max)(ymin, yb), hi = (CGAL::min)(ymax, yt);
        if(lo > hi) continue;
        FT xa, xb;
        if(p.y() == q.y()) {
          xa = (CGAL::min)(p.x(), q.x());
          xb = (CGAL::max)(p.x(), q.x());
        } else {
          const FT s = (q.x() - p.x()) / (q.y() - p.y());
          const FT u = p.x() + (lo - p.y()) * s, v = p.x() + (hi - p.y()) * s;
          xa = (CGAL::min)(u, v);
          xb = (CGAL::max)(u, v);
        }
        for(long i = lower(xa, g.x0, xs), i1 = upper(xb, g.x0); i <= i1; ++i) touched[g.index(i, j)] = 1;
      }
    }
  // touched cells: exact areas
  const FT cell_area = w * w;
  for(long j = 0; j < n; ++j) {
    bool any = false;
    for(long i = 0; i < n && !any; ++i) any = touched[g.index(i, j)] != 0;
    if(!any) continue;
    const FT &yb = ys[static_cast<std::size_t>(j)], &yt = ys[static_cast<std::size_t>(j + 1)];
    const double dyb = CGAL::to_interval(yb).first, dyt = CGAL::to_interval(yt).second; // enclosures
    std::vector<const Tagged*> in_row;
    std::vector<Ring> banded;
    for(const auto& t : rings) {
      if(t.box.ymax() < dyb || t.box.ymin() > dyt) continue; // a conservative filter only
      Ring r = internal::clip_left<K>(t.ring, Point(g.x0, yb), Point(g.x0 + w, yb));
      r = internal::clip_left<K>(r, Point(g.x0 + w, yt), Point(g.x0, yt));
      if(r.size() < 3) continue;
      in_row.push_back(&t);
      banded.push_back(std::move(r));
    }
    for(long i = 0; i < n; ++i) {
      const std::size_t c = g.index(i, j);
      if(!touched[c]) continue;
      const FT &xl = xs[static_cast<std::size_t>(i)], &xr = xs[static_cast<std::size_t>(i + 1)];
      FT in_a = 0, in_m = 0;
      for(std::size_t k = 0; k < banded.size(); ++k) {
        Ring r = internal::clip_left<K>(banded[k], Point(xl, yt), Point(xl, yb));
        r = internal::clip_left<K>(r, Point(xr, yb), Point(xr, yt));
        if(r.size() < 3) continue;
        const FT s = internal::signed_area_of<K>(r) * FT(in_row[k]->sign);
        (in_row[k]->of == 0 ? in_a : in_m) += s;
      }
      if(in_a != 0) g.a_free[c] = 0;
      g.kind[c] = in_m == 0 ? Cell_grid_2<K>::empty : (in_m == cell_area ? Cell_grid_2<K>::whole : Cell_grid_2<K>::partial);
    }
  }
  // the others: by connected sets of untouched cells, one point location each
  std::vector<unsigned char> seen(touched);
  for(std::size_t s = 0; s < cells; ++s) {
    if(seen[s]) continue;
    const long si = static_cast<long>(s % static_cast<std::size_t>(n)), sj = static_cast<long>(s / static_cast<std::size_t>(n));
    const Point centre((xs[static_cast<std::size_t>(si)] + xs[static_cast<std::size_t>(si + 1)]) / FT(2),
                       (ys[static_cast<std::size_t>(sj)] + ys[static_cast<std::size_t>(sj + 1)]) / FT(2));
    const bool in_a = a.bounded_side(centre) == CGAL::ON_BOUNDED_SIDE;
    bool in_m = false;
    for(const auto& m : material) {
      if(m.outer_boundary().bounded_side(centre) != CGAL::ON_BOUNDED_SIDE) continue;
      bool in_hole = false;
      for(auto h = m.holes_begin(); h != m.holes_end() && !in_hole; ++h) in_hole = h->bounded_side(centre) == CGAL::ON_BOUNDED_SIDE;
      if(!in_hole) in_m = true;
    }
    std::deque<std::size_t> queue{s};
    seen[s] = 1;
    while(!queue.empty()) {
      const std::size_t c = queue.front();
      queue.pop_front();
      g.a_free[c] = in_a ? 0 : 1;
      g.kind[c] = in_m ? Cell_grid_2<K>::whole : Cell_grid_2<K>::empty;
      const long i = static_cast<long>(c % static_cast<std::size_t>(n)), j = static_cast<long>(c / static_cast<std::size_t>(n));
      const long ni[4] = {i + 1, i - 1, i, i}, nj[4] = {j, j, j + 1, j - 1};
      for(int k = 0; k < 4; ++k) {
        if(ni[k] < 0 || nj[k] < 0 || ni[k] >= n || nj[k] >= n) continue;
        const std::size_t d = g.index(ni[k], nj[k]);
        if(!seen[d]) {
          seen[d] = 1;
          queue.push_back(d);
        }
      }
    }
  }
  return g;
}

// a polygon with holes in the exact rational kernel
template <class K>
CGAL::Polygon_with_holes_2<Verification_kernel> converted(const CGAL::Polygon_with_holes_2<K>& p)
{
  CGAL::Polygon_with_holes_2<Verification_kernel> out(converted(p.outer_boundary()));
  for(auto h = p.holes_begin(); h != p.holes_end(); ++h) out.add_hole(converted(*h));
  return out;
}

} // namespace internal

template <class K>
Cell_grid_2<K> cell_grid_2(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& material,
                           const CGAL::Iso_rectangle_2<K>& box, const typename K::FT& w, std::size_t max_cells)
{
  typedef internal::Verification_kernel EK;
  if constexpr(std::is_same<K, EK>::value) {
    return internal::cell_grid_exact(a, material, box, w, max_cells);
  } else {
    // in eager exact rationals: many of the comparisons are equalities (grid lines through
    // vertices, whole cells), which a lazy kernel can only decide exactly, one at a time
    CGAL::Cartesian_converter<K, EK> c;
    std::vector<CGAL::Polygon_with_holes_2<EK>> m;
    for(const auto& p : material) m.push_back(internal::converted(p));
    if(!(w > 0)) throw std::invalid_argument("cell_grid_2: the width must be positive");
    const auto e = internal::cell_grid_exact<EK>(internal::converted(a), m, CGAL::Iso_rectangle_2<EK>(c(box.min()), c(box.max())), c(w), max_cells);
    Cell_grid_2<K> g;
    g.x0 = box.xmin();
    g.y0 = box.ymin();
    g.w = w;
    g.n = e.n;
    g.kind = e.kind;
    g.a_free = e.a_free;
    return g;
  }
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
How `grid_grouping_2()` chooses among the candidate motions of a round: `paper` as the paper's
Section III-B says (the cardinal direction in which the whole cells that reach the exit form the
fewest 4-connected groups; when none reaches the exit, motions into the cleared cells), or
`most_per_piece` (every candidate motion competes, the most cells per group wins).
*/
enum class Grid_grouping_rule { paper, most_per_piece };

/*!
\ingroup PkgDisassemblyPlanning2Ref
One round of `grid_grouping_2()`: the motion and what it moved. `steps` is 0 for "straight
out of the box along `direction`", else the number of cells moved along `direction` into cells
cleared before, from where each group follows the moves of what cleared them.
*/
struct Grid_round_2
{
  int direction = 0;       ///< 0 +x, 1 +y, 2 -x, 3 -y
  long steps = 0;
  std::size_t groups = 0;  ///< 4-connected groups of cells (one plan entry each, or one per cycle)
  std::size_t regions = 0; ///< connected regions of material in them: the pieces
  std::size_t cells = 0;
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
The result of `grid_grouping_2()`: the grid, the rounds, the cells moved (in moving order).
*/
template <class K>
struct Grid_grouping_2
{
  Cell_grid_2<K> grid;
  std::vector<Grid_round_2> rounds;
  std::vector<std::size_t> moved_cells; ///< cell indices, in moving order
  /// the pieces made (connected regions of the moved material)
  std::size_t regions() const
  {
    std::size_t s = 0;
    for(const auto& r : rounds) s += r.regions;
    return s;
  }
};

namespace internal {

template <class K>
CGAL::Polygon_2<K> rectangle_2(const typename K::FT& x0, const typename K::FT& y0, const typename K::FT& x1, const typename K::FT& y1)
{
  typedef typename K::Point_2 Point;
  CGAL::Polygon_2<K> r;
  for(const Point& p : {Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)}) r.push_back(p);
  return r;
}

// the cells among `cells` as rectangles: the runs of each row, runs of the same columns in
// consecutive rows joined
template <class K>
std::vector<CGAL::Polygon_2<K>> cell_rectangles(const Cell_grid_2<K>& g, std::vector<std::size_t> cells)
{
  typedef typename K::FT FT;
  std::sort(cells.begin(), cells.end()); // row by row, left to right
  const std::size_t n = static_cast<std::size_t>(g.n);
  struct Rect { std::size_t i0, i1, j0, j1; }; // columns [i0, i1), rows [j0, j1)
  std::vector<Rect> done;
  std::map<std::pair<std::size_t, std::size_t>, Rect> open; // by columns
  for(std::size_t s = 0; s < cells.size();) {
    std::size_t e = s + 1;
    while(e < cells.size() && cells[e] == cells[e - 1] + 1 && cells[e] / n == cells[s] / n) ++e;
    const std::size_t j = cells[s] / n, i0 = cells[s] % n, i1 = cells[e - 1] % n + 1;
    auto it = open.find({i0, i1});
    if(it != open.end() && it->second.j1 == j) it->second.j1 = j + 1;
    else {
      if(it != open.end()) {
        done.push_back(it->second);
        open.erase(it);
      }
      open.emplace(std::make_pair(i0, i1), Rect{i0, i1, j, j + 1});
    }
    s = e;
  }
  for(const auto& o : open) done.push_back(o.second);
  std::vector<CGAL::Polygon_2<K>> out;
  auto at = [&](std::size_t k) { return FT(static_cast<double>(k)); };
  for(const Rect& r : done) out.push_back(rectangle_2<K>(g.x0 + at(r.i0) * g.w, g.y0 + at(r.j0) * g.w, g.x0 + at(r.i1) * g.w, g.y0 + at(r.j1) * g.w));
  return out;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
Grouped grid cells (the paper's Algorithm 2, Section III-B, made exact): the material moves
cell by cell, rigidly in 4-connected groups, by rounds; each round takes one motion for all
the cells that can make it:
- straight out along a cardinal direction d (the cells ahead along d free: no material but
  what moves too, and no A, where the moving cell is all material or free of A; for the
  material of a cell with A in it, the swept hulls of its convex parts are tested against A's
  triangles exactly);
- k cells along d into cells cleared before, then on with the moves of what cleared them: a
  group lands inside cells that were all material of pieces with one same sequence of moves (a
  group moved before, or a peel's regions, `cleared`), so its sweep from there is inside theirs,
  which missed everything still present then; paths of any number of translations arise.
Groups of a round move one after another, none before a group whose cells lie on its way
(groups blocking each other in a cycle move together when their moves are the same, else they
wait for a later round). `Grid_grouping_rule` says which motion a round takes; rounds go on
while anything moves. The moves are appended to `plan` (one entry per group; parts: the rows of
its whole cells, the triangles of the material of its other cells); the material left is for
the grid plan of Algorithm 1. A group's material counts as as many pieces as it has connected
regions. `parts_by_cell`, if given, holds per cell convex parts whose union is the cell's
material (as the components of the grid plan on the same grid are); else they are computed.
Of the motions into cleared cells, at most `max_candidates` per round are evaluated, those that
could move the most cells (an upper bound counted first) first.
\throws std::length_error if the grid would have more than `max_cells` cells.
*/
template <class K>
Grid_grouping_2<K> grid_grouping_2(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& material,
                                   const typename K::FT& w, Grid_grouping_rule rule, Plan_2<K>& plan,
                                   const std::vector<std::pair<std::vector<CGAL::Polygon_with_holes_2<K>>, typename K::Vector_2>>& cleared = {},
                                   std::size_t max_cells = 4000000,
                                   const std::vector<std::vector<CGAL::Polygon_2<K>>>* parts_by_cell = nullptr,
                                   std::size_t max_candidates = static_cast<std::size_t>(-1))
{
  typedef typename K::FT FT;
  typedef typename K::Vector_2 Vector;
  typedef Cell_grid_2<K> G;
  Grid_grouping_2<K> out;
  out.grid = cell_grid_2(a, material, plan.box, w, max_cells);
  const G& g = out.grid;
  const long n = g.n;
  const std::size_t cells = g.size(), none = static_cast<std::size_t>(-1);
  const long di[4] = {1, 0, -1, 0}, dj[4] = {0, 1, 0, -1};
  auto at = [&](long i, long j) -> long { return (i < 0 || j < 0 || i >= n || j >= n) ? -1 : static_cast<long>(g.index(i, j)); };
  auto step_of = [&](std::size_t c, int d, long k) { return at(static_cast<long>(c % static_cast<std::size_t>(n)) + k * di[d], static_cast<long>(c / static_cast<std::size_t>(n)) + k * dj[d]); };
  auto unit = [&](int d, long k) { const FT s = FT(static_cast<double>(k)) * g.w; return Vector(FT(di[d]) * s, FT(dj[d]) * s); };
  // the material still present, by cells
  std::vector<unsigned char> present(cells, 0);
  for(std::size_t c = 0; c < cells; ++c) present[c] = g.kind[c] != G::empty;
  // the convex parts of the material of the cells that are not whole (given, or by Boolean
  // operations)
  CGAL::Polygon_set_2<K> all_material;
  if(!parts_by_cell) all_material.join(material.begin(), material.end());
  else if(parts_by_cell->size() != cells) throw std::invalid_argument("grid_grouping_2: parts_by_cell must have one entry per cell");
  std::vector<std::vector<CGAL::Polygon_2<K>>> parts(cells);
  for(std::size_t c = 0; c < cells; ++c) {
    if(g.kind[c] != G::partial) continue;
    if(parts_by_cell) {
      parts[c] = (*parts_by_cell)[c];
      continue;
    }
    const FT i(static_cast<double>(c % static_cast<std::size_t>(n))), j(static_cast<double>(c / static_cast<std::size_t>(n)));
    CGAL::Polygon_set_2<K> s = all_material;
    s.intersection(internal::rectangle_2<K>(g.x0 + i * g.w, g.y0 + j * g.w, g.x0 + (i + FT(1)) * g.w, g.y0 + (j + FT(1)) * g.w));
    std::vector<CGAL::Polygon_with_holes_2<K>> regions;
    s.polygons_with_holes(std::back_inserter(regions));
    for(const auto& r : regions)
      for(auto& tri : internal::triangles_of(r)) parts[c].push_back(std::move(tri));
  }
  // cells with A and material: how many cells their material can go along each direction
  // without meeting A (monotone in the distance: binary search); n + 1: out of the box
  std::vector<std::array<long, 4>> reach(cells, std::array<long, 4>{0, 0, 0, 0});
  {
    typedef internal::Verification_kernel EK; // eager exact rationals: the sweeps' hulls have many collinear points
    CGAL::Cartesian_converter<K, EK> to_exact;
    const typename EK::FT ew = to_exact(g.w);
    internal::Boxed<EK> a_triangles;
    const CGAL::Polygon_2<EK> ea = internal::converted(a);
    for(auto& tri : internal::odd_depth_triangles<EK>({internal::Convex<EK>(ea.vertices_begin(), ea.vertices_end())})) a_triangles.add(std::move(tri));
    for(std::size_t c = 0; c < cells; ++c) {
      if(g.a_free[c] || g.kind[c] == G::empty) continue;
      std::vector<internal::Convex<EK>> ps;
      for(const auto& p : parts[c]) {
        const auto q = internal::converted(p);
        ps.push_back(internal::Convex<EK>(q.vertices_begin(), q.vertices_end()));
      }
      auto free = [&](int d, long k) {
        const typename EK::FT s = typename EK::FT(static_cast<double>(k)) * ew;
        const typename EK::Vector_2 v(typename EK::FT(di[d]) * s, typename EK::FT(dj[d]) * s);
        for(const auto& p : ps)
          if(a_triangles.first_overlap(internal::swept_hull<EK>(p, v)) != static_cast<std::size_t>(-1)) return false;
        return true;
      };
      const long i = static_cast<long>(c % static_cast<std::size_t>(n)), j = static_cast<long>(c / static_cast<std::size_t>(n));
      const long to_border[4] = {n - i, n - j, i + 1, j + 1};
      for(int d = 0; d < 4; ++d) {
        if(free(d, to_border[d])) {
          reach[c][d] = n + 1;
          continue;
        }
        long lo = 0, hi = to_border[d]; // free(lo), !free(hi)
        while(hi - lo > 1) {
          const long mid = lo + (hi - lo) / 2;
          (free(d, mid) ? lo : hi) = mid;
        }
        reach[c][d] = lo;
      }
    }
  }
  // cleared cells: the moves of what left them, one index per distinct sequence of moves (a
  // group may land on the cells of several pieces that made the same moves)
  std::vector<std::size_t> owner(cells, none);
  std::vector<std::vector<Vector>> controls;
  auto control_id = [&](const std::vector<Vector>& m) {
    for(std::size_t k = 0; k < controls.size(); ++k)
      if(controls[k] == m) return k;
    controls.push_back(m);
    return controls.size() - 1;
  };
  for(const auto& c : cleared) {
    if(c.first.empty()) continue;
    const Cell_grid_2<K> left_by = cell_grid_2(a, c.first, plan.box, w, max_cells);
    const std::size_t id = control_id({c.second});
    for(std::size_t x = 0; x < cells; ++x)
      if(left_by.kind[x] == G::whole && !present[x]) owner[x] = id;
  }
  auto landing = [&](long x) { return x >= 0 && owner[static_cast<std::size_t>(x)] != none && !present[static_cast<std::size_t>(x)]; };
  // may a cell of `moving` go k cells along d (k = 0: out), its way free of material that stays?
  // runs[0][c]: the cells after c along d free of A and of material that stays, runs[1][c]: free
  // of material that stays (n + 1: up to the border)
  auto can_go = [&](std::size_t c, int d, long k, const std::array<std::vector<long>, 2>& runs) {
    const bool whole_way = g.a_free[c] != 0;
    const long r = runs[whole_way ? 0 : 1][c], limit = whole_way ? n + 1 : reach[c][static_cast<std::size_t>(d)];
    if(k == 0) return r == n + 1 && limit == n + 1;
    return r >= k && limit >= k && landing(step_of(c, d, k));
  };
  auto make_runs = [&](int d, const std::vector<unsigned char>& moving) {
    std::array<std::vector<long>, 2> runs{std::vector<long>(cells, 0), std::vector<long>(cells, 0)};
    for(std::size_t c0 = 0; c0 < cells; ++c0) {
      const long i = static_cast<long>(c0 % static_cast<std::size_t>(n)), j = static_cast<long>(c0 / static_cast<std::size_t>(n));
      const bool start = (d == 0 && i == n - 1) || (d == 2 && i == 0) || (d == 1 && j == n - 1) || (d == 3 && j == 0);
      if(!start) continue; // walk each line back from its far end
      long r[2] = {n + 1, n + 1};
      for(long x = static_cast<long>(c0); x >= 0; x = step_of(static_cast<std::size_t>(x), d, -1)) {
        const std::size_t y = static_cast<std::size_t>(x);
        runs[0][y] = r[0];
        runs[1][y] = r[1];
        const bool free_of_material = !present[y] || moving[y];
        r[1] = free_of_material ? (r[1] == n + 1 ? n + 1 : r[1] + 1) : 0;
        r[0] = free_of_material && g.a_free[y] ? (r[0] == n + 1 ? n + 1 : r[0] + 1) : 0;
      }
    }
    return runs;
  };
  struct Candidate
  {
    int d = 0;
    long k = 0; // 0: out of the box
    std::vector<std::size_t> cells;                // moving
    std::vector<std::vector<std::size_t>> groups;  // cells of each group
    std::vector<std::size_t> target;               // per group: the moves it follows (none: out)
    std::vector<std::vector<std::size_t>> entries; // groups moved together, in order
  };
  // the groups of the `moving` cells (4-connected, the same target), their order, cycles
  // together when they follow the same moves; false if a cycle mixes targets (its groups are
  // then taken out of `moving`)
  auto organise = [&](Candidate& cand, std::vector<unsigned char>& moving) -> bool {
    const int d = cand.d;
    const long k = cand.k;
    auto target_of = [&](std::size_t c) { return k == 0 ? none : owner[static_cast<std::size_t>(step_of(c, d, k))]; };
    std::vector<std::size_t> group_of(cells, none);
    cand.groups.clear();
    cand.target.clear();
    cand.entries.clear();
    for(std::size_t s : cand.cells) {
      if(group_of[s] != none) continue;
      const std::size_t id = cand.groups.size(), t = target_of(s);
      cand.groups.emplace_back();
      cand.target.push_back(t);
      std::deque<std::size_t> queue{s};
      group_of[s] = id;
      while(!queue.empty()) {
        const std::size_t c = queue.front();
        queue.pop_front();
        cand.groups[id].push_back(c);
        for(int e = 0; e < 4; ++e) {
          const long x = step_of(c, e, 1);
          if(x < 0) continue;
          const std::size_t y = static_cast<std::size_t>(x);
          if(moving[y] && group_of[y] == none && target_of(y) == t) {
            group_of[y] = id;
            queue.push_back(y);
          }
        }
      }
    }
    // a group waits for the group of the first moving cell on the way of any of its cells
    // (that cell's own way carries the rest)
    std::vector<std::vector<std::size_t>> before(cand.groups.size());
    for(std::size_t c : cand.cells)
      for(long s = 1; k == 0 || s < k; ++s) {
        const long x = step_of(c, d, s);
        if(x < 0) break;
        if(moving[static_cast<std::size_t>(x)]) {
          const std::size_t o = group_of[static_cast<std::size_t>(x)];
          if(o != group_of[c]) before[group_of[c]].push_back(o);
          break;
        }
      }
    for(auto& b : before) {
      std::sort(b.begin(), b.end());
      b.erase(std::unique(b.begin(), b.end()), b.end());
    }
    const auto order = internal::moving_order(before);
    for(std::size_t x : order.first) cand.entries.push_back({x});
    if(!order.second.empty()) {
      bool same = true;
      for(std::size_t x : order.second) same = same && cand.target[x] == cand.target[order.second.front()];
      if(!same) {
        for(std::size_t x : order.second)
          for(std::size_t c : cand.groups[x]) moving[c] = 0;
        return false;
      }
      cand.entries.push_back(order.second);
    }
    return true;
  };
  // the cells that can make the motion (d, k) with all their ways free: the greatest fixed point
  auto evaluate = [&](int d, long k) {
    Candidate cand;
    cand.d = d;
    cand.k = k;
    std::vector<unsigned char> moving(present);
    for(bool changed = true; changed;) {
      changed = false;
      const auto runs = make_runs(d, moving);
      for(std::size_t c = 0; c < cells; ++c)
        if(moving[c] && !can_go(c, d, k, runs)) {
          moving[c] = 0;
          changed = true;
        }
      if(!changed) {
        cand.cells.clear();
        for(std::size_t c = 0; c < cells; ++c)
          if(moving[c]) cand.cells.push_back(c);
        if(!organise(cand, moving)) changed = true;
      }
    }
    return cand;
  };
  // x beats y: with `fewest_groups` (the paper) fewer groups, then more cells; else more cells
  // per group, then more cells
  auto better = [&](const Candidate& x, const Candidate& y, bool fewest_groups) {
    if(y.cells.empty()) return !x.cells.empty();
    if(x.cells.empty()) return false;
    if(fewest_groups && x.groups.size() != y.groups.size()) return x.groups.size() < y.groups.size();
    const double p = static_cast<double>(x.cells.size()) * static_cast<double>(y.groups.size());
    const double q = static_cast<double>(y.cells.size()) * static_cast<double>(x.groups.size());
    if(!fewest_groups && p != q) return p > q;
    return x.cells.size() > y.cells.size();
  };
  for(;;) {
    Candidate best;
    for(int d = 0; d < 4; ++d) {
      Candidate c = evaluate(d, 0);
      if(better(c, best, rule == Grid_grouping_rule::paper)) best = std::move(c);
    }
    if(best.cells.empty() || rule == Grid_grouping_rule::most_per_piece) {
      // into cleared cells: per (d, k), the cells whose way of k cells is free (if everything
      // moved) and ends in a cleared cell: at least what the motion moves; most first
      std::vector<std::pair<std::size_t, std::pair<int, long>>> counts;
      for(int d = 0; d < 4; ++d) {
        const auto runs = make_runs(d, present);
        std::vector<std::size_t> count(static_cast<std::size_t>(n) + 2, 0);
        for(std::size_t c = 0; c < cells; ++c) {
          if(!present[c]) continue;
          const long r = runs[g.a_free[c] ? 0 : 1][c], limit = g.a_free[c] ? n + 1 : reach[c][static_cast<std::size_t>(d)];
          for(long s = 1; s <= (std::min)(r, limit) && s <= n; ++s)
            if(landing(step_of(c, d, s))) ++count[static_cast<std::size_t>(s)];
        }
        for(long s = 1; s <= n; ++s)
          if(count[static_cast<std::size_t>(s)] > 0) counts.push_back({count[static_cast<std::size_t>(s)], {d, s}});
      }
      std::stable_sort(counts.begin(), counts.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
      for(std::size_t e = 0; e < counts.size() && e < max_candidates; ++e) {
        const auto& c = counts[e];
        // a motion moving at most c.first cells cannot have more cells per group than the best
        if(!best.cells.empty() && static_cast<double>(c.first) * static_cast<double>(best.groups.size()) <= static_cast<double>(best.cells.size())) break;
        Candidate x = evaluate(c.second.first, c.second.second);
        if(better(x, best, false)) best = std::move(x);
      }
    }
    if(best.cells.empty()) break;
    // one plan entry per entry (the groups of a cycle together)
    const Vector first = unit(best.d, best.k == 0 ? n : best.k);
    std::map<std::size_t, std::size_t> followed; // target -> the moves of the groups following it
    Grid_round_2 round{best.d, best.k, best.groups.size(), 0, best.cells.size()};
    for(const auto& entry : best.entries) {
      const std::size_t id = plan.pieces.size();
      plan.pieces.push_back({id, {}});
      auto& piece_parts = plan.pieces.back().parts;
      for(std::size_t x : entry) {
        std::vector<std::size_t> whole;
        std::vector<CGAL::Polygon_2<K>> other;
        for(std::size_t c : best.groups[x]) {
          if(g.kind[c] == G::whole) whole.push_back(c);
          else other.insert(other.end(), parts[c].begin(), parts[c].end());
        }
        std::vector<CGAL::Polygon_2<K>> rows = internal::cell_rectangles(g, whole);
        // connected regions: a group of whole cells is one; otherwise count them exactly
        if(other.empty()) round.regions += 1;
        else {
          CGAL::Polygon_set_2<K> u;
          u.join(rows.begin(), rows.end());
          u.join(other.begin(), other.end());
          round.regions += u.number_of_polygons_with_holes();
        }
        piece_parts.insert(piece_parts.end(), rows.begin(), rows.end());
        piece_parts.insert(piece_parts.end(), other.begin(), other.end());
      }
      std::vector<Vector> moves{first};
      const std::size_t t = best.target[entry.front()];
      if(t != none) moves.insert(moves.end(), controls[t].begin(), controls[t].end());
      for(const Vector& v : moves) plan.moves.push_back({id, v});
      auto f = followed.find(t);
      if(f == followed.end()) f = followed.emplace(t, control_id(moves)).first;
      for(std::size_t x : entry)
        for(std::size_t c : best.groups[x]) {
          if(g.kind[c] == G::whole) owner[c] = f->second; // a landing place only where the piece was whole
          present[c] = 0;
          out.moved_cells.push_back(c);
        }
    }
    out.rounds.push_back(round);
  }
  return out;
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_GRID_GROUPING_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_CELL_GRID_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_CELL_GRID_2_H

#include <CGAL/Disassembly_planning_2/internal/Exact_clipping_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>
#include <CGAL/Disassembly_planning_2/internal/Threads_2.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <map>
#include <utility>
#include <stdexcept>
#include <string>
#include <type_traits>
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
  /// How the material lies in a cell.
  enum Kind : unsigned char { empty = 0, whole = 1, partial = 2 };
  typename K::FT x0 = 0; ///< the grid's lower left corner, x
  typename K::FT y0 = 0; ///< the grid's lower left corner, y
  typename K::FT w = 1;  ///< the cells' width
  long n = 0;            ///< cells per row and per column
  std::vector<unsigned char> kind;   ///< per cell `i + n j`
  std::vector<unsigned char> a_free; ///< per cell: 1 if its interior misses the interior of A
  /// the index of cell (i, j) in `kind` and `a_free`
  std::size_t index(long i, long j) const { return static_cast<std::size_t>(i) + static_cast<std::size_t>(n) * static_cast<std::size_t>(j); }
  std::size_t size() const { return kind.size(); } ///< the number of cells, n^2
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
Would the cell grid of width `w` over `box` have at most `max_cells` cells? (A bound by
floating point, with one cell of margin each way.)
*/
template <class K>
bool cell_grid_fits(const CGAL::Iso_rectangle_2<K>& box, const typename K::FT& w, std::size_t max_cells)
{
  const typename K::FT side = (CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin());
  const double nd = std::ceil(CGAL::to_double(side / w)) + 1;
  return nd * nd <= static_cast<double>(max_cells);
}

namespace internal {

template <class K>
typename K::FT signed_area_of(const std::vector<typename K::Point_2>& r)
{
  typename K::FT s = 0;
  for(std::size_t k = 0; k < r.size(); ++k) s += CGAL::determinant(r[k] - CGAL::ORIGIN, r[(k + 1) % r.size()] - CGAL::ORIGIN);
  return s / typename K::FT(2);
}

// the cells of width w across the (square) box: at least its side
template <class K>
long cells_across(const CGAL::Iso_rectangle_2<K>& box, const typename K::FT& w)
{
  typedef typename K::FT FT;
  const FT side = (CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin());
  return (std::max)(1L, -floor_to_long<FT>(-(side / w))); // ceil
}

// A ring of A (sign +1, of 0) or of the material (outer +1, holes -1, of 1), counter-clockwise
// or not (the sign says which).
template <class K>
struct Cell_grid_ring
{
  std::vector<typename K::Point_2> ring;
  int sign, of;
  CGAL::Bbox_2 box;
};

// The lines of a cell grid (n + 1 each way, exact) and its rings.
template <class K>
struct Cell_grid_frame
{
  std::vector<typename K::FT> xs, ys;
  std::vector<Cell_grid_ring<K>> rings;
};

// the cells whose closed square meets an edge of a ring
template <class K>
std::vector<unsigned char> touched_cells(const Cell_grid_2<K>& g, const Cell_grid_frame<K>& f)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  const long n = g.n;
  const FT& w = g.w;
  std::vector<unsigned char> touched(g.size(), 0);
  auto lower = [&](const FT& v, const FT& o, const std::vector<FT>& lines) { // the first cell whose closed span contains v
    long k = floor_to_long<FT>((v - o) / w);
    if(k >= 0 && k <= n && lines[static_cast<std::size_t>(k)] == v) --k;
    return (std::max)(0L, k);
  };
  auto upper = [&](const FT& v, const FT& o) { return (std::min)(n - 1, floor_to_long<FT>((v - o) / w)); };
  for(const auto& t : f.rings)
    for(std::size_t e = 0; e < t.ring.size(); ++e) {
      const Point& p = t.ring[e];
      const Point& q = t.ring[(e + 1) % t.ring.size()];
      const FT ymin = (CGAL::min)(p.y(), q.y()), ymax = (CGAL::max)(p.y(), q.y());
      for(long j = lower(ymin, g.y0, f.ys), j1 = upper(ymax, g.y0); j <= j1; ++j) {
        const FT& yb = f.ys[static_cast<std::size_t>(j)];
        const FT& yt = f.ys[static_cast<std::size_t>(j + 1)];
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
        for(long i = lower(xa, g.x0, f.xs), i1 = upper(xb, g.x0); i <= i1; ++i) touched[g.index(i, j)] = 1;
      }
    }
  return touched;
}

// the touched cells of row j, by their exact areas of intersection with the rings
template <class K>
void classify_row(Cell_grid_2<K>& g, const Cell_grid_frame<K>& f, const std::vector<unsigned char>& touched, long j)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  typedef std::vector<Point> Ring;
  const long n = g.n;
  const FT& w = g.w;
  const FT cell_area = w * w;
  const FT &yb = f.ys[static_cast<std::size_t>(j)], &yt = f.ys[static_cast<std::size_t>(j + 1)];
  const double dyb = CGAL::to_interval(yb).first, dyt = CGAL::to_interval(yt).second; // enclosures
  std::vector<const Cell_grid_ring<K>*> in_row;
  std::vector<Ring> banded;
  for(const auto& t : f.rings) {
    if(t.box.ymax() < dyb || t.box.ymin() > dyt) continue; // a conservative filter only
    Ring r = clip_left<K>(t.ring, Point(g.x0, yb), Point(g.x0 + w, yb));
    r = clip_left<K>(r, Point(g.x0 + w, yt), Point(g.x0, yt));
    if(r.size() < 3) continue;
    in_row.push_back(&t);
    banded.push_back(std::move(r));
  }
  for(long i = 0; i < n; ++i) {
    const std::size_t c = g.index(i, j);
    if(!touched[c]) continue;
    const FT &xl = f.xs[static_cast<std::size_t>(i)], &xr = f.xs[static_cast<std::size_t>(i + 1)];
    FT in_a = 0, in_m = 0;
    for(std::size_t k = 0; k < banded.size(); ++k) {
      Ring r = clip_left<K>(banded[k], Point(xl, yt), Point(xl, yb));
      r = clip_left<K>(r, Point(xr, yb), Point(xr, yt));
      if(r.size() < 3) continue;
      const FT s = signed_area_of<K>(r) * FT(in_row[k]->sign);
      (in_row[k]->of == 0 ? in_a : in_m) += s;
    }
    if(in_a != 0) g.a_free[c] = 0;
    g.kind[c] = in_m == 0 ? Cell_grid_2<K>::empty : (in_m == cell_area ? Cell_grid_2<K>::whole : Cell_grid_2<K>::partial);
  }
}

// the cells no edge touches: by 4-connected sets of them, one point location each
template <class K>
void classify_untouched(Cell_grid_2<K>& g, const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& material,
                        const Cell_grid_frame<K>& f, const std::vector<unsigned char>& touched)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  const long n = g.n;
  std::vector<unsigned char> seen(touched);
  for(std::size_t s = 0; s < g.size(); ++s) {
    if(seen[s]) continue;
    const long si = static_cast<long>(s % static_cast<std::size_t>(n)), sj = static_cast<long>(s / static_cast<std::size_t>(n));
    const Point centre((f.xs[static_cast<std::size_t>(si)] + f.xs[static_cast<std::size_t>(si + 1)]) / FT(2),
                       (f.ys[static_cast<std::size_t>(sj)] + f.ys[static_cast<std::size_t>(sj + 1)]) / FT(2));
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
}

// The cell grid in the kernel of the input (exact constructions needed).
template <class K>
Cell_grid_2<K> cell_grid_exact(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& material,
                               const CGAL::Iso_rectangle_2<K>& box, const typename K::FT& w, std::size_t max_cells, std::size_t threads)
{
  typedef typename K::FT FT;
  Cell_grid_2<K> g;
  if(!(w > 0)) throw std::invalid_argument("cell_grid_2: the width must be positive");
  g.x0 = box.xmin();
  g.y0 = box.ymin();
  g.w = w;
  if(!(cell_grid_fits(box, w, max_cells))) throw std::length_error("the cell grid would have more than " + std::to_string(max_cells) + " cells");
  const long n = cells_across(box, w);
  g.n = n;
  Cell_grid_frame<K> f;
  for(long i = 0; i <= n; ++i) {
    f.xs.push_back(g.x0 + FT(static_cast<double>(i)) * w);
    f.ys.push_back(g.y0 + FT(static_cast<double>(i)) * w);
  }
  g.kind.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), Cell_grid_2<K>::empty);
  g.a_free.assign(g.kind.size(), 1);
  auto add_ring = [&](const CGAL::Polygon_2<K>& p, int sign, int of) {
    f.rings.push_back({{p.vertices_begin(), p.vertices_end()}, p.orientation() == CGAL::COUNTERCLOCKWISE ? sign : -sign, of, p.bbox()});
  };
  add_ring(a, 1, 0);
  for(const auto& m : material) {
    add_ring(m.outer_boundary(), 1, 1);
    for(auto h = m.holes_begin(); h != m.holes_end(); ++h) add_ring(*h, -1, 1);
  }
  const std::vector<unsigned char> touched = touched_cells(g, f);
  std::vector<long> rows; // with touched cells (each row's cells classified on one thread)
  for(long j = 0; j < n; ++j) {
    bool any = false;
    for(long i = 0; i < n && !any; ++i) any = touched[g.index(i, j)] != 0;
    if(any) rows.push_back(j);
  }
  for_each_index(rows.size(), threads, (std::chrono::steady_clock::time_point::max)(), "cell grid",
                 [&](std::size_t k, std::size_t) { classify_row(g, f, touched, rows[k]); });
  classify_untouched(g, a, material, f, touched);
  return g;
}

} // namespace internal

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
Classifies the cells of width `w` over `box` against A and the material (polygons with holes
inside the box). Cells met by no edge are classified by flood fill and one point location per
connected set; the others by their exact areas of intersection (Sutherland-Hodgman clipping of
each ring to the cell's row, then to the cell: the signed area of the clipped ring is the area
of the intersection, even for non-convex rings). The rows of cells met by edges are classified
on `threads` threads (0: the hardware's).
\throws std::invalid_argument if `w` is not positive.
\throws std::length_error if there would be more than `max_cells` cells (`cell_grid_fits()`).
*/
template <class K>
Cell_grid_2<K> cell_grid_2(const CGAL::Polygon_2<K>& a, const std::vector<CGAL::Polygon_with_holes_2<K>>& material,
                           const CGAL::Iso_rectangle_2<K>& box, const typename K::FT& w, std::size_t max_cells, std::size_t threads = 1)
{
  typedef internal::Exact_kernel EK;
  if constexpr(std::is_same<K, EK>::value) {
    return internal::cell_grid_exact(a, material, box, w, max_cells, threads);
  } else {
    // in eager exact rationals: many of the comparisons are equalities (grid lines through
    // vertices, whole cells), which a lazy kernel can only decide exactly, one at a time
    CGAL::Cartesian_converter<K, EK> c;
    std::vector<CGAL::Polygon_with_holes_2<EK>> m;
    for(const auto& p : material) m.push_back(internal::converted(p));
    if(!(w > 0)) throw std::invalid_argument("cell_grid_2: the width must be positive");
    const auto e = internal::cell_grid_exact<EK>(internal::converted(a), m, CGAL::Iso_rectangle_2<EK>(c(box.min()), c(box.max())), c(w), max_cells, threads);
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

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_CELL_GRID_2_H

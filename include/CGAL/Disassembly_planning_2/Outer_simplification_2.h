// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_OUTER_SIMPLIFICATION_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_OUTER_SIMPLIFICATION_2_H

#include <CGAL/Separation_lower_bound_2/Invalid_input.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
A simple polygon with fewer vertices that contains the simple polygon `a`
(\ref secDPSimplified). Greedy, the cheapest step first, on the counter-clockwise ring: a
reflex (or collinear) vertex is removed, which adds the triangle it cut off; two consecutive
convex vertices whose neighbouring edges meet beyond them are replaced by one point near
where those edges' lines meet, a point of the grid of step `step` (a power of two at most
`tolerance` / 8: the coordinates stay short) in the wedge outside both lines, which adds the
region between. A step is taken only if its new edges cross no edge of the ring and the
neighbours stay outside the region added; so every step keeps the ring simple and contains
the last one (decided exactly). The cost of a step is the distance its new vertex or edge moves
from the old ring, measured in double: steps costing more than `tolerance` are not taken (a
choice of steps only, it never decides containment), nor any once `max_vertices` (if not 0)
remain. The vertices whose indices have `keep` set (if given: one flag per vertex of `a`) are
neither removed nor moved. Returns `a` itself (counter-clockwise) when no step is allowed.
\throws Separation_lower_bound_2::Invalid_input if `a` is not simple, has fewer than 3
vertices, or `tolerance` is negative, or `keep` has the wrong size.
*/
template <class K>
CGAL::Polygon_2<K> outer_simplification_2(const CGAL::Polygon_2<K>& a, const typename K::FT& tolerance, std::size_t max_vertices = 0,
                                          const std::vector<char>& keep = {})
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  typedef typename K::Segment_2 Segment;
  using Separation_lower_bound_2::Invalid_input;
  if(a.size() < 3 || !a.is_simple()) throw Invalid_input("outer simplification: the polygon must be simple, with at least 3 vertices");
  if(tolerance < 0) throw Invalid_input("outer simplification: the tolerance must not be negative");
  if(!keep.empty() && keep.size() != a.size()) throw Invalid_input("outer simplification: one keep flag per vertex");
  CGAL::Polygon_2<K> ccw = a;
  std::vector<char> kept = keep;
  if(ccw.orientation() == CGAL::CLOCKWISE) {
    ccw.reverse_orientation();
    if(!kept.empty()) std::reverse(kept.begin() + 1, kept.end()); // (reverse_orientation keeps the first vertex)
  }
  std::vector<Point> v(ccw.vertices_begin(), ccw.vertices_end());
  const std::size_t n = v.size();
  const double tol = CGAL::to_double(tolerance);
  if(!(tol > 0)) return ccw;
  FT step = 1;
  while(step > tolerance / 8) step /= 2;
  while(step * 2 <= tolerance / 8) step *= 2;
  std::vector<std::size_t> prv(n), nxt(n);
  std::vector<char> alive(n, 1);
  std::vector<unsigned> version(n, 0);
  for(std::size_t i = 0; i < n; ++i) {
    prv[i] = (i + n - 1) % n;
    nxt[i] = (i + 1) % n;
  }
  std::size_t count = n;
  const std::size_t floor_count = (std::max)(max_vertices, std::size_t(4));
  auto is_kept = [&](std::size_t i) { return !kept.empty() && kept[i]; };
  // a step: kind 0 removes vertex i, kind 1 replaces i and nxt[i] by q (i takes its place)
  struct Step
  {
    double cost;
    std::size_t i;
    unsigned version_i, version_next;
    int kind;
    Point q;
  };
  auto cheaper = [](const Step& x, const Step& y) { return x.cost > y.cost; };
  std::priority_queue<Step, std::vector<Step>, decltype(cheaper)> steps(cheaper);
  // the distance of x from the line through p and q, in double (a cost, not a predicate)
  auto distance = [](const Point& p, const Point& q, const Point& x) {
    const double px = CGAL::to_double(p.x()), py = CGAL::to_double(p.y());
    const double dx = CGAL::to_double(q.x()) - px, dy = CGAL::to_double(q.y()) - py, l = std::sqrt(dx * dx + dy * dy);
    const double ex = CGAL::to_double(x.x()) - px, ey = CGAL::to_double(x.y()) - py;
    return l == 0 ? std::sqrt(ex * ex + ey * ey) : std::abs(ex * dy - ey * dx) / l;
  };
  auto snapped = [&](const FT& x, bool up) {
    FT f = FT(std::floor(CGAL::to_double(x / step))) * step;
    while(f > x) f -= step;
    while(f + step <= x) f += step;
    if(up && f < x) f += step;
    return f;
  };
  auto consider = [&](std::size_t i) {
    if(!alive[i] || count <= floor_count || is_kept(i)) return;
    const std::size_t p = prv[i], nx = nxt[i];
    if(CGAL::orientation(v[p], v[i], v[nx]) != CGAL::LEFT_TURN) {
      steps.push({distance(v[p], v[nx], v[i]), i, version[i], version[nx], 0, v[i]});
      return;
    }
    const std::size_t nn = nxt[nx];
    if(is_kept(nx) || CGAL::orientation(v[i], v[nx], v[nn]) != CGAL::LEFT_TURN) return;
    if(!(CGAL::determinant(v[i] - v[p], v[nn] - v[nx]) > 0)) return; // the lines meet behind
    const auto x = CGAL::intersection(typename K::Line_2(v[p], v[i]), typename K::Line_2(v[nx], v[nn]));
    const Point* q = x ? boost::get<Point>(&*x) : nullptr;
    if(!q) return;
    // a grid point next to q outside both lines and the edge (i, nx), convex between p and nn
    for(int c = 0; c < 4; ++c) {
      const Point g(snapped(q->x(), c & 1), snapped(q->y(), (c >> 1) & 1));
      if(CGAL::orientation(v[p], v[i], g) != CGAL::LEFT_TURN && CGAL::orientation(v[nx], v[nn], g) != CGAL::LEFT_TURN &&
         CGAL::orientation(v[i], v[nx], g) != CGAL::LEFT_TURN && CGAL::orientation(v[p], g, v[nn]) == CGAL::LEFT_TURN) {
        steps.push({distance(v[i], v[nx], g), i, version[i], version[nx], 1, g});
        return;
      }
    }
  };
  for(std::size_t i = 0; i < n; ++i) consider(i);
  // does the new edge (s, t) meet an edge of the ring but those leaving `skip` and, at the
  // shared vertex only, the edges at its ring endpoints `is`, `it` (none: n)?
  auto crosses = [&](const Point& s, const Point& t, std::size_t is, std::size_t it, std::initializer_list<std::size_t> skip) {
    const Segment seg(s, t);
    const CGAL::Bbox_2 b = seg.bbox();
    for(std::size_t e = 0; e < n; ++e) {
      if(!alive[e] || std::find(skip.begin(), skip.end(), e) != skip.end()) continue;
      const std::size_t f = nxt[e];
      const Segment other(v[e], v[f]);
      if(!CGAL::do_overlap(b, other.bbox()) || !CGAL::do_intersect(seg, other)) continue;
      if(e == is || e == it || f == is || f == it) {
        const auto r = CGAL::intersection(seg, other);
        const Point* at = r ? boost::get<Point>(&*r) : nullptr;
        if(at && (*at == s || *at == t)) continue; // only the shared vertex
      }
      return true;
    }
    return false;
  };
  // is x in the closed cone swept counter-clockwise from the ray (apex, r1) to the ray (apex, r2)?
  auto in_cone = [](const Point& apex, const Point& r1, const Point& r2, const Point& x) {
    return CGAL::orientation(apex, r1, x) != CGAL::RIGHT_TURN && CGAL::orientation(apex, r2, x) != CGAL::LEFT_TURN;
  };
  while(!steps.empty() && count > floor_count) {
    const Step s = steps.top();
    steps.pop();
    if(s.cost > tol) break;
    const std::size_t i = s.i;
    if(!alive[i] || version[i] != s.version_i || version[nxt[i]] != s.version_next) continue;
    const std::size_t p = prv[i], nx = nxt[i];
    if(s.kind == 0) {
      if(in_cone(v[p], v[nx], v[i], v[prv[p]]) || in_cone(v[nx], v[i], v[p], v[nxt[nx]])) continue;
      if(crosses(v[p], v[nx], p, nx, {p, i})) continue;
      alive[i] = 0;
      nxt[p] = nx;
      prv[nx] = p;
      --count;
      ++version[p];
      ++version[nx];
      consider(p);
      consider(nx);
      consider(prv[p]);
    } else {
      const std::size_t nn = nxt[nx];
      if(in_cone(v[p], s.q, v[i], v[prv[p]]) || in_cone(v[nn], v[nx], s.q, v[nxt[nn]])) continue;
      if(crosses(v[p], s.q, p, n, {p, i, nx}) || crosses(s.q, v[nn], n, nn, {p, i, nx})) continue;
      v[i] = s.q;
      alive[nx] = 0;
      nxt[i] = nn;
      prv[nn] = i;
      --count;
      ++version[i];
      ++version[p];
      ++version[nn];
      consider(i);
      consider(p);
      consider(nn);
      consider(prv[p]);
    }
  }
  CGAL::Polygon_2<K> out;
  std::size_t first = 0;
  while(!alive[first]) ++first;
  std::size_t i = first;
  do {
    out.push_back(v[i]);
    i = nxt[i];
  } while(i != first);
  return out;
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_OUTER_SIMPLIFICATION_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_ESCAPE_MOVES_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_ESCAPE_MOVES_2_H

// The way out of one piece: escape paths among A (its configuration-space obstacle, one
// Minkowski sum) or among A and other material (Translation_space_2), as exact moves.

#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Disassembly_planning_2/Path_peeling_2.h>
#include <CGAL/Disassembly_planning_2/Peeling_2.h>
#include <CGAL/Disassembly_planning_2/Translation_space_2.h>
#include <CGAL/Disassembly_planning_2/internal/Exact_clipping_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>

#include <CGAL/Partition_traits_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/bounding_box.h>
#include <CGAL/minkowski_sum_2.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <map>
#include <numeric>
#include <optional>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {
namespace internal {

// The resolution of the probes' paths: the power of two in (s / 2^17, s / 2^16] for
// the box's longer side s. Any path is sound (the path peel and the blockers decide exactly
// what follows it), so rounding costs nothing but a little of what fits; unrounded, the points
// of each path would carry the coordinates of all the cuts before it into the next shadows.
template <class K>
typename K::FT snap_step(const CGAL::Iso_rectangle_2<K>& box)
{
  typedef typename K::FT FT;
  const FT target = (CGAL::max)(box.xmax() - box.xmin(), box.ymax() - box.ymin()) / FT(65536);
  FT s = 1;
  while(s > target) s /= 2;
  while(s * 2 <= target) s *= 2;
  return s;
}

// `p` rounded to the nearest multiple of `step` in each coordinate
template <class K>
typename K::Point_2 snapped(const typename K::Point_2& p, const typename K::FT& step)
{
  typedef typename K::FT FT;
  const FT half(0.5);
  return typename K::Point_2(FT(static_cast<double>(floor_to_long(p.x() / step + half))) * step,
                             FT(static_cast<double>(floor_to_long(p.y() / step + half))) * step);
}

// The moves of the escape path `path` of `space`, each point rounded to multiples of `step`
// (snapped()) where the rounded one keeps both its segments free (a path sliding along A stays
// on it: rounded off it, the piece would leave a sliver along A behind)
// (`is_free(a, b)`: is the move from translation a to translation b free)
template <class K, class Is_free>
std::vector<typename K::Vector_2> snapped_moves(const Is_free& is_free, const std::vector<typename K::Point_2>& path, const typename K::FT& step)
{
  typedef typename K::Point_2 Point;
  std::vector<Point> points{path.front()};
  for(std::size_t i = 1; i < path.size(); ++i) {
    const Point q = snapped<K>(path[i], step);
    const bool keeps = q == path[i] || (is_free(points.back(), q) && (i + 1 == path.size() || is_free(q, path[i + 1])));
    const Point& r = keeps ? q : path[i];
    if(r != points.back()) points.push_back(r);
  }
  return Translation_space_2<K>::moves_of(points);
}

template <class K>
std::vector<typename K::Vector_2> snapped_moves(const Translation_space_2<K>& space, const std::vector<typename K::Point_2>& path,
                                                const typename K::FT& step)
{
  return snapped_moves<K>([&](const typename K::Point_2& a, const typename K::Point_2& b) { return space.is_free_segment(a, b); }, path, step);
}

// `r` without its vertices that lie strictly between their neighbours on one line: the same
// polygon (unions of grid cells have nine in ten of their vertices so), exact
template <class K>
CGAL::Polygon_2<K> without_straight_vertices(const CGAL::Polygon_2<K>& r)
{
  typedef typename K::Point_2 Point;
  std::vector<Point> v(r.vertices_begin(), r.vertices_end());
  for(bool changed = true; changed && v.size() > 3;) {
    changed = false;
    std::vector<Point> kept;
    for(std::size_t i = 0; i < v.size(); ++i) {
      const Point& before = kept.empty() ? v.back() : kept.back();
      const Point& after = i + 1 < v.size() ? v[i + 1] : kept.front();
      if(v.size() - (i - kept.size()) > 3 && CGAL::collinear(before, v[i], after) &&
         CGAL::collinear_are_strictly_ordered_along_line(before, v[i], after)) {
        changed = true;
        continue;
      }
      kept.push_back(v[i]);
    }
    v = std::move(kept);
  }
  return CGAL::Polygon_2<K>(v.begin(), v.end());
}

// The outline of the piece with the convex parts `parts` (their union, its holes filled: a
// larger piece, so a way out of the outline is one of the piece), counter-clockwise, without
// straight vertices (without_straight_vertices(): the same polygon, a smaller sum); none if
// the parts do not make one connected region
template <class K>
std::optional<CGAL::Polygon_2<K>> outline_of(const std::vector<CGAL::Polygon_2<K>>& parts)
{
  CGAL::Polygon_2<K> out;
  if(parts.size() == 1) out = parts.front();
  else {
    std::vector<CGAL::Polygon_2<K>> ccw = parts;
    for(CGAL::Polygon_2<K>& p : ccw)
      if(p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
    CGAL::Polygon_set_2<K> all;
    all.join(ccw.begin(), ccw.end()); // (all at once: joined one by one, many parts cost quadratic time)
    std::vector<CGAL::Polygon_with_holes_2<K>> regions;
    all.polygons_with_holes(std::back_inserter(regions));
    if(regions.size() != 1 || regions.front().is_unbounded()) return std::nullopt;
    out = without_straight_vertices(regions.front().outer_boundary());
  }
  if(out.size() < 3) return std::nullopt;
  if(out.orientation() == CGAL::CLOCKWISE) out.reverse_orientation();
  return out;
}

// The way out of the piece with the convex parts `parts` among A alone, from its
// configuration-space obstacle A + (-P) for P the outline of the parts (outline_of()) as one
// polygon (CGAL::minkowski_sum_2(), a reduced convolution: at full resolution a sum per convex
// part of A, overlapping one another, costs far more). First straight out along one of the
// lattice directions, if that move is free (checked exactly, as every move below; no sum then).
// Translation 0 inside its outer boundary
// (in a hole, or in it): none (P is enclosed, or passages are closed by the regularised sum:
// conservative). Otherwise breadth first through the triangles of a constrained triangulation
// of the frame (as Translation_space_2's) minus the sum, from one at 0 to one on the frame,
// through the midpoints of the edges crossed, pulled straight where a move stays free (each
// move checked exactly: the parts' sweeps along it against A's convex parts, their boxes and
// enclosures made once per call (`Boxed`); the whole path again by path_blockers() at the end),
// rounded (snapped_moves()) and lengthened beyond `box`. No value: none found this way, ask
// Translation_space_2 (no outline, the sum cannot be made, 0 on no free triangle, a move not
// free: it never returns a path that is not free).
// With `others` (convex polygons: material present), their sums with -P are obstacles too
// (the triangles inside them are not free) and the moves are checked against them as well.
template <class K>
std::optional<std::optional<std::vector<typename K::Vector_2>>> escape_moves_among_atomic(const CGAL::Polygon_2<K>& atomic,
                                                                                          const std::vector<CGAL::Polygon_2<K>>& atomic_parts,
                                                                                          const std::vector<CGAL::Polygon_2<K>>& parts,
                                                                                          const CGAL::Iso_rectangle_2<K>& box, const typename K::FT& step,
                                                                                          const std::vector<CGAL::Polygon_2<K>>& others = {})
{
  typedef typename K::Point_2 Point;
  typedef typename K::Vector_2 Vector;
  typedef Decomposition_triangulation<K> T;
  typedef typename T::Face_handle Face_handle;
  typedef std::optional<std::vector<Vector>> Way;
  const std::optional<CGAL::Polygon_2<K>> p = outline_of(parts);
  if(!p) return std::nullopt;
  const Point o = CGAL::ORIGIN;
  // A's parts and the others with their boxes and enclosures, made once for the many moves
  // tested below, and the parts counter-clockwise
  auto boxed = [](const std::vector<CGAL::Polygon_2<K>>& polygons) {
    Boxed<K> b;
    for(const auto& q : polygons) b.add(ccw_convex<K>(q));
    return b;
  };
  const Boxed<K> atomic_boxed = boxed(atomic_parts), others_boxed = boxed(others);
  std::vector<Convex<K>> ccw_parts;
  for(const auto& part : parts) ccw_parts.push_back(ccw_convex<K>(part));
  // is the move m of the parts placed at translation `from` free of A (and the others)?
  auto free_move = [&](const Point& from, const Vector& m) {
    for(const Convex<K>& part : ccw_parts) {
      const Convex<K> sweep = swept_hull<K>(translated<K>(part, from - o), m);
      if(atomic_boxed.meets(sweep) || others_boxed.meets(sweep)) return false;
    }
    return true;
  };
  // straight out from translation `from` along one of the lattice directions, if free: its move
  auto straight_out = [&](const Point& from) -> std::optional<Vector> {
    for(const Vector& d : lattice_directions<K>()) {
      const Vector m = out_of_box<K>(d, box);
      if(free_move(from, m)) return m;
    }
    return std::nullopt;
  };
  // (straight out first: no sum needed, at full resolution the sum is most of the cost)
  if(const auto m = straight_out(o)) return Way(std::vector<Vector>{*m});
  CGAL::Polygon_2<K> minus_p, a = atomic;
  for(const Point& q : p->vertices()) minus_p.push_back(CGAL::ORIGIN - (q - CGAL::ORIGIN));
  if(minus_p.orientation() == CGAL::CLOCKWISE) minus_p.reverse_orientation();
  if(a.orientation() == CGAL::CLOCKWISE) a.reverse_orientation();
  const CGAL::Polygon_with_holes_2<K> sum = CGAL::minkowski_sum_2(a, minus_p);
  const CGAL::Polygon_2<K>& outer = sum.outer_boundary();
  if(outer.size() < 3) return std::nullopt;
  if(outer.bounded_side(o) == CGAL::ON_BOUNDED_SIDE) return Way();
  // the frame: beyond it the piece lies a unit beyond the box (and A)
  const CGAL::Iso_rectangle_2<K> pr = CGAL::bounding_box(p->vertices_begin(), p->vertices_end());
  const CGAL::Iso_rectangle_2<K> frame(box.xmin() - pr.xmax() - 1, box.ymin() - pr.ymax() - 1, box.xmax() - pr.xmin() + 1, box.ymax() - pr.ymin() + 1);
  std::vector<CGAL::Polygon_2<K>> other_sums;
  for(CGAL::Polygon_2<K> q : others) {
    if(q.orientation() == CGAL::CLOCKWISE) q.reverse_orientation();
    other_sums.push_back(CGAL::minkowski_sum_2(q, minus_p).outer_boundary());
    if(other_sums.back().bounded_side(o) == CGAL::ON_BOUNDED_SIDE) return Way(); // (overlapping already)
  }
  T t;
  t.insert(outer, {}, frame);
  for(const auto& q : other_sums) t.constrain(q);
  t.classify(outer, {});
  // (every edge of the sums is a constraint: each triangle lies inside or outside each of them)
  if(!other_sums.empty())
    for(auto f = t.cdt.finite_faces_begin(); f != t.cdt.finite_faces_end(); ++f) {
      if(f->info().index == T::none) continue;
      const Point c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
      for(const auto& q : other_sums)
        if(q.bounded_side(c) == CGAL::ON_BOUNDED_SIDE) {
          f->info().index = T::none;
          break;
        }
    }
  typename T::CDT::Locate_type lt;
  int li = 0;
  const Face_handle located = t.cdt.locate(o, lt, li);
  Face_handle f0;
  auto free_face = [&](Face_handle f) { return !t.cdt.is_infinite(f) && f->info().index != T::none; };
  if(lt == T::CDT::FACE && free_face(located)) f0 = located;
  else if(lt == T::CDT::EDGE) {
    if(free_face(located)) f0 = located;
    else if(free_face(located->neighbor(li))) f0 = located->neighbor(li);
  } else if(lt == T::CDT::VERTEX) {
    auto c = t.cdt.incident_faces(located->vertex(li)), end = c;
    do {
      if(free_face(c)) f0 = c;
    } while(f0 == Face_handle() && ++c != end);
  }
  if(f0 == Face_handle()) return std::nullopt;
  // breadth first to a triangle on the frame
  std::map<Face_handle, Face_handle> from{{f0, Face_handle()}};
  std::vector<Face_handle> queue{f0};
  Face_handle last;
  int frame_edge = -1;
  for(std::size_t q = 0; q < queue.size() && last == Face_handle(); ++q) {
    const Face_handle f = queue[q];
    for(int i = 0; i < 3; ++i) {
      const Face_handle g = f->neighbor(i);
      if(t.cdt.is_infinite(g)) {
        last = f;
        frame_edge = i;
        break;
      }
      if(!free_face(g) || from.count(g) != 0) continue;
      from.emplace(g, f);
      queue.push_back(g);
    }
  }
  if(last == Face_handle()) return Way(); // (the free triangles at 0 do not reach the frame)
  auto midpoint = [](Face_handle f, int i) {
    return CGAL::midpoint(f->vertex(T::CDT::ccw(i))->point(), f->vertex(T::CDT::cw(i))->point());
  };
  std::vector<Point> points{midpoint(last, frame_edge)};
  for(Face_handle f = last; from.at(f) != Face_handle(); f = from.at(f)) {
    const Face_handle g = from.at(f);
    points.push_back(midpoint(f, f->index(g)));
  }
  points.push_back(o);
  std::reverse(points.begin(), points.end());
  // moves checked exactly against A's parts
  auto is_free = [&](const Point& u, const Point& v) { return u == v || free_move(u, v - u); };
  // (straight out as soon as a point of the pulled path allows it)
  std::vector<Point> pulled{points.front()};
  std::optional<Vector> exit;
  for(std::size_t i = 0; i + 1 < points.size();) {
    std::size_t j = i + 1;
    while(j + 1 < points.size() && is_free(points[i], points[j + 1])) ++j;
    if(!is_free(points[i], points[j])) return std::nullopt;
    pulled.push_back(points[j]);
    i = j;
    if(i + 1 < points.size() && (exit = straight_out(points[i]))) break;
  }
  std::vector<Vector> moves = snapped_moves<K>(is_free, pulled, step);
  if(exit) {
    // (from where the snapped path ends: the last point stays as it was, unless it is the start)
    const Point end = std::accumulate(moves.begin(), moves.end(), o, [](const Point& q, const Vector& m) { return q + m; });
    const auto from_end = end == pulled.back() ? exit : straight_out(end);
    if(!from_end) return std::nullopt;
    moves.push_back(*from_end);
  }
  if(moves.empty()) return Way(moves);
  moves = lengthened_path_2(moves, box);
  if(!path_blockers<K>(parts, moves, atomic_parts).empty() || (!others.empty() && !path_blockers<K>(parts, moves, others).empty())) return std::nullopt;
  return Way(moves);
}

// Of `obstacles`, those near the piece with the convex parts `parts` (their boxes meet the
// piece's box grown by its larger side on every side) or marked in `in` (resized to them, the
// near ones marked too)
template <class K>
std::vector<CGAL::Polygon_2<K>> near_obstacles(const std::vector<CGAL::Polygon_2<K>>& parts, const std::vector<CGAL::Polygon_2<K>>& obstacles,
                                               std::vector<char>& in)
{
  CGAL::Bbox_2 b;
  for(const auto& part : parts) b += part.bbox();
  const double g = (CGAL::max)(b.xmax() - b.xmin(), b.ymax() - b.ymin());
  const CGAL::Bbox_2 near(b.xmin() - g, b.ymin() - g, b.xmax() + g, b.ymax() + g);
  in.resize(obstacles.size(), 0);
  std::vector<CGAL::Polygon_2<K>> chosen;
  for(std::size_t o = 0; o < obstacles.size(); ++o) {
    in[o] = in[o] || CGAL::do_overlap(obstacles[o].bbox(), near);
    if(in[o]) chosen.push_back(obstacles[o]);
  }
  return chosen;
}

// The way out of the piece with the convex parts `parts` among A (`atomic`, in the convex parts
// `atomic_parts`) and the convex polygons `others`, from A's sum as one polygon and the sums of
// some of the others (escape_moves_among_atomic()): first those near the piece
// (near_obstacles()), then, while the way found meets one left out, with those too. None: no
// way found so (the regularised sums close passages exactly as wide as the piece: not a proof
// that there is none). Throws Time_limit_reached once `limit` has passed.
template <class K>
std::optional<std::vector<typename K::Vector_2>> escape_moves_among_atomic_and(const CGAL::Polygon_2<K>& atomic,
                                                                               const std::vector<CGAL::Polygon_2<K>>& atomic_parts,
                                                                               const std::vector<CGAL::Polygon_2<K>>& parts,
                                                                               const std::vector<CGAL::Polygon_2<K>>& others,
                                                                               const CGAL::Iso_rectangle_2<K>& box, const typename K::FT& step,
                                                                               std::chrono::steady_clock::time_point limit, const char* stage)
{
  std::vector<char> in;
  std::vector<CGAL::Polygon_2<K>> chosen = near_obstacles(parts, others, in);
  for(;;) {
    check_deadline(limit, stage);
    const auto way = escape_moves_among_atomic(atomic, atomic_parts, parts, box, step, chosen);
    if(!way || !*way || (*way)->empty()) return std::nullopt;
    std::size_t more = 0;
    for(std::size_t o : path_blockers(parts, **way, others))
      if(!in[o]) {
        in[o] = 1;
        chosen.push_back(others[o]);
        ++more;
      }
    if(more == 0) return **way;
  }
}

// The way out of the piece with the convex parts `parts` among the convex polygons `obstacles`,
// found among some of them: first those whose boxes meet the piece's box grown by its larger
// side on every side (and
// those `in` marks), then, while the way found meets one left out, with those too. A way among
// some of them that meets none of the others is one among all; none among some: none among all
// (far from the piece, obstacles cost the sums of the translation space and change nothing). With
// `atomic`, A itself, whose convex parts `obstacles` are: escape_moves_among_atomic() first (and
// only, unless `ask_space`: at full resolution a translation space among A's parts near a
// large piece takes seconds where the sum takes a tenth). Its moves
// (snapped_moves() to multiples of `step`, then lengthened_path_2() to beyond `box`); none
// without a way out. Throws Time_limit_reached once `limit` has passed.
template <class K>
std::optional<std::vector<typename K::Vector_2>> escape_moves(const std::vector<CGAL::Polygon_2<K>>& parts, const std::vector<CGAL::Polygon_2<K>>& obstacles,
                                                              std::vector<char> in, const CGAL::Iso_rectangle_2<K>& box,
                                                              const typename K::FT& step, std::chrono::steady_clock::time_point limit,
                                                              const char* stage, const CGAL::Polygon_2<K>* atomic = nullptr, bool ask_space = true)
{
  typedef typename K::Vector_2 Vector;
  if(atomic) { // (the obstacles: A's parts alone)
    check_deadline(limit, stage);
    // (a way is taken; none is made sure of below: the regularised sum closes the passages
    // exactly as wide as the piece, which the sums per part keep)
    const auto way = escape_moves_among_atomic(*atomic, obstacles, parts, box, step);
    if(way && *way) return *way;
    if(!ask_space) return std::nullopt;
  }
  std::vector<CGAL::Polygon_2<K>> chosen = near_obstacles(parts, obstacles, in);
  for(;;) {
    check_deadline(limit, stage);
    const Translation_space_2<K> space(parts, chosen, box, limit);
    const auto path = space.escape_path();
    if(!path) return std::nullopt;
    std::vector<Vector> moves = snapped_moves(space, *path, step);
    if(moves.empty()) return moves;
    moves = lengthened_path_2(moves, box);
    std::size_t more = 0;
    for(std::size_t o : path_blockers(parts, moves, obstacles))
      if(!in[o]) {
        in[o] = 1;
        chosen.push_back(obstacles[o]);
        ++more;
      }
    if(more == 0) return moves;
  }
}

// A in convex parts, fewer than its triangles (the Hertel-Mehlhorn merge, CGAL's
// approx_convex_partition_2()): the fewer the parts, the fewer the sums a probe's translation
// space is made of
template <class K>
std::vector<CGAL::Polygon_2<K>> merged_convex_parts(CGAL::Polygon_2<K> a)
{
  typedef CGAL::Partition_traits_2<K> Traits;
  if(a.orientation() == CGAL::CLOCKWISE) a.reverse_orientation();
  std::vector<typename Traits::Polygon_2> parts;
  CGAL::approx_convex_partition_2(a.vertices_begin(), a.vertices_end(), std::back_inserter(parts), Traits());
  std::vector<CGAL::Polygon_2<K>> out;
  for(const auto& p : parts) out.emplace_back(p.vertices_begin(), p.vertices_end());
  return out;
}

} // namespace internal
} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_ESCAPE_MOVES_2_H

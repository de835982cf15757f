// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_PATH_PLAN_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_PATH_PLAN_2_H

// The path stage of upper_bound_2() with Grouping::paths: big pieces leave along escape paths.

#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Disassembly_planning_2/Path_peeling_2.h>
#include <CGAL/Disassembly_planning_2/Peeling_2.h>
#include <CGAL/Disassembly_planning_2/Translation_space_2.h>
#include <CGAL/Disassembly_planning_2/Upper_bound_result_2.h>
#include <CGAL/Disassembly_planning_2/internal/Chordal_paths_2.h>
#include <CGAL/Disassembly_planning_2/internal/Escape_moves_2.h>
#include <CGAL/Disassembly_planning_2/internal/Exact_clipping_2.h>
#include <CGAL/Disassembly_planning_2/internal/Threads_2.h>

#include <CGAL/Polygon_set_2.h>
#include <CGAL/bounding_box.h>
#include <CGAL/ch_graham_andrew.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <functional>
#include <iterator>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {
namespace internal {

// A candidate path, with A's shadow along it (where the material it is for lies) and, once evaluated (not `stale`), the largest
// piece found that can follow it now (none: blocked) and the box its regions and their sweeps
// reach (a piece leaving elsewhere changes nothing of that)
template <class K>
struct Path_candidate
{
  std::vector<typename K::Vector_2> moves;
  CGAL::Polygon_set_2<K> shadow;
  // where the piece is looked for (none: everywhere); the shadow is A's only there
  std::optional<CGAL::Iso_rectangle_2<K>> window;
  bool stale = true;
  bool dead = false; // nothing of what is left follows it
  std::optional<CGAL::Polygon_with_holes_2<K>> piece;
  typename K::FT area = 0;
  typename K::FT region_area = 0; // of the region of the path peel the piece was cut from
  std::vector<CGAL::Bbox_2> reach; // per region looked at, per move: the box of its sweep
  std::vector<CGAL::Polygon_2<K>> blockers; // the material in the way of the regions looked at, convex
  // a band candidate (band_paths()): its moves after the first are the path it is a band of
  bool band = false;
  typename K::FT beside = 0; // of a band candidate: the area of the piece it was made beside
};

// The extent of `region` across `d`: the least and the greatest (v - O) . n over its outer
// boundary's vertices v, n = d turned by a quarter (in multiples of |d|; none if no vertex)
template <class K>
std::optional<std::pair<typename K::FT, typename K::FT>> extent_across(const CGAL::Polygon_with_holes_2<K>& region, const typename K::Vector_2& d)
{
  const typename K::Vector_2 n(-d.y(), d.x());
  std::optional<std::pair<typename K::FT, typename K::FT>> out;
  for(const auto& v : region.outer_boundary().vertices()) {
    const typename K::FT t = (v - CGAL::ORIGIN) * n;
    if(!out) out.emplace(t, t);
    else if(t < out->first) out->first = t;
    else if(t > out->second) out->second = t;
  }
  return out;
}

// The band paths beside a piece `region` that left along `moves` (\ref secDPPathPeeling), with
// `base` the path `moves` is a band of (when `band`: the moves after the first; else `moves`
// itself): the material next to the piece across the first move of `base`, in a band as wide as
// the piece there, can go where the piece was and then along `base`. A path per side (for a
// band, the side away from `base` only: the bands nearer it have gone), its first move the way
// back to `base` (rounded to multiples of `step`), then the moves of `base`. The path peel along
// it finds the band exactly: a pocket behind a neck empties in bands parallel to the path
// through the neck, where the escape paths of its cells fan out from the neck in thin wedges.
template <class K>
std::vector<std::vector<typename K::Vector_2>> band_paths(const CGAL::Polygon_with_holes_2<K>& region, const std::vector<typename K::Vector_2>& moves,
                                                          bool band, const typename K::FT& step)
{
  typedef typename K::FT FT;
  typedef typename K::Vector_2 Vector;
  const std::vector<Vector> along(band ? std::next(moves.begin()) : moves.begin(), moves.end()); // `base`
  const Vector offset = band ? -moves.front() : CGAL::NULL_VECTOR; // of `region` from the piece of `along`
  const Vector n(-along.front().y(), along.front().x());
  const auto across = extent_across(region, along.front()); // (of the region across the first move)
  std::vector<std::vector<Vector>> out;
  if(!across) return out;
  const FT w = (across->second - across->first) / (n * n);
  for(const FT sense : {FT(-1), FT(1)}) {
    const Vector side = n * (w * sense);
    if(offset != CGAL::NULL_VECTOR && side * offset < 0) continue;
    const Vector at = snapped<K>(CGAL::ORIGIN + offset + side, step) - CGAL::ORIGIN;
    if(at == CGAL::NULL_VECTOR) continue;
    std::vector<Vector> path{-at};
    path.insert(path.end(), along.begin(), along.end());
    out.push_back(std::move(path));
  }
  return out;
}

// exact polygons in a std::set: lexicographic on their vertices
template <class K>
struct Polygon_less
{
  bool operator()(const std::vector<typename K::Point_2>& a, const std::vector<typename K::Point_2>& b) const
  {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(),
                                        [](const typename K::Point_2& p, const typename K::Point_2& q) { return CGAL::compare_xy(p, q) == CGAL::SMALLER; });
  }
};

// Candidate paths for the convex polygons `polygons` as probe_paths() makes them for cells, in
// their order, on `threads` threads; their shadows are A's within `shadow_box` (where the material they are for lies)
template <class K>
std::vector<Path_candidate<K>> probe_polygons(const std::vector<CGAL::Polygon_2<K>>& atomic_parts, const std::vector<CGAL::Polygon_2<K>>& polygons,
                                              const CGAL::Iso_rectangle_2<K>& box, const CGAL::Iso_rectangle_2<K>& shadow_box,
                                              std::chrono::steady_clock::time_point deadline, const Chordal_paths_2<K>* chordal = nullptr,
                                              std::size_t threads = 1)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  const FT step = snap_step(box);
  std::vector<std::optional<Path_candidate<K>>> found(polygons.size());
  auto probe = [&](std::size_t i) {
    const CGAL::Polygon_2<K>& cp = polygons[i];
    // a cell of many vertices stands in for by the hull of its extreme vertices in x and y (in
    // the cell; the sums of a probe with A's parts grow with its vertices)
    CGAL::Polygon_2<K> p = cp;
    if(p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
    if(p.size() > 8) {
      std::vector<Point> extreme{*p.left_vertex(), *p.bottom_vertex(), *p.right_vertex(), *p.top_vertex()}, hull;
      CGAL::ch_graham_andrew(extreme.begin(), extreme.end(), std::back_inserter(hull));
      if(hull.size() < 3) return;
      p = CGAL::Polygon_2<K>(hull.begin(), hull.end());
    }
    const Point c = vertex_centroid(p);
    if(chordal) {
      check_deadline(deadline, "path peeling (the probes' chordal paths)");
      if(const auto path = chordal->from(c)) {
        const std::vector<typename K::Vector_2> moves = Translation_space_2<K>::moves_of(*path);
        if(!moves.empty()) {
          Path_candidate<K> cand;
          cand.moves = lengthened_path_2(moves, box);
          const CGAL::Iso_rectangle_2<K> cb = CGAL::bounding_box(cp.vertices_begin(), cp.vertices_end());
          const FT grow = (CGAL::max)(cb.xmax() - cb.xmin(), cb.ymax() - cb.ymin());
          cand.window = CGAL::Iso_rectangle_2<K>(cb.xmin() - grow, cb.ymin() - grow, cb.xmax() + grow, cb.ymax() + grow);
          cand.shadow = windowed_path_shadow(atomic_parts, cand.moves, *cand.window);
          found[i] = std::move(cand);
        }
      }
      return;
    }
    FT f = 1;
    for(int k = 0; k < 4; ++k, f /= 2) {
      check_deadline(deadline, "path peeling (the probes' escape paths)");
      CGAL::Polygon_2<K> shrunk;
      for(const Point& q : p.vertices()) shrunk.push_back(c + (q - c) * f);
      const auto moves = escape_moves({shrunk}, atomic_parts, {}, box, step, deadline, "path peeling (the probes' escape paths)");
      if(!moves) continue;
      if(moves->empty()) break;
      Path_candidate<K> cand;
      cand.moves = *moves;
      cand.shadow = windowed_path_shadow(atomic_parts, cand.moves, shadow_box);
      found[i] = std::move(cand);
      break;
    }
  };
  // (a triangulation's point location is not for several threads: the chordal paths on one)
  for_each_index(polygons.size(), chordal ? 1 : threads, deadline, "path peeling (the probes)", [&](std::size_t i, std::size_t) { probe(i); });
  std::vector<Path_candidate<K>> out;
  for(auto& c : found)
    if(c) out.push_back(std::move(*c));
  return out;
}

// Candidate paths for `left`: in each of its full convex cells not in `probed` (the largest
// first, at most `max_probes`, their number in `cells_probed`; added to `probed`), the escape path among A alone of a probe: the
// cell (of more than 8 vertices: the convex hull of its extreme vertices in x and y), or, where
// that finds no way out, that shrunk about its vertex centroid by 1/2, 1/4 or 1/8 (escape_moves():
// among the parts of A near it first); the path's points rounded to multiples of `snap_step()`
// where that keeps the path free for the probe, A's shadow along it within `shadow_box`.
// With `chordal`: instead, the chordal path of the probe's vertex centroid, with the window
// about the cell (its box grown by its larger side on every side) and A's shadow within it.
template <class K>
std::vector<Path_candidate<K>> probe_paths(const CGAL::Polygon_2<K>& atomic, const std::vector<CGAL::Polygon_2<K>>& atomic_parts,
                                           const std::vector<CGAL::Polygon_with_holes_2<K>>& left, const CGAL::Iso_rectangle_2<K>& box,
                                           const CGAL::Iso_rectangle_2<K>& shadow_box, std::size_t max_probes, std::set<std::vector<typename K::Point_2>, Polygon_less<K>>& probed,
                                           std::chrono::steady_clock::time_point deadline, std::size_t* cells_probed = nullptr,
                                           const Chordal_paths_2<K>* chordal = nullptr, std::size_t threads = 1)
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  const Convex_decomposition_2<K> dec = convex_decomposition_2(atomic, left, box);
  auto ring = [&](std::size_t c) { return std::vector<Point>(dec.cells[c].polygon.vertices_begin(), dec.cells[c].polygon.vertices_end()); };
  std::vector<std::pair<FT, std::size_t>> cells;
  for(std::size_t c = 0; c < dec.cells.size(); ++c)
    if(dec.cells[c].full && probed.count(ring(c)) == 0) cells.push_back({CGAL::abs(dec.cells[c].polygon.area()), c});
  std::stable_sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if(cells.size() > max_probes) cells.resize(max_probes); // (the others: for later rounds)
  for(const auto& cell : cells) probed.insert(ring(cell.second));
  if(cells_probed) *cells_probed = cells.size();
  std::vector<CGAL::Polygon_2<K>> polygons;
  for(const auto& cell : cells) polygons.push_back(dec.cells[cell.second].polygon);
  return probe_polygons(atomic_parts, polygons, box, shadow_box, deadline, chordal, threads);
}

// The largest part of `region` (a region of `remaining` that follows `moves` among A) that can
// follow the path now, with the rest of `remaining` still in place: the region minus the
// shadows along the path of the triangles of the rest in its way, its largest connected part,
// again while something is in its way (at most `rounds` times; a part's sweep lies in the
// region's, so only material in the region's way can be in its way). None when nothing larger
// than `at_least` is left. Throws Time_limit_reached once `deadline` has passed (asked per round).
template <class K>
std::optional<CGAL::Polygon_with_holes_2<K>> free_part(const std::vector<CGAL::Polygon_2<K>>& remaining_triangles, const CGAL::Polygon_with_holes_2<K>& region,
                                                       const std::vector<typename K::Vector_2>& moves, const typename K::FT& at_least,
                                                       std::chrono::steady_clock::time_point deadline, int rounds = 4,
                                                       std::vector<CGAL::Polygon_2<K>>* first_in_the_way = nullptr)
{
  typedef CGAL::Polygon_with_holes_2<K> PWH;
  typedef typename K::Vector_2 Vector;
  PWH piece = region;
  for(int round = 0; round <= rounds; ++round) {
    check_deadline(deadline, "path peeling (a piece's blockers)");
    const std::vector<CGAL::Polygon_2<K>> piece_parts = convex_parts_of(piece);
    // the rest of `remaining` in the piece's way, in convex parts: the triangles of what is left
    // in its way, those that meet the piece's box less the piece
    const CGAL::Bbox_2 piece_box = piece.outer_boundary().bbox();
    std::vector<Convex<K>> piece_convex;
    std::vector<CGAL::Bbox_2> piece_part_boxes;
    for(const auto& t : piece_parts) {
      piece_convex.push_back(ccw_convex<K>(t));
      piece_part_boxes.push_back(t.bbox());
    }
    // does the triangle's interior miss the piece's? (then none of it is the piece)
    auto misses_piece = [&](const CGAL::Polygon_2<K>& tri) {
      const CGAL::Bbox_2 tb = tri.bbox();
      if(!CGAL::do_overlap(tb, piece_box)) return true;
      const Convex<K> tc = ccw_convex<K>(tri);
      for(std::size_t i = 0; i < piece_convex.size(); ++i)
        if(CGAL::do_overlap(tb, piece_part_boxes[i]) && !interiors_disjoint<K>(tc, piece_convex[i])) return false;
      return true;
    };
    std::vector<CGAL::Polygon_2<K>> in_the_way;
    for(std::size_t t : path_blockers(piece_parts, moves, remaining_triangles)) {
      const CGAL::Polygon_2<K>& tri = remaining_triangles[t];
      if(misses_piece(tri)) {
        in_the_way.push_back(tri);
        continue;
      }
      CGAL::Polygon_set_2<K> rest(tri);
      rest.difference(piece);
      std::vector<PWH> rs;
      rest.polygons_with_holes(std::back_inserter(rs));
      std::vector<CGAL::Polygon_2<K>> parts;
      for(const PWH& o : rs)
        for(auto& q : triangles_of(o)) parts.push_back(std::move(q));
      for(std::size_t b : path_blockers(piece_parts, moves, parts)) in_the_way.push_back(parts[b]);
    }
    if(round == 0 && first_in_the_way) first_in_the_way->insert(first_in_the_way->end(), in_the_way.begin(), in_the_way.end());
    if(in_the_way.empty()) return piece;
    if(round == rounds) break;
    // the points of the piece whose path meets a blocker: the blockers swept backwards along the
    // path (those missing the piece's interior cut nothing off)
    std::vector<CGAL::Polygon_2<K>> shadows;
    for(const CGAL::Polygon_2<K>& b : in_the_way) {
      const Convex<K> base(b.vertices_begin(), b.vertices_end());
      Convex<K> at = base;
      Vector back = CGAL::NULL_VECTOR;
      for(const Vector& m : moves) {
        const Convex<K> s = swept_hull<K>(at, -m);
        const CGAL::Bbox_2 sb = bbox_of<K>(s);
        bool cuts = false;
        if(CGAL::do_overlap(sb, piece_box))
          for(std::size_t t = 0; t < piece_convex.size() && !cuts; ++t)
            cuts = CGAL::do_overlap(sb, piece_part_boxes[t]) && !interiors_disjoint<K>(s, piece_convex[t]);
        if(cuts) shadows.push_back(CGAL::Polygon_2<K>(s.begin(), s.end()));
        back = back - m;
        at = translated<K>(base, back);
      }
    }
    CGAL::Polygon_set_2<K> cut(piece);
    CGAL::Polygon_set_2<K> shadow;
    shadow.join(shadows.begin(), shadows.end());
    cut.difference(shadow);
    std::vector<PWH> parts;
    cut.polygons_with_holes(std::back_inserter(parts));
    std::optional<PWH> largest;
    typename K::FT largest_area = at_least;
    for(PWH& p : parts) {
      const typename K::FT a = area_of(p);
      if(a > largest_area) {
        largest_area = a;
        largest = std::move(p);
      }
    }
    if(!largest) break;
    piece = std::move(*largest);
  }
  return std::nullopt;
}

// Evaluates `cand` for what is left (`remaining`): its largest piece that can go now among the
// first `max_regions` regions of its path peel, and the box they reach. Throws
// Time_limit_reached once `deadline` has passed.
template <class K>
void evaluate(Path_candidate<K>& cand, const CGAL::Polygon_set_2<K>& remaining, const std::vector<CGAL::Polygon_2<K>>& remaining_triangles, std::size_t max_regions,
              std::chrono::steady_clock::time_point deadline)
{
  cand.stale = false;
  cand.piece.reset();
  cand.area = 0;
  cand.reach.clear();
  cand.blockers.clear();
  CGAL::Polygon_set_2<K> clipped;
  if(cand.window) {
    CGAL::Polygon_2<K> w;
    for(int i = 0; i < 4; ++i) w.push_back(cand.window->vertex(i));
    clipped.intersection(remaining, CGAL::Polygon_set_2<K>(w)); // (into the empty set: no copy of `remaining` first)
  }
  const Path_peel_2<K> peel = path_peel_2(cand.window ? clipped : remaining, cand.shadow, cand.moves);
  cand.dead = peel.regions.empty();
  for(std::size_t r = 0; r < peel.regions.size() && r < max_regions && peel.areas[r] > cand.area; ++r) {
    // the region's box along the path, a box per move (rounded: widened by a unit in the last
    // place and more, to contain the exact boxes)
    const CGAL::Bbox_2 b = peel.regions[r].outer_boundary().bbox();
    double dx = 0, dy = 0;
    typename K::Vector_2 at = CGAL::NULL_VECTOR;
    for(const auto& m : cand.moves) {
      at = at + m;
      const double ex = CGAL::to_double(at.x()), ey = CGAL::to_double(at.y());
      CGAL::Bbox_2 sweep(b.xmin() + (CGAL::min)(dx, ex), b.ymin() + (CGAL::min)(dy, ey), b.xmax() + (CGAL::max)(dx, ex), b.ymax() + (CGAL::max)(dy, ey));
      const double e = 1e-9 * (1 + (CGAL::max)((CGAL::max)(std::abs(sweep.xmin()), std::abs(sweep.xmax())),
                                               (CGAL::max)(std::abs(sweep.ymin()), std::abs(sweep.ymax()))));
      cand.reach.push_back(CGAL::Bbox_2(sweep.xmin() - e, sweep.ymin() - e, sweep.xmax() + e, sweep.ymax() + e));
      dx = ex;
      dy = ey;
    }
    std::optional<CGAL::Polygon_with_holes_2<K>> piece = free_part(remaining_triangles, peel.regions[r], cand.moves, cand.area, deadline, 4, &cand.blockers);
    if(!piece) continue;
    cand.area = area_of(*piece);
    cand.region_area = peel.areas[r];
    cand.piece = std::move(piece);
  }
}

// The material in the way of the candidates `cands` (`Path_candidate::blockers`) not in
// `probed` yet, the largest first, at most `max_probes` of them (added to `probed`): probes for
// the path stage once no cell is left (a blocker that is a cell's bottom strip may fit its
// corridor where the cell does not)
template <class K>
std::vector<CGAL::Polygon_2<K>> blocker_probes(const std::vector<Path_candidate<K>>& cands, std::size_t max_probes,
                                               std::set<std::vector<typename K::Point_2>, Polygon_less<K>>& probed)
{
  typedef std::vector<typename K::Point_2> Ring;
  std::set<Ring, Polygon_less<K>> seen;
  std::vector<std::pair<typename K::FT, const CGAL::Polygon_2<K>*>> blocking;
  for(const auto& c : cands)
    for(const auto& b : c.blockers) {
      Ring ring(b.vertices_begin(), b.vertices_end());
      if(probed.count(ring) == 0 && seen.insert(std::move(ring)).second) blocking.push_back({CGAL::abs(b.area()), &b});
    }
  std::stable_sort(blocking.begin(), blocking.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  if(blocking.size() > max_probes) blocking.resize(max_probes);
  std::vector<CGAL::Polygon_2<K>> out;
  for(const auto& b : blocking) {
    probed.insert(Ring(b.second->vertices_begin(), b.second->vertices_end()));
    out.push_back(*b.second);
  }
  return out;
}

// Path peeling, greedy (\ref secDPPathPeeling): while some region of what is left follows a
// candidate path with nothing in its way, the largest such piece leaves along it, appended to
// `out.plan` (its moves: the path). The candidates: the escape paths of probes in the convex
// cells of what is left (`probe_paths()`), more of them (in cells not probed yet) when none
// moves anything, then, when no cell is left for escape paths, chordal paths of the cells
// (the number of pieces made before the first round of those in `escape_pieces`, if given),
// then escape paths for the material in the candidates' way (`Path_candidate::blockers`); and
// after each piece, the band paths beside it (band_paths()); with `beside_peels` (regions of
// the straight peels, each with its translation), the band paths beside each of them too, as
// candidates from the start, after a first round of probes.
// A candidate is evaluated again only where a piece left within its reach.
// Ends after `max_pieces` pieces, when no cell is left to probe, or at `stage_end` (then
// `out.path_stopped`; the pieces made so far stay). Hands what is left of `material` to
// `after_piece` (if any) after each piece. The candidates are evaluated, and the probes
// searched, on `threads` threads. With `small_from`: the number of pieces made when the mean area
// of the last four first fell below half the mean area of the full convex cells of what is left
// (`convex_decomposition_2()`, asked after each piece until then; unchanged if never): from there
// on the pieces are smaller than the cells the cell escapes start from. Throws Time_limit_reached
// once `deadline` has passed.
template <class K>
void path_peel_plan(const CGAL::Polygon_2<K>& atomic,
                    const std::vector<CGAL::Polygon_with_holes_2<K>>& material,
                    std::size_t max_pieces, std::size_t max_probes, std::size_t max_regions,
                    std::chrono::steady_clock::time_point deadline, Upper_bound_2<K>& out,
                    std::chrono::steady_clock::time_point stage_end = (std::chrono::steady_clock::time_point::max)(),
                    const std::function<void(std::vector<CGAL::Polygon_with_holes_2<K>>)>& after_piece = {},
                    std::size_t* escape_pieces = nullptr, std::size_t threads = 1, std::size_t* small_from = nullptr,
                    const std::vector<std::pair<CGAL::Polygon_with_holes_2<K>, typename K::Vector_2>>& beside_peels = {})
{
  typedef CGAL::Polygon_with_holes_2<K> PWH;
  const auto limit = (std::min)(deadline, stage_end);
  const CGAL::Iso_rectangle_2<K>& box = out.plan.box;
  const std::vector<CGAL::Polygon_2<K>> atomic_parts = merged_convex_parts(atomic);
  const Chordal_paths_2<K> chordal(atomic, box);
  const typename K::FT step = snap_step(box);
  CGAL::Polygon_set_2<K> remaining;
  remaining.join(material.begin(), material.end());
  // (what is left stays in the box of the material: A's shadows are needed there only)
  std::vector<typename K::Point_2> corners;
  for(const PWH& m : material) corners.insert(corners.end(), m.outer_boundary().vertices_begin(), m.outer_boundary().vertices_end());
  const CGAL::Iso_rectangle_2<K> shadow_box = corners.empty() ? box : CGAL::bounding_box(corners.begin(), corners.end());
  auto left = [&]() {
    std::vector<PWH> l;
    remaining.polygons_with_holes(std::back_inserter(l));
    return l;
  };
  std::vector<Path_candidate<K>> cands;
  std::set<std::vector<typename K::Point_2>, Polygon_less<K>> probed, probed_chordal, probed_blockers; // cells, by their escape paths / chordal paths; blockers
  bool fresh = false; // probes searched since the last piece
  std::size_t cells_probed = 0; // by the last round of probes
  std::size_t made = 0;
  std::vector<typename K::FT> areas; // of the pieces made, while `small_from` is asked for
  bool small = false;
  // the band candidates beside `region`, which left along `moves` (`area`: their
  // Path_candidate::beside); beside each peel's region as if it had left along its translation,
  // their `beside` 0: the region may reach far beyond the material next to it (a slot's strip
  // beyond the chamber behind it), so its area does not limit the chain of bands
  auto add_bands = [&](const PWH& region, const std::vector<typename K::Vector_2>& moves, bool band, const typename K::FT& area) {
    for(auto& m : band_paths(region, moves, band, step)) {
      Path_candidate<K> b;
      b.moves = std::move(m);
      b.band = true;
      b.beside = area;
      b.shadow = windowed_path_shadow(atomic_parts, b.moves, shadow_box);
      cands.push_back(std::move(b));
    }
  };
  for(const auto& [region, translation] : beside_peels) add_bands(region, {translation}, false, typename K::FT(0));
  // (a piece goes, and what is left loses it, only between the evaluations that may stop)
  try {
  while(made < max_pieces && !remaining.is_empty()) {
    std::vector<std::size_t> stale;
    for(std::size_t i = 0; i < cands.size(); ++i)
      if(cands[i].stale) stale.push_back(i);
    if(!stale.empty()) {
      check_deadline(limit, "path peeling");
      std::vector<CGAL::Polygon_2<K>> triangles; // of what is left
      for(const PWH& l : left())
        for(auto& t : triangles_of(l)) triangles.push_back(std::move(t));
      // (an overlay marks the vertices of its operands: a copy of what is left per thread)
      const std::size_t workers = worker_count(stale.size(), threads);
      const std::vector<CGAL::Polygon_set_2<K>> copies(workers > 1 ? workers : 0, remaining);
      for_each_index(stale.size(), workers, limit, "path peeling", [&](std::size_t i, std::size_t w) {
        evaluate(cands[stale[i]], workers > 1 ? copies[w] : remaining, triangles, max_regions, limit);
      });
    }
    cands.erase(std::remove_if(cands.begin(), cands.end(), [](const Path_candidate<K>& c) { return c.dead; }), cands.end());
    std::size_t best = cands.size();
    for(std::size_t i = 0; i < cands.size(); ++i)
      if(cands[i].piece && (best == cands.size() || cands[i].area > cands[best].area)) best = i;
    // a sliver (less than 1/8 of the region it is cut from: most of that region is blocked)
    // does not go: the cells not probed yet get probes, and if those find nothing better the
    // stage ends (slivers cut from slivers grow ever thinner, their coordinates ever longer)
    const bool sliver = best < cands.size() && cands[best].area * 8 < cands[best].region_area;
    // (with bands beside the peels, a first round of probes before any piece: the bands are
    // there from the start, and the probes' pieces are to compete with them)
    if(best == cands.size() || sliver || (!beside_peels.empty() && made == 0 && !fresh)) {
      // nothing (or only a sliver) can go: probes in the cells not probed yet, until none is left
      if(fresh && cells_probed == 0) break;
      check_deadline(limit, "path peeling (the probes' escape paths)");
      const std::vector<PWH> l = left();
      std::vector<Path_candidate<K>> more = probe_paths(atomic, atomic_parts, l, box, shadow_box, max_probes, probed, limit, &cells_probed, static_cast<const Chordal_paths_2<K>*>(nullptr), threads);
      if(cells_probed == 0) {
        if(probed_chordal.empty() && escape_pieces) *escape_pieces = made;
        more = probe_paths(atomic, atomic_parts, l, box, shadow_box, max_probes, probed_chordal, limit, &cells_probed, &chordal, threads);
      }
      if(cells_probed == 0) {
        // no cell left for either: escape paths for what blocks the candidates
        const std::vector<CGAL::Polygon_2<K>> probes = blocker_probes(cands, max_probes, probed_blockers);
        cells_probed = probes.size();
        more = probe_polygons(atomic_parts, probes, box, shadow_box, limit, static_cast<const Chordal_paths_2<K>*>(nullptr), threads);
      }
      for(auto& c : more) cands.push_back(std::move(c));
      fresh = true;
      continue;
    }
    const PWH piece_region = *cands[best].piece;
    Piece_2<K> piece{out.plan.pieces.size(), convex_parts_of(piece_region)};
    for(const auto& m : cands[best].moves) out.plan.moves.push_back({piece.id, m});
    out.plan.pieces.push_back(std::move(piece));
    ++out.path_regions;
    ++made;
    fresh = false;
    remaining.difference(piece_region);
    std::vector<PWH> l; // what is left, for the cells' test and `after_piece`
    if(after_piece || (small_from && !small)) l = left();
    if(small_from && !small) {
      areas.push_back(cands[best].area);
      constexpr std::size_t last = 4;
      if(areas.size() >= last) {
        const Convex_decomposition_2<K> dec = convex_decomposition_2(atomic, l, box);
        typename K::FT left_area = 0, recent = 0;
        std::size_t full = 0;
        for(const PWH& x : l) left_area += area_of(x);
        for(const auto& c : dec.cells) full += c.full ? 1 : 0;
        for(std::size_t i = areas.size() - last; i < areas.size(); ++i) recent += areas[i];
        // (mean of the last four < half the cells' mean)
        if(full > 0 && recent * typename K::FT(static_cast<double>(2 * full)) < left_area * typename K::FT(static_cast<double>(last))) {
          small = true;
          *small_from = made;
        }
      }
    }
    if(after_piece) after_piece(std::move(l));
    const CGAL::Bbox_2 gone = piece_region.outer_boundary().bbox();
    for(auto& c : cands)
      for(const CGAL::Bbox_2& r : c.reach)
        if(CGAL::do_overlap(r, gone)) {
          c.stale = true;
          break;
        }
    cands[best].stale = true;
    // the bands beside the piece, as candidates (not beside a piece cut within a window: its
    // shadow lies there only; beside a band only if it has at least half the area of the piece
    // it was made beside: a chain of ever thinner bands would keep the probes of new cells, and
    // their larger pieces, waiting)
    if(!cands[best].window && (!cands[best].band || cands[best].area * 2 >= cands[best].beside)) {
      const std::vector<typename K::Vector_2> moves = cands[best].moves; // (cands grows)
      add_bands(piece_region, moves, cands[best].band, cands[best].area);
    }
  }
  } catch(const Time_limit_reached&) {
    if(std::chrono::steady_clock::now() >= deadline) throw;
    out.path_stopped = true;
  }
}

} // namespace internal
} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_PATH_PLAN_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_MERGE_PIECES_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_MERGE_PIECES_2_H

#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Disassembly_planning_2/Upper_bound_result_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>

#include <chrono>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

namespace internal {

// do two convex polygons have edges overlapping in a segment of positive length? Exact.
template <class K>
bool share_a_segment(const Convex<K>& a, const Convex<K>& b)
{
  for(std::size_t i = 0; i < a.size(); ++i) {
    const auto& p = a[i];
    const auto& q = a[(i + 1) % a.size()];
    const auto lo = (CGAL::min)(p, q), hi = (CGAL::max)(p, q); // lexicographic: the order along the line
    for(std::size_t j = 0; j < b.size(); ++j) {
      const auto& r = b[j];
      const auto& s = b[(j + 1) % b.size()];
      if(CGAL::orientation(p, q, r) != CGAL::COLLINEAR || CGAL::orientation(p, q, s) != CGAL::COLLINEAR) continue;
      if((CGAL::max)(lo, (CGAL::min)(r, s)) < (CGAL::min)(hi, (CGAL::max)(r, s))) return true;
    }
  }
  return false;
}

// the connected regions of a piece's parts
template <class K>
std::size_t regions_of(const std::vector<CGAL::Polygon_2<K>>& parts)
{
  CGAL::Polygon_set_2<K> u;
  u.join(parts.begin(), parts.end());
  return u.number_of_polygons_with_holes();
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
Merges pieces of `plan` (\ref secDPMerging): a piece Q is merged into an earlier piece P it
touches along a boundary of positive length (their union has fewer connected regions than the
two) when Q can make P's moves with P, at P's time: the sweeps of Q's parts along P's moves miss
A and every piece still present then (the later ones, at their places). That is what the
verifier checks for the merged piece; the other pieces only lose an obstacle (Q leaves earlier).
Greedy, in plan order. Requires each piece's moves to be consecutive in the plan, in the order
of the pieces (as the planners make them); otherwise nothing is merged. Returns, per piece of
the merged plan, the pieces of the input it is made of (the first one giving its moves); adds
to `regions_fewer`, if given, how many connected regions of material the merges joined.
*/
template <class K>
std::vector<std::vector<std::size_t>> merge_pieces_2(Plan_2<K>& plan, std::size_t* regions_fewer = nullptr)
{
  typedef internal::Exact_kernel EK; // the sweeps in eager exact rationals
  typedef typename EK::Vector_2 Vector;
  typedef internal::Convex<EK> Convex;
  CGAL::Cartesian_converter<K, EK> to_exact;
  const std::size_t n = plan.pieces.size();
  std::vector<std::vector<std::size_t>> made_of(n);
  for(std::size_t k = 0; k < n; ++k) made_of[k] = {k};
  // each piece's moves, consecutive and in the pieces' order
  std::vector<std::vector<Vector>> moves(n);
  std::vector<std::size_t> index(n, n);
  for(std::size_t k = 0; k < n; ++k)
    if(plan.pieces[k].id < n) index[plan.pieces[k].id] = k; else return made_of;
  std::size_t last = 0;
  for(const auto& m : plan.moves) {
    if(m.piece >= n || index[m.piece] == n || index[m.piece] < last) return made_of;
    last = index[m.piece];
    moves[last].push_back(to_exact(m.translation));
  }
  std::vector<std::vector<Convex>> parts(n);
  std::vector<std::vector<CGAL::Bbox_2>> boxes(n);
  std::vector<CGAL::Bbox_2> piece_box(n);
  for(std::size_t k = 0; k < n; ++k) {
    for(const auto& p : plan.pieces[k].parts) {
      const CGAL::Polygon_2<EK> e = internal::converted(p);
      parts[k].push_back(Convex(e.vertices_begin(), e.vertices_end()));
      boxes[k].push_back(internal::bbox_of<EK>(parts[k].back()));
      piece_box[k] += boxes[k].back();
    }
  }
  internal::Boxed<EK> a_triangles;
  const CGAL::Polygon_2<EK> ea = internal::converted(plan.atomic);
  for(auto& t : internal::odd_depth_triangles<EK>({Convex(ea.vertices_begin(), ea.vertices_end())})) a_triangles.add(std::move(t));
  std::vector<std::size_t> regions(n);
  for(std::size_t k = 0; k < n; ++k) regions[k] = internal::regions_of(plan.pieces[k].parts);
  std::vector<bool> gone(n, false);
  std::vector<Vector> total(n, CGAL::NULL_VECTOR);
  for(std::size_t k = 0; k < n; ++k)
    for(const Vector& v : moves[k]) total[k] = total[k] + v;
  // may q make p's moves at p's time (and end beyond a side of the box with p)?
  auto can_follow = [&](std::size_t p, std::size_t q) {
    Vector offset = CGAL::NULL_VECTOR;
    for(const Vector& v : moves[p]) {
      for(const Convex& part : parts[q]) {
        Convex at = part;
        for(auto& x : at) x = x + offset;
        const Convex sweep = internal::swept_hull<EK>(at, v);
        if(a_triangles.meets(sweep)) return false;
        const CGAL::Bbox_2 b = internal::bbox_of<EK>(sweep);
        for(std::size_t r = p + 1; r < n; ++r) {
          if(r == q || gone[r] || !CGAL::do_overlap(b, piece_box[r])) continue;
          for(std::size_t j = 0; j < parts[r].size(); ++j)
            if(CGAL::do_overlap(b, boxes[r][j]) && !internal::interiors_disjoint<EK>(sweep, parts[r][j])) return false;
        }
      }
      offset = offset + v;
    }
    // and it ends beyond the side of the box p ends beyond
    const CGAL::Iso_rectangle_2<EK> box(to_exact(plan.box.min()), to_exact(plan.box.max()));
    bool sides[4] = {true, true, true, true}; // x <= xmin, x >= xmax, y <= ymin, y >= ymax
    for(std::size_t k : {p, q})
      for(const Convex& part : parts[k])
        for(const auto& x : part) {
          const auto y = x + (k == q ? offset : CGAL::NULL_VECTOR) + (k == p ? total[p] : CGAL::NULL_VECTOR);
          sides[0] = sides[0] && y.x() <= box.xmin();
          sides[1] = sides[1] && y.x() >= box.xmax();
          sides[2] = sides[2] && y.y() <= box.ymin();
          sides[3] = sides[3] && y.y() >= box.ymax();
        }
    return sides[0] || sides[1] || sides[2] || sides[3];
  };
  // do p and q touch along a segment of positive length (two of their convex parts share one)?
  auto touch = [&](std::size_t p, std::size_t q) {
    for(std::size_t i = 0; i < parts[p].size(); ++i)
      for(std::size_t j = 0; j < parts[q].size(); ++j)
        if(CGAL::do_overlap(boxes[p][i], boxes[q][j]) && internal::share_a_segment<EK>(parts[p][i], parts[q][j])) return true;
    return false;
  };
  for(std::size_t p = 0; p < n; ++p) {
    if(gone[p]) continue;
    for(bool grew = true; grew;) {
      grew = false;
      for(std::size_t q = p + 1; q < n; ++q) {
        if(gone[q] || !CGAL::do_overlap(piece_box[p], piece_box[q])) continue;
        if(!touch(p, q) || !can_follow(p, q)) continue;
        std::vector<CGAL::Polygon_2<K>> both = plan.pieces[p].parts;
        both.insert(both.end(), plan.pieces[q].parts.begin(), plan.pieces[q].parts.end());
        const std::size_t together = internal::regions_of(both);
        if(regions_fewer) *regions_fewer += regions[p] + regions[q] - together;
        plan.pieces[p].parts = std::move(both);
        for(std::size_t j = 0; j < parts[q].size(); ++j) {
          parts[p].push_back(parts[q][j]);
          boxes[p].push_back(boxes[q][j]);
        }
        piece_box[p] += piece_box[q];
        regions[p] = together;
        made_of[p].insert(made_of[p].end(), made_of[q].begin(), made_of[q].end());
        gone[q] = true;
        grew = true;
      }
    }
  }
  // the merged plan
  std::vector<Piece_2<K>> pieces;
  std::vector<std::vector<std::size_t>> out_made_of;
  std::vector<std::size_t> new_id(n, n);
  for(std::size_t k = 0; k < n; ++k) {
    if(gone[k]) continue;
    new_id[k] = pieces.size();
    pieces.push_back({pieces.size(), std::move(plan.pieces[k].parts)});
    out_made_of.push_back(made_of[k]);
  }
  std::vector<Move_2<K>> kept;
  for(const auto& m : plan.moves)
    if(!gone[index[m.piece]]) kept.push_back({new_id[index[m.piece]], m.translation});
  plan.pieces = std::move(pieces);
  plan.moves = std::move(kept);
  return out_made_of;
}

namespace internal {

// merging on a plan of the planner (if small enough), its counts kept exact: the merged grid
// components leave the component lists, the regions fewer beyond them go to `merged_regions`
template <class K>
void merged(Upper_bound_2<K>& out, const Upper_bound_options<K>& options)
{
  if(out.plan.pieces.size() > options.max_merge_pieces || out.plan.pieces.size() < 2) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<bool> merged_away(out.plan.pieces.size(), false);
  std::size_t fewer = 0;
  const auto made_of = merge_pieces_2(out.plan, &fewer);
  for(const auto& m : made_of)
    for(std::size_t k = 1; k < m.size(); ++k) {
      merged_away[m[k]] = true;
      ++out.merges;
    }
  out.merged_regions += fewer;
  // grid components merged into an earlier piece: out of the component lists (their one region
  // each counted there already)
  std::vector<std::size_t> polygon;
  std::vector<Grid_cell_2> cell;
  std::size_t first = out.first_component;
  for(std::size_t k = 0; k < out.first_component; ++k)
    if(merged_away[k]) --first;
  for(std::size_t c = 0; c < out.component_cell.size(); ++c) {
    if(merged_away[out.first_component + c]) {
      out.merged_regions -= 1;
      continue;
    }
    polygon.push_back(out.component_polygon[c]);
    cell.push_back(out.component_cell[c]);
  }
  out.component_polygon = std::move(polygon);
  out.component_cell = std::move(cell);
  out.first_component = first;
  out.timings.merging = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.timings.total += out.timings.merging;
}

} // namespace internal

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_MERGE_PIECES_2_H

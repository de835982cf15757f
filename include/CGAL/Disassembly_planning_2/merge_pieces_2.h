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

namespace internal {

// merge_pieces_2(): the pieces' parts, boxes and moves in eager exact rationals, and the merges
template <class K>
class Piece_merger
{
public:
  typedef Exact_kernel EK; // the sweeps in eager exact rationals
  typedef typename EK::Vector_2 Vector;
  typedef Convex<EK> Ring;

  explicit Piece_merger(Plan_2<K>& plan) : m_plan(plan), n(plan.pieces.size()), m_made_of(n)
  {
    for(std::size_t k = 0; k < n; ++k) m_made_of[k] = {k};
  }

  // each piece's moves, consecutive and in the pieces' order; false if they are not
  bool read_moves()
  {
    CGAL::Cartesian_converter<K, EK> to_exact;
    m_moves.assign(n, {});
    m_index.assign(n, n);
    for(std::size_t k = 0; k < n; ++k) {
      if(m_plan.pieces[k].id >= n) return false;
      m_index[m_plan.pieces[k].id] = k;
    }
    std::size_t last = 0;
    for(const auto& m : m_plan.moves) {
      if(m.piece >= n || m_index[m.piece] == n || m_index[m.piece] < last) return false;
      last = m_index[m.piece];
      m_moves[last].push_back(to_exact(m.translation));
    }
    return true;
  }

  // the parts and their boxes, A's triangles, the regions of each piece, where each piece ends
  void set_up()
  {
    m_parts.assign(n, {});
    m_boxes.assign(n, {});
    m_piece_box.assign(n, CGAL::Bbox_2());
    for(std::size_t k = 0; k < n; ++k)
      for(const auto& p : m_plan.pieces[k].parts) {
        const CGAL::Polygon_2<EK> e = converted(p);
        m_parts[k].push_back(Ring(e.vertices_begin(), e.vertices_end()));
        m_boxes[k].push_back(bbox_of<EK>(m_parts[k].back()));
        m_piece_box[k] += m_boxes[k].back();
      }
    const CGAL::Polygon_2<EK> ea = converted(m_plan.atomic);
    for(auto& t : odd_depth_triangles<EK>({Ring(ea.vertices_begin(), ea.vertices_end())})) m_a_triangles.add(std::move(t));
    m_regions.resize(n);
    for(std::size_t k = 0; k < n; ++k) m_regions[k] = regions_of(m_plan.pieces[k].parts);
    m_gone.assign(n, false);
    m_total.assign(n, CGAL::NULL_VECTOR);
    for(std::size_t k = 0; k < n; ++k)
      for(const Vector& v : m_moves[k]) m_total[k] = m_total[k] + v;
  }

  // greedy, in plan order: every later piece that touches p and can follow it merges into it;
  // false if `deadline` ended it (before a piece p: the merges made stand)
  bool merge_all(std::size_t* regions_fewer, std::chrono::steady_clock::time_point deadline)
  {
    for(std::size_t p = 0; p < n; ++p) {
      if(m_gone[p]) continue;
      if(deadline != (std::chrono::steady_clock::time_point::max)() && std::chrono::steady_clock::now() >= deadline) return false;
      for(bool grew = true; grew;) {
        grew = false;
        for(std::size_t q = p + 1; q < n; ++q) {
          if(m_gone[q] || !CGAL::do_overlap(m_piece_box[p], m_piece_box[q])) continue;
          if(!touch(p, q) || !can_follow(p, q)) continue;
          merge(p, q, regions_fewer);
          grew = true;
        }
      }
    }
    return true;
  }

  // the merged plan into `m_plan`; per piece of it, the pieces it is made of
  std::vector<std::vector<std::size_t>> result()
  {
    std::vector<Piece_2<K>> pieces;
    std::vector<std::vector<std::size_t>> out_made_of;
    std::vector<std::size_t> new_id(n, n);
    for(std::size_t k = 0; k < n; ++k) {
      if(m_gone[k]) continue;
      new_id[k] = pieces.size();
      pieces.push_back({pieces.size(), std::move(m_plan.pieces[k].parts)});
      out_made_of.push_back(m_made_of[k]);
    }
    std::vector<Move_2<K>> kept;
    for(const auto& m : m_plan.moves)
      if(!m_gone[m_index[m.piece]]) kept.push_back({new_id[m_index[m.piece]], m.translation});
    m_plan.pieces = std::move(pieces);
    m_plan.moves = std::move(kept);
    return out_made_of;
  }

  // each piece made of itself (the plan left as it is)
  const std::vector<std::vector<std::size_t>>& unmerged() const { return m_made_of; }

private:
  // may q make p's moves at p's time (and end beyond a side of the box with p)?
  bool can_follow(std::size_t p, std::size_t q) const
  {
    Vector offset = CGAL::NULL_VECTOR;
    for(const Vector& v : m_moves[p]) {
      for(const Ring& part : m_parts[q]) {
        Ring at = part;
        for(auto& x : at) x = x + offset;
        const Ring sweep = swept_hull<EK>(at, v);
        if(m_a_triangles.meets(sweep)) return false;
        const CGAL::Bbox_2 b = bbox_of<EK>(sweep);
        for(std::size_t r = p + 1; r < n; ++r) {
          if(r == q || m_gone[r] || !CGAL::do_overlap(b, m_piece_box[r])) continue;
          for(std::size_t j = 0; j < m_parts[r].size(); ++j)
            if(CGAL::do_overlap(b, m_boxes[r][j]) && !interiors_disjoint<EK>(sweep, m_parts[r][j])) return false;
        }
      }
      offset = offset + v;
    }
    return ends_beyond_the_same_side(p, q, offset);
  }

  // do p, after all its moves, and q, moved by `offset`, lie beyond one same side of the box?
  bool ends_beyond_the_same_side(std::size_t p, std::size_t q, const Vector& offset) const
  {
    CGAL::Cartesian_converter<K, EK> to_exact;
    const CGAL::Iso_rectangle_2<EK> box(to_exact(m_plan.box.min()), to_exact(m_plan.box.max()));
    bool sides[4] = {true, true, true, true}; // x <= xmin, x >= xmax, y <= ymin, y >= ymax
    for(std::size_t k : {p, q})
      for(const Ring& part : m_parts[k])
        for(const auto& x : part) {
          const auto y = x + (k == q ? offset : CGAL::NULL_VECTOR) + (k == p ? m_total[p] : CGAL::NULL_VECTOR);
          sides[0] = sides[0] && y.x() <= box.xmin();
          sides[1] = sides[1] && y.x() >= box.xmax();
          sides[2] = sides[2] && y.y() <= box.ymin();
          sides[3] = sides[3] && y.y() >= box.ymax();
        }
    return sides[0] || sides[1] || sides[2] || sides[3];
  }

  // do p and q touch along a segment of positive length (two of their convex parts share one)?
  bool touch(std::size_t p, std::size_t q) const
  {
    for(std::size_t i = 0; i < m_parts[p].size(); ++i)
      for(std::size_t j = 0; j < m_parts[q].size(); ++j)
        if(CGAL::do_overlap(m_boxes[p][i], m_boxes[q][j]) && share_a_segment<EK>(m_parts[p][i], m_parts[q][j])) return true;
    return false;
  }

  void merge(std::size_t p, std::size_t q, std::size_t* regions_fewer)
  {
    std::vector<CGAL::Polygon_2<K>> both = m_plan.pieces[p].parts;
    both.insert(both.end(), m_plan.pieces[q].parts.begin(), m_plan.pieces[q].parts.end());
    const std::size_t together = regions_of(both);
    if(regions_fewer) *regions_fewer += m_regions[p] + m_regions[q] - together;
    m_plan.pieces[p].parts = std::move(both);
    for(std::size_t j = 0; j < m_parts[q].size(); ++j) {
      m_parts[p].push_back(m_parts[q][j]);
      m_boxes[p].push_back(m_boxes[q][j]);
    }
    m_piece_box[p] += m_piece_box[q];
    m_regions[p] = together;
    m_made_of[p].insert(m_made_of[p].end(), m_made_of[q].begin(), m_made_of[q].end());
    m_gone[q] = true;
  }

  Plan_2<K>& m_plan;
  const std::size_t n;
  std::vector<std::vector<std::size_t>> m_made_of;
  std::vector<std::vector<Vector>> m_moves;  // per piece
  std::vector<std::size_t> m_index;          // piece id -> position
  std::vector<std::vector<Ring>> m_parts;    // per piece, in the exact kernel
  std::vector<std::vector<CGAL::Bbox_2>> m_boxes;
  std::vector<CGAL::Bbox_2> m_piece_box;
  Boxed<EK> m_a_triangles;
  std::vector<std::size_t> m_regions;        // connected regions per piece
  std::vector<bool> m_gone;                  // merged into an earlier piece
  std::vector<Vector> m_total;               // the sum of each piece's moves
};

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
to `regions_fewer`, if given, how many connected regions of material the merges joined. No
piece is merged into after `deadline` (the merges made by then stand, each valid on its own;
`*stopped`, if given, is set).
*/
template <class K>
std::vector<std::vector<std::size_t>> merge_pieces_2(Plan_2<K>& plan, std::size_t* regions_fewer = nullptr,
                                                     std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)(),
                                                     bool* stopped = nullptr)
{
  internal::Piece_merger<K> merger(plan);
  if(!merger.read_moves()) return merger.unmerged();
  merger.set_up();
  if(!merger.merge_all(regions_fewer, deadline) && stopped) *stopped = true;
  return merger.result();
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
  bool stopped = false;
  const auto made_of = merge_pieces_2(out.plan, &fewer, options.deadline, &stopped);
  out.truncated = out.truncated || stopped;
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

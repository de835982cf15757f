// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_MERGE_PIECES_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_MERGE_PIECES_2_H

#include <CGAL/Disassembly_planning_2/Peeling_2.h>
#include <CGAL/Disassembly_planning_2/Plan_2.h>
#include <CGAL/Disassembly_planning_2/Upper_bound_result_2.h>
#include <CGAL/Disassembly_planning_2/internal/Escape_moves_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>
#include <CGAL/Disassembly_planning_2/internal/Threads_2.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Cartesian_converter.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

namespace internal {

// The strip a convex polygon sweeps along v (between its support lines parallel to v), as an
// interval filter: `misses(box)` is true only if the box lies certainly outside the strip, so
// nothing in it meets the sweep (long diagonal sweeps have boxes that overlap almost everything).
template <class K>
class Sweep_strip
{
  typedef CGAL::Interval_nt<false> I;

public:
  Sweep_strip(const Convex<K>& part, const typename K::Vector_2& v)
    : m_vx(CGAL::to_interval(v.x())), m_vy(CGAL::to_interval(v.y()))
  {
    CGAL::Protect_FPU_rounding<true> upward; // Interval_nt<false> needs it
    for(const auto& x : part) {
      const I c = across(I(CGAL::to_interval(x.x())), I(CGAL::to_interval(x.y())));
      m_lo = (std::min)(m_lo, c.inf());
      m_hi = (std::max)(m_hi, c.sup());
    }
  }

  bool misses(const CGAL::Bbox_2& b) const
  {
    CGAL::Protect_FPU_rounding<true> upward;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for(const double x : {b.xmin(), b.xmax()})
      for(const double y : {b.ymin(), b.ymax()}) {
        const I c = across(I(x), I(y));
        lo = (std::min)(lo, c.inf());
        hi = (std::max)(hi, c.sup());
      }
    return hi < m_lo || lo > m_hi;
  }

private:
  I across(const I& x, const I& y) const { return m_vx * y - m_vy * x; } // v x (x, y)
  I m_vx, m_vy;
  double m_lo = std::numeric_limits<double>::infinity(), m_hi = -std::numeric_limits<double>::infinity();
};

// the connected regions of a piece's parts
template <class K>
std::size_t regions_of(const std::vector<CGAL::Polygon_2<K>>& parts)
{
  CGAL::Polygon_set_2<K> u;
  u.join(parts.begin(), parts.end());
  return u.number_of_polygons_with_holes();
}

// The moves of each piece of `plan`, by its position in plan.pieces, if each piece's moves are
// consecutive and in the order of the pieces (as the planners make them); none otherwise
template <class K>
std::optional<std::vector<std::vector<typename K::Vector_2>>> moves_per_piece(const Plan_2<K>& plan)
{
  const std::size_t n = plan.pieces.size();
  std::vector<std::size_t> index(n, n); // piece id -> position
  for(std::size_t k = 0; k < n; ++k) {
    if(plan.pieces[k].id >= n) return std::nullopt;
    index[plan.pieces[k].id] = k;
  }
  std::vector<std::vector<typename K::Vector_2>> moves(n);
  std::size_t last = 0;
  for(const auto& m : plan.moves) {
    if(m.piece >= n || index[m.piece] == n || index[m.piece] < last) return std::nullopt;
    last = index[m.piece];
    moves[last].push_back(m.translation);
  }
  return moves;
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

  // `directions`: the straight moves two pieces may take together instead of their own;
  // `escape_paths`: their union's escape path among A too
  // `escape_outline`: a polygon containing A among which those paths are looked for (checked
  // against A itself); not used unless simple and in the plan's box; `threads`: the paths of
  // that many pairs looked for at once (the same merges on any number)
  explicit Piece_merger(Plan_2<K>& plan, const std::vector<typename K::Vector_2>& directions = {}, bool escape_paths = false,
                        const CGAL::Polygon_2<K>* escape_outline = nullptr, std::size_t threads = 1)
    : m_plan(plan), n(plan.pieces.size()), m_made_of(n), m_escape(escape_paths), m_threads(thread_count(threads))
  {
    if(escape_outline && escape_outline->size() >= 3 && escape_outline->is_simple() &&
       std::all_of(escape_outline->vertices_begin(), escape_outline->vertices_end(), [&](const typename K::Point_2& x) { return !plan.box.has_on_unbounded_side(x); })) {
      m_outline = *escape_outline;
      if(m_outline->orientation() == CGAL::CLOCKWISE) m_outline->reverse_orientation();
    }
    for(std::size_t k = 0; k < n; ++k) m_made_of[k] = {k};
    CGAL::Cartesian_converter<K, EK> to_exact;
    for(const auto& d : directions) {
      if(d == CGAL::NULL_VECTOR) continue;
      const typename K::Vector_2 v = out_of_box<K>(d, plan.box);
      m_straight.push_back({{v}, {to_exact(v)}});
    }
  }

  // each piece's moves, consecutive and in the pieces' order; false if they are not
  bool read_moves()
  {
    auto moves = moves_per_piece(m_plan);
    if(!moves) return false;
    CGAL::Cartesian_converter<K, EK> to_exact;
    m_kmoves = std::move(*moves);
    m_moves.assign(n, {});
    for(std::size_t k = 0; k < n; ++k)
      for(const auto& v : m_kmoves[k]) m_moves[k].push_back(to_exact(v));
    return true;
  }

  // the parts and their boxes, A's triangles, the regions of each piece, where each piece ends
  void set_up()
  {
    m_parts.assign(n, {});
    m_boxes.assign(n, {});
    m_enclosed.assign(n, {});
    m_piece_box.assign(n, CGAL::Bbox_2());
    for(std::size_t k = 0; k < n; ++k)
      for(const auto& p : m_plan.pieces[k].parts) {
        const CGAL::Polygon_2<EK> e = converted(p);
        m_parts[k].push_back(Ring(e.vertices_begin(), e.vertices_end()));
        m_boxes[k].push_back(bbox_of<EK>(m_parts[k].back()));
        m_enclosed[k].push_back(enclosures<EK>(m_parts[k].back()));
        m_piece_box[k] += m_boxes[k].back();
      }
    const CGAL::Polygon_2<EK> ea = converted(m_plan.atomic);
    for(auto& t : odd_depth_triangles<EK>({Ring(ea.vertices_begin(), ea.vertices_end())})) m_a_triangles.add(std::move(t));
    m_gone.assign(n, false);
    m_total.assign(n, CGAL::NULL_VECTOR);
    for(std::size_t k = 0; k < n; ++k)
      for(const Vector& v : m_moves[k]) m_total[k] = m_total[k] + v;
    for(std::size_t k = 0; k < n; ++k) m_own_parts.push_back(m_parts[k].size());
    m_meets_a.assign(n, std::vector<signed char>(m_straight.size(), -1));
    m_blocker.assign(n, std::vector<std::size_t>(m_straight.size(), n));
    m_root.resize(n);
    m_owner.resize(n);
    for(std::size_t k = 0; k < n; ++k) {
      m_root[k] = k;
      m_owner[k].assign(m_parts[k].size(), k);
    }
    m_ways.assign(n, Swept_way());
    m_version.assign(n, 0);
  }

  // greedy, in plan order: every later piece q that touches p and can follow it merges into
  // it; failing that, p and q merge if together they can leave at p's time by q's moves or by
  // one of the straight moves (p then takes that way), or at q's time, p waiting at rest (p
  // then merges into q). With `escapes`, instead, p and q merge only if together they can leave
  // at p's time along their union's escape path among A (p then takes it): the costly way, for
  // the pairs left once the others merge nothing. False if `deadline` ended it (the merges made
  // stand).
  bool merge_all(std::chrono::steady_clock::time_point deadline, bool escapes = false)
  {
    auto late = [&] { return deadline != (std::chrono::steady_clock::time_point::max)() && std::chrono::steady_clock::now() >= deadline; };
    for(std::size_t p = 0; p < n; ++p) {
      if(m_gone[p]) continue;
      if(late()) return false;
      for(bool grew = true; grew;) {
        grew = false;
        for(std::size_t q = p + 1; q < n && !m_gone[p]; ++q) {
          if(!touching(p, q)) continue;
          if(escapes) {
            if(escape_tried(p, q)) continue;
            if(escape_together(p, q, late)) {
              merge(p, q);
              grew = true;
            } else if(!late()) {
              m_escape_tried[{p, q}] = {m_version[p], m_version[q]};
            }
            continue;
          }
          if(can_follow(p, q)) {
            merge(p, q);
            grew = true;
            continue;
          }
          // (a pair that found no new way is not tried again until p or q changes)
          auto tried = m_tried.find({p, q});
          if(tried != m_tried.end() && tried->second == std::make_pair(m_version[p], m_version[q])) continue;
          if(leave_together(p, q, late)) {
            merge(p, q);
            grew = true;
          } else if(wait_for(p, q, late)) {
            merge(q, p); // (p is gone: on to the next one)
          } else if(!late()) {
            m_tried[{p, q}] = {m_version[p], m_version[q]};
          }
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
    std::vector<Move_2<K>> kept; // (the moves were grouped by piece, in the pieces' order)
    for(std::size_t k = 0; k < n; ++k)
      if(!m_gone[k])
        for(const auto& v : m_kmoves[k]) kept.push_back({new_id[k], v});
    m_plan.pieces = std::move(pieces);
    m_plan.moves = std::move(kept);
    return out_made_of;
  }

  std::size_t merges() const { return m_merges; }

  // how many connected regions of material the merges joined (before result())
  std::size_t regions_joined() const
  {
    std::size_t fewer = 0;
    for(std::size_t k = 0; k < n; ++k) {
      if(m_gone[k] || m_made_of[k].size() < 2) continue;
      std::size_t apart = 0;
      for(std::size_t x : m_made_of[k]) {
        const auto& parts = m_plan.pieces[x].parts;
        apart += regions_of(std::vector<CGAL::Polygon_2<K>>(parts.begin(), parts.begin() + static_cast<std::ptrdiff_t>(m_own_parts[x])));
      }
      fewer += apart - regions_of(m_plan.pieces[k].parts);
    }
    return fewer;
  }

  // each piece made of itself (the plan left as it is)
  const std::vector<std::vector<std::size_t>>& unmerged() const { return m_made_of; }

private:
  // moves in the input kernel and exactly
  struct Way
  {
    std::vector<typename K::Vector_2> moves;
    std::vector<Vector> exact;
  };

  // may q make p's moves at p's time (and end beyond a side of the box with p)?
  bool can_follow(std::size_t p, std::size_t q) const
  {
    return sweeps_free(q, m_moves[p], p, q) && ends_beyond_the_same_side(p, q, m_total[p]);
  }

  // may p and q leave together at p's time by a straight move or q's moves? If so, p takes it.
  template <class Late>
  bool leave_together(std::size_t p, std::size_t q, const Late& late)
  {
    if(m_straight.empty()) return false;
    const std::size_t w = straight_way(p, q, late);
    if(w < m_straight.size()) {
      take_way(p, m_straight[w].moves, m_straight[w].exact, m_straight[w].exact[0]);
      return true;
    }
    if(late() || !short_way(p, q) || !sweeps_free(p, m_moves[q], p, q) || !sweeps_free(q, m_moves[q], p, q) ||
       !ends_beyond_the_same_side(p, q, m_total[q]))
      return false;
    take_way(p, std::vector<typename K::Vector_2>(m_kmoves[q]), std::vector<Vector>(m_moves[q]), m_total[q]);
    return true;
  }

  // is q's way short enough to try for p's parts (at most `max_way_sweeps` sweeps)?
  bool short_way(std::size_t p, std::size_t q) const
  {
    return static_cast<double>(m_parts[p].size()) * static_cast<double>(m_moves[q].size()) <= static_cast<double>(max_way_sweeps);
  }
  static constexpr std::size_t max_way_sweeps = 1000;

  // may p stay at rest until q's time (the pieces leaving between them miss it) and leave with
  // q then, by a straight move or q's moves? If so, q takes that way.
  template <class Late>
  bool wait_for(std::size_t p, std::size_t q, const Late& late)
  {
    if(m_straight.empty()) return false;
    const std::size_t w = straight_way(q, p, late);
    const bool own = w == m_straight.size();
    if(own && (late() || !short_way(p, q) || !sweeps_free(p, m_moves[q], q, p) || !ends_beyond_the_same_side(p, q, m_total[q]))) return false;
    for(std::size_t r = p + 1; r < q; ++r) {
      if(m_gone[r] || !CGAL::do_overlap(way_of(r, false).box, m_piece_box[p])) continue;
      for(const auto& [swept, b] : way_of(r, true).sweeps) {
        std::vector<Enclosure> es; // (made once a box overlaps)
        for(std::size_t j = 0; j < m_parts[p].size(); ++j)
          if(CGAL::do_overlap(b, m_boxes[p][j]) && !disjoint(swept, es, p, j)) return false;
      }
    }
    if(!own) take_way(q, m_straight[w].moves, m_straight[w].exact, m_straight[w].exact[0]);
    return true;
  }

  // is q still there and touching p (boxes first)?
  bool touching(std::size_t p, std::size_t q) const
  {
    return !m_gone[q] && CGAL::do_overlap(m_piece_box[p], m_piece_box[q]) && touch(p, q);
  }

  // (a pair without an escape path is not tried again until p or q changes)
  bool escape_tried(std::size_t p, std::size_t q) const
  {
    auto tried = m_escape_tried.find({p, q});
    return tried != m_escape_tried.end() && tried->second == std::make_pair(m_version[p], m_version[q]);
  }

  // the escape path of the union of p and q among A (escape_moves_among_atomic()), if any
  std::optional<std::vector<typename K::Vector_2>> union_way(std::size_t p, std::size_t q) const
  {
    std::vector<CGAL::Polygon_2<K>> parts = m_plan.pieces[p].parts;
    parts.insert(parts.end(), m_plan.pieces[q].parts.begin(), m_plan.pieces[q].parts.end());
    auto way = escape_moves_among_atomic(escape_obstacle(parts), m_atomic_parts, parts, m_plan.box, m_step);
    if(!way || !*way || (*way)->empty()) return std::nullopt;
    return std::move(**way);
  }

  // union_way(p, q), looked for with those of the next pairs of p the pass will try (up to
  // `m_threads` of them, on as many threads) while p and they stay as they are
  template <class Late>
  std::optional<std::vector<typename K::Vector_2>> union_way_ahead(std::size_t p, std::size_t q, const Late& late)
  {
    const auto known = m_ahead.find(q);
    if(m_ahead_piece != p || m_ahead_version != m_version[p] || known == m_ahead.end() || known->second.first != m_version[q]) {
      m_ahead.clear();
      m_ahead_piece = p;
      m_ahead_version = m_version[p];
      std::vector<std::size_t> batch{q};
      for(std::size_t r = q + 1; r < n && batch.size() < m_threads; ++r)
        if(touching(p, r) && !escape_tried(p, r)) batch.push_back(r);
      std::vector<std::optional<std::vector<typename K::Vector_2>>> ways(batch.size());
      for_each_index(batch.size(), m_threads, (std::chrono::steady_clock::time_point::max)(), "merging", [&](std::size_t i, std::size_t) {
        if(!late()) ways[i] = union_way(p, batch[i]);
      });
      for(std::size_t i = 0; i < batch.size(); ++i) m_ahead[batch[i]] = {m_version[batch[i]], std::move(ways[i])};
    }
    return m_ahead[q].second;
  }

  // may p and q leave together at p's time along the escape path of their union among A alone
  // (escape_moves_among_atomic(): A's sum with the union's outline), if the sweeps of both
  // along it miss A and every piece present then and both end beyond one side of the box? If
  // so, p takes it.
  template <class Late>
  bool escape_together(std::size_t p, std::size_t q, const Late& late)
  {
    if(!m_escape || late()) return false;
    if(m_atomic_parts.empty()) {
      m_atomic_parts = merged_convex_parts(m_plan.atomic);
      m_step = snap_step(m_plan.box);
      if(!m_atomic_parts.empty()) m_inside_a = vertex_centroid(m_atomic_parts.front()); // (inside A's first convex part)
    }
    const auto way = union_way_ahead(p, q, late);
    if(!way || late()) return false;
    CGAL::Cartesian_converter<K, EK> to_exact;
    std::vector<Vector> exact;
    Vector total = CGAL::NULL_VECTOR;
    for(const auto& m : *way) {
      exact.push_back(to_exact(m));
      total = total + exact.back();
    }
    if(!sweeps_free(p, exact, p, q) || !sweeps_free(q, exact, p, q) || !ends_beyond_the_same_side(p, q, total)) return false;
    take_way(p, *way, std::move(exact), total);
    return true;
  }

  // the polygon among which the piece with the convex parts `parts` looks for its escape path:
  // A; with an escape outline A' (containing A), the region of A' less the piece that holds A
  // (a point inside A's first convex part) if it has no holes: it contains A, not the piece, and
  // has few more vertices than A'. The path's moves are checked against A's parts all the same.
  CGAL::Polygon_2<K> escape_obstacle(const std::vector<CGAL::Polygon_2<K>>& parts) const
  {
    if(!m_outline || m_atomic_parts.empty()) return m_plan.atomic;
    std::vector<CGAL::Polygon_2<K>> ccw = parts;
    for(auto& c : ccw)
      if(c.orientation() == CGAL::CLOCKWISE) c.reverse_orientation();
    CGAL::Polygon_set_2<K> piece, h(*m_outline);
    piece.join(ccw.begin(), ccw.end());
    h.difference(piece);
    std::vector<CGAL::Polygon_with_holes_2<K>> regions;
    h.polygons_with_holes(std::back_inserter(regions));
    // (a hole: part of the piece inside A', in a gap the outline bridges, which no path among A'
    // leaves; then A itself)
    for(const auto& r : regions)
      if(!r.is_unbounded() && r.outer_boundary().bounded_side(m_inside_a) == CGAL::ON_BOUNDED_SIDE && r.number_of_holes() == 0) return r.outer_boundary();
    return m_plan.atomic;
  }

  // the first straight way by which `first` and `second` may leave together at `first`'s time
  // (m_straight.size() if none)
  template <class Late>
  std::size_t straight_way(std::size_t first, std::size_t second, const Late& late)
  {
    for(std::size_t w = 0; w < m_straight.size(); ++w) {
      if(late()) break;
      if(straight_free(first, first, second, w) && straight_free(second, first, second, w) && ends_beyond_the_same_side(first, second, m_straight[w].exact[0]))
        return w;
    }
    return m_straight.size();
  }

  void take_way(std::size_t k, std::vector<typename K::Vector_2> moves, std::vector<Vector> exact, const Vector& total)
  {
    m_kmoves[k] = std::move(moves);
    m_moves[k] = std::move(exact);
    m_total[k] = total;
    m_ways[k].boxed = m_ways[k].swept = false;
    ++m_version[k];
  }

  // the box of piece r's sweeps along its moves, from its parts' exact extremes, and, if
  // `sweeps`, the sweeps with their boxes (made when asked, again once r's parts or moves changed)
  struct Swept_way
  {
    bool boxed = false, swept = false;
    CGAL::Bbox_2 box;
    std::vector<std::pair<Ring, CGAL::Bbox_2>> sweeps;
  };
  const Swept_way& way_of(std::size_t r, bool sweeps)
  {
    typedef typename EK::FT EFT;
    typedef typename EK::Point_2 EPoint;
    Swept_way& w = m_ways[r];
    if(!w.boxed) {
      w = Swept_way();
      w.boxed = true;
      const EPoint& v0 = m_parts[r].front().front();
      EFT x0 = v0.x(), x1 = v0.x(), y0 = v0.y(), y1 = v0.y();
      for(const Ring& part : m_parts[r])
        for(const EPoint& x : part) {
          x0 = (CGAL::min)(x0, x.x()), x1 = (CGAL::max)(x1, x.x());
          y0 = (CGAL::min)(y0, x.y()), y1 = (CGAL::max)(y1, x.y());
        }
      EFT lx = 0, hx = 0, ly = 0, hy = 0; // the extremes of the offsets along the way
      Vector offset = CGAL::NULL_VECTOR;
      for(const Vector& v : m_moves[r]) {
        offset = offset + v;
        lx = (CGAL::min)(lx, offset.x()), hx = (CGAL::max)(hx, offset.x());
        ly = (CGAL::min)(ly, offset.y()), hy = (CGAL::max)(hy, offset.y());
      }
      w.box = EPoint(x0 + lx, y0 + ly).bbox() + EPoint(x1 + hx, y1 + hy).bbox();
    }
    if(sweeps && !w.swept) {
      w.swept = true;
      Vector offset = CGAL::NULL_VECTOR;
      for(const Vector& v : m_moves[r]) {
        for(const Ring& part : m_parts[r]) {
          Ring at = part;
          for(auto& x : at) x = x + offset;
          Ring swept = swept_hull<EK>(at, v);
          const CGAL::Bbox_2 b = bbox_of<EK>(swept);
          w.sweeps.emplace_back(std::move(swept), b);
        }
        offset = offset + v;
      }
    }
    return w;
  }

  // do the sweeps along the straight way w of the pieces merged into k miss A and every piece
  // present at p's time other than p and q?
  bool straight_free(std::size_t k, std::size_t p, std::size_t q, std::size_t w)
  {
    for(std::size_t x : m_made_of[k])
      if(meets_a(x, w)) return false;
    // (each piece of the input remembers the last piece of the input its sweep met: often
    // still present)
    auto present = [&](std::size_t r) { return r != n && m_root[r] > p && m_root[r] != q; };
    for(std::size_t x : m_made_of[k])
      if(present(m_blocker[x][w])) return false;
    for(std::size_t x : m_made_of[k])
      for(std::size_t i = 0; i < m_own_parts[x]; ++i) {
        const Ring sweep = swept_hull<EK>(m_parts[x][i], m_straight[w].exact[0]);
        const CGAL::Bbox_2 b = bbox_of<EK>(sweep);
        const Sweep_strip<EK> strip(m_parts[x][i], m_straight[w].exact[0]);
        std::vector<Enclosure> es; // (made once a box overlaps)
        for(std::size_t r = p + 1; r < n; ++r) {
          if(r == q || m_gone[r] || !CGAL::do_overlap(b, m_piece_box[r]) || strip.misses(m_piece_box[r])) continue;
          for(std::size_t j = 0; j < m_parts[r].size(); ++j)
            if(CGAL::do_overlap(b, m_boxes[r][j]) && !strip.misses(m_boxes[r][j]) && !disjoint(sweep, es, r, j)) {
              m_blocker[x][w] = m_owner[r][j];
              return false;
            }
        }
      }
    return true;
  }

  // does the sweep of piece x of the input along the straight way w, from where x lies, meet A?
  // (decided once)
  bool meets_a(std::size_t x, std::size_t w)
  {
    signed char& s = m_meets_a[x][w];
    if(s < 0) {
      s = 0;
      for(std::size_t i = 0; i < m_own_parts[x] && s == 0; ++i) {
        const Sweep_strip<EK> strip(m_parts[x][i], m_straight[w].exact[0]);
        if(m_a_triangles.meets(swept_hull<EK>(m_parts[x][i], m_straight[w].exact[0]), [&](const CGAL::Bbox_2& b) { return strip.misses(b); })) s = 1;
      }
    }
    return s == 1;
  }

  // do the sweeps of piece k's parts along `moves` miss A and every piece present at p's time
  // other than p and q?
  bool sweeps_free(std::size_t k, const std::vector<Vector>& moves, std::size_t p, std::size_t q) const
  {
    Vector offset = CGAL::NULL_VECTOR;
    for(const Vector& v : moves) {
      for(const Ring& part : m_parts[k]) {
        Ring at = part;
        for(auto& x : at) x = x + offset;
        const Ring sweep = swept_hull<EK>(at, v);
        if(m_a_triangles.meets(sweep)) return false;
        const CGAL::Bbox_2 b = bbox_of<EK>(sweep);
        std::vector<Enclosure> es; // (made once a box overlaps)
        for(std::size_t r = p + 1; r < n; ++r) {
          if(r == q || m_gone[r] || !CGAL::do_overlap(b, m_piece_box[r])) continue;
          for(std::size_t j = 0; j < m_parts[r].size(); ++j)
            if(CGAL::do_overlap(b, m_boxes[r][j]) && !disjoint(sweep, es, r, j)) return false;
        }
      }
      offset = offset + v;
    }
    return true;
  }

  // do the interiors of `sweep` (its vertices' enclosures in `es`, made here if empty) and of
  // part j of piece r miss each other?
  bool disjoint(const Ring& sweep, std::vector<Enclosure>& es, std::size_t r, std::size_t j) const
  {
    if(es.empty()) es = enclosures<EK>(sweep);
    return interiors_disjoint<EK>(sweep, es, m_parts[r][j], m_enclosed[r][j]);
  }

  // do p and q, moved by `offset`, lie beyond one same side of the box?
  bool ends_beyond_the_same_side(std::size_t p, std::size_t q, const Vector& offset) const
  {
    CGAL::Cartesian_converter<K, EK> to_exact;
    const CGAL::Iso_rectangle_2<EK> box(to_exact(m_plan.box.min()), to_exact(m_plan.box.max()));
    unsigned sides = 15;
    for(std::size_t k : {p, q})
      for(const Ring& part : m_parts[k])
        for(const auto& x : part) sides &= box_sides_of<EK>(x + offset, box);
    return sides != 0;
  }

  // do p and q touch along a segment of positive length (two of their convex parts share one)?
  bool touch(std::size_t p, std::size_t q) const
  {
    for(std::size_t i = 0; i < m_parts[p].size(); ++i)
      for(std::size_t j = 0; j < m_parts[q].size(); ++j)
        if(CGAL::do_overlap(m_boxes[p][i], m_boxes[q][j]) && share_a_segment<EK>(m_parts[p][i], m_parts[q][j])) return true;
    return false;
  }

  // q into p (q's parts stay in m_plan too, its own first: for regions_joined())
  void merge(std::size_t p, std::size_t q)
  {
    auto& parts = m_plan.pieces[p].parts;
    parts.insert(parts.end(), m_plan.pieces[q].parts.begin(), m_plan.pieces[q].parts.end());
    for(std::size_t j = 0; j < m_parts[q].size(); ++j) {
      m_parts[p].push_back(m_parts[q][j]);
      m_boxes[p].push_back(m_boxes[q][j]);
      m_enclosed[p].push_back(m_enclosed[q][j]);
      m_owner[p].push_back(m_owner[q][j]);
    }
    m_piece_box[p] += m_piece_box[q];
    m_ways[p].boxed = m_ways[p].swept = false;
    ++m_version[p];
    for(std::size_t x : m_made_of[q]) m_root[x] = p;
    m_made_of[p].insert(m_made_of[p].end(), m_made_of[q].begin(), m_made_of[q].end());
    m_gone[q] = true;
    ++m_merges;
  }

  Plan_2<K>& m_plan;
  const std::size_t n;
  std::vector<std::vector<std::size_t>> m_made_of;
  std::vector<std::vector<Vector>> m_moves;  // per piece
  std::vector<std::vector<typename K::Vector_2>> m_kmoves; // the same in the input kernel
  std::vector<Way> m_straight;               // the straight moves out of the box
  std::vector<std::vector<Ring>> m_parts;    // per piece, in the exact kernel
  std::vector<std::vector<CGAL::Bbox_2>> m_boxes;
  std::vector<std::vector<std::vector<Enclosure>>> m_enclosed; // per piece and part: its vertices' enclosures
  std::vector<CGAL::Bbox_2> m_piece_box;
  Boxed<EK> m_a_triangles;
  std::vector<bool> m_gone;                  // merged into an earlier piece
  std::size_t m_merges = 0;
  std::vector<Vector> m_total;               // the sum of each piece's moves
  std::vector<std::size_t> m_own_parts;      // per piece of the input: its parts, the first of m_parts
  std::vector<std::vector<std::size_t>> m_blocker; // per piece of the input and straight way: the last piece of the input its sweep met (n: none)
  std::vector<std::size_t> m_root;           // per piece of the input: the piece it is merged into (or itself)
  std::vector<std::vector<std::size_t>> m_owner; // per piece and part: the piece of the input it came from
  std::vector<std::vector<signed char>> m_meets_a; // per piece of the input and straight way: meets_a(), -1 unknown
  std::vector<Swept_way> m_ways;             // per piece
  std::vector<std::size_t> m_version;        // per piece: how often its parts or moves changed
  std::map<std::pair<std::size_t, std::size_t>, std::pair<std::size_t, std::size_t>> m_tried; // pairs without a new way, at their versions
  std::map<std::pair<std::size_t, std::size_t>, std::pair<std::size_t, std::size_t>> m_escape_tried; // pairs without an escape path, at their versions
  bool m_escape;                             // escape_together() asked
  std::size_t m_threads;                     // union_way_ahead()'s batch
  // per q: its version and union_way(m_ahead_piece, q), m_ahead_piece at m_ahead_version
  std::map<std::size_t, std::pair<std::size_t, std::optional<std::vector<typename K::Vector_2>>>> m_ahead;
  std::size_t m_ahead_piece = static_cast<std::size_t>(-1), m_ahead_version = 0;
  std::vector<CGAL::Polygon_2<K>> m_atomic_parts; // A in convex parts (once escape_together() asks)
  std::optional<CGAL::Polygon_2<K>> m_outline; // the escape outline, counter-clockwise
  typename K::Point_2 m_inside_a;             // a point inside A (once escape_together() asks)
  typename K::FT m_step;                     // snap_step() of the box
};

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
Merges pieces of `plan` (\ref secDPMerging): a piece Q is merged into an earlier piece P it
touches along a boundary of positive length (their union has fewer connected regions than the
two) when Q can make P's moves with P, at P's time: the sweeps of Q's parts along P's moves miss
A and every piece still present then (the later ones, at their places). That is what the
verifier checks for the merged piece; the other pieces only lose an obstacle (Q leaves earlier).
When Q cannot, P and Q still merge if together they can leave by a new way: at P's time by one
straight move along one of `directions` (scaled to leave the box) or by Q's moves (the sweeps of
both pieces' parts miss A and every piece still present, and both end beyond the same box side;
the pieces between P and Q only lose an obstacle); or at Q's time, P waiting at rest, if no
piece that moves between P's and Q's times sweeps through P; or, with `escape_paths`, at P's time
along the escape path of their union among A alone (the configuration-space obstacle of the
union's outline, \ref secDPCellEscapes), if the sweeps of both pieces' parts along it miss A and
every piece still present and both end beyond the same box side; given `escape_outline`, a
simple polygon containing A of fewer vertices (an outer simplification, \ref secDPSimplified),
in the plan's box, that path is looked for among the region of the outline less the union that holds A instead of
A itself (unless that region has holes, part of the union inside the outline: then among A; a sum of far fewer vertices; the path's moves are checked against A all the same, so
an outline that does not contain A costs merges, never validity). None of the other pieces moves
differently. Q's moves are tried only when P's parts times Q's moves make at most 1,000 sweeps.
Without `directions` and `escape_paths` (the defaults) only the first kind of merge is made. Greedy, in plan order,
in passes until one merges nothing; escape paths (each a Minkowski sum) only in a pass of their
own once the other ways merge nothing, and again after any pass that merged. Requires each piece's moves to be consecutive in the plan, in
the order of the pieces (as the planners make them); otherwise nothing is merged. Returns, per
piece of the merged plan, the pieces of the input it is made of (the first one: its place in
the order, and its moves unless it took a new way); adds to `regions_fewer`, if given, how many connected regions of
material the merges joined. No piece is merged into after `deadline` (the merges made by then
stand, each valid on its own; `*stopped`, if given, is set). On `threads` threads (0: the
hardware's) the escape paths of a piece's next pairs are looked for at once; the merges are the
same on any number of threads.
*/
template <class K>
std::vector<std::vector<std::size_t>> merge_pieces_2(Plan_2<K>& plan, std::size_t* regions_fewer = nullptr,
                                                     std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)(),
                                                     bool* stopped = nullptr, const std::vector<typename K::Vector_2>& directions = {},
                                                     bool escape_paths = false, const CGAL::Polygon_2<K>* escape_outline = nullptr,
                                                     std::size_t threads = 1)
{
  internal::Piece_merger<K> merger(plan, directions, escape_paths, escape_outline, threads);
  if(!merger.read_moves()) return merger.unmerged();
  merger.set_up();
  // passes until one merges nothing; then, with `escape_paths`, a pass by escape paths, and
  // again, until that merges nothing either
  for(bool escapes = false;;) {
    const std::size_t before = merger.merges();
    if(!merger.merge_all(deadline, escapes)) {
      if(stopped) *stopped = true;
      break;
    }
    if(merger.merges() != before) escapes = false;
    else if(escape_paths && !escapes) escapes = true;
    else break;
  }
  if(regions_fewer) *regions_fewer += merger.regions_joined();
  return merger.result();
}

namespace internal {

// `parts` (of one piece: interiors disjoint) as the convex parts of the regions of their union
// (convex_parts_of()) where those are fewer (grouped grid cells: a piece of hundreds of cells
// is a polygon of tens of vertices) and cover the same area, exactly: the same material, fewer
// sweeps to test
template <class K>
void coarsen_parts(std::vector<CGAL::Polygon_2<K>>& parts)
{
  if(parts.size() <= 8) return;
  std::vector<CGAL::Polygon_2<K>> ccw = parts;
  typename K::FT area = 0;
  for(auto& c : ccw) {
    if(c.orientation() == CGAL::CLOCKWISE) c.reverse_orientation();
    area += c.area();
  }
  CGAL::Polygon_set_2<K> u;
  u.join(ccw.begin(), ccw.end());
  std::vector<CGAL::Polygon_with_holes_2<K>> regions;
  u.polygons_with_holes(std::back_inserter(regions));
  std::vector<CGAL::Polygon_2<K>> fewer;
  typename K::FT fewer_area = 0;
  for(const auto& r : regions)
    for(auto& c : convex_parts_of(r)) {
      fewer_area += CGAL::abs(c.area());
      fewer.push_back(std::move(c));
    }
  if(fewer.size() < parts.size() && fewer_area == area) parts = std::move(fewer);
}

// merging on a plan of the planner (if small enough; escape paths among `escape_outline` if
// given, see merge_pieces_2(); each piece's parts coarsened first), its counts kept exact: the merged grid
// components leave the component lists, the regions fewer beyond them go to `merged_regions`.
// Once per plan (`out.merged`).
template <class K>
void merged(Upper_bound_2<K>& out, const Upper_bound_options<K>& options, const CGAL::Polygon_2<K>* escape_outline = nullptr)
{
  if(out.merged) return;
  out.merged = true;
  if(out.plan.pieces.size() > options.max_merge_pieces || out.plan.pieces.size() < 2) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<bool> merged_away(out.plan.pieces.size(), false);
  std::size_t fewer = 0;
  bool stopped = false;
  // (new ways: the 16 fixed directions of default_peel_directions(), its first ones; those
  // from A's edges made merging up to ten times slower for one merge more, on gecko and canada)
  std::vector<typename K::Vector_2> directions = default_peel_directions(out.plan.atomic);
  directions.resize((std::min)(directions.size(), std::size_t(16)));
  for_each_index(out.plan.pieces.size(), options.threads, (std::chrono::steady_clock::time_point::max)(), "merging",
                 [&](std::size_t i, std::size_t) { coarsen_parts(out.plan.pieces[i].parts); });
  const auto made_of = merge_pieces_2(out.plan, &fewer, options.deadline, &stopped, directions, true, escape_outline, options.threads);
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

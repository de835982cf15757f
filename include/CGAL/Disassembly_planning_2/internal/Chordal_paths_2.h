// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_CHORDAL_PATHS_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_CHORDAL_PATHS_2_H

// Paths along the middle of the corridors of box - A, and A's shadow along a path near a cell,
// for the path stage (Path_plan_2.h).

#include <CGAL/Disassembly_planning_2/Convex_decomposition_2.h>
#include <CGAL/Disassembly_planning_2/internal/Planning_geometry_2.h>

#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {
namespace internal {

// A's shadow along `moves` (`path_shadow_2()`) within `window`: the sweeps of A's convex parts
// `atomic_parts` (the convex hulls of their placements before and after each move) whose boxes
// meet the window's; what lies in the window outside them follows the path
template <class K>
CGAL::Polygon_set_2<K> windowed_path_shadow(const std::vector<CGAL::Polygon_2<K>>& atomic_parts, const std::vector<typename K::Vector_2>& moves,
                                            const CGAL::Iso_rectangle_2<K>& window)
{
  const CGAL::Bbox_2 w = window.bbox();
  std::vector<CGAL::Polygon_2<K>> hulls;
  std::vector<Convex<K>> at;
  for(const auto& c : atomic_parts) at.emplace_back(c.vertices_begin(), c.vertices_end());
  for(const auto& m : moves)
    for(auto& c : at) {
      const Convex<K> h = swept_hull<K>(c, -m);
      if(CGAL::do_overlap(bbox_of<K>(h), w)) hulls.emplace_back(h.begin(), h.end());
      for(auto& q : c) q = q - m;
    }
  CGAL::Polygon_set_2<K> s;
  s.join(hulls.begin(), hulls.end());
  return s;
}

// Paths along the middle of the corridors of box - A: a constrained Delaunay triangulation of
// box - A, each face outside A with its neighbour one step nearer to the box's frame (breadth
// first, in faces, from the faces on the frame). The chordal path from a point runs through
// the midpoints of the edges it crosses on that way (the chordal axis: in a corridor each edge
// spans it from wall to wall), thinned where it keeps within an eighth of the local width,
// then straight out through the frame. Any path is sound (the path peel decides exactly what
// follows it); the middle of a corridor is where the most material does.
template <class K>
class Chordal_paths_2
{
  typedef typename K::FT FT;
  typedef typename K::Point_2 Point;
  typedef Decomposition_triangulation<K> T;
  typedef typename T::Face_handle Face_handle;
  static constexpr std::size_t none = T::none;

public:
  Chordal_paths_2(const CGAL::Polygon_2<K>& atomic, const CGAL::Iso_rectangle_2<K>& box) : m_box(box)
  {
    m_t.insert(atomic, {}, box);
    m_t.classify(atomic, {});
    const std::size_t n = m_t.faces.size();
    m_next.assign(n, none);
    m_frame_edge.assign(n, -1);
    std::vector<bool> seen(n, false);
    std::vector<std::size_t> queue;
    for(std::size_t k = 0; k < n; ++k)
      for(int i = 0; i < 3; ++i)
        if(m_t.cdt.is_infinite(m_t.faces[k]->neighbor(i))) {
          m_frame_edge[k] = i;
          if(!seen[k]) queue.push_back(k);
          seen[k] = true;
        }
    for(std::size_t q = 0; q < queue.size(); ++q) {
      const Face_handle f = m_t.faces[queue[q]];
      for(int i = 0; i < 3; ++i) {
        const Face_handle g = f->neighbor(i);
        if(m_t.cdt.is_infinite(g)) continue;
        const std::size_t gi = g->info().index;
        if(gi == none || seen[gi]) continue;
        seen[gi] = true;
        m_next[gi] = queue[q];
        queue.push_back(gi);
      }
    }
  }

  // The chordal path from `p` (a point of box - A), as points p, ..., a point beyond the box;
  // none if `p` lies in A or no way leads out
  std::optional<std::vector<Point>> from(const Point& p) const
  {
    const Face_handle f0 = m_t.cdt.locate(p);
    if(m_t.cdt.is_infinite(f0)) return std::nullopt;
    std::size_t k = f0->info().index;
    if(k == none || (m_next[k] == none && m_frame_edge[k] < 0)) return std::nullopt; // (not reached from the frame)
    std::vector<Point> pts{p};
    std::vector<FT> tol{0}; // per point: how far the thinned path may pass from it (squared)
    // the midpoint of edge i of `face`, with its tolerance: (an eighth of the edge's length)^2, on the frame 0
    auto crossing = [&](std::size_t face, int i, bool frame) {
      const Face_handle f = m_t.faces[face];
      const Point& u = f->vertex(T::CDT::ccw(i))->point();
      const Point& v = f->vertex(T::CDT::cw(i))->point();
      pts.push_back(CGAL::midpoint(u, v));
      tol.push_back(frame ? FT(0) : CGAL::squared_distance(u, v) / FT(64));
    };
    for(; m_next[k] != none; k = m_next[k]) {
      int i = 0;
      while(m_t.faces[k]->neighbor(i) != m_t.faces[m_next[k]]) ++i;
      crossing(k, i, false);
    }
    crossing(k, m_frame_edge[k], true);
    const Point out = pts.back();
    // straight out across the side of the frame `out` lies on
    const FT w = m_box.xmax() - m_box.xmin(), h = m_box.ymax() - m_box.ymin();
    typename K::Vector_2 d(0, 0);
    if(out.x() == m_box.xmin()) d = typename K::Vector_2(-w, 0);
    else if(out.x() == m_box.xmax()) d = typename K::Vector_2(w, 0);
    else if(out.y() == m_box.ymin()) d = typename K::Vector_2(0, -h);
    else d = typename K::Vector_2(0, h);
    pts.push_back(out + d);
    tol.push_back(0);
    std::vector<bool> keep(pts.size(), false);
    keep.front() = keep.back() = true;
    keep[pts.size() - 2] = true;
    thin(pts, tol, 0, pts.size() - 2, keep);
    std::vector<Point> out_pts;
    for(std::size_t j = 0; j < pts.size(); ++j)
      if(keep[j] && (out_pts.empty() || out_pts.back() != pts[j])) out_pts.push_back(pts[j]);
    return out_pts;
  }

private:
  // Douglas-Peucker between kept points i and j, exact: of the points between them (midpoints,
  // each with a positive tolerance) the one farthest beyond its tolerance, in the ratio of
  // squared distance to tolerance, is kept, recursively
  static void thin(const std::vector<Point>& pts, const std::vector<FT>& tol, std::size_t i, std::size_t j, std::vector<bool>& keep)
  {
    if(j <= i + 1) return;
    std::size_t best = j;
    FT bd = 0, bt = 1;
    for(std::size_t k = i + 1; k < j; ++k) {
      const FT d = pts[i] == pts[j] ? CGAL::squared_distance(pts[k], pts[i]) : CGAL::squared_distance(pts[k], typename K::Segment_2(pts[i], pts[j]));
      if(d > tol[k] && d * bt > bd * tol[k]) {
        best = k;
        bd = d;
        bt = tol[k];
      }
    }
    if(best == j) return;
    keep[best] = true;
    thin(pts, tol, i, best, keep);
    thin(pts, tol, best, j, keep);
  }

  T m_t;
  CGAL::Iso_rectangle_2<K> m_box;
  std::vector<std::size_t> m_next; // per face: the next one towards the frame, or none
  std::vector<int> m_frame_edge; // per face: its edge on the frame, or -1
};

} // namespace internal
} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_CHORDAL_PATHS_2_H

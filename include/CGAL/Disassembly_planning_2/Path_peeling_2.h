// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_PATH_PEELING_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_PATH_PEELING_2_H

#include <CGAL/Disassembly_planning_2/Peeling_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>

#include <CGAL/Iso_rectangle_2.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Disassembly_planning_2 {

/*!
\ingroup PkgDisassemblyPlanning2Ref
A path `moves` (translations executed one after another) whose last move is lengthened along
itself, if needed, so that any point of `box`, translated by the sum of the moves, lies in the
closed half-plane beyond a side of the box: whatever lies in the box and follows the path is
gone at its end (\ref secDPPathPeeling). The side is the one the last move heads for along its
larger coordinate; the last move is multiplied by the smallest power of two that does it (a
short factor: the coordinates of the shadows along the path stay short). Exact.
\throws Separation_lower_bound_2::Invalid_input if `moves` is empty or its last move is null.
*/
template <class K>
std::vector<typename K::Vector_2> lengthened_path_2(std::vector<typename K::Vector_2> moves, const CGAL::Iso_rectangle_2<K>& box)
{
  typedef typename K::FT FT;
  typedef typename K::Vector_2 Vector;
  if(moves.empty()) throw Separation_lower_bound_2::Invalid_input("a path needs a move");
  const Vector& v = moves.back();
  if(v == CGAL::NULL_VECTOR) throw Separation_lower_bound_2::Invalid_input("the last move of a path is null");
  Vector before = CGAL::NULL_VECTOR;
  for(std::size_t i = 0; i + 1 < moves.size(); ++i) before = before + moves[i];
  const bool along_x = CGAL::abs(v.x()) >= CGAL::abs(v.y());
  const FT vc = along_x ? v.x() : v.y();
  const FT side = along_x ? box.xmax() - box.xmin() : box.ymax() - box.ymin();
  const FT sense = vc > 0 ? FT(1) : FT(-1);
  // sense (before + mu v) reaches the side: every point of the box beyond it
  const FT mu = (side - sense * (along_x ? before.x() : before.y())) / (sense * vc);
  FT k = 1;
  while(k < mu) k *= 2;
  if(k > 1) moves.back() = v * k;
  return moves;
}

/*!
\ingroup PkgDisassemblyPlanning2Ref
A path peel (\ref secDPPathPeeling): the regions of the remaining material whose points all follow
the path `moves` without meeting the interior of A, largest first. A region moves as one piece
along the path once nothing else lies in its way (`path_sweep_is_free_2()`).
*/
template <class K>
struct Path_peel_2
{
  std::vector<typename K::Vector_2> moves;            ///< the path, executed in order
  std::vector<CGAL::Polygon_with_holes_2<K>> regions; ///< connected, largest first
  std::vector<typename K::FT> areas;                  ///< per region
};

/*!
\ingroup PkgDisassemblyPlanning2Ref
The path peel of `remaining` along `moves`: `remaining` minus `shadow`, the shadow of A along
the path (`path_shadow_2()` of A and `moves`), in its connected regions, largest first (then in
the order the polygon set lists them).
*/
template <class K>
Path_peel_2<K> path_peel_2(const CGAL::Polygon_set_2<K>& remaining, const CGAL::Polygon_set_2<K>& shadow,
                           const std::vector<typename K::Vector_2>& moves)
{
  Path_peel_2<K> peel;
  peel.moves = moves;
  CGAL::Polygon_set_2<K> free;
  free.difference(remaining, shadow); // (into the empty set: no copy of `remaining` first)
  std::vector<CGAL::Polygon_with_holes_2<K>> regions;
  free.polygons_with_holes(std::back_inserter(regions));
  std::vector<std::size_t> order(regions.size());
  std::vector<typename K::FT> areas;
  for(std::size_t r = 0; r < regions.size(); ++r) {
    order[r] = r;
    areas.push_back(internal::area_of(regions[r]));
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return areas[a] > areas[b]; });
  for(std::size_t r : order) {
    peel.regions.push_back(std::move(regions[r]));
    peel.areas.push_back(areas[r]);
  }
  return peel;
}

namespace internal {

// the indices of the convex polygons `others` (either orientation) whose interiors the piece
// with convex parts `parts` overlaps as it moves along `moves` (see path_sweep_is_free_2())
template <class K>
std::vector<std::size_t> path_blockers(const std::vector<CGAL::Polygon_2<K>>& parts, const std::vector<typename K::Vector_2>& moves,
                                       const std::vector<CGAL::Polygon_2<K>>& others)
{
  std::vector<Convex<K>> sweeps;
  CGAL::Bbox_2 all;
  for(const auto& p : parts) {
    const Convex<K> base = ccw_convex<K>(p);
    Convex<K> at = base;
    typename K::Vector_2 by = CGAL::NULL_VECTOR;
    for(const auto& m : moves) {
      sweeps.push_back(swept_hull<K>(at, m));
      all += bbox_of<K>(sweeps.back());
      by = by + m;
      at = translated<K>(base, by);
    }
  }
  std::vector<CGAL::Bbox_2> boxes;
  for(const auto& s : sweeps) boxes.push_back(bbox_of<K>(s));
  std::vector<std::size_t> out;
  for(std::size_t o = 0; o < others.size(); ++o) {
    const CGAL::Bbox_2 b = others[o].bbox();
    if(!CGAL::do_overlap(b, all)) continue;
    const Convex<K> c = ccw_convex<K>(others[o]);
    for(std::size_t s = 0; s < sweeps.size(); ++s)
      if(CGAL::do_overlap(b, boxes[s]) && !interiors_disjoint<K>(sweeps[s], c)) {
        out.push_back(o);
        break;
      }
  }
  return out;
}

} // namespace internal

/*!
\ingroup PkgDisassemblyPlanning2Ref
Does the piece with convex parts `parts`, moved along `moves` one after another, sweep past the
convex polygons `others` (the material still present, and A if asked) without overlapping any of
their interiors? Parts and others in either orientation. Exact: each part's sweep along each move
is the convex hull of its two placements.
*/
template <class K>
bool path_sweep_is_free_2(const std::vector<CGAL::Polygon_2<K>>& parts, const std::vector<typename K::Vector_2>& moves,
                          const std::vector<CGAL::Polygon_2<K>>& others)
{
  return internal::path_blockers(parts, moves, others).empty();
}

} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_PATH_PEELING_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_CONTACTS_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_CONTACTS_2_H

#include <CGAL/Separation_lower_bound_2/internal/boundary_incidence.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref

A one-dimensional part of the contact ∂A ∩ ∂B: the
maximal sub-segment of one edge of the atomic polygon A along which B lies
against A. Its endpoints are given by exact parameters along that edge
(0 at the edge's source vertex, 1 at its target vertex, A counter-clockwise).
*/
template <class K>
struct Contact_segment_2
{
  std::size_t edge;          ///< index i of the edge of A, from `A.vertex(i)` to `A.vertex(i+1)`
  typename K::FT t0;         ///< parameter of the start along the edge, `0 <= t0 < t1`
  typename K::FT t1;         ///< parameter of the end along the edge, `t1 <= 1`
  typename K::Segment_2 segment; ///< the contact segment, oriented like A
};

/*!
\ingroup PkgSeparationLowerBound2Ref

A point where B touches A without a contact segment through it (for example
a vertex of B touching an edge of A, or two polygons meeting at a vertex).
*/
template <class K>
struct Isolated_contact_2
{
  typename K::Point_2 point;         ///< where B touches A
  std::size_t edge;                  ///< an edge of A containing the point (for a vertex: the edge it starts)
  std::optional<std::size_t> vertex; ///< the vertex of A at the point, if any
};

/*!
\ingroup PkgSeparationLowerBound2Ref
All of ∂A ∩ ∂B: contact segments ordered along the
boundary of A, then isolated contact points.
*/
template <class K>
struct Contacts_2
{
  std::vector<Contact_segment_2<K>> segments; ///< ordered along the boundary of A
  std::vector<Isolated_contact_2<K>> points;  ///< where B touches A at a point only
  bool empty() const { return segments.empty() && points.empty(); } ///< no contact at all
};

namespace internal {

// Contacts from the incidences of B's edges with A's edges (A counter-clockwise, B's rings
// oriented with B's interior on their left). Call only once A and B are known not to overlap.
template <class K>
Contacts_2<K> contacts_from_incidences(const Ring<K>& a, const std::vector<std::vector<Incidence<K>>>& inc)
{
  typedef typename K::FT FT;
  const std::size_t n = a.size();
  Contacts_2<K> result;
  // merged overlap intervals per edge
  std::vector<std::vector<std::pair<FT, FT>>> intervals(n);
  for(std::size_t i = 0; i < n; ++i) {
    std::vector<std::pair<FT, FT>> iv;
    for(const Incidence<K>& x : inc[i])
      if(x.is_overlap) iv.push_back({x.t0, x.t1});
    std::sort(iv.begin(), iv.end());
    for(const auto& p : iv) {
      if(!intervals[i].empty() && !(intervals[i].back().second < p.first))
        intervals[i].back().second = (std::max)(intervals[i].back().second, p.second);
      else
        intervals[i].push_back(p);
    }
  }
  const auto edge = [&](std::size_t i) { return typename K::Segment_2(a[i], a[(i + 1) % n]); };
  for(std::size_t i = 0; i < n; ++i)
    for(const auto& p : intervals[i])
      result.segments.push_back(Contact_segment_2<K>{i, p.first, p.second,
        typename K::Segment_2(point_at<K>(edge(i), p.first), point_at<K>(edge(i), p.second))});

  auto covered = [&](std::size_t i, const FT& t) {
    for(const auto& p : intervals[i])
      if(!(t < p.first) && !(p.second < t)) return true;
    return false;
  };
  std::vector<bool> vertex_done(n, false);
  for(std::size_t i = 0; i < n; ++i) {
    std::vector<FT> ts;
    for(const Incidence<K>& x : inc[i])
      if(!x.is_overlap) ts.push_back(x.t0);
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    for(const FT& t : ts) {
      if(covered(i, t)) continue;
      if(t == FT(0) || t == FT(1)) {
        const std::size_t v = (t == FT(0)) ? i : (i + 1) % n;
        const std::size_t prev = (v + n - 1) % n;
        if(vertex_done[v] || covered(prev, FT(1)) || covered(v, FT(0))) continue;
        vertex_done[v] = true;
        result.points.push_back(Isolated_contact_2<K>{a[v], v, v});
      } else {
        result.points.push_back(Isolated_contact_2<K>{point_at<K>(edge(i), t), i, std::nullopt});
      }
    }
  }
  return result;
}

} // namespace internal
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_CONTACTS_2_H

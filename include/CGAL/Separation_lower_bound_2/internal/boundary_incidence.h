// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BOUNDARY_INCIDENCE_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BOUNDARY_INCIDENCE_H

#include <CGAL/Separation_lower_bound_2/internal/segment_pairs.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/intersections.h>
#include <CGAL/number_utils.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <boost/variant/get.hpp>

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace internal {

// A ring is a cyclic sequence of points; its edge i goes from ring[i] to ring[i+1].
template <class K>
using Ring = std::vector<typename K::Point_2>;

template <class K>
std::string approx_point_string(const typename K::Point_2& p)
{
  std::ostringstream os;
  os.precision(8);
  os << "(" << CGAL::to_double(p.x()) << ", " << CGAL::to_double(p.y()) << ")";
  return os.str();
}

template <class K>
std::vector<typename K::Segment_2> ring_edges(const Ring<K>& ring)
{
  std::vector<typename K::Segment_2> edges;
  edges.reserve(ring.size());
  for(std::size_t i = 0; i < ring.size(); ++i)
    edges.push_back(typename K::Segment_2(ring[i], ring[(i + 1) % ring.size()]));
  return edges;
}

// Parameter of point p (known to lie on the line of s) along s: 0 at the source, 1 at the target.
template <class K>
typename K::FT parameter_on(const typename K::Segment_2& s, const typename K::Point_2& p)
{
  const typename K::Vector_2 d = s.target() - s.source();
  return ((p - s.source()) * d) / d.squared_length();
}

// How the edges of another boundary meet one edge: a single point at parameter t0 (= t1),
// or a collinear overlap [t0, t1] with t0 < t1 along an edge running in the same or the
// opposite direction.
template <class K>
struct Incidence
{
  typename K::FT t0, t1;
  bool is_overlap;
  bool same_direction; // meaningful for overlaps
  std::size_t other_edge;
};

// For every edge of `edges`, the incidences of the segments `others` with it.
template <class K>
std::vector<std::vector<Incidence<K>>>
incidences(const std::vector<typename K::Segment_2>& edges, const std::vector<typename K::Segment_2>& others)
{
  typedef typename K::Point_2 Point_2;
  typedef typename K::Segment_2 Segment_2;
  typedef typename K::FT FT;
  std::vector<std::vector<Incidence<K>>> result(edges.size());
  for_each_box_overlap(edges, others, [&](std::size_t i, std::size_t j) {
    const Segment_2& e = edges[i];
    const Segment_2& o = others[j];
    if(!CGAL::do_intersect(e, o)) return;
    auto inter = CGAL::intersection(e, o);
    if(!inter) return;
    if(const Point_2* p = boost::get<Point_2>(&*inter)) {
      FT t = parameter_on<K>(e, *p);
      result[i].push_back(Incidence<K>{t, t, false, false, j});
    } else if(const Segment_2* s = boost::get<Segment_2>(&*inter)) {
      FT ta = parameter_on<K>(e, s->source()), tb = parameter_on<K>(e, s->target());
      if(tb < ta) std::swap(ta, tb);
      const bool same = ((o.target() - o.source()) * (e.target() - e.source())) > 0;
      result[i].push_back(Incidence<K>{ta, tb, ta != tb, same, j});
    }
  });
  return result;
}

// The pieces an edge is cut into by its incidences: consecutive parameters
// 0 = u_0 < u_1 < ... < u_m = 1 (every incidence end is one of them).
template <class K>
std::vector<typename K::FT> split_parameters(const std::vector<Incidence<K>>& inc)
{
  typedef typename K::FT FT;
  std::vector<FT> u{FT(0), FT(1)};
  for(const Incidence<K>& x : inc) { u.push_back(x.t0); u.push_back(x.t1); }
  std::sort(u.begin(), u.end());
  u.erase(std::unique(u.begin(), u.end()), u.end());
  return u;
}

template <class K>
typename K::Point_2 point_at(const typename K::Segment_2& s, const typename K::FT& t)
{
  return s.source() + (s.target() - s.source()) * t;
}

// Position of p with respect to a region given by an outer ring and holes.
template <class K>
CGAL::Bounded_side region_side(const typename K::Point_2& p, const Ring<K>& outer, const std::vector<Ring<K>>& holes)
{
  K k;
  CGAL::Bounded_side s = CGAL::bounded_side_2(outer.begin(), outer.end(), p, k);
  if(s != CGAL::ON_BOUNDED_SIDE) return s;
  for(const Ring<K>& h : holes) {
    CGAL::Bounded_side sh = CGAL::bounded_side_2(h.begin(), h.end(), p, k);
    if(sh == CGAL::ON_BOUNDARY) return CGAL::ON_BOUNDARY;
    if(sh == CGAL::ON_BOUNDED_SIDE) return CGAL::ON_UNBOUNDED_SIDE;
  }
  return CGAL::ON_BOUNDED_SIDE;
}

} // namespace internal
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_BOUNDARY_INCIDENCE_H

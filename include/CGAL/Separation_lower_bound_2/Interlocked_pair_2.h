// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERLOCKED_PAIR_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERLOCKED_PAIR_2_H

#include <CGAL/Separation_lower_bound_2/Contacts_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/internal/boundary_incidence.h>
#include <CGAL/Separation_lower_bound_2/internal/ring_checks.h>

#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref

The input of both packages: an *atomic* simple polygon A, which may not be cut,
and a *divisible* polygon with holes B, which may be cut, with disjoint
interiors and touching along (part of) the boundary of A.

Construction validates and normalises: repeated consecutive vertices (and a
closing vertex equal to the first) are removed; collinear consecutive vertices
are kept (each edge is sampled on its own, and a vertex between collinear edges
counts as an *edge point*); A and the outer ring of B are made
counter-clockwise, the holes of B clockwise (CGAL's convention). Every problem
is reported by throwing `Invalid_input` with a one-line message.

\tparam K a CGAL kernel; exact constructions (`Exact_predicates_exact_constructions_kernel`)
are needed for exact results.
*/
template <class K>
class Interlocked_pair_2
{
public:
  typedef K Kernel;                                     ///< the kernel
  typedef typename K::FT FT;                            ///< its field type
  typedef typename K::Point_2 Point_2;                  ///< its point type
  typedef typename K::Segment_2 Segment_2;              ///< its segment type
  typedef CGAL::Polygon_2<K> Polygon_2;                 ///< A's type
  typedef CGAL::Polygon_with_holes_2<K> Polygon_with_holes_2; ///< B's type

  /// The relative margin used when B is not given: the box side is
  /// `(1 + 2 * margin)` times the larger side of A's bounding box.
  static FT default_margin() { return FT(1) / FT(10); }

  /*!
  A frozen in a block: B is the axis-aligned square box around A, minus A.
  The square is centred on the bounding box of A; its side is
  `(1 + 2 * margin)` times the larger side of that bounding box.
  \throws Invalid_input if A is not a valid simple polygon or `margin <= 0`.
  */
  explicit Interlocked_pair_2(const Polygon_2& atomic, const FT& margin = default_margin())
  {
    m_atomic = normalised_atomic(atomic);
    if(!(margin > 0)) throw Invalid_input("the box margin must be positive");
    const FT xmin = extreme(0, false), xmax = extreme(0, true), ymin = extreme(1, false), ymax = extreme(1, true);
    const FT side = (std::max)(xmax - xmin, ymax - ymin);
    const FT half = side * (FT(1) + FT(2) * margin) / FT(2);
    const FT cx = (xmin + xmax) / FT(2), cy = (ymin + ymax) / FT(2);
    Polygon_2 box;
    box.push_back(Point_2(cx - half, cy - half));
    box.push_back(Point_2(cx + half, cy - half));
    box.push_back(Point_2(cx + half, cy + half));
    box.push_back(Point_2(cx - half, cy + half));
    Polygon_2 hole = m_atomic;
    hole.reverse_orientation();
    m_divisible = Polygon_with_holes_2(box);
    m_divisible.add_hole(hole);
    m_default_divisible = true;
    m_margin = margin;
    compute_contacts_and_check();
  }

  /*!
  A and B given explicitly.
  \throws Invalid_input if a ring is not simple or has zero area, if B's holes are not
  disjoint from each other and from B's outer ring and inside it, if A and B overlap in
  area, or if B does not touch A.
  */
  Interlocked_pair_2(const Polygon_2& atomic, const Polygon_with_holes_2& divisible)
  {
    m_atomic = normalised_atomic(atomic);
    m_divisible = normalised_divisible(divisible);
    m_default_divisible = false;
    compute_contacts_and_check();
  }

  /// The atomic polygon A, counter-clockwise.
  const Polygon_2& atomic() const { return m_atomic; }
  /// The divisible region B: outer ring counter-clockwise, holes clockwise.
  const Polygon_with_holes_2& divisible() const { return m_divisible; }
  /// True when B was not given and is the square box around A minus A.
  bool has_default_divisible() const { return m_default_divisible; }
  /// The margin used to build the default B (meaningful when `has_default_divisible()`).
  const FT& margin() const { return m_margin; }
  /// ∂A ∩ ∂B: contact segments and isolated contact points.
  const Contacts_2<K>& contacts() const { return m_contacts; }

  /// Area of B (outer area minus the holes), exact.
  FT divisible_area() const
  {
    FT a = m_divisible.outer_boundary().area();
    for(auto h = m_divisible.holes_begin(); h != m_divisible.holes_end(); ++h) a += h->area(); // holes are CW: negative
    return a;
  }

private:
  typedef internal::Ring<K> Ring;

  FT extreme(int coord, bool max) const
  {
    FT best = m_atomic.vertex(0).cartesian(coord);
    for(const Point_2& p : m_atomic.vertices()) {
      const FT& c = p.cartesian(coord);
      if(max ? (best < c) : (c < best)) best = c;
    }
    return best;
  }

  static Ring ring_of(const Polygon_2& p) { return Ring(p.vertices_begin(), p.vertices_end()); }

  static Ring normalised_ring(const Polygon_2& p, const std::string& name, bool ccw)
  {
    Ring r = internal::remove_repeated_vertices<K>(ring_of(p));
    internal::check_simple_ring<K>(r, name);
    if(internal::is_counterclockwise<K>(r) != ccw) std::reverse(r.begin(), r.end());
    return r;
  }

  static Polygon_2 normalised_atomic(const Polygon_2& a)
  {
    Ring r = normalised_ring(a, "the atomic polygon A", true);
    return Polygon_2(r.begin(), r.end());
  }

  static Polygon_with_holes_2 normalised_divisible(const Polygon_with_holes_2& b)
  {
    Ring outer = normalised_ring(b.outer_boundary(), "the outer ring of B", true);
    std::vector<Ring> holes;
    std::size_t k = 0;
    for(auto h = b.holes_begin(); h != b.holes_end(); ++h, ++k)
      holes.push_back(normalised_ring(*h, "hole " + std::to_string(k + 1) + " of B", false));
    for(std::size_t i = 0; i < holes.size(); ++i) {
      const std::string name = "hole " + std::to_string(i + 1) + " of B";
      internal::check_disjoint_rings<K>(holes[i], name, outer, "the outer ring of B");
      if(internal::region_side<K>(holes[i][0], outer, {}) != CGAL::ON_BOUNDED_SIDE)
        throw Invalid_input(name + " lies outside the outer ring of B");
      for(std::size_t j = 0; j < i; ++j) {
        const std::string other = "hole " + std::to_string(j + 1) + " of B";
        internal::check_disjoint_rings<K>(holes[i], name, holes[j], other);
        if(internal::region_side<K>(holes[i][0], holes[j], {}) == CGAL::ON_BOUNDED_SIDE)
          throw Invalid_input(name + " lies inside " + other);
        if(internal::region_side<K>(holes[j][0], holes[i], {}) == CGAL::ON_BOUNDED_SIDE)
          throw Invalid_input(other + " lies inside " + name);
      }
    }
    Polygon_with_holes_2 result(Polygon_2(outer.begin(), outer.end()));
    for(const Ring& h : holes) result.add_hole(Polygon_2(h.begin(), h.end()));
    return result;
  }

  // Exact overlap test of the interiors, then the contacts. Every edge of one boundary is cut
  // at the points where the other boundary meets it; a piece off the other boundary lies wholly
  // inside or outside the other region (its midpoint tells), and a piece along the other
  // boundary has the other region on its inner side exactly when both edges run the same way.
  void compute_contacts_and_check()
  {
    const Ring a = ring_of(m_atomic);
    const Ring b_outer = ring_of(m_divisible.outer_boundary());
    std::vector<Ring> b_holes;
    for(auto h = m_divisible.holes_begin(); h != m_divisible.holes_end(); ++h) b_holes.push_back(ring_of(*h));
    std::vector<Segment_2> ea = internal::ring_edges<K>(a);
    std::vector<Segment_2> eb = internal::ring_edges<K>(b_outer);
    for(const Ring& h : b_holes) {
      std::vector<Segment_2> e = internal::ring_edges<K>(h);
      eb.insert(eb.end(), e.begin(), e.end());
    }
    const auto inc_a = internal::incidences<K>(ea, eb);
    const auto inc_b = internal::incidences<K>(eb, ea);
    const auto overlap_error = [](const Point_2& p) {
      return Invalid_input("A and B overlap in area (near " + internal::approx_point_string<K>(p) + ")");
    };
    auto check_side = [&](const std::vector<Segment_2>& edges,
                          const std::vector<std::vector<internal::Incidence<K>>>& inc,
                          const Ring& outer, const std::vector<Ring>& holes) {
      for(std::size_t i = 0; i < edges.size(); ++i) {
        const std::vector<FT> u = internal::split_parameters<K>(inc[i]);
        for(std::size_t k = 0; k + 1 < u.size(); ++k) {
          bool along = false;
          for(const internal::Incidence<K>& x : inc[i])
            if(x.is_overlap && !(u[k] < x.t0) && !(x.t1 < u[k + 1])) {
              along = true;
              if(x.same_direction) throw overlap_error(internal::point_at<K>(edges[i], (u[k] + u[k + 1]) / FT(2)));
            }
          if(along) continue;
          const Point_2 m = internal::point_at<K>(edges[i], (u[k] + u[k + 1]) / FT(2));
          if(internal::region_side<K>(m, outer, holes) == CGAL::ON_BOUNDED_SIDE) throw overlap_error(m);
        }
      }
    };
    check_side(ea, inc_a, b_outer, b_holes);
    check_side(eb, inc_b, a, {});
    m_contacts = internal::contacts_from_incidences<K>(a, inc_a);
    if(m_contacts.empty())
      throw Invalid_input("B does not touch A: the divisible part must be in contact with the atomic part");
  }

  Polygon_2 m_atomic;
  Polygon_with_holes_2 m_divisible;
  bool m_default_divisible = false;
  FT m_margin = default_margin();
  Contacts_2<K> m_contacts;
};

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERLOCKED_PAIR_2_H

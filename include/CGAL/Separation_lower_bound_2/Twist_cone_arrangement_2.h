// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_TWIST_CONE_ARRANGEMENT_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_TWIST_CONE_ARRANGEMENT_2_H

#include <CGAL/Separation_lower_bound_2/Contact_points_2.h>
#include <CGAL/Separation_lower_bound_2/Invalid_input.h>
#include <CGAL/Separation_lower_bound_2/Motion_2.h>
#include <CGAL/Separation_lower_bound_2/Normal_line_arrangement_2.h>
#include <CGAL/Separation_lower_bound_2/IO/exact_number_io.h>

#include <CGAL/Arr_curve_data_traits_2.h>
#include <CGAL/Arr_geodesic_arc_on_sphere_traits_2.h>
#include <CGAL/Arr_spherical_topology_traits_2.h>
#include <CGAL/Arrangement_on_surface_2.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref

The row of the constraint (p, n) in the twist view (\ref secSLBAlgebraic, the paper's M = N J):
a planar rigid velocity of B is the twist u = (vx, vy, w), under which p moves with
(vx - w p.y, vy + w p.x), so that n . (velocity of p) = m . u with

  m = (n.x, n.y, cross(p, n)) = (n.x, n.y, p.x n.y - p.y n.x).

The constraint is satisfied iff m . u >= 0; w > 0 is counter-clockwise. Exact.

The paper (Section II-B, Fig. 5) writes its rows for the motion of A with the angle
measured the other way: its (a, b, c) is our (n.x, n.y, -cross(p, n)) (tested).
*/
template <class K>
typename K::Vector_3 twist_row(const typename K::Point_2& p, const typename K::Vector_2& n)
{
  return typename K::Vector_3(n.x(), n.y(), p.x() * n.y() - p.y() * n.x());
}

/*!
\ingroup PkgSeparationLowerBound2Ref
The matrix M = N J: one `twist_row()` per constraint, in the order of
`normal_constraints()` (a contact point's rows are consecutive).
*/
template <class K>
std::vector<typename K::Vector_3> twist_matrix(const std::vector<Contact_point_2<K>>& contacts)
{
  std::vector<typename K::Vector_3> rows;
  for(const auto& c : contacts)
    for(const auto& n : c.normals) rows.push_back(twist_row<K>(c.point, n));
  return rows;
}

/*!
\ingroup PkgSeparationLowerBound2Ref
A twist of motion `m`, determined up to a positive factor: (s c.y, -s c.x, s) for
the rotation of sense s about c, (d.x, d.y, 0) for the translation along d.
*/
template <class K>
typename K::Vector_3 twist_of(const Motion_2<K>& m)
{
  if(m.is_rotation()) {
    const typename K::FT s(m.sign);
    return typename K::Vector_3(s * m.center.y(), -s * m.center.x(), s);
  }
  return typename K::Vector_3(m.direction.x(), m.direction.y(), 0);
}

/*!
\ingroup PkgSeparationLowerBound2Ref
The motion of twist u != 0: for w != 0 the rotation about (-vy / w, vx / w) with the
sense of w, for w = 0 the translation along (vx, vy). Inverse of `twist_of()` up to
a positive factor; `is_feasible(c, motion_of_twist(u))` holds iff every constraint
of c has m . u >= 0 (edge), some (convex) or all (concave).

\throws Invalid_input if u = 0 (no motion).
*/
template <class K>
Motion_2<K> motion_of_twist(const typename K::Vector_3& u)
{
  if(u == CGAL::NULL_VECTOR) throw Invalid_input("the zero twist is not a motion");
  const CGAL::Sign s = CGAL::sign(u.z());
  if(s == CGAL::ZERO) return Motion_2<K>::translation(typename K::Vector_2(u.x(), u.y()));
  return Motion_2<K>::rotation(typename K::Point_2(-u.y() / u.z(), u.x() / u.z()), s == CGAL::POSITIVE ? 1 : -1);
}

namespace internal {

// Exact rows and their distinct planes: constraints whose rows are proportional (with either
// sign) share a great circle, exactly as their normal lines coincide.
template <class K>
struct Twist_rows
{
  typedef internal::Exact_value_t<typename K::FT> ET;
  std::vector<std::array<ET, 3>> rows;       // per constraint
  std::vector<std::size_t> circle;           // per constraint: its great circle
  std::vector<std::size_t> representative;   // per circle: its first constraint
  std::vector<std::vector<std::size_t>> on;  // per circle: its constraints

  explicit Twist_rows(const std::vector<Contact_point_2<K>>& contacts)
  {
    std::map<std::array<ET, 3>, std::size_t> planes;
    for(const auto& m : twist_matrix(contacts)) {
      std::array<ET, 3> r{internal::exact_value(m.x()), internal::exact_value(m.y()), internal::exact_value(m.z())};
      const ET& lead = r[0] != 0 ? r[0] : r[1]; // n != 0, so one of the first two is not 0
      const std::array<ET, 3> key{r[0] / lead, r[1] / lead, r[2] / lead};
      const auto it = planes.emplace(key, representative.size()).first;
      if(it->second == representative.size()) {
        representative.push_back(rows.size());
        on.emplace_back();
      }
      circle.push_back(it->second);
      on[it->second].push_back(rows.size());
      rows.push_back(std::move(r));
    }
  }

  static signed char sign_of_dot(const std::array<ET, 3>& m, const std::array<ET, 3>& u)
  {
    return static_cast<signed char>(CGAL::sign(m[0] * u[0] + m[1] * u[1] + m[2] * u[2]));
  }
};

} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref

The linear-algebraic method's cone arrangement (the paper's Section II-B, Theorem 2),
exactly. Every constraint row m (`twist_row()`) is a plane through the origin of
twist space, i.e. a great circle on the sphere of twist directions; the circles are
inserted, once per distinct plane, into a `CGAL::Arrangement_on_surface_2` with
`CGAL::Arr_geodesic_arc_on_sphere_traits_2<K>` and
`CGAL::Arr_spherical_topology_traits_2` (circles through the poles, i.e. normal lines
through the origin, are split at the poles by the traits; every other circle is split
where it crosses the traits' identification meridian, adding a vertex of degree 2).

The candidate twists are the arrangement's vertices: the feasibility region of every
constraint is a closed hemisphere, so the set at a vertex contains the sets of all the
faces and edges around it, and every circle carries at least two vertices. A vertex
u with w != 0 is a rotation about a crossing of normal lines; with w = 0 it is a
translation perpendicular to parallel normals. The feasible sets are maintained along
each circle: between two consecutive vertices only the constraints through them change
sign, so a step costs one exact sign evaluation per such constraint.

Same maximal feasible sets as the graphical method for the same contacts (a tested
identity): the cone arrangement is the normal-line arrangement seen on the sphere,
with its line at infinity.
*/
template <class K>
class Twist_cone_arrangement_2
{
public:
  typedef CGAL::Arr_geodesic_arc_on_sphere_traits_2<K> Geodesic_traits; ///< great-circle arcs
  typedef CGAL::Arr_curve_data_traits_2<Geodesic_traits, std::size_t> Traits; ///< data: the circle index
  typedef CGAL::Arr_spherical_topology_traits_2<Traits> Topology_traits; ///< the sphere
  typedef CGAL::Arrangement_on_surface_2<Traits, Topology_traits> Arrangement; ///< the cone arrangement

  /// The arrangement of the great circles of the constraints of `contacts` (which must outlive it).
  explicit Twist_cone_arrangement_2(const std::vector<Contact_point_2<K>>& contacts)
    : m_contacts(contacts), m_rows(contacts), m_first(internal::first_constraints(contacts))
  {
    for(std::size_t i = 0; i < contacts.size(); ++i) m_contact.insert(m_contact.end(), contacts[i].normals.size(), i);
    Traits traits;
    const auto circle = traits.construct_curve_2_object();
    std::vector<typename Traits::Curve_2> curves;
    for(std::size_t c = 0; c < m_rows.representative.size(); ++c) {
      const auto& r = m_rows.rows[m_rows.representative[c]];
      const typename K::Direction_3 normal{typename K::FT(r[0]), typename K::FT(r[1]), typename K::FT(r[2])};
      curves.emplace_back(circle(normal), c);
    }
    CGAL::insert(m_arr, curves.begin(), curves.end());
    std::unordered_map<const void*, std::size_t> index;
    for(auto v = m_arr.vertices_begin(); v != m_arr.vertices_end(); ++v) {
      if(v->is_isolated()) continue; // cannot happen: every vertex ends an arc
      index[&*v] = m_vertices.size();
      const auto& d = v->point();
      m_vertices.push_back({internal::exact_value(d.dx()), internal::exact_value(d.dy()), internal::exact_value(d.dz())});
      std::vector<std::size_t> through;
      auto he = v->incident_halfedges(), end = he;
      do through.push_back(he->curve().data()); while(++he != end);
      std::sort(through.begin(), through.end());
      through.erase(std::unique(through.begin(), through.end()), through.end());
      m_through.push_back(std::move(through));
    }
    // per circle, one halfedge along it: the walk's start
    m_start.assign(m_rows.representative.size(), Halfedge_const_handle());
    m_has_start.assign(m_rows.representative.size(), false);
    for(auto e = m_arr.edges_begin(); e != m_arr.edges_end(); ++e) {
      const std::size_t c = e->curve().data();
      if(!m_has_start[c]) { m_start[c] = e; m_has_start[c] = true; }
    }
    m_index = std::move(index);
  }

  const Arrangement& arrangement() const { return m_arr; } ///< the CGAL arrangement on the sphere
  /// Distinct great circles (equal to the number of distinct normal lines).
  std::size_t number_of_circles() const { return m_rows.representative.size(); }
  /// Same as `number_of_circles()`: each circle is a normal line seen on the sphere.
  std::size_t number_of_lines() const { return number_of_circles(); }
  /// Vertices of the arrangement: the candidate twists.
  std::size_t number_of_vertices() const { return m_vertices.size(); }
  /// The circle of constraint `k` (constraints in the order of `normal_constraints()`).
  std::size_t circle_of(std::size_t k) const { return m_rows.circle[k]; }

  /// Calls `f(const Motion_2<K>&, const Bitset&)` once per vertex: its motion (`motion_of_twist()`) and feasible set.
  template <class F>
  void for_each_candidate(F f) const
  {
    typedef typename internal::Twist_rows<K>::ET ET;
    const std::size_t nc = m_rows.rows.size();
    std::vector<signed char> sign(nc, 0);
    std::vector<char> dirty(nc, 0);
    std::vector<std::size_t> changed;
    std::vector<bool> emitted(m_vertices.size(), false);
    internal::Feasibility_state<K> state(m_contacts, m_first);
    auto vertex_of = [&](Vertex_const_handle v) { return m_index.at(&*v); };
    auto emit = [&](std::size_t v) {
      emitted[v] = true;
      const std::array<ET, 3>& u = m_vertices[v];
      f(motion_of_twist<K>(typename K::Vector_3(typename K::FT(u[0]), typename K::FT(u[1]), typename K::FT(u[2]))), state.ccw());
    };
    for(std::size_t c = 0; c < m_start.size(); ++c) {
      if(!m_has_start[c]) continue;
      const Halfedge_const_handle start = m_start[c];
      // signs at the start vertex: 0 on the circles through it, exact elsewhere
      const std::size_t v0 = vertex_of(start->source());
      for(std::size_t d : m_through[v0])
        for(std::size_t k : m_rows.on[d]) dirty[k] = 1;
      for(std::size_t k = 0; k < nc; ++k) sign[k] = dirty[k] ? 0 : m_rows.sign_of_dot(m_rows.rows[k], m_vertices[v0]);
      for(std::size_t d : m_through[v0])
        for(std::size_t k : m_rows.on[d]) dirty[k] = 0;
      for(std::size_t i = 0; i < m_contacts.size(); ++i) state.update(i, sign);
      if(!emitted[v0]) emit(v0);
      // around the circle, back to the start
      Halfedge_const_handle h = start;
      for(;;) {
        const std::size_t u = vertex_of(h->source()), v = vertex_of(h->target());
        changed.clear();
        for(std::size_t d : m_through[v])
          for(std::size_t k : m_rows.on[d]) { sign[k] = 0; dirty[k] = 1; changed.push_back(k); }
        for(std::size_t d : m_through[u])
          for(std::size_t k : m_rows.on[d]) {
            if(dirty[k]) continue; // also through v
            sign[k] = m_rows.sign_of_dot(m_rows.rows[k], m_vertices[v]);
            dirty[k] = 1;
            changed.push_back(k);
          }
        for(std::size_t k : changed) {
          dirty[k] = 0;
          state.update(m_contact[k], sign);
        }
        if(!emitted[v]) emit(v);
        // the other arc of circle c at v
        Halfedge_const_handle next;
        bool found = false;
        auto g = h->target()->incident_halfedges(), end = g;
        do {
          if(g != h && g->curve().data() == c) { next = g->twin(); found = true; break; }
        } while(++g != end);
        CGAL_assertion(found);
        if(!found || next == start) break;
        h = next;
      }
    }
  }

private:
  typedef typename Arrangement::Halfedge_const_handle Halfedge_const_handle;
  typedef typename Arrangement::Vertex_const_handle Vertex_const_handle;

  const std::vector<Contact_point_2<K>>& m_contacts;
  internal::Twist_rows<K> m_rows;
  std::vector<std::size_t> m_first;
  std::vector<std::size_t> m_contact; // per constraint: its contact point
  Arrangement m_arr;
  std::vector<std::array<typename internal::Twist_rows<K>::ET, 3>> m_vertices;
  std::vector<std::vector<std::size_t>> m_through;
  std::vector<Halfedge_const_handle> m_start;
  std::vector<bool> m_has_start;
  std::unordered_map<const void*, std::size_t> m_index;
};

/*!
\ingroup PkgSeparationLowerBound2Ref
The paper's Algorithm 2 (lines 4-7), exactly: for every pair of linearly independent
rows of M, the null space is the line through m_a x m_b; both of its unit directions
are candidate twists, each set evaluated from scratch with the reference predicate
`is_feasible()`. When no two rows are independent (a single normal line), a twist on
the one circle. Quadratic in the number of rows: the cross-check of
`Twist_cone_arrangement_2`.
*/
template <class K, class F>
void for_each_null_space_candidate(const std::vector<Contact_point_2<K>>& contacts, F f)
{
  typedef typename K::Vector_3 V;
  const std::vector<V> rows = twist_matrix(contacts);
  auto both = [&](const V& u) {
    for(const V& x : {u, -u}) {
      const Motion_2<K> m = motion_of_twist<K>(x);
      f(m, internal::feasible_set(contacts, m));
    }
  };
  bool independent = false;
  for(std::size_t a = 0; a < rows.size(); ++a)
    for(std::size_t b = a + 1; b < rows.size(); ++b) {
      const V u = CGAL::cross_product(rows[a], rows[b]);
      if(u == CGAL::NULL_VECTOR) continue;
      independent = true;
      both(u);
    }
  if(!independent && !rows.empty()) // one plane: any direction in it (m is not along (0, 0, 1) since n != 0)
    both(CGAL::cross_product(rows[0], V(0, 0, 1)));
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_TWIST_CONE_ARRANGEMENT_2_H

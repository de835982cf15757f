// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_NORMAL_LINE_ARRANGEMENT_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_NORMAL_LINE_ARRANGEMENT_2_H

#include <CGAL/Separation_lower_bound_2/Candidate_motions_2.h>
#include <CGAL/Separation_lower_bound_2/Maximal_family_2.h>
#include <CGAL/Separation_lower_bound_2/Normal_line_walk_2.h>

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_linear_traits_2.h>
#include <CGAL/Arrangement_2.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <numeric>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref

The arrangement of the normal lines of a set of contact points (the paper's
Section II-A, Fig. 2(b)), `CGAL::Arrangement_2` of `CGAL::Arr_linear_traits_2<K>`
lines, each edge carrying the indices of the constraints whose line contains it
(concurrent lines meet at one vertex; coincident lines share their edges).

`for_each_candidate()` enumerates the candidate motions (\ref secSLBGraphical) with their
exact feasible sets: both senses of rotation about every vertex, the translations
along the tangent of every normal and, when no two lines cross, a point of every
line. Feasibility regions are closed, so the sets at the vertices contain those of
all faces and edges around them; no "triangle centre" sampling is involved.

The sets along each line are maintained incrementally: between two consecutive
vertices of a line only the constraints through those vertices change sign, so each
step costs O(degree) predicate evaluations plus a copy of the bitsets.
*/
template <class K>
class Normal_line_arrangement_2
{
public:
  typedef CGAL::Arr_linear_traits_2<K> Line_traits; ///< lines of the kernel
  typedef CGAL::Arr_consolidated_curve_data_traits_2<Line_traits, std::size_t> Traits; ///< each curve with its constraints
  typedef CGAL::Arrangement_2<Traits> Arrangement; ///< the arrangement of the normal lines

  /// The arrangement of the normal lines of `contacts` (which must outlive it).
  explicit Normal_line_arrangement_2(const std::vector<Contact_point_2<K>>& contacts)
    : m_contacts(contacts), m_constraints(normal_constraints(contacts)), m_first(internal::first_constraints(contacts))
  {
    std::vector<typename Traits::Curve_2> curves;
    curves.reserve(m_constraints.size());
    for(std::size_t k = 0; k < m_constraints.size(); ++k) {
      const auto& c = m_constraints[k];
      // the line through the point along the normal, with its coefficients made exact leaves
      // (short lazy-evaluation DAGs make the sweep several times faster)
      typename K::FT a = -c.normal.y(), b = c.normal.x(), d = c.normal.y() * c.point.x() - c.normal.x() * c.point.y();
      CGAL::exact(a); CGAL::exact(b); CGAL::exact(d);
      curves.push_back(typename Traits::Curve_2(typename K::Line_2(a, b, d), k));
    }
    CGAL::insert(m_arr, curves.begin(), curves.end());
    // vertices with the constraints through them
    std::unordered_map<const void*, std::size_t> index;
    for(auto v = m_arr.vertices_begin(); v != m_arr.vertices_end(); ++v) {
      if(v->is_at_open_boundary()) continue;
      index[&*v] = m_points.size();
      m_points.push_back(v->point());
      std::vector<std::size_t> through;
      auto he = v->incident_halfedges(), end = he;
      do {
        for(auto d = he->curve().data().begin(); d != he->curve().data().end(); ++d) through.push_back(*d);
      } while(++he != end);
      std::sort(through.begin(), through.end());
      through.erase(std::unique(through.begin(), through.end()), through.end());
      m_through.push_back(std::move(through));
    }
    // the constraints sharing a geometric line: the data of any of its edges
    m_line_rep.assign(m_constraints.size(), m_constraints.size());
    for(auto e = m_arr.edges_begin(); e != m_arr.edges_end(); ++e) {
      std::size_t lo = m_constraints.size();
      for(auto d = e->curve().data().begin(); d != e->curve().data().end(); ++d) lo = (std::min)(lo, *d);
      for(auto d = e->curve().data().begin(); d != e->curve().data().end(); ++d) m_line_rep[*d] = (std::min)(m_line_rep[*d], lo);
    }
    for(std::size_t k = 0; k < m_line_rep.size(); ++k)
      if(m_line_rep[k] == m_constraints.size()) m_line_rep[k] = k;
  }

  const Arrangement& arrangement() const { return m_arr; } ///< the CGAL arrangement
  const std::vector<Normal_constraint_2<K>>& constraints() const { return m_constraints; } ///< as `normal_constraints()`
  /// Number of distinct normal lines.
  std::size_t number_of_lines() const
  {
    std::size_t c = 0;
    for(std::size_t k = 0; k < m_line_rep.size(); ++k) c += (m_line_rep[k] == k);
    return c;
  }
  /// Finite vertices (candidate rotation centres).
  std::size_t number_of_vertices() const { return m_points.size(); }
  const std::vector<typename K::Point_2>& vertex_points() const { return m_points; } ///< the finite vertices

  /// Calls `f(const Motion_2<K>&, const Bitset&)` for every candidate motion and its feasible set.
  template <class F>
  void for_each_candidate(F f) const
  {
    const std::size_t nc = m_constraints.size();
    if(m_points.empty()) { // no two lines cross: a point of every line, both senses
      for(std::size_t k = 0; k < nc; ++k)
        if(m_line_rep[k] == k) internal::for_each_rotation_about(m_contacts, m_constraints[k].point, f);
    } else {
      walk_vertices(f);
    }
    internal::for_each_translation_candidate(m_contacts, f);
  }

private:
  template <class F>
  void walk_vertices(F f) const
  {
    const std::size_t nc = m_constraints.size();
    std::vector<std::vector<std::size_t>> on_line(nc);
    for(std::size_t v = 0; v < m_points.size(); ++v)
      for(std::size_t k : m_through[v])
        if(m_line_rep[k] == k) on_line[k].push_back(v);
    std::vector<bool> emitted(m_points.size(), false);
    std::vector<signed char> sign(nc, 0);
    std::vector<char> dirty(nc, 0);
    std::vector<std::size_t> changed;
    internal::Feasibility_state<K> state(m_contacts, m_first);
    std::vector<typename K::Point_2> ahead; // a second point of every normal line
    ahead.reserve(nc);
    for(const auto& x : m_constraints) ahead.push_back(x.point + x.normal);
    auto orientation_at = [&](std::size_t k, const typename K::Point_2& c) {
      return static_cast<signed char>(CGAL::orientation(m_constraints[k].point, ahead[k], c));
    };
    auto emit = [&](std::size_t v) {
      emitted[v] = true;
      f(Motion_2<K>::rotation(m_points[v], 1), state.ccw());
      f(Motion_2<K>::rotation(m_points[v], -1), state.cw());
    };
    for(std::size_t line = 0; line < nc; ++line) {
      std::vector<std::size_t>& vs = on_line[line];
      if(vs.empty()) continue;
      std::sort(vs.begin(), vs.end(), [&](std::size_t a, std::size_t b) {
        return CGAL::compare_xy(m_points[a], m_points[b]) == CGAL::SMALLER;
      });
      // walk only the stretch between the first and last vertex not yet emitted
      std::size_t first = 0, last = vs.size();
      while(first < vs.size() && emitted[vs[first]]) ++first;
      if(first == vs.size()) continue;
      while(emitted[vs[last - 1]]) --last;
      // the lines through the start vertex are known to give 0 (no exact evaluation needed)
      for(std::size_t k : m_through[vs[first]]) dirty[k] = 1;
      for(std::size_t k = 0; k < nc; ++k) sign[k] = dirty[k] ? 0 : orientation_at(k, m_points[vs[first]]);
      for(std::size_t k : m_through[vs[first]]) dirty[k] = 0;
      for(std::size_t i = 0; i < m_contacts.size(); ++i) state.update(i, sign);
      emit(vs[first]);
      for(std::size_t j = first + 1; j < last; ++j) {
        const std::size_t u = vs[j - 1], v = vs[j];
        changed.clear();
        for(std::size_t k : m_through[v]) {
          sign[k] = 0;
          dirty[k] = 1;
          changed.push_back(k);
        }
        for(std::size_t k : m_through[u]) {
          if(dirty[k]) continue; // also through v
          sign[k] = orientation_at(k, m_points[v]);
          dirty[k] = 1;
          changed.push_back(k);
        }
        for(std::size_t k : changed) {
          dirty[k] = 0;
          state.update(m_constraints[k].contact, sign);
        }
        if(!emitted[v]) emit(v);
      }
    }
  }

  const std::vector<Contact_point_2<K>>& m_contacts;
  std::vector<Normal_constraint_2<K>> m_constraints;
  std::vector<std::size_t> m_first;
  Arrangement m_arr;
  std::vector<typename K::Point_2> m_points;
  std::vector<std::vector<std::size_t>> m_through;
  std::vector<std::size_t> m_line_rep;
};

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_NORMAL_LINE_ARRANGEMENT_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_FILTERED_FEASIBILITY_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_FILTERED_FEASIBILITY_H

// is_feasible() for many contacts under one motion: each constraint's sign taken from interval
// arithmetic when the interval decides it, from is_feasible() itself (the kernel's exact
// predicates) when not. The same answers, without the kernel's per-call overhead.

#include <CGAL/Separation_lower_bound_2/Motion_2.h>

#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace internal {

template <class K>
class Filtered_feasibility
{
  typedef CGAL::Interval_nt<false> I;
  struct Constraint_box { I px, py, nx, ny; };

public:
  explicit Filtered_feasibility(const std::vector<Contact_point_2<K>>& contacts) : m_contacts(contacts), m_boxes(contacts.size()), m_ahead(contacts.size())
  {
    for(std::size_t c = 0; c < contacts.size(); ++c)
      for(std::size_t k = 0; k < contacts[c].normals.size() && k < 2; ++k) {
        const auto& p = contacts[c].point;
        const auto& n = contacts[c].normals[k];
        m_boxes[c][k] = Constraint_box{I(CGAL::to_interval(p.x())), I(CGAL::to_interval(p.y())), I(CGAL::to_interval(n.x())), I(CGAL::to_interval(n.y()))};
        m_ahead[c][k] = p + n;
      }
  }

  // f(position in `on`, contact, is_feasible(contact, m)) for every contact of `on`, in order
  template <class F>
  void for_each(const Motion_2<K>& m, const std::vector<std::size_t>& on, F f) const
  {
    m_answer.assign(on.size(), -1);
    {
      CGAL::Protect_FPU_rounding<true> upward; // Interval_nt<false> needs it
      const bool rotation = m.is_rotation();
      const I cx(CGAL::to_interval(rotation ? m.center.x() : m.direction.x())), cy(CGAL::to_interval(rotation ? m.center.y() : m.direction.y()));
      // +1: the constraint certainly holds, -1: certainly not, 0: the interval cannot tell
      auto holds = [&](const Constraint_box& b) {
        const I v = rotation ? (b.px - cx) * b.ny - (b.py - cy) * b.nx : b.nx * cx + b.ny * cy;
        const double lo = rotation && m.sign < 0 ? -v.sup() : v.inf(), hi = rotation && m.sign < 0 ? -v.inf() : v.sup();
        return lo >= 0 ? 1 : (hi < 0 ? -1 : 0);
      };
      for(std::size_t k = 0; k < on.size(); ++k) {
        const Contact_point_2<K>& c = m_contacts[on[k]];
        const int s0 = holds(m_boxes[on[k]][0]);
        if(c.kind == Contact_kind::edge) {
          if(s0 != 0) m_answer[k] = s0 > 0;
          continue;
        }
        const int s1 = holds(m_boxes[on[k]][1]);
        if(c.kind == Contact_kind::convex) { // one of the two
          if(s0 > 0 || s1 > 0) m_answer[k] = 1;
          else if(s0 < 0 && s1 < 0) m_answer[k] = 0;
        } else { // both
          if(s0 < 0 || s1 < 0) m_answer[k] = 0;
          else if(s0 > 0 && s1 > 0) m_answer[k] = 1;
        }
      }
    }
    for(std::size_t k = 0; k < on.size(); ++k)
      f(k, on[k], m_answer[k] >= 0 ? m_answer[k] == 1 : is_feasible(m_contacts[on[k]], m, m_ahead[on[k]].data()));
  }

private:
  const std::vector<Contact_point_2<K>>& m_contacts;
  std::vector<std::array<Constraint_box, 2>> m_boxes;
  std::vector<std::array<typename K::Point_2, 2>> m_ahead;
  mutable std::vector<signed char> m_answer;
};

} // namespace internal
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_FILTERED_FEASIBILITY_H

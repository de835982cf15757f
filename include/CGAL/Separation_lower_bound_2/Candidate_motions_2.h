// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_CANDIDATE_MOTIONS_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_CANDIDATE_MOTIONS_2_H

// The constraints of the lower bound (contact points and their normals) and the candidate
// motions common to the enumerations: rotations about a point, translations, the paper's
// pairwise enumeration (Section II-A).

#include <CGAL/Separation_lower_bound_2/Bitset.h>
#include <CGAL/Separation_lower_bound_2/Contact_points_2.h>
#include <CGAL/Separation_lower_bound_2/Motion_2.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/intersections.h>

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
One constraint of the lower bound: a contact point and one of its normals. Its
*normal line* passes through the point along the normal; a rotation centre on
it leaves the constraint exactly satisfied in both directions.
*/
template <class K>
struct Normal_constraint_2
{
  std::size_t contact;       ///< index of the contact point
  typename K::Point_2 point; ///< the contact point
  typename K::Vector_2 normal; ///< one of its normals (outward from A, unnormalised)
};

/// The constraints of the contact points, in order (a point's constraints are consecutive).
template <class K>
std::vector<Normal_constraint_2<K>> normal_constraints(const std::vector<Contact_point_2<K>>& contacts)
{
  std::vector<Normal_constraint_2<K>> out;
  for(std::size_t i = 0; i < contacts.size(); ++i)
    for(const auto& n : contacts[i].normals) out.push_back({i, contacts[i].point, n});
  return out;
}

namespace internal {

// Feasibility bits of the contact points from the signs of their constraints (sign >= 0 satisfied
// for the counter-clockwise sense; the clockwise sense flips every sign).
template <class K>
class Feasibility_state
{
public:
  Feasibility_state(const std::vector<Contact_point_2<K>>& contacts, const std::vector<std::size_t>& first_constraint)
    : m_contacts(contacts), m_first(first_constraint), m_pos(contacts.size()), m_neg(contacts.size())
  {}

  void update(std::size_t point, const std::vector<signed char>& sign)
  {
    const std::size_t k = m_first[point];
    const signed char a = sign[k];
    bool pos, neg;
    switch(m_contacts[point].kind) {
      case Contact_kind::edge: pos = a >= 0; neg = a <= 0; break;
      case Contact_kind::convex: pos = a >= 0 || sign[k + 1] >= 0; neg = a <= 0 || sign[k + 1] <= 0; break;
      default: pos = a >= 0 && sign[k + 1] >= 0; neg = a <= 0 && sign[k + 1] <= 0;
    }
    m_pos[point] = pos;
    m_neg[point] = neg;
  }

  const Bitset& ccw() const { return m_pos; }
  const Bitset& cw() const { return m_neg; }

private:
  const std::vector<Contact_point_2<K>>& m_contacts;
  const std::vector<std::size_t>& m_first;
  Bitset m_pos, m_neg;
};

// Candidates (nodes) compared pairwise: a node whose set is strictly inside another's is dominated,
// and so is every node joined to it through equal sets (union-find).
class Dominance_closure
{
public:
  explicit Dominance_closure(std::size_t nodes) : m_parent(nodes), m_flag(nodes, 0)
  {
    CGAL_precondition(nodes < (std::size_t(1) << 32));
    std::iota(m_parent.begin(), m_parent.end(), std::uint32_t(0));
  }

  void compare(std::size_t a, const Bitset& sa, std::size_t b, const Bitset& sb)
  {
    if(sa == sb) m_parent[find(a)] = static_cast<std::uint32_t>(find(b));
    else if(sa.is_subset_of(sb)) m_flag[a] = 1;
    else if(sb.is_subset_of(sa)) m_flag[b] = 1;
  }

  // per node: 1 if dominated (directly or through equal sets) or not the first node of its class of
  // nodes joined through equal sets, 0 for the nodes to report
  std::vector<char> skipped()
  {
    for(std::size_t x = 0; x < m_parent.size(); ++x)
      if(m_flag[x]) m_flag[find(x)] = 1;
    std::vector<char> out(m_parent.size());
    for(std::size_t x = 0; x < m_parent.size(); ++x) {
      char& root = m_flag[find(x)];
      out[x] = root;
      root = 1; // the later nodes of the class are skipped
    }
    return out;
  }

private:
  std::size_t find(std::size_t x)
  {
    while(m_parent[x] != x) x = m_parent[x] = m_parent[m_parent[x]];
    return x;
  }

  std::vector<std::uint32_t> m_parent;
  std::vector<char> m_flag;
};

template <class K>
std::vector<std::size_t> first_constraints(const std::vector<Contact_point_2<K>>& contacts)
{
  std::vector<std::size_t> first;
  std::size_t k = 0;
  for(const auto& c : contacts) { first.push_back(k); k += c.normals.size(); }
  return first;
}

// Feasible set of every contact under m, from scratch with the reference predicate.
template <class K>
Bitset feasible_set(const std::vector<Contact_point_2<K>>& contacts, const Motion_2<K>& m)
{
  Bitset b(contacts.size());
  for(std::size_t i = 0; i < contacts.size(); ++i) b[i] = is_feasible(contacts[i], m);
  return b;
}

// Both senses of rotation about c, each set evaluated from scratch with the reference predicate.
template <class K, class F>
void for_each_rotation_about(const std::vector<Contact_point_2<K>>& contacts, const typename K::Point_2& c, F& f)
{
  for(int s : {1, -1}) {
    const Motion_2<K> m = Motion_2<K>::rotation(c, s);
    f(m, feasible_set(contacts, m));
  }
}

// Translations along +-tangent of every distinct normal direction.
template <class K, class F>
void for_each_translation_candidate(const std::vector<Contact_point_2<K>>& contacts, F f, const std::function<bool()>& stop = {})
{
  std::map<typename K::Direction_2, typename K::Vector_2> dirs;
  for(const auto& c : contacts)
    for(const auto& n : c.normals) {
      const typename K::Vector_2 t(-n.y(), n.x());
      dirs.emplace(typename K::Direction_2(t), t);
      dirs.emplace(typename K::Direction_2(-t), -t);
    }
  const std::vector<std::size_t> first = first_constraints(contacts);
  std::vector<signed char> sign;
  for(const auto& c : contacts)
    for(std::size_t j = 0; j < c.normals.size(); ++j) sign.push_back(0);
  Feasibility_state<K> state(contacts, first);
  for(const auto& d : dirs) {
    if(stop && stop()) return;
    const Motion_2<K> m = Motion_2<K>::translation(d.second);
    std::size_t k = 0;
    for(const auto& c : contacts)
      for(const auto& n : c.normals) sign[k++] = static_cast<signed char>(constraint_sign<K>(c.point, n, m));
    for(std::size_t i = 0; i < contacts.size(); ++i) state.update(i, sign);
    f(m, state.ccw());
  }
}

} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref
The paper's enumeration, exactly: every intersection point of two non-parallel
normal lines, both senses, plus the same translation (and no-crossing) candidates
as `Normal_line_arrangement_2`, every set evaluated from scratch with the
reference predicate `is_feasible()`. Quadratic in the number of lines and slow:
the cross-check of the arrangement walk.
*/
template <class K, class F>
void for_each_pairwise_candidate(const std::vector<Contact_point_2<K>>& contacts, F f)
{
  const auto cons = normal_constraints(contacts);
  bool crossing = false;
  for(std::size_t a = 0; a < cons.size(); ++a)
    for(std::size_t b = a + 1; b < cons.size(); ++b) {
      const typename K::Line_2 la(cons[a].point, cons[a].point + cons[a].normal);
      const typename K::Line_2 lb(cons[b].point, cons[b].point + cons[b].normal);
      if(CGAL::parallel(la, lb)) continue;
      auto inter = CGAL::intersection(la, lb);
      const typename K::Point_2* c = boost::get<typename K::Point_2>(&*inter);
      crossing = true;
      internal::for_each_rotation_about(contacts, *c, f);
    }
  if(!crossing)
    for(const auto& x : cons) internal::for_each_rotation_about(contacts, x.point, f);
  internal::for_each_translation_candidate(contacts, f);
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_CANDIDATE_MOTIONS_2_H

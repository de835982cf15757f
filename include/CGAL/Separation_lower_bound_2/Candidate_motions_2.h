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
// for the counter-clockwise sense; the clockwise sense flips every sign). It counts the points
// feasible in one sense only, and on request records each updated point's bits from before the
// last begin_step(): how the sets compare is then known from the few updated points.
template <class K>
class Feasibility_state
{
public:
  Feasibility_state(const std::vector<Contact_point_2<K>>& contacts, const std::vector<std::size_t>& first_constraint,
                    bool record_changes = false)
    : m_contacts(contacts), m_first(first_constraint), m_pos(contacts.size()), m_neg(contacts.size()),
      m_stamp(record_changes ? contacts.size() : 0, 0)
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
    const bool old_pos = m_pos[point], old_neg = m_neg[point];
    if(!m_stamp.empty() && m_stamp[point] != m_epoch) {
      m_stamp[point] = m_epoch;
      m_changes.push_back({point, old_pos, old_neg});
    }
    m_pos_only = m_pos_only + (pos && !neg) - (old_pos && !old_neg);
    m_neg_only = m_neg_only + (neg && !pos) - (old_neg && !old_pos);
    m_pos[point] = pos;
    m_neg[point] = neg;
  }

  const Bitset& ccw() const { return m_pos; }
  const Bitset& cw() const { return m_neg; }

  /// How ccw() compares with cw(), as Dominance_closure::relate() takes it.
  int senses_relation() const { return (m_pos_only > 0 ? 2 : 0) + (m_neg_only > 0 ? 1 : 0); }

  /// Starts recording the bits as they are now (with record_changes).
  void begin_step()
  {
    m_changes.clear();
    if(++m_epoch == 0) { std::fill(m_stamp.begin(), m_stamp.end(), 0); m_epoch = 1; }
  }

  /// How the set of sense `s` (0: ccw, 1: cw) at the last begin_step() compares with it now,
  /// as Dominance_closure::relate() takes it (with record_changes).
  int change_relation(int s) const
  {
    const Bitset& now = s == 0 ? m_pos : m_neg;
    bool gained = false, lost = false;
    for(const Change& c : m_changes) {
      const bool before = s == 0 ? c.pos : c.neg;
      gained = gained || (!before && now[c.point]);
      lost = lost || (before && !now[c.point]);
    }
    return (lost ? 2 : 0) + (gained ? 1 : 0);
  }

private:
  struct Change { std::size_t point; bool pos, neg; };

  const std::vector<Contact_point_2<K>>& m_contacts;
  const std::vector<std::size_t>& m_first;
  Bitset m_pos, m_neg;
  std::size_t m_pos_only = 0, m_neg_only = 0; // points feasible counter-clockwise only, clockwise only
  std::vector<std::uint32_t> m_stamp;         // per point: the step of its change record
  std::uint32_t m_epoch = 1;
  std::vector<Change> m_changes;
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
    if(sa == sb) relate(a, b, 0);
    else if(sa.is_subset_of(sb)) relate(a, b, 1);
    else relate(a, b, sb.is_subset_of(sa) ? 2 : 3);
  }

  /// `relation`: 2 if a's set has a point b's has not, plus 1 if b's has a point a's has not
  /// (0: equal sets, 1: a's strictly inside b's, 2: b's strictly inside a's, 3: neither).
  void relate(std::size_t a, std::size_t b, int relation)
  {
    if(relation == 0) m_parent[find(a)] = static_cast<std::uint32_t>(find(b));
    else if(relation == 1) m_flag[a] = 1;
    else if(relation == 2) m_flag[b] = 1;
  }

  /// Adds what `other` (over the same nodes) has found: its classes joined, its flags.
  void merge(Dominance_closure& other)
  {
    CGAL_precondition(other.m_parent.size() == m_parent.size());
    for(std::size_t x = 0; x < m_parent.size(); ++x) {
      const std::size_t r = other.find(x);
      if(r != x) m_parent[find(x)] = static_cast<std::uint32_t>(find(r));
      m_flag[x] = m_flag[x] | other.m_flag[x];
    }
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

// The translations along +-tangent of every distinct normal direction, each with the first
// tangent vector met in contact order, sorted counter-clockwise from +x.
template <class K>
std::map<typename K::Direction_2, typename K::Vector_2> translation_directions(const std::vector<Contact_point_2<K>>& contacts)
{
  std::map<typename K::Direction_2, typename K::Vector_2> dirs;
  for(const auto& c : contacts)
    for(const auto& n : c.normals) {
      const typename K::Vector_2 t(-n.y(), n.x());
      dirs.emplace(typename K::Direction_2(t), t);
      dirs.emplace(typename K::Direction_2(-t), -t);
    }
  return dirs;
}

// The translation candidates, every set evaluated from scratch with the reference predicate: the
// cross-check of the sweep below, and the float baselines' enumeration.
template <class K, class F>
void for_each_translation_candidate_from_scratch(const std::vector<Contact_point_2<K>>& contacts, F f)
{
  for(const auto& d : translation_directions(contacts)) {
    const Motion_2<K> m = Motion_2<K>::translation(d.second);
    f(m, feasible_set(contacts, m));
  }
}

// The same translations and sets, by a sweep of the directions in counter-clockwise order. The
// constraint with normal n, tangent t = n rotated by +90 degrees, has sign(n . d): 0 at the
// directions of t and -t, +1 on the open arc counter-clockwise from -t to t, -1 on the other; so
// between consecutive directions only the constraints whose t or -t is one of them change, and
// no predicate is evaluated after the sort.
template <class K, class F>
void for_each_translation_candidate(const std::vector<Contact_point_2<K>>& contacts, F f, const std::function<bool()>& stop = {})
{
  const auto dirs = translation_directions(contacts);
  std::vector<typename K::Direction_2> order;
  std::vector<typename K::Vector_2> vectors;
  for(const auto& d : dirs) { order.push_back(d.first); vectors.push_back(d.second); }
  const std::size_t nd = order.size();
  auto index_of = [&](const typename K::Vector_2& v) {
    return static_cast<std::size_t>(std::lower_bound(order.begin(), order.end(), typename K::Direction_2(v)) - order.begin());
  };
  // per constraint: the index of t and of -t; per direction: the constraints with an event there
  std::vector<std::size_t> at_t, at_minus_t, owner;
  std::vector<std::vector<std::size_t>> events(nd);
  for(std::size_t i = 0; i < contacts.size(); ++i)
    for(const auto& n : contacts[i].normals) {
      const typename K::Vector_2 t(-n.y(), n.x());
      const std::size_t k = at_t.size();
      at_t.push_back(index_of(t));
      at_minus_t.push_back(index_of(-t));
      owner.push_back(i);
      events[at_t.back()].push_back(k);
      events[at_minus_t.back()].push_back(k);
    }
  const std::vector<std::size_t> first = first_constraints(contacts);
  std::vector<signed char> sign(at_t.size());
  for(std::size_t k = 0; k < sign.size(); ++k) {
    const std::size_t a = at_t[k], b = at_minus_t[k];
    sign[k] = static_cast<signed char>((a == 0 || b == 0) ? 0 : (b > a ? 1 : -1));
  }
  Feasibility_state<K> state(contacts, first);
  for(std::size_t i = 0; i < contacts.size(); ++i) state.update(i, sign);
  for(std::size_t d = 0; d < nd; ++d) {
    if(stop && stop()) return;
    if(d > 0) {
      for(std::size_t k : events[d - 1]) sign[k] = static_cast<signed char>(at_t[k] == d - 1 ? -1 : 1);
      for(std::size_t k : events[d]) sign[k] = 0;
      for(std::size_t k : events[d - 1]) state.update(owner[k], sign);
      for(std::size_t k : events[d]) state.update(owner[k], sign);
    }
    f(Motion_2<K>::translation(vectors[d]), state.ccw());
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
  internal::for_each_translation_candidate_from_scratch(contacts, f);
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_CANDIDATE_MOTIONS_2_H

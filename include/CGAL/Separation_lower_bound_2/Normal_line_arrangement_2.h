// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_NORMAL_LINE_ARRANGEMENT_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_NORMAL_LINE_ARRANGEMENT_2_H

#include <CGAL/Separation_lower_bound_2/Contact_points_2.h>
#include <CGAL/Separation_lower_bound_2/Motion_2.h>
#include <CGAL/Separation_lower_bound_2/Set_cover.h>

#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_linear_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Interval_nt.h>

#include <boost/functional/hash.hpp>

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
  typename K::Vector_2 normal;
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

The arrangement of the normal lines of a set of contact points (the paper's
Section II-A, Fig. 2(b)), `CGAL::Arrangement_2` of `CGAL::Arr_linear_traits_2<K>`
lines, each edge carrying the indices of the constraints whose line contains it
(concurrent lines meet at one vertex; coincident lines share their edges).

`for_each_candidate()` enumerates the candidate motions of DESIGN §3 with their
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
  typedef CGAL::Arr_linear_traits_2<K> Line_traits;
  typedef CGAL::Arr_consolidated_curve_data_traits_2<Line_traits, std::size_t> Traits;
  typedef CGAL::Arrangement_2<Traits> Arrangement;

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

  const Arrangement& arrangement() const { return m_arr; }
  const std::vector<Normal_constraint_2<K>>& constraints() const { return m_constraints; }
  /// Number of distinct normal lines.
  std::size_t number_of_lines() const
  {
    std::size_t c = 0;
    for(std::size_t k = 0; k < m_line_rep.size(); ++k) c += (m_line_rep[k] == k);
    return c;
  }
  /// Finite vertices (candidate rotation centres).
  std::size_t number_of_vertices() const { return m_points.size(); }
  const std::vector<typename K::Point_2>& vertex_points() const { return m_points; }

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

/*!
\ingroup PkgSeparationLowerBound2Ref

The vertices of the normal-line arrangement enumerated line by line, without
building the arrangement: for each distinct normal line, the parameters of its
crossings with every other line are sorted exactly and grouped (concurrent
lines give one vertex); a vertex is reported by the first of its lines only.
Along a line, the sign of every other constraint follows from the sorted order
alone (it changes exactly at its crossing), so after the sort no geometric
predicate is evaluated. Memory is O(lines + contacts) besides what `f` keeps.

Same candidates and feasible sets as `Normal_line_arrangement_2` (a tested
identity), several times faster, and usable where the full arrangement would not
fit in memory.
*/
template <class K>
class Normal_line_walk_2
{
public:
  explicit Normal_line_walk_2(const std::vector<Contact_point_2<K>>& contacts)
    : m_contacts(contacts), m_constraints(normal_constraints(contacts)), m_first(internal::first_constraints(contacts))
  {
    // distinct lines: normalised exact coefficients (a, b, c) of a x + b y + c = 0
    typedef typename K::FT FT;
    std::map<std::array<FT, 3>, std::size_t> lines;
    m_rep.resize(m_constraints.size());
    for(std::size_t k = 0; k < m_constraints.size(); ++k) {
      const auto& x = m_constraints[k];
      FT a = -x.normal.y(), b = x.normal.x(), c = x.normal.y() * x.point.x() - x.normal.x() * x.point.y();
      const FT lead = (a != 0) ? a : b;
      std::array<FT, 3> key{a / lead, b / lead, c / lead};
      for(FT& v : key) CGAL::exact(v);
      m_rep[k] = lines.emplace(key, k).first->second;
    }
    m_lines = lines.size();
    m_line_rank.assign(m_constraints.size(), 0);
    for(std::size_t k = 0, r = 0; k < m_constraints.size(); ++k)
      if(m_rep[k] == k) m_line_rank[k] = r++;
    for(std::size_t k = 0; k < m_constraints.size() && !m_any_crossing; ++k)
      m_any_crossing = CGAL::orientation(m_constraints[0].normal, m_constraints[k].normal) != CGAL::COLLINEAR;
    for(const auto& c : contacts) m_convex_contacts = m_convex_contacts || c.kind == Contact_kind::convex;
    // the coordinates of every constraint, exact and enclosed in intervals, for the walk
    m_exact.resize(m_constraints.size());
    m_interval.resize(m_constraints.size());
    for(std::size_t k = 0; k < m_constraints.size(); ++k) {
      const auto& x = m_constraints[k];
      m_exact[k] = {internal::exact_value(x.point.x()), internal::exact_value(x.point.y()),
                    internal::exact_value(x.normal.x()), internal::exact_value(x.normal.y())};
      for(int c = 0; c < 4; ++c) m_interval[k][c] = CGAL::Interval_nt<false>(CGAL::to_interval(m_exact[k][c]));
    }
  }

  std::size_t number_of_lines() const { return m_lines; }

  /// Stops every later walk at `deadline`, checked before each line: the candidates reported
  /// until then are then incomplete and `stopped()` is true.
  void set_deadline(std::chrono::steady_clock::time_point deadline) { m_deadline = deadline; }
  /// Called before each line with the fraction of the walk done (in [0, 1], over all the walk's
  /// passes); returning false stops the walk as the deadline does (a memory limit, a user's abort).
  void set_monitor(std::function<bool(double)> monitor) { m_monitor = std::move(monitor); }
  /// True when the last walk was stopped by the deadline or the monitor: its candidates are incomplete.
  bool stopped() const { return m_stopped; }
  /// Vertices reported by the last `for_each_candidate()`.
  std::size_t number_of_vertices() const { return m_vertices; }

  /*!
  A candidate motion in a few bytes: the rotation with sense `sign` about the crossing of the
  normal lines of constraints `line` and `other`, or (`other == no_line`) the motion `line` of the
  extra candidates (translations; rotations about a point of every line when no two lines cross).
  `motion()` constructs it exactly.
  */
  struct Candidate
  {
    static constexpr std::uint32_t no_line = 0xffffffffu;
    std::uint32_t line = 0, other = no_line;
    signed char sign = 1;
    /// 0 and 1: counter-clockwise and clockwise rotations about a vertex, 2: the extra candidates.
    int slot() const { return other == no_line ? 2 : (sign > 0 ? 0 : 1); }
  };

  /// The exact motion of a candidate of the last `for_each_keyed_candidate()`.
  Motion_2<K> motion(const Candidate& c) const
  {
    if(c.other == Candidate::no_line) return m_extra[c.line];
    typedef typename K::FT FT;
    const auto& b = m_exact[c.line];
    const ET s = crossing_parameter(c.line, c.other);
    return Motion_2<K>::rotation(typename K::Point_2(FT(b[0] + s * b[2]), FT(b[1] + s * b[3])), c.sign);
  }

  /// Calls `f(const Motion_2<K>&, const Bitset&)` for every candidate motion and its feasible set.
  template <class F>
  void for_each_candidate(F f)
  {
    for_each_keyed_candidate([&](const Candidate& c, const Bitset& b) { f(motion(c), b); });
  }

  /*!
  Calls `f(const Candidate&, const Bitset&)` for every candidate motion and its feasible set: the
  same candidates as `for_each_candidate()`, the motions not constructed (`motion()` does that for
  the few that are kept, `maximal_family_of()`).

  The crossings along a line are sorted by interval enclosures of their parameters (computed in
  double precision with directed rounding from the exact coordinates); the exact parameters are
  computed and compared only inside runs of overlapping intervals, where concurrent lines (equal
  parameters) are found. So the order and the vertices are exact, at nearly the cost of a sort of
  doubles.

  With `maximal_only`, the candidates whose sets are found to be strictly inside another
  candidate's set by the local test below are not reported (the others are, duplicates included).
  When `local_test_is_complete()`, every reported set is maximal; otherwise the reported ones
  still need a dominance filter (`maximal_family_of()` does it).

  The local test compares neighbours of the arrangement of great circles on the sphere of twists
  (the cone arrangement of the linear-algebraic method, whose vertices are our rotations, both
  senses, and translations): consecutive vertices along a line (same sense), the two senses at a
  vertex, the ends of every line with the translations along its normal's tangent (where the line
  passes from one sense to the other), and opposite translations. A set strictly inside a
  neighbour's set is not maximal, and neither is any vertex's set equal to it across a chain of
  neighbours (union-find). Complete for edge and concave contacts: their feasible regions are closed
  hemispheres or intersections of two, so the region of twists freeing a set S is convex; inside it,
  a path along the arrangement from a vertex with set S to any vertex with a larger set passes two
  neighbours, one with set S and one with a larger set (or the region is an antipodal pair: the
  two senses at a vertex, or opposite translations). Convex contacts (an *or* of two normals) make
  the region a union, possibly disconnected.
  */
  template <class F>
  void for_each_keyed_candidate(F f, bool maximal_only = false)
  {
    m_vertices = 0;
    m_stopped = false;
    m_pass = 0;
    m_passes = (maximal_only && local_test_applies()) ? 2 : 1;
    m_extra.clear();
    std::vector<Bitset> extra_sets;
    auto collect = [&](const Motion_2<K>& m, const Bitset& b) { m_extra.push_back(m); extra_sets.push_back(b); };
    if(!m_any_crossing) // no two lines cross: a point of every line, both senses
      for(std::size_t k = 0; k < m_constraints.size(); ++k)
        if(m_rep[k] == k) internal::for_each_rotation_about(m_contacts, m_constraints[k].point, collect);
    const std::size_t first_translation = m_extra.size();
    internal::for_each_translation_candidate(m_contacts, collect, [&] {
      m_stopped = m_stopped || std::chrono::steady_clock::now() >= m_deadline || (m_monitor && !m_monitor(0.0));
      return m_stopped;
    });
    if(m_stopped) return;
    auto report_extras = [&](const std::vector<char>* skip) {
      for(std::uint32_t e = 0; e < m_extra.size(); ++e) {
        if(skip && (*skip)[e]) continue;
        Candidate c;
        c.line = e;
        f(static_cast<const Candidate&>(c), extra_sets[e]);
      }
    };
    auto report_vertex = [&](std::size_t k, std::uint64_t key, const internal::Feasibility_state<K>& state, const char* skip) {
      Candidate c;
      c.line = static_cast<std::uint32_t>(k);
      c.other = static_cast<std::uint32_t>((key >> 1) & 0xffffffffu);
      c.sign = 1;
      if(!skip || !skip[0]) f(static_cast<const Candidate&>(c), state.ccw());
      c.sign = -1;
      if(!skip || !skip[1]) f(static_cast<const Candidate&>(c), state.cw());
    };
    if(!maximal_only || !local_test_applies()) {
      walk_lines([&](std::size_t k, std::uint64_t key, bool first_line, const internal::Feasibility_state<K>& state) {
        if(!first_line) return; // a vertex is reported from the first of its lines only
        ++m_vertices;
        report_vertex(k, key, state, nullptr);
      }, [](std::size_t) {});
      if(!m_stopped) report_extras(nullptr);
      return;
    }
    // nodes: the extras, then sense s at the vertex whose two lowest lines have ranks a < b as node
    // extras + 2 (pair number of (a, b)) + s (pairs that are no vertex stay unused)
    const std::size_t extras = m_extra.size();
    const std::size_t L = m_lines;
    auto node_of = [&](std::uint64_t key) {
      const std::size_t a = m_line_rank[static_cast<std::size_t>(key >> 33)];
      const std::size_t b = m_line_rank[static_cast<std::size_t>((key >> 1) & 0xffffffffu)];
      return extras + 2 * (a * L - a * (a + 1) / 2 + (b - a - 1));
    };
    internal::Dominance_closure closure(extras + L * (L - 1));
    // the translations along the tangent of every line's normal, and opposite translations
    std::map<typename K::Direction_2, std::size_t> translation;
    for(std::size_t e = first_translation; e < extras; ++e) translation.emplace(typename K::Direction_2(m_extra[e].direction), e);
    auto tangent_translation = [&](std::size_t k, int s) {
      const auto& n = m_constraints[k].normal;
      return translation.find(typename K::Direction_2(typename K::Vector_2(-s * n.y(), s * n.x())))->second;
    };
    for(const auto& t : translation) {
      const std::size_t o = translation.find(-t.first)->second;
      closure.compare(t.second, extra_sets[t.second], o, extra_sets[o]);
    }
    // neighbours along each line: the vertices' sets in order, the ends' sets kept for the translations
    Bitset previous[2], first_set[2];
    std::size_t previous_node = 0, first_node = 0;
    bool on_line = false;
    walk_lines([&](std::size_t, std::uint64_t key, bool, const internal::Feasibility_state<K>& state) {
      const std::size_t v = node_of(key);
      const Bitset* here[2] = {&state.ccw(), &state.cw()};
      closure.compare(v, *here[0], v + 1, *here[1]);
      for(int s = 0; s < 2; ++s) {
        if(on_line) closure.compare(previous_node + s, previous[s], v + s, *here[s]);
        else first_set[s] = *here[s];
        previous[s] = *here[s];
      }
      if(!on_line) first_node = v;
      previous_node = v;
      on_line = true;
    }, [&](std::size_t line) {
      // where the line leaves the plane: its ends, either sense, meet the tangent translations and
      // each other (the other sense comes back from the opposite end)
      for(int t : {1, -1}) {
        const std::size_t e = tangent_translation(line, t);
        for(int s = 0; s < 2; ++s) {
          closure.compare(first_node + s, first_set[s], e, extra_sets[e]);
          closure.compare(previous_node + s, previous[s], e, extra_sets[e]);
        }
      }
      closure.compare(first_node, first_set[0], previous_node + 1, previous[1]);
      closure.compare(first_node + 1, first_set[1], previous_node, previous[0]);
      on_line = false;
    });
    if(m_stopped) return;
    ++m_pass;
    const std::vector<char> skipped = closure.skipped();
    walk_lines([&](std::size_t k, std::uint64_t key, bool first_line, const internal::Feasibility_state<K>& state) {
      if(!first_line) return;
      ++m_vertices;
      report_vertex(k, key, state, skipped.data() + node_of(key));
    }, [](std::size_t) {});
    if(!m_stopped) report_extras(&skipped);
  }

  /// True when, with `maximal_only`, `for_each_keyed_candidate()` reports maximal sets only: no
  /// convex contact (an *or* of two normals), some two normal lines cross, and fewer than 2^15
  /// distinct lines (beyond, the local test is not run: its union-find numbers every pair of lines).
  bool local_test_is_complete() const { return local_test_applies() && !m_convex_contacts; }

  /// Candidate motions examined by the last `for_each_keyed_candidate()` (both senses at every
  /// vertex, and the extra candidates), whether reported or not.
  std::size_t number_of_candidates() const { return 2 * m_vertices + m_extra.size(); }

private:
  typedef internal::Exact_value_t<typename K::FT> ET; // for Epeck: the rationals behind the lazy numbers

  // The local test needs vertices, and numbers a node for each sense of each pair of lines (32 bits)
  bool local_test_applies() const { return m_any_crossing && m_lines < (std::size_t(1) << 15); }

  // Walks every distinct line, calling vertex(k, key, first_line, state) at each vertex along
  // line k in order (key: the vertex's two lowest lines, line << 33 | other line << 1; first_line:
  // k is the lower; state: the feasible sets there) and end_line(k) after each line with vertices.
  template <class Vertex, class End_line>
  void walk_lines(Vertex vertex, End_line end_line) const
  {
    typedef CGAL::Interval_nt<false> I;
    const std::size_t nc = m_constraints.size();
    std::vector<signed char> sign(nc, 0), side(nc, 0);
    std::vector<std::size_t> group(nc, 0);
    std::vector<double> lo(nc), hi(nc);
    std::vector<ET> t(nc);
    std::vector<char> has_exact(nc, 0);
    std::vector<std::size_t> crossing, unsure, starts;
    internal::Feasibility_state<K> state(m_contacts, m_first);
    auto exact_t = [&](std::size_t k, std::size_t j) -> const ET& {
      if(!has_exact[j]) { t[j] = crossing_parameter(k, j); has_exact[j] = 1; }
      return t[j];
    };
    for(std::size_t k = 0; k < nc; ++k) {
      if(m_rep[k] != k) continue; // walk every geometric line once
      if(std::chrono::steady_clock::now() >= m_deadline ||
         (m_monitor && !m_monitor((static_cast<double>(m_pass) + static_cast<double>(k) / static_cast<double>(nc)) / static_cast<double>(m_passes)))) {
        m_stopped = true;
        return;
      }
      const auto& base = m_constraints[k];
      crossing.clear();
      unsure.clear();
      {
        CGAL::Protect_FPU_rounding<true> upward; // Interval_nt<false> needs it
        const I &bx = m_interval[k][0], &by = m_interval[k][1], &dx = m_interval[k][2], &dy = m_interval[k][3];
        for(std::size_t j = 0; j < nc; ++j) {
          has_exact[j] = 0;
          if(m_rep[j] == k) { sign[j] = 0; side[j] = 0; continue; } // the line itself
          const I &px = m_interval[j][0], &py = m_interval[j][1], &nx = m_interval[j][2], &ny = m_interval[j][3];
          const I den = dx * ny - dy * nx; // cross(d, n_j)
          if(!(den.inf() > 0 || den.sup() < 0)) { unsure.push_back(j); continue; }
          // the line of j crosses at base.point + t d; the orientation of base.point + s d with
          // respect to line j is sign(cross(n_j, base.point - p_j) + s cross(n_j, d)): it is 0 at
          // s = t, and has the sign of cross(n_j, d) = -den beyond it
          const I tj = ((px - bx) * ny - (py - by) * nx) / den;
          if(!(std::isfinite(tj.inf()) && std::isfinite(tj.sup()))) { unsure.push_back(j); continue; } // overflow
          lo[j] = tj.inf();
          hi[j] = tj.sup();
          side[j] = den.inf() > 0 ? -1 : 1;
          crossing.push_back(j);
        }
      }
      for(std::size_t j : unsure) { // decided exactly: the sign of the denominator, the parameter
        const ET den = m_exact[k][2] * m_exact[j][3] - m_exact[k][3] * m_exact[j][2];
        const CGAL::Sign ds = CGAL::sign(den);
        if(ds == CGAL::ZERO) { // parallel: a constant sign along the line
          const auto& x = m_constraints[j];
          sign[j] = static_cast<signed char>(CGAL::orientation(x.point, x.point + x.normal, base.point));
          side[j] = 0;
          continue;
        }
        const std::pair<double, double> iv = CGAL::to_interval(exact_t(k, j));
        lo[j] = iv.first;
        hi[j] = iv.second;
        side[j] = static_cast<signed char>(-static_cast<int>(ds));
        crossing.push_back(j);
      }
      if(crossing.empty()) continue;
      // sorted by lower ends; a run whose intervals overlap (one chain) is sorted exactly, and an
      // interval that starts beyond every earlier upper end lies beyond all of them
      std::sort(crossing.begin(), crossing.end(), [&](std::size_t a, std::size_t b) { return lo[a] < lo[b]; });
      starts.clear();
      for(std::size_t i = 0; i < crossing.size();) {
        std::size_t end = i + 1;
        double reach = hi[crossing[i]];
        while(end < crossing.size() && lo[crossing[end]] <= reach) reach = (std::max)(reach, hi[crossing[end++]]);
        if(end - i > 1) {
          for(std::size_t q = i; q < end; ++q) exact_t(k, crossing[q]);
          std::sort(crossing.begin() + i, crossing.begin() + end, [&](std::size_t a, std::size_t b) { return t[a] < t[b]; });
          for(std::size_t q = i; q < end; ++q)
            if(q == i || t[crossing[q - 1]] < t[crossing[q]]) starts.push_back(q);
        } else {
          starts.push_back(i);
        }
        i = end;
      }
      starts.push_back(crossing.size());
      for(std::size_t g = 0; g + 1 < starts.size(); ++g)
        for(std::size_t i = starts[g]; i < starts[g + 1]; ++i) group[crossing[i]] = g;
      // signs at the first vertex: before their crossing, constraints have the opposite sign
      for(std::size_t j : crossing) sign[j] = group[j] == 0 ? 0 : static_cast<signed char>(-side[j]);
      for(std::size_t i = 0; i < m_contacts.size(); ++i) state.update(i, sign);
      for(std::size_t g = 0; g + 1 < starts.size(); ++g) {
        if(g > 0) {
          for(std::size_t i = starts[g - 1]; i < starts[g]; ++i) sign[crossing[i]] = side[crossing[i]];
          for(std::size_t i = starts[g]; i < starts[g + 1]; ++i) sign[crossing[i]] = 0;
          for(std::size_t i = starts[g - 1]; i < starts[g + 1]; ++i) state.update(m_constraints[crossing[i]].contact, sign);
        }
        // the vertex's key: its two lowest lines (k may be one), each a line's first constraint
        std::size_t low = k, second = nc;
        for(std::size_t i = starts[g]; i < starts[g + 1]; ++i) {
          const std::size_t r = m_rep[crossing[i]];
          if(r < low) { second = low; low = r; }
          else if(r != low && r < second) second = r;
        }
        vertex(k, (std::uint64_t(low) << 33) | (std::uint64_t(second) << 1), low == k, static_cast<const internal::Feasibility_state<K>&>(state));
      }
      end_line(k);
    }
  }


  // The parameter t of the crossing of line j with line k, at point_k + t normal_k, exactly.
  ET crossing_parameter(std::size_t k, std::size_t j) const
  {
    const auto &b = m_exact[k], &x = m_exact[j];
    return ((x[0] - b[0]) * x[3] - (x[1] - b[1]) * x[2]) / (b[2] * x[3] - b[3] * x[2]);
  }

  const std::vector<Contact_point_2<K>>& m_contacts;
  std::vector<Normal_constraint_2<K>> m_constraints;
  std::vector<std::size_t> m_first;
  std::vector<std::size_t> m_rep;
  std::size_t m_lines = 0, m_vertices = 0;
  bool m_any_crossing = false, m_convex_contacts = false;
  std::vector<std::size_t> m_line_rank; // of every line's first constraint: 0, 1, ... in order
  std::vector<std::array<ET, 4>> m_exact;                   // exact p.x, p.y, n.x, n.y of every constraint
  std::vector<std::array<CGAL::Interval_nt<false>, 4>> m_interval; // their enclosures
  std::vector<Motion_2<K>> m_extra;                         // the extra candidates of the last walk
  std::chrono::steady_clock::time_point m_deadline = (std::chrono::steady_clock::time_point::max)();
  std::function<bool(double)> m_monitor;
  mutable bool m_stopped = false;
  std::size_t m_pass = 0, m_passes = 1; // of the last walk, for the monitor's fraction
};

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

/*!
\ingroup PkgSeparationLowerBound2Ref
Candidate feasible sets reduced to the maximal ones: duplicates merged (the first
motion found is kept), sets contained in another set dropped.
*/
template <class K>
struct Maximal_family_2
{
  std::size_t candidates = 0;            ///< candidate motions evaluated
  std::size_t distinct = 0;              ///< distinct feasible sets among them
  std::vector<Motion_2<K>> motions;      ///< one motion per maximal set
  std::vector<Bitset> sets;              ///< the maximal sets, largest first
};

namespace internal {

template <class K>
int candidate_slot(const Motion_2<K>& m) { return m.is_rotation() ? (m.sign > 0 ? 0 : 1) : 2; }
template <class C>
auto candidate_slot(const C& c) -> decltype(c.slot()) { return c.slot(); }

} // namespace internal

/*!
Collects the candidates of `enumerate(f)`, which calls `f(const Stored&, const Bitset&)` for
every candidate, into their maximal family; `motion(stored)` gives the `Motion_2<K>` of the kept
ones only (so an engine may pass a few-byte key, `Normal_line_walk_2::Candidate`, and construct
the motions of the maximal sets alone). `Stored` also tells which kind of candidate it is:
`stored.slot()` or, for `Motion_2<K>`, its kind and sense.

The distinct sets are stored in one flat array of words; a set is dropped when a kept set (largest
first) contains it: only the kept sets through its rarest element are tried. With
`enumerated_sets_are_maximal` (the enumeration vouches for it, as
`Normal_line_walk_2::for_each_keyed_candidate()` with `maximal_only` does when its local test is
complete), only duplicates are merged.
*/
template <class K, class Stored, class Enumerate, class Make_motion>
Maximal_family_2<K> maximal_family_of(std::size_t number_of_contacts, Enumerate enumerate, Make_motion motion,
                                      bool enumerated_sets_are_maximal = false)
{
  Maximal_family_2<K> out;
  const std::size_t W = (number_of_contacts + 63) / 64; // words per set (Bitset blocks)
  // the distinct sets, W words each, in chunks of 2^14 sets (a growing vector would need up to
  // three times the room while it moves)
  const std::size_t chunk_sets = std::size_t(1) << 14;
  std::vector<std::vector<std::uint64_t>> pool;
  std::vector<Stored> stored;
  auto words = [&](std::size_t i) { return pool[i >> 14].data() + (i & (chunk_sets - 1)) * W; };
  auto hash = [&](std::size_t i) { return boost::hash_range(words(i), words(i) + W); };
  auto equal = [&](std::size_t i, std::size_t j) { return std::equal(words(i), words(i) + W, words(j)); };
  std::unordered_set<std::size_t, decltype(hash), decltype(equal)> index(1024, hash, equal);
  Bitset last[3]; // the previous set of each kind of motion: neighbours along a line often agree
  enumerate([&](const Stored& m, const Bitset& b) {
    ++out.candidates;
    if(b.none()) return;
    Bitset& prev = last[internal::candidate_slot(m)];
    if(prev == b) return; // already in the index
    prev = b;
    const std::size_t id = stored.size();
    if(id % chunk_sets == 0 && pool.size() == id / chunk_sets) pool.emplace_back().reserve(chunk_sets * W);
    std::vector<std::uint64_t>& chunk = pool.back();
    boost::to_block_range(b, std::back_inserter(chunk));
    if(index.insert(id).second) stored.push_back(m);
    else chunk.resize((id % chunk_sets) * W);
  });
  index.clear();
  const std::size_t count = stored.size();
  out.distinct = count;
  std::vector<std::size_t> size(count, 0);
  for(std::size_t i = 0; i < count; ++i)
    for(std::size_t w = 0; w < W; ++w) size[i] += static_cast<std::size_t>(__builtin_popcountll(words(i)[w]));
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return size[a] > size[b]; });
  // a superset of S contains every element of S: only the kept sets through S's rarest element are
  // tried, their words compared in a copy of the kept sets (in the order kept: fewer cache misses)
  std::vector<std::vector<std::uint32_t>> kept_with(number_of_contacts);
  std::vector<std::size_t> kept;
  std::vector<std::uint64_t> kept_words;
  for(std::size_t i : order) {
    if(enumerated_sets_are_maximal) { kept.push_back(i); continue; }
    const std::uint64_t* s = words(i);
    std::size_t rare = number_of_contacts;
    Set_cover::internal::for_each_bit(s, W, [&](std::size_t e) {
      if(rare == number_of_contacts || kept_with[e].size() < kept_with[rare].size()) rare = e;
    });
    bool dominated = false;
    for(std::uint32_t k : kept_with[rare]) {
      const std::uint64_t* t = kept_words.data() + std::size_t(k) * W;
      std::size_t w = 0;
      while(w < W && (s[w] & ~t[w]) == 0) ++w;
      if(w == W) { dominated = true; break; }
    }
    if(dominated) continue;
    const std::uint32_t k = static_cast<std::uint32_t>(kept.size());
    kept.push_back(i);
    kept_words.insert(kept_words.end(), s, s + W);
    Set_cover::internal::for_each_bit(s, W, [&](std::size_t e) { kept_with[e].push_back(k); });
  }
  for(std::size_t i : kept) {
    Bitset b(words(i), words(i) + W);
    b.resize(number_of_contacts);
    out.sets.push_back(std::move(b));
    out.motions.push_back(motion(stored[i]));
  }
  return out;
}

/// Collects the candidates of `enumerate(f)`, which calls `f(const Motion_2<K>&, const Bitset&)`,
/// into their maximal family (`maximal_family_of()` with the motions themselves stored).
template <class K, class Enumerate>
Maximal_family_2<K> maximal_family(std::size_t number_of_contacts, Enumerate enumerate)
{
  return maximal_family_of<K, Motion_2<K>>(number_of_contacts, enumerate, [](const Motion_2<K>& m) { return m; });
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_NORMAL_LINE_ARRANGEMENT_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_LOWER_BOUND_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_LOWER_BOUND_2_H

#include <CGAL/Separation_lower_bound_2/Contact_points_2.h>
#include <CGAL/Separation_lower_bound_2/Interlocked_pair_2.h>
#include <CGAL/Separation_lower_bound_2/Motion_2.h>
#include <CGAL/Separation_lower_bound_2/Normal_line_arrangement_2.h>
#include <CGAL/Separation_lower_bound_2/Set_cover.h>
#include <CGAL/Separation_lower_bound_2/Twist_cone_arrangement_2.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref
How the candidate motions are enumerated. The first two are the graphical method
(paper Section II-A: rotation centres at the vertices of the normal-line
arrangement), the last two the linear-algebraic method (Section II-B: twists at the
vertices of the cone arrangement on the sphere). All four give the same maximal
feasible sets for the same contact points (tested).
*/
enum class Candidate_engine {
  line_walk,        ///< graphical: `Normal_line_walk_2`, line by line, no global arrangement (default, fastest)
  arrangement,      ///< graphical: `Normal_line_arrangement_2`, the CGAL `Arrangement_2` and a walk along its lines
  cone_arrangement, ///< algebraic: `Twist_cone_arrangement_2`, great circles in a CGAL arrangement on the sphere
  null_space        ///< algebraic: the paper's Algorithm 2, `for_each_null_space_candidate()` (quadratic, slow)
};

/// `"graphical"` or `"algebraic"`: the method an engine belongs to.
inline const char* method_of(Candidate_engine e)
{
  return (e == Candidate_engine::line_walk || e == Candidate_engine::arrangement) ? "graphical" : "algebraic";
}

/// `"lines"`, `"arrangement"`, `"cones"` or `"pairs"` (the names of `divsep lower-bound --engine`).
inline const char* to_string(Candidate_engine e)
{
  switch(e) {
    case Candidate_engine::line_walk: return "lines";
    case Candidate_engine::arrangement: return "arrangement";
    case Candidate_engine::cone_arrangement: return "cones";
    default: return "pairs";
  }
}

/*!
\ingroup PkgSeparationLowerBound2Ref
Settings of `compute_lower_bound_2()`.
*/
struct Lower_bound_options
{
  Candidate_engine engine = Candidate_engine::line_walk; ///< method and candidate enumeration
  Vertex_model vertex_model = Vertex_model::strong; ///< how convex vertices are modelled
  std::size_t points_per_edge = 3;                   ///< K points per contact segment (K >= 2)
  /// `line_walk` only: drop the non-maximal candidates by comparing neighbours of the arrangement
  /// (`Normal_line_walk_2::for_each_keyed_candidate()` with `maximal_only`) before the dominance
  /// filter, which is then skipped when the local test is complete. Same maximal sets either way.
  bool local_dominance = true;
  Set_cover::Options cover;                          ///< solver and time limit
};

/*!
\ingroup PkgSeparationLowerBound2Ref

A lower bound on the number of pieces B must be cut into, with its certificate:
the contact points, the maximal feasible sets with one motion each, and the
cover (chosen sets with their motions). `check_lower_bound_2()` re-validates it.

The bound is the minimum number of maximal feasible sets covering all contact
points (`cover.optimal`), or a proven lower bound on that minimum: the certified
LP bound (`cover.dual`) or ceil(greedy / H(d)).
*/
template <class K>
struct Lower_bound_2
{
  std::string method = "graphical";     ///< `method_of(engine)`
  Candidate_engine engine = Candidate_engine::line_walk;
  Vertex_model vertex_model = Vertex_model::strong;
  std::size_t points_per_edge = 3;
  std::vector<Contact_point_2<K>> contacts;
  std::size_t lines = 0;                 ///< distinct normal lines (= distinct great circles of the cone arrangement)
  std::size_t arrangement_vertices = 0;  ///< vertices of the engine's arrangement (finite vertices in the plane, or on the sphere)
  std::size_t candidate_motions = 0;     ///< candidate motions examined
  /// distinct feasible sets among the candidates given to the dominance filter (with the line
  /// walk's local dominance test, the non-maximal ones are mostly or entirely dropped before)
  std::size_t distinct_sets = 0;
  std::vector<Motion_2<K>> maximal_motions;
  std::vector<Bitset> maximal_sets;
  Set_cover::Result cover;               ///< indices into the maximal sets
  std::size_t lower_bound = 0;
  double seconds_contacts = 0, seconds_arrangement = 0, seconds_candidates = 0, seconds_cover = 0, seconds_total = 0;

  /// The contact ids of maximal set `i`.
  std::vector<std::size_t> ids(std::size_t i) const
  {
    std::vector<std::size_t> r;
    for(std::size_t j = maximal_sets[i].find_first(); j != Bitset::npos; j = maximal_sets[i].find_next(j)) r.push_back(j);
    return r;
  }
};

namespace internal {
inline double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref
Finishes a lower bound from a maximal family (shared by the graphical and the
linear-algebraic method): solves the set cover and fills `r`.
*/
template <class K>
void solve_cover(Lower_bound_2<K>& r, Maximal_family_2<K>&& family, const Lower_bound_options& options)
{
  const auto t = std::chrono::steady_clock::now();
  r.candidate_motions = family.candidates;
  r.distinct_sets = family.distinct;
  r.maximal_motions = std::move(family.motions);
  r.maximal_sets = std::move(family.sets);
  r.cover = Set_cover::solve(r.contacts.size(), r.maximal_sets, options.cover);
  r.lower_bound = r.cover.lower_bound;
  r.seconds_cover = internal::seconds_since(t);
}

/*!
\ingroup PkgSeparationLowerBound2Ref

The lower bound, exactly: contact points sampled with `options.points_per_edge` per
contact segment, the candidate motions of `options.engine` with their exact feasible
sets, reduced to the maximal sets, then minimum set cover.
- graphical method (paper Section II-A, Algorithm 1): rotations about the vertices
  of the arrangement of the normal lines, plus translations (`line_walk`, `arrangement`);
- linear-algebraic method (Section II-B, Algorithm 2): twists at the vertices of the
  arrangement of great circles m . u = 0 on the sphere (`cone_arrangement`), or at the
  null spaces of all pairs of rows (`null_space`).

Both methods give the same maximal sets, hence the same bound and the same kind of
certificate; `check_lower_bound_2()` validates either.

\throws Invalid_input if `options.points_per_edge < 2`.
*/
template <class K>
Lower_bound_2<K> compute_lower_bound_2(const Interlocked_pair_2<K>& pair, const Lower_bound_options& options = Lower_bound_options())
{
  const auto t0 = std::chrono::steady_clock::now();
  Lower_bound_2<K> r;
  r.engine = options.engine;
  r.method = method_of(options.engine);
  r.vertex_model = options.vertex_model;
  r.points_per_edge = options.points_per_edge;
  r.contacts = sample_contact_points(pair, options.points_per_edge, options.vertex_model);
  r.seconds_contacts = internal::seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  Maximal_family_2<K> family;
  // engines with an arrangement: its construction is timed apart from the candidates
  auto from_arrangement = [&](const auto& arr) {
    r.lines = arr.number_of_lines();
    r.arrangement_vertices = arr.number_of_vertices();
    r.seconds_arrangement = internal::seconds_since(t1);
    const auto t2 = std::chrono::steady_clock::now();
    family = maximal_family<K>(r.contacts.size(), [&](auto f) { arr.for_each_candidate(f); });
    r.seconds_candidates = internal::seconds_since(t2);
  };
  switch(options.engine) {
    case Candidate_engine::arrangement: from_arrangement(Normal_line_arrangement_2<K>(r.contacts)); break;
    case Candidate_engine::cone_arrangement: from_arrangement(Twist_cone_arrangement_2<K>(r.contacts)); break;
    case Candidate_engine::null_space: {
      r.lines = internal::Twist_rows<K>(r.contacts).representative.size();
      family = maximal_family<K>(r.contacts.size(), [&](auto f) { for_each_null_space_candidate(r.contacts, f); });
      r.arrangement_vertices = family.candidates; // one candidate per null-space direction
      r.seconds_candidates = internal::seconds_since(t1);
      break;
    }
    default: {
      Normal_line_walk_2<K> walk(r.contacts);
      r.lines = walk.number_of_lines();
      // non-maximal sets dropped by the walk's local test (for edge and concave contacts, all of
      // them), the others by the dominance filter
      family = maximal_family_of<K, typename Normal_line_walk_2<K>::Candidate>(
        r.contacts.size(), [&](auto f) { walk.for_each_keyed_candidate(f, options.local_dominance); },
        [&](const typename Normal_line_walk_2<K>::Candidate& c) { return walk.motion(c); },
        options.local_dominance && walk.local_test_is_complete());
      family.candidates = walk.number_of_candidates();
      r.arrangement_vertices = walk.number_of_vertices();
      r.seconds_candidates = internal::seconds_since(t1); // the walk does both: no separate arrangement stage
    }
  }
  solve_cover(r, std::move(family), options);
  r.seconds_total = internal::seconds_since(t0);
  return r;
}

/*!
\ingroup PkgSeparationLowerBound2Ref

Re-checks a lower bound exactly, independently of how it was computed, and
returns an empty string when it is valid, otherwise the first problem found:
- every maximal set is exactly the set of contacts feasible for its motion
  (`is_feasible()`, the reference predicate);
- the cover's sets are maximal sets and cover every contact;
- `lower_bound` is at most the cover size and is justified: by optimality, by an
  exactly feasible LP dual (y >= 0, sum over every maximal set <= 1, ceil(sum y)
  >= the claimed LP bound), by contacts no two of which share a maximal set, by
  ceil(greedy / H(d)) recomputed, or by the search's finished levels
  (`Set_cover::Result::search_bound`: like optimality, a result of the branch and
  bound, which this function does not re-run).
*/
template <class K>
std::string check_lower_bound_2(const Lower_bound_2<K>& r)
{
  const std::size_t n = r.contacts.size();
  if(r.maximal_sets.size() != r.maximal_motions.size()) return "maximal sets and motions differ in number";
  std::vector<std::array<typename K::Point_2, 2>> ahead(n); // point + normal, once per constraint
  for(std::size_t c = 0; c < n; ++c)
    for(std::size_t k = 0; k < r.contacts[c].normals.size() && k < 2; ++k) ahead[c][k] = r.contacts[c].point + r.contacts[c].normals[k];
  for(std::size_t i = 0; i < r.maximal_sets.size(); ++i) {
    if(r.maximal_sets[i].size() != n) return "maximal set " + std::to_string(i) + " has the wrong universe";
    for(std::size_t c = 0; c < n; ++c)
      if(r.maximal_sets[i][c] != is_feasible(r.contacts[c], r.maximal_motions[i], ahead[c].data()))
        return "maximal set " + std::to_string(i) + ": contact " + std::to_string(c) +
               (r.maximal_sets[i][c] ? " is listed but cannot move" : " can move but is not listed");
  }
  if(!Set_cover::is_cover(n, r.maximal_sets, r.cover.cover)) return "the cover does not cover every contact";
  if(r.lower_bound > r.cover.cover.size()) return "the lower bound exceeds the size of a cover";
  if(r.cover.optimal) {
    if(r.lower_bound != r.cover.cover.size()) return "an optimal cover must give the bound";
    return "";
  }
  // recomputed from the greedy cover itself, for which Chvatal's bound holds
  std::size_t justified = Set_cover::greedy_over_H(Set_cover::greedy_cover(n, r.maximal_sets).size(), r.maximal_sets);
  if(!r.cover.independent.empty()) {
    for(std::size_t i : r.cover.independent)
      if(i >= n) return "an independent contact id is out of range";
    if(!Set_cover::are_independent(r.maximal_sets, r.cover.independent))
      return "two 'independent' contacts share a maximal set";
    justified = (std::max)(justified, r.cover.independent.size());
  }
  if(r.cover.has_lp) {
    if(r.cover.dual.size() != n || !Set_cover::is_dual_feasible(r.maximal_sets, r.cover.dual))
      return "the LP dual certificate is not feasible";
    justified = (std::max)(justified, Set_cover::dual_bound(r.cover.dual));
  }
  if(r.cover.search_bound > r.cover.cover.size()) return "the search's bound exceeds the size of a cover";
  justified = (std::max)(justified, r.cover.search_bound);
  if(r.lower_bound > justified)
    return "the lower bound is not justified by the LP dual, independent contacts, greedy / H(d) or the search's levels";
  return "";
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_LOWER_BOUND_2_H

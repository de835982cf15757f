// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_VERIFY_LOWER_BOUND_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_VERIFY_LOWER_BOUND_2_H

// The checker of a lower bound's certificate, independent of how the bound was computed.

#include <CGAL/Separation_lower_bound_2/Certificate_verdict.h>
#include <CGAL/Separation_lower_bound_2/Set_cover.h>
#include <CGAL/Separation_lower_bound_2/internal/Filtered_feasibility.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref
The verdict of `verify_lower_bound_2()`. With a deadline the check may stop early: `stopped`
is then true, and `valid` says whether what was checked still proves a bound (`bound`, with
`complete` false).
*/
struct Lower_bound_verdict : Certificate_verdict
{
  /// The bound the check proves: `Lower_bound_2::lower_bound` when `complete`; else the part of it
  /// resting on the checked contacts only (the LP dual and the independent contacts).
  std::size_t bound = 0;
  /// The contacts on which every maximal set was checked: all of them when `complete`; else the
  /// contacts the bound rests on (the core or reduced instance, the LP dual's support, the
  /// independent contacts; the cover's sets are checked in full first).
  std::size_t contacts_checked = 0;
};

/*!
\ingroup PkgSeparationLowerBound2Ref
What `verify_lower_bound_2()` re-checks of the maximal sets' memberships.
*/
enum class Check_scope {
  everything,             ///< every membership of every maximal set
  /// the cover's sets on every contact, the other sets on the contacts the bound rests on (the
  /// core or reduced instance, the LP dual's support, the independent contacts); everything when
  /// those do not prove the whole bound
  what_the_bound_rests_on
};

namespace internal {

// memberships of the maximal sets `sets` on the contacts `on`, against the reference predicate
// (is_feasible(), filtered); the first mismatch in `problem`, or `stopped` at the deadline (asked
// every 256 sets)
template <class K, class Out_of_time>
bool check_memberships(const Lower_bound_2<K>& r, const Filtered_feasibility<K>& feasible, const std::vector<std::size_t>& sets,
                       const std::vector<std::size_t>& on, Out_of_time out_of_time, std::string& problem, bool& stopped)
{
  for(std::size_t k = 0; k < sets.size(); ++k) {
    if((k & 255) == 0 && out_of_time()) {
      stopped = true;
      return false;
    }
    const std::size_t i = sets[k];
    feasible.for_each(r.maximal_motions[i], on, [&](std::size_t, std::size_t c, bool can_move) {
      if(problem.empty() && r.maximal_sets[i][c] != can_move)
        problem = "maximal set " + std::to_string(i) + ": contact " + std::to_string(c) +
                  (can_move ? " can move but is not listed" : " is listed but cannot move");
    });
    if(!problem.empty()) return false;
  }
  return true;
}

// the cover, the ranges and the certificates' shapes; empty, or the first problem
template <class K>
std::string structure_problem(const Lower_bound_2<K>& r)
{
  const std::size_t n = r.contacts.size();
  if(!r.complete) return "the candidate phase was stopped (" + r.stopped_in + "): nothing is proven";
  if(r.maximal_sets.size() != r.maximal_motions.size()) return "maximal sets and motions differ in number";
  for(std::size_t i = 0; i < r.maximal_sets.size(); ++i)
    if(r.maximal_sets[i].size() != n) return "maximal set " + std::to_string(i) + " has the wrong universe";
  for(std::size_t s : r.cover.cover)
    if(s >= r.maximal_sets.size()) return "a cover set is out of range";
  if(!r.sampled_ids.empty()) {
    if(r.sampled_ids.size() != n) return "the subset's sampled ids and the contacts differ in number";
    for(std::size_t i = 0; i < n; ++i)
      if((i > 0 && r.sampled_ids[i] <= r.sampled_ids[i - 1]) || r.sampled_ids[i] >= r.contacts_sampled)
        return "the subset's sampled ids are not increasing ids of the sampled contacts";
    if(!r.sampled_contacts.empty()) {
      if(r.sampled_contacts.size() != r.contacts_sampled) return "the sampled contacts and their count differ";
      for(std::size_t i = 0; i < n; ++i) {
        const auto& a = r.contacts[i];
        const auto& b = r.sampled_contacts[r.sampled_ids[i]];
        if(a.point != b.point || a.kind != b.kind || a.normals != b.normals)
          return "contact " + std::to_string(i) + " is not sampled contact " + std::to_string(r.sampled_ids[i]);
      }
    }
  }
  if(r.frees_all_sampled) {
    if(r.sampled_ids.empty() || r.sampled_contacts.empty()) return "'frees every sampled contact' is claimed without the sampled contacts";
    if(!r.cover.optimal) return "'frees every sampled contact' is claimed for a cover not proven minimum";
    const std::vector<std::size_t> left = not_freed_by_cover(r);
    if(!left.empty()) return "sampled contact " + std::to_string(left.front()) + " is freed by no motion of the cover";
  }
  return {};
}

// verify_lower_bound_2() with `out_of_time(part)` asked every 256 sets of part 1 (the contacts
// the LP dual and the independent contacts rest on) and part 2 (the others); the cover's sets
// are checked in full before, with no deadline (there are few)
template <class K, class Out_of_time>
Lower_bound_verdict verify_lower_bound_until(const Lower_bound_2<K>& r, Out_of_time out_of_time, Check_scope scope = Check_scope::everything)
{
  const auto t0 = std::chrono::steady_clock::now();
  Lower_bound_verdict v;
  auto done = [&](std::string why) {
    v.valid = why.empty();
    v.problem = std::move(why);
    v.timings.total = internal::seconds_since(t0);
    return v;
  };
  std::string problem = structure_problem(r);
  if(!problem.empty()) return done(problem);
  const std::size_t n = r.contacts.size();
  const Filtered_feasibility<K> feasible(r.contacts);
  std::vector<std::size_t> all(n);
  for(std::size_t c = 0; c < n; ++c) all[c] = c;
  bool stopped = false;
  if(!check_memberships(r, feasible, r.cover.cover, all, [] { return false; }, problem, stopped)) return done(problem);
  std::vector<char> in_cover(r.maximal_sets.size(), 0);
  for(std::size_t s : r.cover.cover) in_cover[s] = 1;
  std::vector<std::size_t> others; // the maximal sets not in the cover, checked below
  for(std::size_t s = 0; s < r.maximal_sets.size(); ++s)
    if(!in_cover[s]) others.push_back(s);
  if(!Set_cover::is_cover(n, r.maximal_sets, r.cover.cover)) return done("the cover does not cover every contact");
  if(r.lower_bound > r.cover.cover.size()) return done("the lower bound exceeds the size of a cover");
  for(std::size_t i : r.cover.independent)
    if(i >= n) return done("an independent contact id is out of range");
  for(std::size_t i : r.cover.kernel)
    if(i >= n) return done("a contact id of the reduced instance is out of range");
  if(r.cover.has_lp && r.cover.dual.size() != n) return done("the LP dual certificate is not feasible");
  // first the contacts the bound rests on: those of the reduced instance (any subset of the
  // contacts gives a valid bound: its minimum cover is at most the full one), and the LP dual's
  // support and the independent contacts
  std::vector<char> first(n, 0);
  for(std::size_t i : r.cover.kernel) first[i] = 1;
  for(std::size_t i : r.cover.independent) first[i] = 1;
  if(r.cover.has_lp)
    for(std::size_t c = 0; c < n; ++c)
      if(r.cover.dual[c] != 0) first[c] = 1;
  std::vector<std::size_t> on_first, on_rest;
  for(std::size_t c = 0; c < n; ++c) (first[c] ? on_first : on_rest).push_back(c);
  if(!check_memberships(r, feasible, others, on_first, [&] { return out_of_time(1); }, problem, stopped)) {
    v.stopped = stopped;
    return done(stopped ? "the time limit stopped the certificate check before the sets were checked on the contacts the bound rests on" : problem);
  }
  std::size_t partial = 0;
  if(!r.cover.independent.empty()) {
    if(!Set_cover::are_independent(r.maximal_sets, r.cover.independent)) return done("two 'independent' contacts share a maximal set");
    partial = r.cover.independent.size();
  }
  if(r.cover.has_lp) {
    if(!Set_cover::is_dual_feasible(r.maximal_sets, r.cover.dual)) return done("the LP dual certificate is not feasible");
    partial = (std::max)(partial, Set_cover::dual_bound(r.cover.dual));
  }
  if(r.cover.search_bound > r.cover.cover.size()) return done("the search's bound exceeds the size of a cover");
  if(!r.cover.kernel.empty()) // the search ran on the reduced instance: its results rest on its contacts
    partial = (std::max)(partial, r.cover.optimal ? r.cover.cover.size() : r.cover.search_bound);
  if(scope == Check_scope::what_the_bound_rests_on && partial >= r.lower_bound && !on_first.empty()) {
    v.bound = r.lower_bound;
    v.contacts_checked = on_first.size();
    return done("");
  }
  if(!check_memberships(r, feasible, others, on_rest, [&] { return out_of_time(2); }, problem, stopped)) {
    if(!stopped) return done(problem);
    v.stopped = true;
    v.bound = (std::min)(partial, r.lower_bound);
    v.contacts_checked = on_first.size();
    return done(partial > 0 ? std::string() : "the time limit stopped the certificate check; the contacts checked prove no bound");
  }
  v.complete = true;
  v.contacts_checked = n;
  v.bound = r.lower_bound;
  if(r.cover.optimal) return done(r.lower_bound != r.cover.cover.size() ? "an optimal cover must give the bound" : "");
  std::size_t justified = (std::max)(partial, r.cover.search_bound);
  // else recomputed from the greedy cover itself, for which Chvatal's bound holds
  if(r.lower_bound > justified)
    justified = (std::max)(justified, Set_cover::greedy_over_H(Set_cover::greedy_cover(n, r.maximal_sets).size(), r.maximal_sets));
  if(r.lower_bound > justified)
    return done("the lower bound is not justified by the LP dual, independent contacts, greedy / H(d) or the search's levels");
  return done("");
}

} // namespace internal

/*!
\ingroup PkgSeparationLowerBound2Ref

Re-checks a lower bound exactly, independently of how it was computed:
- every maximal set is exactly the set of contacts feasible for its motion
  (`is_feasible()`, the reference predicate);
- the cover's sets are maximal sets and cover every contact;
- `lower_bound` is at most the cover size and is justified: by optimality, by an
  exactly feasible LP dual (y >= 0, sum over every maximal set <= 1, ceil(sum y)
  >= the claimed LP bound), by contacts no two of which share a maximal set, by
  ceil(greedy / H(d)) recomputed, or by the search's finished levels
  (`Set_cover::Result::search_bound`: like optimality, a result of the branch and
  bound, which this function does not re-run).

The cover's sets are checked in full first. The memberships of the other sets are then checked
on the contacts the bound rests on: those of the core or reduced instance the search ran on
(`Set_cover::Result::kernel`; any subset of the contacts gives a valid bound, so the optimum
or the search's levels proven there need nothing else), the LP dual's support and the
independent contacts; then on all the other contacts. With `Check_scope::what_the_bound_rests_on`
the check ends before those others when the first part proves the whole bound
(`Lower_bound_verdict::complete` false, `stopped` false). A check that reaches `deadline` in that
second part stops there and proves the bound of the first (`Lower_bound_verdict::complete` false,
`stopped` true, `valid` true if that bound is positive); one that reaches it earlier proves
nothing (`valid` false). A result whose candidate phase was stopped
(`Lower_bound_2::complete` false) proves nothing either.
*/
template <class K>
Lower_bound_verdict verify_lower_bound_2(const Lower_bound_2<K>& r,
                                         std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)(),
                                         Check_scope scope = Check_scope::everything)
{
  return internal::verify_lower_bound_until(r, [deadline](int) { return std::chrono::steady_clock::now() >= deadline; }, scope);
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_VERIFY_LOWER_BOUND_2_H

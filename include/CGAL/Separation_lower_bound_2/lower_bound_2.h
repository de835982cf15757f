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
#include <CGAL/Separation_lower_bound_2/internal/Filtered_feasibility.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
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

/// The name of the enumerator: `"line_walk"`, `"arrangement"`, `"cone_arrangement"` or `"null_space"`.
inline const char* to_string(Candidate_engine e)
{
  switch(e) {
    case Candidate_engine::line_walk: return "line_walk";
    case Candidate_engine::arrangement: return "arrangement";
    case Candidate_engine::cone_arrangement: return "cone_arrangement";
    default: return "null_space";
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
  /// `line_walk` only: threads of the walk (`Normal_line_walk_2::set_threads()`; 0, the default:
  /// one per core, one below 128 normal lines). The result is the same for any number.
  std::size_t threads = 0;
  /// The work bounded by contacts: when nonzero and below the number sampled, only this many of
  /// the sampled contacts are used, evenly spaced along the boundary of A (`evenly_spaced_ids()`).
  /// A subset of the contacts still gives a valid lower bound for the whole pair, never above the
  /// bound of all of them (a cover of all the contacts is one of the subset), but possibly below
  /// it. The result says so (`Lower_bound_2::sampled_ids`). Default 0: all the contacts.
  std::size_t max_contacts = 0;
  /// An explicit subset: the ids, in the full sampling of `sample_contact_points()`, of the
  /// contacts to use (any order, no repeats); when not empty it takes precedence over
  /// `max_contacts`. Default: empty (all the contacts, or `max_contacts` of them).
  std::vector<std::size_t> contact_ids;
  /// With a subset (`max_contacts`, `contact_ids`; neither: `grow_from` contacts evenly spaced): when
  /// the subset's minimum cover is found, its sets are exchanged for others of the subset's
  /// maximal sets while that keeps a cover and frees more of the sampled contacts; if its motions
  /// still do not free every sampled contact, the contacts they leave are added to the subset
  /// (at most as many as it holds, evenly spaced among them, each with `grow_neighbours` sampled
  /// contacts on either side) and the bound computed again, until the cover's motions free every
  /// sampled contact (`Lower_bound_2::frees_all_sampled`: the bound is then the minimum cover of
  /// all of them, as without a subset) or the deadline stops a round (the last finished round is
  /// returned). The timings are summed over the rounds.
  bool grow_contacts = false;
  /// With `grow_contacts`: the sampled contacts on each side, along the boundary, that join the
  /// subset with a contact left (a cover's motions that fail at a contact tend to fail at its
  /// neighbours; wider neighbourhoods mean fewer, larger rounds).
  std::size_t grow_neighbours = 24;
  /// Growth without being asked: when neither a subset (`max_contacts`, `contact_ids`) nor
  /// `grow_contacts` is given and more than this many contacts are sampled, the run grows a
  /// subset as `grow_contacts` does, from `grow_from` contacts. If the growth ends with the cover's
  /// motions freeing every sampled contact, its bound is the minimum cover of all of them, as the
  /// complete run's would be (`Lower_bound_2::grown_automatically`); if not (a round's cover not a
  /// proven minimum, or the deadline), the complete run follows with what the deadline leaves, and
  /// if that one cannot finish either, the grown run's bound (valid, resting on its subset) is
  /// returned. 0: never (always the complete run unless a subset is asked for).
  std::size_t grow_above = 3000;
  /// The contacts a grown subset starts from when no subset is given (evenly spaced along A).
  std::size_t grow_from = 1000;
  Set_cover::Options cover;                          ///< solver and time limit
  /// The end of the whole computation: the line walk stops between two lines (the other engines
  /// after their enumeration), the maximal family's dominance filter and motions every 4096 sets,
  /// and the cover's time limit is cut to `cover_share` of what is left (the rest is for
  /// `verify_lower_bound_2()`). A run stopped before the cover's first cover has no bound
  /// (`Lower_bound_2::complete` false). Default: none.
  std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)();
  double cover_share = 0.6;                          ///< see `deadline`
  /// Called during the candidate phase (the line walk: before each line) with the phase's name
  /// and the fraction of it done; returning false stops the run as the deadline does (a memory
  /// limit, a user's abort). Default: none.
  std::function<bool(const char*, double)> monitor;
};

/*!
\ingroup PkgSeparationLowerBound2Ref

A lower bound on the number of pieces B must be cut into, with its certificate:
the contact points, the maximal feasible sets with one motion each, and the
cover (chosen sets with their motions). `verify_lower_bound_2()` re-validates it.

The bound is the minimum number of maximal feasible sets covering all contact
points (`cover.optimal`), or a proven lower bound on that minimum: the certified
LP bound (`cover.dual`) or ceil(greedy / H(d)).
*/
template <class K>
struct Lower_bound_2
{
  std::string method = "graphical";     ///< `method_of(engine)`
  Candidate_engine engine = Candidate_engine::line_walk; ///< the engine that enumerated the candidates
  Vertex_model vertex_model = Vertex_model::strong;      ///< how convex vertices were modelled
  std::size_t points_per_edge = 3;                       ///< K, points per contact segment
  /// the contact points used, by id (`contacts[i].id == i`): all those sampled, or the subset
  /// of `Lower_bound_options::max_contacts` or `contact_ids`
  std::vector<Contact_point_2<K>> contacts;
  std::size_t contacts_sampled = 0;      ///< the contact points sampled (`contacts.size()` unless a subset was used)
  /// A subset of the contacts was used: for each contact used, its id in the full sampling
  /// (increasing); empty when all the sampled contacts were used. The bound then holds for the
  /// whole pair but rests on these contacts only.
  std::vector<std::size_t> sampled_ids;
  /// With a subset: all the sampled contacts (`sampled_ids` index them); empty otherwise.
  std::vector<Contact_point_2<K>> sampled_contacts;
  /// With a subset whose cover is a proven minimum: the cover's motions free every sampled contact
  /// (each contact is feasible for one of them). The minimum cover of all the sampled contacts is
  /// then at most the cover's size, and at least the subset's minimum, which it is: `lower_bound`
  /// is the minimum of all of them. Checked by `verify_lower_bound_2()`.
  bool frees_all_sampled = false;
  std::size_t contact_rounds = 1;       ///< rounds of `Lower_bound_options::grow_contacts` (1 without)
  /// The subset was grown without being asked (`Lower_bound_options::grow_above`)
  bool grown_automatically = false;
  std::size_t lines = 0;                 ///< distinct normal lines (= distinct great circles of the cone arrangement)
  std::size_t arrangement_vertices = 0;  ///< vertices of the engine's arrangement (finite vertices in the plane, or on the sphere)
  std::size_t candidate_motions = 0;     ///< candidate motions examined
  /// distinct feasible sets among the candidates given to the dominance filter (with the line
  /// walk's local dominance test, the non-maximal ones are mostly or entirely dropped before)
  std::size_t distinct_sets = 0;
  std::vector<Motion_2<K>> maximal_motions; ///< one motion per maximal set
  std::vector<Bitset> maximal_sets;         ///< the maximal feasible sets (bit i: contact i)
  Set_cover::Result cover;               ///< indices into the maximal sets
  std::size_t lower_bound = 0;          ///< proven (see `verify_lower_bound_2()`)
  /// False when `Lower_bound_options::deadline` or the monitor stopped the run before anything
  /// was proven (`stopped_in` says where): in the candidate phase (the family is incomplete, no
  /// cover was solved), or in the cover's greedy, before its first cover. Nothing is proven then.
  bool complete = true;
  std::string stopped_in;               ///< the phase a stop happened in (`contacts`, `candidates`, `cover`)
  /// Wall-clock seconds of the stages (`arrangement`: the engine's arrangement, when it builds one
  /// apart from the candidates).
  struct Timings
  {
    double contacts = 0;    ///< `sample_contact_points()`
    double arrangement = 0; ///< the engine's arrangement
    double candidates = 0;  ///< the candidate motions and the maximal family
    double cover = 0;       ///< `Set_cover::solve()`
    double total = 0;       ///< all of it
  };
  Timings timings; ///< see `Timings`

  /// The contact ids of maximal set `i`.
  std::vector<std::size_t> ids(std::size_t i) const { return internal::ids_of(maximal_sets[i]); }
};

/*!
\ingroup PkgSeparationLowerBound2Ref
`m` of the ids 0, ..., n - 1, evenly spaced: floor(i n / m) for i = 0, ..., m - 1 (all of them
when m >= n). The subset `Lower_bound_options::max_contacts` selects.
*/
inline std::vector<std::size_t> evenly_spaced_ids(std::size_t n, std::size_t m)
{
  if(m > n) m = n;
  std::vector<std::size_t> ids(m);
  for(std::size_t i = 0; i < m; ++i) ids[i] = static_cast<std::size_t>((static_cast<unsigned long long>(i) * n) / m);
  return ids;
}

namespace internal {
inline double seconds_since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// keeps the contacts of `options`' subset (if any) in `r.contacts`, renumbered, and records their
// ids in the full sampling
template <class K>
void keep_subset(Lower_bound_2<K>& r, const Lower_bound_options& options)
{
  const std::size_t n = r.contacts.size();
  r.contacts_sampled = n;
  std::vector<std::size_t> keep = options.contact_ids;
  if(!keep.empty()) {
    std::sort(keep.begin(), keep.end());
    if(keep.back() >= n)
      throw Invalid_input("contact id " + std::to_string(keep.back()) + " is out of range: " + std::to_string(n) + " contacts are sampled");
    if(std::adjacent_find(keep.begin(), keep.end()) != keep.end()) throw Invalid_input("a contact id is listed twice");
  } else if(options.max_contacts != 0 && options.max_contacts < n)
    keep = evenly_spaced_ids(n, options.max_contacts);
  if(keep.empty() || keep.size() == n) return; // all of them
  std::vector<Contact_point_2<K>> kept;
  kept.reserve(keep.size());
  for(std::size_t id : keep) {
    kept.push_back(r.contacts[id]);
    kept.back().id = kept.size() - 1;
  }
  r.sampled_contacts = std::move(r.contacts);
  r.contacts = std::move(kept);
  r.sampled_ids = std::move(keep);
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
  Set_cover::Options cover = options.cover;
  cover.sets_are_maximal = true; // (a maximal family)
  if(options.deadline != (std::chrono::steady_clock::time_point::max)()) {
    const double left = std::chrono::duration<double>(options.deadline - t).count();
    cover.time_limit_seconds = (std::min)(cover.time_limit_seconds, (std::max)(0.0, left * options.cover_share));
  }
  r.cover = Set_cover::solve(r.contacts.size(), r.maximal_sets, cover);
  r.lower_bound = r.cover.lower_bound;
  r.timings.cover = internal::seconds_since(t);
}

namespace internal {

template <class K>
Lower_bound_2<K> lower_bound_once(const Interlocked_pair_2<K>& pair, const Lower_bound_options& options)
{
  const auto t0 = std::chrono::steady_clock::now();
  Lower_bound_2<K> r;
  r.engine = options.engine;
  r.method = method_of(options.engine);
  r.vertex_model = options.vertex_model;
  r.points_per_edge = options.points_per_edge;
  r.contacts = sample_contact_points(pair, options.points_per_edge, options.vertex_model);
  internal::keep_subset(r, options);
  r.timings.contacts = internal::seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  auto stop = [&](const char* where) {
    r.complete = false;
    r.stopped_in = where;
    r.timings.total = internal::seconds_since(t0);
    return r;
  };
  auto past_deadline = [&](const char* phase) {
    return std::chrono::steady_clock::now() >= options.deadline || (options.monitor && !options.monitor(phase, 1.0));
  };
  if(past_deadline("contacts")) return stop("contacts");
  const std::function<bool()> stop_family = [&] { return past_deadline("candidates"); };
  Maximal_family_2<K> family;
  // engines with an arrangement: its construction is timed apart from the candidates
  auto from_arrangement = [&](const auto& arr) {
    r.lines = arr.number_of_lines();
    r.arrangement_vertices = arr.number_of_vertices();
    r.timings.arrangement = internal::seconds_since(t1);
    const auto t2 = std::chrono::steady_clock::now();
    family = maximal_family<K>(r.contacts.size(), [&](auto f) { arr.for_each_candidate(f); }, stop_family);
    r.timings.candidates = internal::seconds_since(t2);
  };
  switch(options.engine) {
    case Candidate_engine::arrangement: from_arrangement(Normal_line_arrangement_2<K>(r.contacts)); break;
    case Candidate_engine::cone_arrangement: from_arrangement(Twist_cone_arrangement_2<K>(r.contacts)); break;
    case Candidate_engine::null_space: {
      r.lines = internal::Twist_rows<K>(r.contacts).representative.size();
      family = maximal_family<K>(r.contacts.size(), [&](auto f) { for_each_null_space_candidate(r.contacts, f); }, stop_family);
      r.arrangement_vertices = family.candidates; // one candidate per null-space direction
      r.timings.candidates = internal::seconds_since(t1);
      break;
    }
    default: {
      Normal_line_walk_2<K> walk(r.contacts);
      walk.set_deadline(options.deadline);
      walk.set_threads(options.threads);
      if(options.monitor) walk.set_monitor([&](double f) { return options.monitor("candidates", f); });
      r.lines = walk.number_of_lines();
      // non-maximal sets dropped by the walk's local test (for edge and concave contacts, all of
      // them), the others by the dominance filter
      family = maximal_family_of<K, typename Normal_line_walk_2<K>::Candidate>(
        r.contacts.size(), [&](auto f) { walk.for_each_keyed_candidate(f, options.local_dominance); },
        [&](const typename Normal_line_walk_2<K>::Candidate& c) { return walk.motion(c); },
        options.local_dominance && walk.local_test_is_complete(), stop_family);
      family.candidates = walk.number_of_candidates();
      r.arrangement_vertices = walk.number_of_vertices();
      r.timings.candidates = internal::seconds_since(t1); // the walk does both: no separate arrangement stage
      if(walk.stopped()) return stop("candidates");
    }
  }
  if(!family.complete || past_deadline("candidates")) return stop("candidates");
  solve_cover(r, std::move(family), options);
  if(r.cover.cover.empty() && !r.contacts.empty()) return stop("cover"); // stopped before its first cover
  r.timings.total = internal::seconds_since(t0);
  return r;
}

// the sampled contacts (of `r.sampled_contacts`) freed by no motion of `r`'s cover
template <class K>
std::vector<std::size_t> not_freed_by_cover(const Lower_bound_2<K>& r)
{
  const std::size_t n = r.sampled_contacts.size();
  const Filtered_feasibility<K> feasible(r.sampled_contacts);
  std::vector<std::size_t> left(n);
  for(std::size_t c = 0; c < n; ++c) left[c] = c;
  for(std::size_t s : r.cover.cover) {
    std::vector<char> freed(left.size(), 0);
    feasible.for_each(r.maximal_motions[s], left, [&](std::size_t k, std::size_t, bool can_move) { freed[k] = can_move; });
    std::vector<std::size_t> still;
    for(std::size_t k = 0; k < left.size(); ++k)
      if(!freed[k]) still.push_back(left[k]);
    left.swap(still);
  }
  return left;
}

// The sets of `r`'s cover (a minimum cover of the subset) exchanged one at a time for other
// maximal sets holding what the others leave of the subset, for the one whose motion fails at the
// fewest of the sampled contacts the others do not free, while that is fewer: still a minimum
// cover of the subset, whose motions free more of the sampled contacts. Stops at `deadline` (the
// cover is one at every step). Returns the sampled contacts its motions do not free, increasing
// (what `not_freed_by_cover()` gives for the new cover).
template <class K>
std::vector<std::size_t> exchange_for_freeing(Lower_bound_2<K>& r, std::chrono::steady_clock::time_point deadline)
{
  const std::size_t N = r.sampled_contacts.size(), n = r.contacts.size(), k = r.cover.cover.size();
  const Filtered_feasibility<K> feasible(r.sampled_contacts);
  // the contacts of `on` motion `s` frees (in `freed`), or none once it fails at `limit` of them
  // (tried 256 at a time: most sets fail early)
  std::vector<std::size_t> chunk;
  auto freed_by = [&](std::size_t s, const std::vector<std::size_t>& on, std::size_t limit, Bitset& freed) {
    freed.reset();
    std::size_t fails = 0;
    for(std::size_t first = 0; first < on.size() && fails < limit; first += 256) {
      chunk.assign(on.begin() + first, on.begin() + (std::min)(on.size(), first + 256));
      feasible.for_each(r.maximal_motions[s], chunk, [&](std::size_t, std::size_t c, bool can_move) {
        if(can_move) freed.set(c);
        else ++fails;
      });
    }
    return fails;
  };
  Bitset everything(N);
  everything.set();
  const std::vector<std::size_t> all = ids_of(everything);
  std::vector<Bitset> freed(k, Bitset(N));
  for(std::size_t j = 0; j < k; ++j) freed_by(r.cover.cover[j], all, N + 1, freed[j]);
  auto not_freed = [&] {
    Bitset left = everything;
    for(const Bitset& f : freed) left -= f;
    return left;
  };
  Bitset f(N);
  for(bool improved = k > 1; improved && not_freed().any();) {
    improved = false;
    for(std::size_t j = 0; j < k; ++j) {
      Bitset need(n), missing = everything; // what the others leave, of the subset and of the sampled contacts
      need.set();
      for(std::size_t i = 0; i < k; ++i)
        if(i != j) {
          need -= r.maximal_sets[r.cover.cover[i]];
          missing -= freed[i];
        }
      const std::vector<std::size_t> missing_ids = ids_of(missing);
      std::size_t fewest = missing_ids.size() - (freed[j] & missing).count();
      for(std::size_t s = 0; s < r.maximal_sets.size() && fewest > 0; ++s) {
        if((s & 1023) == 0 && std::chrono::steady_clock::now() >= deadline) return ids_of(not_freed());
        if(s == r.cover.cover[j] || !need.is_subset_of(r.maximal_sets[s])) continue;
        const std::size_t fails = freed_by(s, missing_ids, fewest, f);
        if(fails < fewest) {
          fewest = fails;
          r.cover.cover[j] = s;
          freed_by(s, all, N + 1, freed[j]); // all it frees, the others' too (they may be exchanged next)
          improved = true;
        }
      }
    }
  }
  return ids_of(not_freed());
}

// compute_lower_bound_2() with `options.grow_contacts`
template <class K>
Lower_bound_2<K> grown_lower_bound(const Interlocked_pair_2<K>& pair, const Lower_bound_options& options)
{
  const auto t0 = std::chrono::steady_clock::now();
  Lower_bound_options o = options;
  if(o.contact_ids.empty() && o.max_contacts == 0) o.max_contacts = (std::max)(options.grow_from, std::size_t(1));
  Lower_bound_2<K> r = internal::lower_bound_once(pair, o);
  typename Lower_bound_2<K>::Timings sum = r.timings; // over the rounds
  double reduction = r.cover.timings.reduction;
  for(std::size_t round = 1;; ++round) {
    r.contact_rounds = round;
    if(!r.complete || r.sampled_ids.empty() || !r.cover.optimal) break;
    const std::vector<std::size_t> left = internal::exchange_for_freeing(r, options.deadline);
    if(left.empty()) {
      r.frees_all_sampled = true;
      break;
    }
    // the contacts left, at most as many as the subset holds, evenly spaced among them, with their
    // neighbours along A (the next cover's motions tend to fail next to this one's)
    std::vector<char> in(r.contacts_sampled, 0);
    for(std::size_t id : r.sampled_ids) in[id] = 1;
    const std::size_t reach = options.grow_neighbours;
    for(std::size_t k : evenly_spaced_ids(left.size(), (std::min)(left.size(), r.sampled_ids.size())))
      for(std::size_t c = left[k] - (std::min)(left[k], reach); c <= left[k] + reach && c < in.size(); ++c) in[c] = 1;
    std::vector<std::size_t> ids;
    for(std::size_t c = 0; c < in.size(); ++c)
      if(in[c]) ids.push_back(c);
    o.contact_ids = std::move(ids);
    Lower_bound_2<K> next = internal::lower_bound_once(pair, o);
    sum.contacts += next.timings.contacts;
    sum.arrangement += next.timings.arrangement;
    sum.candidates += next.timings.candidates;
    sum.cover += next.timings.cover;
    reduction += next.cover.timings.reduction;
    if(!next.complete) break; // stopped: the last finished round stands
    r = std::move(next);
  }
  r.timings = sum;
  r.cover.timings.reduction = reduction;
  r.timings.total = internal::seconds_since(t0);
  return r;
}

} // namespace internal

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
certificate; `verify_lower_bound_2()` validates either.

With `options.max_contacts` or `options.contact_ids`, only a subset of the sampled contacts is
used (`Lower_bound_2::sampled_ids`): the bound is still valid for the pair, and never above the
bound of all the contacts. With `options.grow_contacts` as well, the subset grows until the
cover's motions free every sampled contact: the bound is then the minimum cover of all of them
(`Lower_bound_2::frees_all_sampled`), often found long before the whole family would be.
Without a subset, on more than `options.grow_above` sampled contacts (3000), the run grows one
all the same, and falls back to all the contacts at once if the growth does not end with that
proof (`Lower_bound_options::grow_above`, `Lower_bound_2::grown_automatically`).

\throws Invalid_input if `options.points_per_edge < 2`, or if `options.contact_ids` holds an id
out of range or twice.
*/
template <class K>
Lower_bound_2<K> compute_lower_bound_2(const Interlocked_pair_2<K>& pair, const Lower_bound_options& options = Lower_bound_options())
{
  if(options.grow_contacts) return internal::grown_lower_bound(pair, options);
  if(options.grow_above == 0 || options.max_contacts != 0 || !options.contact_ids.empty() ||
     sample_contact_points(pair, options.points_per_edge, options.vertex_model).size() <= options.grow_above)
    return internal::lower_bound_once(pair, options);
  const auto t0 = std::chrono::steady_clock::now();
  Lower_bound_2<K> grown = internal::grown_lower_bound(pair, options);
  grown.grown_automatically = true;
  if(!grown.frees_all_sampled) {
    Lower_bound_2<K> all = internal::lower_bound_once(pair, options);
    if(all.complete || !grown.complete) grown = std::move(all);
  }
  grown.timings.total = internal::seconds_since(t0); // the growth and the complete run, if any
  return grown;
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

// its checker, verify_lower_bound_2(), in its own header
#include <CGAL/Separation_lower_bound_2/verify_lower_bound_2.h>

#endif // CGAL_SEPARATION_LOWER_BOUND_2_LOWER_BOUND_2_H

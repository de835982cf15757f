// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SET_COVER_CORE_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SET_COVER_CORE_H

// Set_cover::solve() on families of millions of sets: the minimum cover of the sets restricted to
// a core of the elements, the core grown until a minimum cover of it, its sets taken whole, covers
// everything (Set_cover::Options::core_memberships).

#include <CGAL/Separation_lower_bound_2/Set_cover.h>
#include <CGAL/Separation_lower_bound_2/internal/bit_operations.h>

#include <boost/functional/hash.hpp>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace Set_cover {
namespace internal {

// Per element, the sets holding it (bit s of the column: sets[s] holds the element), made when
// first asked for and kept: the core's rounds restrict the family to growing sets of elements.
class Element_columns
{
public:
  explicit Element_columns(const std::vector<Bitset>& sets) : m_sets(sets), m_columns(sets.empty() ? 0 : sets.front().size()) {}

  // the columns of `elements`, the missing ones made in one pass over the sets (each set's words
  // read once for all of them)
  std::vector<const std::vector<std::uint64_t>*> of(const std::vector<std::size_t>& elements)
  {
    std::vector<std::size_t> missing;
    for(std::size_t e : elements)
      if(m_columns[e].empty()) {
        missing.push_back(e);
        m_columns[e].assign((m_sets.size() + 63) / 64, 0);
      }
    for(std::size_t s = 0; !missing.empty() && s < m_sets.size(); ++s)
      for(std::size_t e : missing)
        if(m_sets[s][e]) m_columns[e][s / 64] |= std::uint64_t(1) << (s % 64);
    std::vector<const std::vector<std::uint64_t>*> out;
    for(std::size_t e : elements) out.push_back(&m_columns[e]);
    return out;
  }

private:
  const std::vector<Bitset>& m_sets;
  std::vector<std::vector<std::uint64_t>> m_columns;
};

// What maximal_restrictions() keeps from one call to the next: the core only grows, at its end.
struct Core_restrictions
{
  std::size_t elements = 0;            // the core's size at the last call
  std::size_t words = 0;               // words per restriction in `pool`
  std::vector<std::uint64_t> pool;     // the distinct restrictions of the last call
  std::vector<std::uint32_t> class_of; // per set of the family, its restriction there (`none`: empty)
  std::vector<std::uint32_t> holders;  // per set of the family, a set whose restriction held its own
  static constexpr std::uint32_t none = ~std::uint32_t(0);
};

// The distinct non-empty restrictions of `sets` to `elements` (bit j: `elements[j]`), the
// inclusion-maximal ones only, each with the first set of the family that has it; `stopped` (and
// nothing) at the deadline. `elements` extends the last call's (`state`): a set's restriction is
// its last one and its bits on the new elements, read 64 sets by 64 elements at a time from their
// columns, transposed; only they are hashed with the last restriction's number. A set whose
// restriction held another's last time is tried first for it (most still do).
template <class Time_point>
std::pair<std::vector<Bitset>, std::vector<std::size_t>> maximal_restrictions(const std::vector<Bitset>& sets, const std::vector<std::size_t>& elements,
                                                                              Element_columns& columns, Core_restrictions& state,
                                                                              Time_point deadline, bool& stopped)
{
  constexpr std::uint32_t none = Core_restrictions::none;
  const std::size_t k = elements.size(), K = (k + 63) / 64, blocks = (sets.size() + 63) / 64;
  CGAL_precondition(state.elements <= k);
  const std::size_t old_k = state.elements, added = k - old_k, A = (added + 63) / 64;
  if(state.class_of.empty()) state.class_of.assign(sets.size(), none);
  const std::vector<std::size_t> fresh(elements.begin() + static_cast<std::ptrdiff_t>(old_k), elements.end());
  const std::vector<const std::vector<std::uint64_t>*> column = columns.of(fresh);
  // the keys: the last restriction's number and the bits on the new elements (A words)
  const std::size_t key_words = 1 + A;
  std::vector<std::uint64_t> keys; // of the distinct restrictions, key_words each
  std::vector<std::size_t> of;
  std::vector<std::uint32_t> class_of(sets.size(), none);
  auto key = [&](std::size_t i) { return keys.data() + i * key_words; };
  auto hash = [&](std::size_t i) { return boost::hash_range(key(i), key(i) + key_words); };
  auto equal = [&](std::size_t i, std::size_t j) { return std::equal(key(i), key(i) + key_words, key(j)); };
  std::unordered_set<std::size_t, decltype(hash), decltype(equal)> first(1024, hash, equal);
  std::vector<std::uint64_t> block(64 * (A + 1)), rows(64);
  for(std::size_t b = 0; b < blocks; ++b) {
    if((b & 1023) == 1023 && std::chrono::steady_clock::now() >= deadline) { stopped = true; return {}; }
    for(std::size_t w = 0; w < A; ++w) {
      for(std::size_t j = 0; j < 64; ++j) rows[j] = w * 64 + j < added ? (*column[w * 64 + j])[b] : 0;
      Separation_lower_bound_2::internal::transpose_64(rows.data()); // rows[i]: the new elements w*64.. held by set 64 b + i
      for(std::size_t i = 0; i < 64; ++i) block[i * key_words + 1 + w] = rows[i];
    }
    for(std::size_t i = 0; i < 64 && b * 64 + i < sets.size(); ++i) {
      const std::size_t set = b * 64 + i;
      std::uint64_t* r = block.data() + i * key_words;
      r[0] = state.class_of[set];
      if(r[0] == none && std::all_of(r + 1, r + key_words, [](std::uint64_t x) { return x == 0; })) continue;
      const std::size_t id = of.size();
      keys.insert(keys.end(), r, r + key_words);
      const auto inserted = first.insert(id);
      class_of[set] = static_cast<std::uint32_t>(*inserted.first);
      if(inserted.second) of.push_back(set);
      else keys.resize(id * key_words);
    }
  }
  first.clear();
  // the restrictions: the last one's words, the new bits after them
  const std::size_t count = of.size();
  std::vector<std::uint64_t> pool(count * K, 0);
  auto words = [&](std::size_t i) { return pool.data() + i * K; };
  for(std::size_t i = 0; i < count; ++i) {
    const std::uint64_t* q = key(i);
    if(q[0] != none) std::copy(state.pool.data() + q[0] * state.words, state.pool.data() + (q[0] + 1) * state.words, words(i));
    Separation_lower_bound_2::internal::for_each_bit(q + 1, A, [&](std::size_t j) {
      words(i)[(old_k + j) / 64] |= std::uint64_t(1) << ((old_k + j) % 64);
    });
  }
  keys.clear();
  keys.shrink_to_fit();
  const std::vector<std::size_t> order = Separation_lower_bound_2::internal::by_decreasing_size(count, K, words);
  // the restriction of the set that held restriction i's first set last time (none the first time)
  auto hint = [&](std::size_t i) -> std::size_t {
    if(state.holders.empty()) return count;
    const std::uint32_t c = class_of[state.holders[of[i]]];
    return c == none ? count : c;
  };
  std::vector<std::size_t> holder;
  std::vector<std::size_t> kept = Separation_lower_bound_2::internal::undominated_in_order(
      k, K, order, words, Separation_lower_bound_2::internal::Never_stop(), nullptr, hint, &holder);
  std::sort(kept.begin(), kept.end());
  state.holders.assign(sets.size(), 0);
  for(std::size_t s = 0; s < sets.size(); ++s)
    state.holders[s] = static_cast<std::uint32_t>(class_of[s] == none ? s : of[holder[class_of[s]]]);
  std::pair<std::vector<Bitset>, std::vector<std::size_t>> out;
  for(std::size_t i : kept) {
    Bitset d(words(i), words(i) + K);
    d.resize(k);
    out.first.push_back(std::move(d));
    out.second.push_back(of[i]);
  }
  state.elements = k;
  state.words = K;
  state.pool = std::move(pool);
  state.class_of = std::move(class_of);
  return out;
}

// The sets of the family for a cover of the core's restrictions (`cover`, indices into `restrictions`):
// a restriction maximal among them is the restriction of exactly the sets holding all its elements
// (the AND of their columns), any of which can stand for it. Chosen to cover as much as possible:
// greedily slot by slot (or the first sets having the restrictions, `first_set`, if they cover
// more), then each slot's set replaced by the one of its candidates that adds most to the others',
// while that covers more. Every set chosen has its slot's restriction: the same cover
// of the core.
template <class Time_point>
std::vector<std::size_t> lifted_cover(const std::vector<Bitset>& sets, const std::vector<std::size_t>& core, const std::vector<Bitset>& restrictions,
                                      const std::vector<std::size_t>& first_set, const std::vector<std::size_t>& cover, Element_columns& columns,
                                      Time_point deadline)
{
  const std::size_t n = sets.front().size(), blocks = (sets.size() + 63) / 64;
  const std::vector<const std::vector<std::uint64_t>*> column = columns.of(core);
  std::vector<std::vector<std::uint64_t>> candidates;
  for(std::size_t c : cover) {
    std::vector<std::uint64_t> words(blocks, ~std::uint64_t(0));
    if(sets.size() % 64 != 0) words.back() = (std::uint64_t(1) << (sets.size() % 64)) - 1;
    const Bitset& r = restrictions[c];
    for(std::size_t k = r.find_first(); k != Bitset::npos; k = r.find_next(k))
      for(std::size_t b = 0; b < blocks; ++b) words[b] &= (*column[k])[b];
    candidates.push_back(std::move(words));
  }
  std::vector<std::size_t> chosen(cover.size(), sets.size());
  Bitset part(n), others(n);
  // the candidate of slot j adding most to `others` (the first on ties), and how much
  auto best_for = [&](std::size_t j, std::size_t& gain) {
    std::size_t best = sets.size();
    gain = 0;
    auto consider = [&](std::size_t s) {
      part = sets[s];
      part -= others;
      const std::size_t g = part.count();
      if(best == sets.size() || g > gain) { best = s; gain = g; }
    };
    Separation_lower_bound_2::internal::for_each_bit(candidates[j].data(), blocks, consider);
    return best;
  };
  std::size_t gain = 0;
  for(std::size_t j = 0; j < cover.size(); ++j) {
    chosen[j] = best_for(j, gain);
    CGAL_assertion(chosen[j] < sets.size());
    others |= sets[chosen[j]];
  }
  Bitset firsts(n); // the first sets having the restrictions, if they cover more
  for(std::size_t c : cover) firsts |= sets[first_set[c]];
  if(firsts.count() > others.count()) {
    for(std::size_t j = 0; j < cover.size(); ++j) chosen[j] = first_set[cover[j]];
    others = firsts;
  }
  // each slot's set replaced by the best of its candidates given the others', while that covers more
  for(bool improved = true; improved && others.count() < n && std::chrono::steady_clock::now() < deadline;) {
    improved = false;
    for(std::size_t j = 0; j < cover.size(); ++j) {
      others.reset();
      for(std::size_t i = 0; i < cover.size(); ++i)
        if(i != j) others |= sets[chosen[i]];
      part = sets[chosen[j]];
      part -= others;
      const std::size_t current = part.count();
      const std::size_t s = best_for(j, gain);
      if(gain > current) { chosen[j] = s; improved = true; }
      others |= sets[chosen[j]];
    }
  }
  return chosen;
}

// solve() on a core of the elements: the minimum cover of the sets restricted to the core bounds the
// full minimum from below (a cover of everything covers the core); when a minimum cover of the core,
// its sets taken whole, covers everything, it is a minimum cover. Else the elements it misses (a few
// of them) join the core, and again. Every round proves its core's bound; the best is kept.
template <class Time_point>
void solve_by_core(std::size_t n, const std::vector<Bitset>& sets, const Options& options, Time_point start, Time_point deadline, Result& r)
{
  std::vector<std::size_t> degree(n, 0); // in a sample of up to 2^16 sets spread over the family
  const std::size_t step = (std::max)(std::size_t(1), sets.size() >> 16);
  for(std::size_t k = 0; k < sets.size(); k += step)
    for(std::size_t i = sets[k].find_first(); i != Bitset::npos; i = sets[k].find_next(i)) ++degree[i];
  std::vector<std::size_t> by_degree(n);
  std::iota(by_degree.begin(), by_degree.end(), std::size_t(0));
  std::stable_sort(by_degree.begin(), by_degree.end(), [&](std::size_t a, std::size_t b) { return degree[a] < degree[b]; });
  std::vector<char> in_core(n, 0);
  std::vector<std::size_t> core;
  Element_columns columns(sets);
  Core_restrictions restrictions; // from one round to the next
  auto add = [&](std::size_t e) { if(!in_core[e]) { in_core[e] = 1; core.push_back(e); } };
  // the rarest elements first: they are the hardest to cover
  for(std::size_t i = 0; i < n && core.size() < 2 * r.cover.size(); ++i) add(by_degree[i]);
  const std::size_t per_round = 4; // at least, then half the core
  r.solver = "greedy";
  for(std::size_t round = 1;; ++round) {
    bool stopped = false; // (the core in the order its elements joined: each round's restrictions extend the last's)
    const auto family = maximal_restrictions(sets, core, columns, restrictions, deadline, stopped);
    if(stopped) break;
    Options sub = options;
    sub.core_memberships = (std::numeric_limits<std::size_t>::max)();
    sub.sets_are_maximal = true; // (the distinct maximal restrictions)
    sub.time_limit_seconds = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if(sub.time_limit_seconds <= 0) break;
    const Result q = solve(core.size(), family.first, sub);
    if(q.cover.empty()) break; // stopped in its greedy
    std::vector<std::size_t> chosen = lifted_cover(sets, core, family.first, family.second, q.cover, columns, deadline);
    Bitset covered(n);
    for(std::size_t i : chosen) covered |= sets[i];
    // what the core proves: its optimum, or the bounds a check can re-justify on it (greedy / H(d)
    // of the core's sets is not one of them: checkers recompute it on the whole family)
    const std::size_t proven = q.optimal ? q.cover.size() : (std::max)({q.search_bound, q.has_lp ? q.lp_bound : 0, q.independent.size()});
    if(proven > r.lower_bound || (proven == r.lower_bound && r.kernel.empty())) { // this core's bound and certificates
      r.lower_bound = proven;
      r.kernel = core;
      std::sort(r.kernel.begin(), r.kernel.end());
      r.reduced_sets = family.first.size();
      r.reduction_rounds = round;
      r.independent.clear();
      for(std::size_t i : q.independent) r.independent.push_back(core[i]);
      std::sort(r.independent.begin(), r.independent.end());
      r.has_lp = q.has_lp;
      r.lp_converged = q.lp_converged;
      r.lp_bound = q.lp_bound;
      r.dual.clear();
      if(q.has_lp) {
        r.dual.assign(n, CGAL::Exact_rational(0));
        for(std::size_t k = 0; k < q.dual.size(); ++k) r.dual[core[k]] = q.dual[k];
      }
      r.search_bound = q.optimal ? q.cover.size() : q.search_bound; // the core's optimum, proven by its search
      r.solver = "core of " + std::to_string(core.size()) + " elements: " + q.solver;
      r.timings.to_bound = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    r.nodes += q.nodes;
    r.timings.lp += q.timings.lp;
    // the core's cover completed greedily (the set missing most of the rest, again) covers everything
    std::vector<std::size_t> full = chosen;
    Bitset missing = ~covered, part(n);
    bool completion_stopped = false;
    while(missing.any() && full.size() + 1 < r.cover.size()) {
      if(std::chrono::steady_clock::now() >= deadline) { // (a pass over every set each time)
        completion_stopped = true;
        break;
      }
      std::size_t best = sets.size(), most = 0;
      for(std::size_t i = 0; i < sets.size(); ++i) {
        part = sets[i];
        part &= missing;
        const std::size_t c = part.count();
        if(c > most) { most = c; best = i; }
      }
      full.push_back(best);
      missing -= sets[best];
    }
    if(!completion_stopped && missing.none() && full.size() < r.cover.size()) r.cover = full;
    if(r.lower_bound >= r.cover.size()) break;
    if(!q.optimal || covered.count() == n) break; // the core's search did not finish, or its cover is a minimum of everything
    std::size_t added = 0;
    const std::size_t more = (std::max)(per_round, core.size() / 2); // the core grows geometrically: few rounds
    for(std::size_t i = 0; i < n && added < more; ++i) {
      const std::size_t e = by_degree[i];
      if(!covered[e] && !in_core[e]) { add(e); ++added; }
    }
    if(std::chrono::steady_clock::now() >= deadline) break;
  }
  r.optimal = r.lower_bound >= r.cover.size();
  if(r.optimal) r.lower_bound = r.cover.size();
  r.timed_out = !r.optimal;
}

} // namespace internal
} // namespace Set_cover
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_SET_COVER_CORE_H

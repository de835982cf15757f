// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_MAXIMAL_FAMILY_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_MAXIMAL_FAMILY_2_H

#include <CGAL/Separation_lower_bound_2/Bitset.h>
#include <CGAL/Separation_lower_bound_2/Motion_2.h>
#include <CGAL/Separation_lower_bound_2/internal/bit_operations.h>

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
  /// False when `maximal_family_of()`'s `stop` ended it early: `sets` and `motions` are then a
  /// part of the maximal family only (sets inside no other set found so far, not all of them).
  bool complete = true;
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

`stop()`, if given, is asked every 4096 sets after the enumeration (in the dominance filter and
while the motions are made); once it returns true the family is returned as it stands (the
maximal sets whose motions were made by then, none if the filter was stopped), with `complete`
false.
*/
template <class K, class Stored, class Enumerate, class Make_motion>
Maximal_family_2<K> maximal_family_of(std::size_t number_of_contacts, Enumerate enumerate, Make_motion motion,
                                      bool enumerated_sets_are_maximal = false, const std::function<bool()>& stop = {})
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
  const std::vector<std::size_t> order = internal::by_decreasing_size(count, W, words);
  auto stopped = [&](std::size_t k) { return (k & 4095) == 4095 && stop && stop(); };
  bool dominance_stopped = false;
  const std::vector<std::size_t> kept = enumerated_sets_are_maximal
    ? order : internal::undominated_in_order(number_of_contacts, W, order, words, stopped, &dominance_stopped);
  if(dominance_stopped) {
    out.complete = false;
    return out;
  }
  // the kept sets out of the pool in pool order, each chunk freed once read: the family is held
  // once, not twice
  constexpr std::size_t not_kept = ~std::size_t(0);
  std::vector<std::size_t> rank(count, not_kept);
  for(std::size_t r = 0; r < kept.size(); ++r) rank[kept[r]] = r;
  out.sets.resize(kept.size());
  for(std::size_t i = 0; i < count; ++i) {
    if(rank[i] != not_kept) {
      Bitset& b = out.sets[rank[i]];
      b.append(words(i), words(i) + W);
      b.resize(number_of_contacts);
    }
    if((i & (chunk_sets - 1)) == chunk_sets - 1 || i + 1 == count) std::vector<std::uint64_t>().swap(pool[i >> 14]);
  }
  out.motions.reserve(kept.size());
  for(std::size_t r = 0; r < kept.size(); ++r) {
    if(stopped(r)) {
      out.complete = false;
      out.sets.resize(r);
      break;
    }
    out.motions.push_back(motion(stored[kept[r]]));
  }
  return out;
}

/// Collects the candidates of `enumerate(f)`, which calls `f(const Motion_2<K>&, const Bitset&)`,
/// into their maximal family (`maximal_family_of()` with the motions themselves stored).
template <class K, class Enumerate>
Maximal_family_2<K> maximal_family(std::size_t number_of_contacts, Enumerate enumerate, const std::function<bool()>& stop = {})
{
  return maximal_family_of<K, Motion_2<K>>(number_of_contacts, enumerate, [](const Motion_2<K>& m) { return m; }, false, stop);
}

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_MAXIMAL_FAMILY_2_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_SET_COVER_REDUCTION_H
#define CGAL_SEPARATION_LOWER_BOUND_2_SET_COVER_REDUCTION_H

#include <CGAL/Separation_lower_bound_2/Bitset.h>
#include <CGAL/Separation_lower_bound_2/internal/bit_operations.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <numeric>
#include <random>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

namespace internal {

// the 64 x 64 bit matrix transposed in place: bit j of row b becomes bit b of row j
inline void transpose_64(std::uint64_t* row)
{
  std::uint64_t mask = 0x00000000FFFFFFFFull;
  for(unsigned j = 32; j != 0; j >>= 1, mask ^= mask << j)
    for(unsigned k = 0; k < 64; k = ((k | j) + 1) & ~j) { // the rows with bit j clear, each paired with k + j
      const std::uint64_t t = ((row[k] >> j) ^ row[k | j]) & mask;
      row[k] ^= t << j;
      row[k | j] ^= t;
    }
}

// the words of a bitset (its blocks), appended to `out`
inline void append_words(const Bitset& b, std::vector<std::uint64_t>& out) { boost::to_block_range(b, std::back_inserter(out)); }

} // namespace internal

namespace Set_cover {

/// The sets restricted to `elements` (increasing element ids): bit k of set i is bit `elements[k]`
/// of `sets[i]`.
inline std::vector<Bitset> restricted(const std::vector<Bitset>& sets, const std::vector<std::size_t>& elements)
{
  std::vector<Bitset> out;
  out.reserve(sets.size());
  if(sets.empty()) return out;
  const std::size_t n = sets.front().size();
  std::vector<std::size_t> position(n, elements.size());
  std::vector<std::uint64_t> mask((n + 63) / 64, 0), words;
  for(std::size_t k = 0; k < elements.size(); ++k) {
    position[elements[k]] = k;
    mask[elements[k] / 64] |= std::uint64_t(1) << (elements[k] % 64);
  }
  for(const Bitset& s : sets) {
    words.clear();
    internal::append_words(s, words);
    for(std::size_t w = 0; w < words.size(); ++w) words[w] &= mask[w];
    Bitset b(elements.size());
    internal::for_each_bit(words.data(), words.size(), [&](std::size_t e) { b.set(position[e]); });
    out.push_back(std::move(b));
  }
  return out;
}

/// The indices, increasing, of the sets inside no other set; of equal sets, the first.
inline std::vector<std::size_t> maximal_sets(const std::vector<Bitset>& sets)
{
  if(sets.empty()) return {};
  const std::size_t n = sets.front().size(), W = (n + 63) / 64;
  std::vector<std::uint64_t> words;
  words.reserve(sets.size() * W);
  for(const Bitset& s : sets) internal::append_words(s, words);
  auto set_words = [&](std::size_t i) { return words.data() + i * W; };
  std::vector<std::size_t> kept = internal::undominated_in_order(n, W, internal::by_decreasing_size(sets.size(), W, set_words), set_words);
  std::sort(kept.begin(), kept.end());
  return kept;
}

/*!
The elements of {0, ..., n-1} dominated by no other element, increasing. Element a dominates b
when every set holding a also holds b: a cover covers b whenever it covers a, so b can be left
out. Of elements held by exactly the same sets, the first dominates the others. Every element
left out is dominated by one kept (dominance is transitive, and the ties go to the first).

All of them (nothing left out) when `deadline` passes first (checked every 2^18 sets).
\pre every element is in some set.
*/
inline std::vector<std::size_t> undominated_elements(std::size_t n, const std::vector<Bitset>& sets,
                                                     std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)())
{
  std::vector<std::size_t> all(n);
  std::iota(all.begin(), all.end(), std::size_t(0));
  // The sets 64 at a time, transposed: column[a] has bit j when the chunk's set j holds a. For
  // every element a, the elements b in every set holding a (column[a] inside column[b] in every
  // chunk): all b that pass in the first chunk where a appears, then filtered by each chunk.
  // The chunks are drawn in a shuffled order (the answer does not depend on it): neighbours in a
  // family are alike, and the few sets that tell two elements apart come sooner so, shortening
  // the lists early.
  const std::size_t W = (n + 63) / 64;
  std::vector<std::size_t> order(sets.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::mt19937_64 rng(sets.size());
  for(std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]); // Fisher-Yates, the same everywhere
  std::vector<std::uint64_t> column(W * 64), rows(64 * W), words;
  std::vector<std::vector<std::uint32_t>> with(n);
  std::vector<char> started(n, 0);
  for(std::size_t first = 0; first < sets.size(); first += 64) {
    if((first & 262143) == 0 && std::chrono::steady_clock::now() >= deadline) return all;
    const std::size_t count = (std::min)(std::size_t(64), sets.size() - first);
    std::fill(rows.begin(), rows.end(), 0);
    for(std::size_t j = 0; j < count; ++j) {
      words.clear();
      internal::append_words(sets[order[first + j]], words);
      for(std::size_t w = 0; w < W; ++w) rows[w * 64 + j] = words[w];
    }
    for(std::size_t w = 0; w < W; ++w) {
      internal::transpose_64(rows.data() + w * 64);
      std::copy(rows.begin() + w * 64, rows.begin() + w * 64 + 64, column.begin() + w * 64);
    }
    for(std::size_t a = 0; a < n; ++a) {
      const std::uint64_t ca = column[a];
      if(ca == 0) continue;
      std::vector<std::uint32_t>& l = with[a];
      if(!started[a]) {
        started[a] = 1;
        for(std::size_t b = 0; b < n; ++b)
          if(b != a && (ca & ~column[b]) == 0) l.push_back(static_cast<std::uint32_t>(b));
      } else if(!l.empty()) {
        l.erase(std::remove_if(l.begin(), l.end(), [&](std::uint32_t b) { return (ca & ~column[b]) != 0; }), l.end());
      }
    }
  }
  // b is left out when some a has b in its list (every set holding a holds b) and either b's list
  // lacks a (b is in more sets) or they are tied and a comes first. An a left out itself is
  // dominated by a kept one, which then dominates b as well.
  std::vector<char> out(n, 0);
  for(std::size_t a = 0; a < n; ++a)
    for(std::uint32_t b : with[a])
      if(!out[b] && (a < b || !std::binary_search(with[b].begin(), with[b].end(), static_cast<std::uint32_t>(a)))) out[b] = 1;
  std::vector<std::size_t> kept;
  for(std::size_t a = 0; a < n; ++a)
    if(!out[a]) kept.push_back(a);
  return kept;
}

/// What `reduce()` leaves.
struct Reduction
{
  std::vector<std::size_t> elements; ///< the elements kept, increasing
  std::vector<std::size_t> sets;     ///< the sets kept (indices into the family), increasing
  /// `sets[i]` restricted to `elements` (bit k: `elements[k]`); empty when nothing was left out
  /// (`rounds` 0): the family itself
  std::vector<Bitset> restricted;
  std::size_t rounds = 0;            ///< rounds that left something out
  bool stopped = false;              ///< the deadline stopped it: the rounds finished until then
};

/*!
Reduces a set cover instance to a fixpoint: dominated elements left out
(`undominated_elements()`), then the sets inside others on the elements left (`maximal_sets()`),
again until neither leaves anything out. The minimum cover is the same: a cover of the kept
elements by kept sets covers every element (each element left out is in every set holding the
element that dominates it), and any cover of the family, every set replaced by a kept set
containing it on the kept elements, is one of the reduction no larger. Lower bounds carry over
as well: a packing (LP dual) on the kept elements is feasible for every set of the family, and
kept elements no two of which share a kept set share no set of the family.

On a family of more than `large_family_words` words (32 MiB by default), a round that would leave
out fewer than 1/8 of the elements ends the reduction instead: a saving that small does not pay
for the copy of the family a round makes (the fixpoint is then not reached). On a family of more
than `checked_family_words` words (2 MiB by default), such a round leaves out its elements but
does not check the sets again (`maximal_sets()` there takes seconds and would leave out few of
them): the reduction ends with the sets restricted, some possibly inside others. The minimum is
the same either way.

When `deadline` passes, the rounds finished by then are returned (`stopped`; none: the family
itself, all elements and sets, `restricted` empty).

With `sets_are_maximal` (no set lies inside another, as in a maximal family), a first round that
leaves out no element ends the reduction at once: the sets are not checked again.
\pre every element is in some set.
*/
inline Reduction reduce(std::size_t n, const std::vector<Bitset>& sets,
                        std::chrono::steady_clock::time_point deadline = (std::chrono::steady_clock::time_point::max)(),
                        std::size_t large_family_words = std::size_t(1) << 22, bool sets_are_maximal = false,
                        std::size_t checked_family_words = std::size_t(1) << 18)
{
  auto all_indices = [](std::size_t m) {
    std::vector<std::size_t> all(m);
    std::iota(all.begin(), all.end(), std::size_t(0));
    return all;
  };
  Reduction r;
  r.elements.resize(n);
  std::iota(r.elements.begin(), r.elements.end(), std::size_t(0));
  r.sets.resize(sets.size());
  std::iota(r.sets.begin(), r.sets.end(), std::size_t(0));
  const std::vector<Bitset>* current = &sets; // the family of the last round, on r.elements
  for(;;) {
    const std::vector<std::size_t> kept = undominated_elements(r.elements.size(), *current, deadline);
    if(std::chrono::steady_clock::now() >= deadline) { r.stopped = true; break; }
    if(kept.size() == r.elements.size() && (r.rounds > 0 || sets_are_maximal)) break; // the sets are maximal on them already
    // on a large family a round leaving out few elements would not pay for its copy of the family
    const std::size_t words = current->size() * ((r.elements.size() + 63) / 64);
    const bool few_left_out = kept.size() > r.elements.size() - r.elements.size() / 8;
    if(words > large_family_words && few_left_out) break;
    // on a family this size the sets' check (maximal_sets()) costs seconds; after a round leaving
    // out few elements it would leave out few sets: the sets are kept as they are, the fixpoint not reached
    const bool check_sets = !(words > checked_family_words && few_left_out);
    if(!check_sets && kept.size() == r.elements.size()) break; // nothing to leave out, nor to check
    std::vector<Bitset> on_kept = restricted(*current, kept);
    const std::vector<std::size_t> maximal = check_sets ? maximal_sets(on_kept) : all_indices(on_kept.size());
    if(kept.size() == r.elements.size() && maximal.size() == on_kept.size()) break;
    if(std::chrono::steady_clock::now() >= deadline) { r.stopped = true; break; }
    std::vector<std::size_t> elements, set_ids;
    for(std::size_t k : kept) elements.push_back(r.elements[k]);
    std::vector<Bitset> next;
    for(std::size_t i : maximal) {
      set_ids.push_back(r.sets[i]);
      next.push_back(std::move(on_kept[i]));
    }
    r.elements.swap(elements);
    r.sets.swap(set_ids);
    r.restricted.swap(next);
    current = &r.restricted;
    ++r.rounds;
    if(!check_sets) break;
  }
  return r;
}

} // namespace Set_cover
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_SET_COVER_REDUCTION_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_BITSET_H
#define CGAL_SEPARATION_LOWER_BOUND_2_BITSET_H

#include <boost/dynamic_bitset.hpp>
#include <boost/functional/hash.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/// A set of contact points (bit i: contact i).
typedef boost::dynamic_bitset<std::uint64_t> Bitset;

/// Hash of a bitset, for deduplication.
struct Bitset_hash
{
  std::size_t operator()(const Bitset& b) const { return boost::hash_value(b); } ///< the hash of `b`
};

namespace internal {

// the indices of the bits set in `b`, increasing
inline std::vector<std::size_t> ids_of(const Bitset& b)
{
  std::vector<std::size_t> ids;
  for(std::size_t i = b.find_first(); i != Bitset::npos; i = b.find_next(i)) ids.push_back(i);
  return ids;
}

} // namespace internal

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_BITSET_H

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_BITSET_H
#define CGAL_SEPARATION_LOWER_BOUND_2_BITSET_H

#include <boost/dynamic_bitset.hpp>
#include <boost/functional/hash.hpp>

#include <cstddef>
#include <cstdint>

namespace CGAL {
namespace Separation_lower_bound_2 {

/// A set of contact points (bit i: contact i).
typedef boost::dynamic_bitset<std::uint64_t> Bitset;

/// Hash of a bitset, for deduplication.
struct Bitset_hash
{
  std::size_t operator()(const Bitset& b) const { return boost::hash_value(b); } ///< the hash of `b`
};

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_BITSET_H

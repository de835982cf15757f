// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the lower-bound test programs: seeded random polygons, maximal families as
// sets of contact ids, a lower bound whose certificate is checked on the way.
#ifndef DIVSEP_TEST_LOWER_BOUND_SUPPORT_H
#define DIVSEP_TEST_LOWER_BOUND_SUPPORT_H

#include <CGAL/Separation_lower_bound_2/IO/WKT.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace divsep_test {

namespace SLB = CGAL::Separation_lower_bound_2;

inline std::set<std::vector<std::size_t>> as_id_sets(const std::vector<SLB::Bitset>& sets)
{
  std::set<std::vector<std::size_t>> out;
  for(const auto& s : sets) {
    std::vector<std::size_t> ids;
    for(std::size_t i = s.find_first(); i != SLB::Bitset::npos; i = s.find_next(i)) ids.push_back(i);
    out.insert(ids);
  }
  return out;
}

inline std::string polygon_wkt(const std::vector<std::pair<long, long>>& pts)
{
  std::ostringstream os;
  os << "POLYGON((";
  for(std::size_t i = 0; i <= pts.size(); ++i)
    os << (i ? ", " : "") << pts[i % pts.size()].first << " " << pts[i % pts.size()].second;
  os << "))";
  return os.str();
}

// A random star-shaped polygon with integer vertices (distinct angles around the origin).
inline std::string random_star(std::mt19937& rng, int n)
{
  std::uniform_real_distribution<double> angle(0, 2 * 3.14159265358979);
  std::uniform_int_distribution<int> radius(3, 20);
  std::vector<double> a;
  for(int i = 0; i < n; ++i) a.push_back(angle(rng));
  std::sort(a.begin(), a.end());
  std::vector<std::pair<long, long>> pts;
  for(double t : a) {
    const int r = radius(rng);
    std::pair<long, long> p{std::lround(r * std::cos(t)), std::lround(r * std::sin(t))};
    if(pts.empty() || pts.back() != p) pts.push_back(p);
  }
  return polygon_wkt(pts);
}

// A random rectilinear "histogram" polygon: columns of random heights on a base.
inline std::string random_histogram(std::mt19937& rng, int columns)
{
  std::uniform_int_distribution<int> height(1, 4);
  std::vector<std::pair<long, long>> pts{{0, 0}, {columns, 0}};
  for(int i = columns - 1; i >= 0; --i) {
    const int h = height(rng);
    pts.push_back({i + 1, h});
    pts.push_back({i, h});
  }
  return polygon_wkt(pts);
}

// The pair of a random polygon's WKT, or nothing when rounding made the polygon degenerate
template <class K>
std::optional<SLB::Interlocked_pair_2<K>> random_pair(const std::string& wkt)
{
  try {
    return SLB::read_interlocked_pair_wkt<K>(wkt);
  } catch(const SLB::Invalid_input&) {
    return std::nullopt;
  }
}

// compute_lower_bound_2 with its certificate checked (a failed check is a test failure)
template <class K>
SLB::Lower_bound_2<K> checked_lower_bound(const SLB::Interlocked_pair_2<K>& p, const SLB::Lower_bound_options& o)
{
  SLB::Lower_bound_2<K> r = SLB::compute_lower_bound_2(p, o);
  INFO("certificate: " << SLB::verify_lower_bound_2(r).problem);
  CHECK(SLB::verify_lower_bound_2(r).valid);
  return r;
}

} // namespace divsep_test

#endif // DIVSEP_TEST_LOWER_BOUND_SUPPORT_H

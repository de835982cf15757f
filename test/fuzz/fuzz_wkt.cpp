// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the WKT reader, then on small valid instances the contacts and the exact lower
// bound, whose certificate verify_lower_bound_2() must accept. A refused input must be refused
// with Invalid_input; anything else (a crash, another exception, an invalid certificate) aborts.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>

#include <cstdint>
#include <cstdlib>
#include <string>

namespace divsep_fuzz {

inline int wkt_one_input(const std::uint8_t* data, std::size_t size)
{
  namespace SLB = CGAL::Separation_lower_bound_2;
  typedef CGAL::Epeck K;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const SLB::Interlocked_pair_2<K> pair = SLB::read_interlocked_pair_wkt<K>(text);
    std::size_t vertices = pair.atomic().size() + pair.divisible().outer_boundary().size();
    for(auto h = pair.divisible().holes_begin(); h != pair.divisible().holes_end(); ++h) vertices += h->size();
    if(vertices > 24) return 0; // the bound's cost grows fast; the reader has been exercised
    SLB::Lower_bound_options options;
    options.cover.time_limit_seconds = 5;
    const SLB::Lower_bound_2<K> lb = SLB::compute_lower_bound_2(pair, options);
    if(!SLB::verify_lower_bound_2(lb).valid) std::abort();
    if(lb.lower_bound < 1 && !lb.contacts.empty()) std::abort();
  } catch(const SLB::Invalid_input&) {
  }
  return 0;
}

} // namespace divsep_fuzz

#ifndef DIVSEP_FUZZ_NO_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { return divsep_fuzz::wkt_one_input(data, size); }
#endif

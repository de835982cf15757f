// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the exact number reader. Whatever it accepts must survive the round trips
// through the writers (exact string, WKT number) with the same value, and through the finite
// decimal whenever the reader takes that back; whatever it refuses must be refused with
// Invalid_input, never a crash or another exception.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2/IO/exact_number_io.h>

#include <cstdint>
#include <cstdlib>
#include <string>

namespace divsep_fuzz {

inline int number_one_input(const std::uint8_t* data, std::size_t size)
{
  namespace SLB = CGAL::Separation_lower_bound_2;
  typedef CGAL::Epeck::FT FT;
  const std::string text(reinterpret_cast<const char*>(data), size);
  FT x;
  try {
    x = SLB::parse_exact_number<FT>(text);
  } catch(const SLB::Invalid_input&) {
    return 0;
  }
  auto same = [&](const std::string& s) {
    if(SLB::parse_exact_number<FT>(s) != x) std::abort();
  };
  same(SLB::to_exact_string(x));
  same(SLB::to_wkt_number(x));
  if(const auto d = SLB::to_decimal_string(x)) { // beyond the reader's resolution, refused; else the same value
    FT y;
    try {
      y = SLB::parse_exact_number<FT>(*d);
    } catch(const SLB::Invalid_input&) {
      if(SLB::internal::readable_decimal(*d)) std::abort();
      return 0;
    }
    if(y != x) std::abort();
  }
  return 0;
}

} // namespace divsep_fuzz

#ifndef DIVSEP_FUZZ_NO_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { return divsep_fuzz::number_one_input(data, size); }
#endif

// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_THREADS_2_H
#define CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_THREADS_2_H

// Calls on several threads (`Upper_bound_options::threads`), over package 1's ordered pipeline.

#include <CGAL/Disassembly_planning_2/Time_limit_reached.h>
#include <CGAL/Separation_lower_bound_2/internal/ordered_pipeline.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <string>
#include <thread>

namespace CGAL {
namespace Disassembly_planning_2 {
namespace internal {

// The number of threads `threads` stands for (0: the hardware's)
inline std::size_t thread_count(std::size_t threads)
{
  return threads ? threads : (std::max)(std::size_t(1), static_cast<std::size_t>(std::thread::hardware_concurrency()));
}

// The threads for_each_index() runs n calls on: `threads` (0: the hardware's), at most n
inline std::size_t worker_count(std::size_t n, std::size_t threads)
{
  return (std::min)(thread_count(threads), n);
}

// Calls f(i, w) for i = 0, ..., n - 1 on worker_count(n, threads) threads (one: the calling
// thread), each i once, w the number of the thread that runs it; f must only read what other
// calls read and write what is its own (or its thread's). Throws Time_limit_reached (`what`)
// once `deadline` has passed (asked before each call) and rethrows an exception of f on the
// calling thread.
template <class F>
void for_each_index(std::size_t n, std::size_t threads, std::chrono::steady_clock::time_point deadline, const char* what, const F& f)
{
  const bool all = Separation_lower_bound_2::internal::run_ordered(
      n, worker_count(n, threads), n, [](std::size_t w) { return w; }, [&](std::size_t i, std::size_t w, bool) { f(i, w); },
      [](std::size_t) {}, [](std::size_t) { return true; }, [&] { return std::chrono::steady_clock::now() >= deadline; });
  if(!all) throw Time_limit_reached(std::string("the time limit stopped the ") + what);
}

} // namespace internal
} // namespace Disassembly_planning_2
} // namespace CGAL

#endif // CGAL_DISASSEMBLY_PLANNING_2_INTERNAL_THREADS_2_H

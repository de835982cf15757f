// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_ORDERED_PIPELINE_H
#define CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_ORDERED_PIPELINE_H

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {
namespace internal {

// An ordered pipeline: calls work(i, scratch, direct) for the items i = 0, 1, ..., n - 1 and
// done(i) after each, done on the calling thread and in order. With at most one thread both
// run on the calling thread (direct: true, so work may do done's part itself); with more,
// work runs on `threads` worker threads, each with its own scratch (make_scratch(w), w the
// worker's number), at most `window` items ahead of done (direct: false). go_on(i), on the
// calling thread before item i, and past_deadline(), before each item on whichever thread takes
// it, stop the run: it then returns false and no later item is done. A worker's exception is
// rethrown on the calling thread (the run stops).
template <class Make_scratch, class Work, class Done, class Go_on, class Past_deadline>
bool run_ordered(std::size_t n, std::size_t threads, std::size_t window, Make_scratch make_scratch, Work work, Done done, Go_on go_on,
                 Past_deadline past_deadline)
{
  if(threads <= 1) {
    auto scratch = make_scratch(std::size_t(0));
    for(std::size_t i = 0; i < n; ++i) {
      if(past_deadline() || !go_on(i)) return false;
      work(i, scratch, true);
      done(i);
    }
    return true;
  }
  std::mutex mutex;
  std::condition_variable item_done, slot_free;
  std::size_t next = 0, consumed = 0;
  std::vector<char> finished(n, 0);
  bool stop = false;
  std::exception_ptr failure;
  auto worker = [&](std::size_t w) {
    try {
      auto scratch = make_scratch(w);
      for(;;) {
        std::size_t i;
        {
          std::unique_lock<std::mutex> lock(mutex);
          slot_free.wait(lock, [&] { return stop || next >= n || next < consumed + window; });
          if(stop || next >= n) return;
          i = next++;
        }
        if(past_deadline()) {
          std::lock_guard<std::mutex> lock(mutex);
          stop = true;
          item_done.notify_all();
          slot_free.notify_all();
          return;
        }
        work(i, scratch, false);
        std::lock_guard<std::mutex> lock(mutex);
        finished[i] = 1;
        item_done.notify_all();
      }
    } catch(...) {
      std::lock_guard<std::mutex> lock(mutex);
      if(!failure) failure = std::current_exception();
      stop = true;
      item_done.notify_all();
      slot_free.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for(std::size_t w = 0; w < threads; ++w) pool.emplace_back(worker, w);
  for(std::size_t i = 0; i < n; ++i) {
    const bool go = go_on(i);
    std::unique_lock<std::mutex> lock(mutex);
    if(!go) stop = true;
    item_done.wait(lock, [&] { return stop || finished[i]; });
    if(stop) break;
    lock.unlock();
    done(i);
    lock.lock();
    consumed = i + 1;
    slot_free.notify_all();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    if(consumed < n) stop = true;
    slot_free.notify_all();
  }
  for(std::thread& t : pool) t.join();
  if(failure) std::rethrow_exception(failure);
  return consumed == n;
}

} // namespace internal
} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_INTERNAL_ORDERED_PIPELINE_H

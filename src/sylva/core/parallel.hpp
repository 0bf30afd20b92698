#pragma once
// Parallel loops whose work split does not depend on the number of threads, so that results
// computed with per-chunk random streams (Rng::for_task(seed, chunk)) are reproducible.

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

namespace sylva {

// Limits the worker threads of every later parallel loop; 0 restores the default (all cores).
void set_thread_count(int n);
// The number of worker threads parallel loops use now.
int thread_count();

// Runs fn(begin, end, chunk) for consecutive chunks [begin, end) of [0, n), each of `grain` items
// (the last may be shorter), chunk = begin / grain. Chunks run concurrently, in any order.
// The first exception thrown by fn is rethrown here after the loop stops. A pending cancellation
// (core/cancel.hpp) throws Cancelled before the next chunk starts.
void parallel_for_chunks(std::size_t n, std::size_t grain,
                         const std::function<void(std::size_t, std::size_t, std::size_t)>& fn);

// Runs fn(i) for every i in [0, n), in parallel.
template <typename Fn>
void parallel_for(std::size_t n, Fn&& fn, std::size_t grain = 256) {
  parallel_for_chunks(n, grain, [&](std::size_t b, std::size_t e, std::size_t) {
    for (std::size_t i = b; i < e; ++i) fn(i);
  });
}

// Sums fn(begin, end, partial) over the chunks of [0, n): each chunk adds its width values into its own
// partial sums, which are then added in chunk order, so the totals do not depend on the threads.
template <typename Fn>
std::vector<double> parallel_sum_chunks(std::size_t n, std::size_t width, std::size_t grain, Fn&& fn) {
  const std::size_t chunks = (n + grain - 1) / grain;
  std::vector<double> partial(std::max<std::size_t>(1, chunks) * width, 0.0);
  parallel_for_chunks(n, grain, [&](std::size_t begin, std::size_t end, std::size_t c) { fn(begin, end, &partial[c * width]); });
  std::vector<double> total(width, 0.0);
  for (std::size_t c = 0; c < chunks; ++c)
    for (std::size_t k = 0; k < width; ++k) total[k] += partial[c * width + k];
  return total;
}

}  // namespace sylva

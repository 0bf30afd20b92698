#include <sylva/core/parallel.hpp>

#include <memory>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>

#include <sylva/core/cancel.hpp>
#include <sylva/core/error.hpp>

namespace sylva {
namespace {
std::mutex g_control_mutex;
std::unique_ptr<tbb::global_control> g_control;
}  // namespace

void set_thread_count(int n) {
  if (n < 0) throw InputError(fmt::format("thread count {} is negative", n));
  std::lock_guard lock(g_control_mutex);
  g_control.reset();
  if (n > 0) g_control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, n);
}

int thread_count() {
  return int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}

void parallel_for_chunks(std::size_t n, std::size_t grain,
                         const std::function<void(std::size_t, std::size_t, std::size_t)>& fn) {
  if (n == 0) return;
  if (grain == 0) grain = 1;
  const std::size_t chunks = (n + grain - 1) / grain;
  // Every chunk starts with a look at the cancellation flag: an interrupted run stops within one chunk.
  if (chunks == 1 || thread_count() == 1) {
    for (std::size_t c = 0; c < chunks; ++c) {
      throw_if_cancelled();
      fn(c * grain, std::min(n, (c + 1) * grain), c);
    }
    return;
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, chunks, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t c = r.begin(); c != r.end(); ++c) {
          throw_if_cancelled();
          fn(c * grain, std::min(n, (c + 1) * grain), c);
        }
      },
      tbb::simple_partitioner());
}

}  // namespace sylva

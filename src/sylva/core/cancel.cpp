#include <sylva/core/cancel.hpp>

#include <algorithm>
#include <atomic>
#include <csignal>

#include <fmt/format.h>

namespace sylva {
namespace {
// -1: no request; otherwise the signal number (0 for a request without one).
std::atomic<int> g_request{-1};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free atomic");

extern "C" void on_signal(int sig) {
  int none = -1;
  if (!g_request.compare_exchange_strong(none, sig) && g_request.load() == sig) {
    // A second Ctrl-C: the user does not want to wait for the clean stop.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}
}  // namespace

void request_cancel(int signal) noexcept {
  int none = -1;
  g_request.compare_exchange_strong(none, signal);
}

bool cancel_requested() noexcept { return g_request.load(std::memory_order_relaxed) >= 0; }

int cancel_signal() noexcept { return std::max(0, g_request.load()); }

void reset_cancel() noexcept { g_request.store(-1); }

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return fmt::format("signal {}", signal);
}

void throw_if_cancelled(const char* where) {
  if (!cancel_requested()) [[likely]]
    return;
  const int sig = cancel_signal();
  const std::string by = sig ? " by " + signal_name(sig) : "";
  throw Cancelled(sig, where ? fmt::format("interrupted{} during {}", by, where) : fmt::format("interrupted{}", by));
}

void install_cancel_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace sylva

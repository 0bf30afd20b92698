#pragma once
// Cooperative cancellation of long work. A signal handler (or any thread) requests it; long loops check
// it (parallel_for_chunks before every chunk, Progress::add) and throw Cancelled, which unwinds the run:
// files not committed are removed by AtomicFile's destructor, complete files stay.

#include <string>

#include <sylva/core/error.hpp>

namespace sylva {

// The run was interrupted. signal() is the signal that asked for it (SIGINT, SIGTERM), or 0 when it was
// requested by the program itself.
class Cancelled : public Error {
 public:
  Cancelled(int signal, const std::string& message) : Error(message), m_signal(signal) {}
  int signal() const { return m_signal; }

 private:
  int m_signal;
};

// Asks every long loop to stop. Async-signal-safe: it only stores into a lock-free atomic.
void request_cancel(int signal = 0) noexcept;
bool cancel_requested() noexcept;
// The signal of the first request (0 when none or requested without a signal).
int cancel_signal() noexcept;
// Forgets a request (tests; a library user that wants to run again after an interruption).
void reset_cancel() noexcept;
// Throws Cancelled if a request is pending; `where` names the work that stopped ("form factors").
void throw_if_cancelled(const char* where = nullptr);

// Installs handlers for SIGINT and SIGTERM that request cancellation. A second signal of the same kind
// while the first is pending ends the process at once with the default action (nothing is cleaned up).
void install_cancel_handlers();

// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int signal);

}  // namespace sylva

#pragma once
// Progress of long work, on stderr by default:
//  - on a terminal, a live bar with the rate and the time left, redrawn at most 10 times a second;
//  - elsewhere (a log file, CI), a plain line every few seconds and one at the end;
//  - nothing at all in quiet mode (the CLI's --quiet).
// add() is thread-safe and cheap: call it once per chunk of work, not per ray. It throws Cancelled
// (core/cancel.hpp) when an interruption is pending, naming this reporter's label.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <mutex>
#include <string>

namespace sylva {

enum class ProgressMode { Auto, Bar, Lines, Quiet };

class Progress {
 public:
  using Clock = std::chrono::steady_clock;

  // The mode of reporters created with ProgressMode::Auto (Bar on a terminal, else Lines).
  static void set_default_mode(ProgressMode mode);
  static ProgressMode default_mode();

  // total = 0 means unknown (no percentage nor time left). unit names what is counted ("rays").
  Progress(std::string label, std::uint64_t total, std::string unit = "items",
           ProgressMode mode = ProgressMode::Auto, std::ostream* out = nullptr);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void add(std::uint64_t n = 1);
  // Prints the final line (once); the destructor calls it too.
  void finish();

  std::uint64_t count() const { return m_count.load(std::memory_order_relaxed); }
  ProgressMode mode() const { return m_mode; }
  // Seconds between plain lines (default 5).
  void set_line_interval(double seconds) { m_line_interval = seconds; }

  // "1.2k", "3.4M": a count in three significant digits.
  static std::string human(double value);
  // "0:07", "1:02:03": seconds as a clock.
  static std::string clock(double seconds);

 private:
  void report(bool final);

  std::string m_label, m_unit;
  std::uint64_t m_total;
  ProgressMode m_mode;
  std::ostream* m_out;
  std::atomic<std::uint64_t> m_count{0};
  Clock::time_point m_start, m_last;
  double m_line_interval = 5.0;
  std::mutex m_mutex;
  bool m_finished = false;
};

}  // namespace sylva

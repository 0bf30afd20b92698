#include <sylva/core/progress.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include <sylva/core/cancel.hpp>

namespace sylva {
namespace {
std::atomic<ProgressMode> g_default_mode{ProgressMode::Auto};
}

void Progress::set_default_mode(ProgressMode mode) { g_default_mode = mode; }
ProgressMode Progress::default_mode() { return g_default_mode; }

Progress::Progress(std::string label, std::uint64_t total, std::string unit, ProgressMode mode, std::ostream* out)
    : m_label(std::move(label)), m_unit(std::move(unit)), m_total(total), m_out(out ? out : &std::cerr) {
  if (mode == ProgressMode::Auto) mode = g_default_mode.load();
  if (mode == ProgressMode::Auto) mode = (out == nullptr && ::isatty(STDERR_FILENO)) ? ProgressMode::Bar : ProgressMode::Lines;
  m_mode = mode;
  m_start = m_last = Clock::now();
}

Progress::~Progress() {
  try {
    finish();
  } catch (...) {
  }
}

void Progress::add(std::uint64_t n) {
  m_count.fetch_add(n, std::memory_order_relaxed);
  throw_if_cancelled(m_label.c_str());
  if (m_mode == ProgressMode::Quiet) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - m_last).count();
  const double interval = m_mode == ProgressMode::Bar ? 0.1 : m_line_interval;
  if (since < interval) return;
  std::unique_lock lock(m_mutex, std::try_to_lock);
  if (!lock.owns_lock() || m_finished) return;
  m_last = now;
  report(false);
}

void Progress::finish() {
  std::lock_guard lock(m_mutex);
  if (m_finished) return;
  m_finished = true;
  if (m_mode != ProgressMode::Quiet) report(true);
}

std::string Progress::human(double v) {
  const char* suffix[] = {"", "k", "M", "G", "T"};
  int k = 0;
  while (std::abs(v) >= 1000.0 && k < 4) {
    v /= 1000.0;
    ++k;
  }
  // Whole numbers (counts) as they are; below 100, a rate keeps two significant digits ("0.63 orders/s").
  if (k == 0 && (v == std::floor(v) || std::abs(v) >= 100)) return fmt::format("{:.0f}", v);
  if (k == 0) return fmt::format("{:.{}f}", v, std::abs(v) < 1 ? 2 : (std::abs(v) < 10 ? 1 : 0));
  const int digits = v < 10 ? 2 : (v < 100 ? 1 : 0);
  return fmt::format("{:.{}f}{}", v, digits, suffix[k]);
}

std::string Progress::clock(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto t = static_cast<long long>(std::llround(s));
  if (t >= 3600) return fmt::format("{}:{:02d}:{:02d}", t / 3600, int(t / 60 % 60), int(t % 60));
  return fmt::format("{}:{:02d}", t / 60, int(t % 60));
}

void Progress::report(bool final) {
  const std::uint64_t c = count();
  const double elapsed = std::chrono::duration<double>(Clock::now() - m_start).count();
  const double rate = elapsed > 0 ? double(c) / elapsed : 0.0;
  std::string line;
  if (m_total > 0) {
    const double frac = std::min(1.0, double(c) / double(m_total));
    const double left = rate > 0 ? double(m_total - std::min(c, m_total)) / rate : NAN;
    if (m_mode == ProgressMode::Bar) {
      const int width = 30, full = int(frac * width);
      line = fmt::format("\r{} [{}{}] {:3.0f}% {} {}/s {} {}", m_label, std::string(full, '#'),
                         std::string(width - full, ' '), 100 * frac, human(rate), m_unit,
                         final ? "in" : "ETA", final ? clock(elapsed) : clock(left));
    } else {
      line = fmt::format("{}: {:.0f}% ({}/{} {}), {} {}/s, {} {}\n", m_label, 100 * frac, c, m_total, m_unit,
                         human(rate), m_unit, final ? "took" : "left", final ? clock(elapsed) : clock(left));
    }
  } else {
    line = fmt::format("{}{}: {} {}, {} {}/s, {}{}", m_mode == ProgressMode::Bar ? "\r" : "", m_label, c, m_unit,
                       human(rate), m_unit, clock(elapsed), m_mode == ProgressMode::Bar ? "" : "\n");
  }
  if (m_mode == ProgressMode::Bar && final) line += "\n";
  (*m_out) << line << std::flush;
}

}  // namespace sylva

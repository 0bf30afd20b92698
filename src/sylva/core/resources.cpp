#include <sylva/core/resources.hpp>

#include <sys/resource.h>
#include <sys/stat.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include <sylva/core/error.hpp>

namespace sylva {
namespace {
std::atomic<std::uint64_t> g_cap{0};
}

std::uint64_t peak_memory_bytes() {
  rusage ru{};
  if (getrusage(RUSAGE_SELF, &ru) != 0) return 0;
  return std::uint64_t(ru.ru_maxrss) * 1024;  // Linux reports kB
}

std::uint64_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t value = 0;
  std::string unit;
  while (in >> key >> value) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return value * 1024;  // the kernel reports kB
  }
  return 0;
}

void set_memory_cap(std::uint64_t bytes) { g_cap = bytes; }
std::uint64_t memory_cap() { return g_cap; }

std::uint64_t memory_limit() {
  const std::uint64_t cap = memory_cap(), avail = available_memory_bytes();
  if (cap == 0) return avail;
  if (avail == 0) return cap;
  return std::min(cap, avail);
}

void check_memory(std::uint64_t bytes, const std::string& what) {
  const std::uint64_t cap = memory_cap(), avail = available_memory_bytes();
  if (cap && bytes > cap)
    throw LimitError(fmt::format("{} needs about {} of memory, more than the cap of {} (--max-memory)", what,
                                 format_bytes(bytes), format_bytes(cap)));
  if (avail && bytes > avail)
    throw LimitError(fmt::format("{} needs about {} of memory, more than the {} available", what, format_bytes(bytes),
                                 format_bytes(avail)));
}

std::uint64_t check_input_file(const std::filesystem::path& path, double bytes_per_byte) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw IoError(fmt::format("cannot open '{}': {}", path.string(), std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) throw IoError(fmt::format("cannot read '{}': not a regular file", path.string()));
  const auto size = std::uint64_t(st.st_size);
  check_memory(std::uint64_t(std::ceil(double(size) * bytes_per_byte)),
               fmt::format("reading '{}' ({})", path.string(), format_bytes(size)));
  return size;
}

std::string read_text_file(const std::filesystem::path& path, double bytes_per_byte) {
  const std::uint64_t size = check_input_file(path, bytes_per_byte);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot open '{}': {}", path.string(), std::strerror(errno)));
  std::string text;
  text.resize(std::size_t(size));
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(std::size_t(in.gcount()));
  if (in.bad()) throw IoError(fmt::format("reading '{}' failed", path.string()));
  return text;
}

std::string format_bytes(std::uint64_t bytes) {
  const char* unit[] = {"B", "kB", "MB", "GB", "TB", "PB"};
  double v = double(bytes);
  int k = 0;
  while (v >= 1024 && k < 5) {
    v /= 1024;
    ++k;
  }
  return k == 0 ? fmt::format("{} B", bytes) : fmt::format("{:.1f} {}", v, unit[k]);
}

std::uint64_t parse_bytes(const std::string& text) {
  double v = 0;
  std::size_t used = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const std::string suffix = used ? text.substr(used) : "";
  double scale = 0;
  if (suffix.empty() || suffix == "B") scale = 1;
  else if (suffix == "k" || suffix == "K" || suffix == "kB" || suffix == "KB") scale = 1024.0;
  else if (suffix == "M" || suffix == "MB") scale = 1024.0 * 1024;
  else if (suffix == "G" || suffix == "GB") scale = 1024.0 * 1024 * 1024;
  else if (suffix == "T" || suffix == "TB") scale = 1024.0 * 1024 * 1024 * 1024;
  if (used == 0 || scale == 0 || !(v >= 0) || !std::isfinite(v * scale) || v * scale >= 0x1p63)
    throw InputError(fmt::format("'{}' is not a size (examples: 4G, 512M, 100k)", text));
  return std::uint64_t(v * scale);
}

}  // namespace sylva

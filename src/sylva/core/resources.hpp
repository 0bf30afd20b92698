#pragma once
// Memory guards: work that would need more memory than is available (MemAvailable of /proc/meminfo) or
// than a configured cap (the CLI's --max-memory) is refused up front with its estimate, rather than
// failing half-way through a run or pushing the machine into swap.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace sylva {

// Bytes of memory the kernel says can be had without swapping (MemAvailable); 0 if unknown.
std::uint64_t available_memory_bytes();

// The process's peak resident memory so far (getrusage's maximum resident set), bytes; 0 if unknown.
std::uint64_t peak_memory_bytes();

// An allocator whose value-initialisation (vector::resize, vector(n)) leaves elements uninitialised, so that
// the pages of a large buffer are made resident only when they are first written, not all at once.
template <typename T, typename A = std::allocator<T>>
class DefaultInitAllocator : public A {
  using traits = std::allocator_traits<A>;

 public:
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U, typename traits::template rebind_alloc<U>>;
  };
  using A::A;
  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    traits::construct(static_cast<A&>(*this), p, std::forward<Args>(args)...);
  }
};
// A vector of trivially constructible values whose resize() writes nothing.
template <typename T>
using UninitVector = std::vector<T, DefaultInitAllocator<T>>;

// A cap on the memory one estimate may ask for, in bytes; 0 = no cap (the default). Process-wide.
void set_memory_cap(std::uint64_t bytes);
std::uint64_t memory_cap();

// The smaller of the cap and the available memory, ignoring whichever is unknown or unset; 0 = no limit.
std::uint64_t memory_limit();

// Throws LimitError naming `what`, the estimate and the limit, if `bytes` exceeds memory_limit().
void check_memory(std::uint64_t bytes, const std::string& what);

// Checks, before an input file is read, that it is a regular file (not a FIFO or a device that never
// ends: IoError) and that reading it, `bytes_per_byte` bytes of memory per byte of file, fits the memory
// limit (LimitError naming the file and its size). Returns its size in bytes.
std::uint64_t check_input_file(const std::filesystem::path& path, double bytes_per_byte = 1.0);
// Reads a whole input file as text after check_input_file(). IoError if it cannot be read.
std::string read_text_file(const std::filesystem::path& path, double bytes_per_byte = 1.0);

// "512 B", "3.2 MB", "4.0 GB" (powers of 1024, one decimal).
std::string format_bytes(std::uint64_t bytes);
// "4G", "512M", "1.5G", "100k", "2000000" (a plain count is bytes); throws InputError otherwise.
std::uint64_t parse_bytes(const std::string& text);

}  // namespace sylva

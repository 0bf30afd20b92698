#pragma once
// Memory guards: work that would need more memory than is available (MemAvailable of /proc/meminfo) or
// than a configured cap (the CLI's --max-memory) is refused up front with its estimate, rather than
// failing half-way through a run or pushing the machine into swap.

#include <cstdint>
#include <filesystem>
#include <string>

namespace sylva {

// Bytes of memory the kernel says can be had without swapping (MemAvailable); 0 if unknown.
std::uint64_t available_memory_bytes();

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

#pragma once
// The processes a run is spread over (docs/distributed.md). A run started by an MPI launcher (mpirun,
// srun) is split over its ranks; any other run is one rank of one, and every collective below is then a
// no-op or a copy, so a single-process run needs neither MPI_Init nor a launcher.
//
// Every rank holds the scene and its ray caster; the work (form-factor and sun rays, the radiosity
// orders, sensor batches, photon batches, sweep combinations) is split in blocks, and the collectives
// here bring the blocks together. They are called from the thread that started the run only, never inside
// a parallel loop, and by every rank of the active group in the same sequence.
//
// Reproducibility: the collectives that move data (share_blocks, exchange) are exact. The sums whose
// result must not depend on the rank count are done over per-block partials added in block order
// (ordered_sum); sum_exact adds integers.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sylva {

// [0, n) cut into `parts` consecutive blocks of whole chunks of `chunk` items: block r holds chunks
// [C r / parts, C (r + 1) / parts), C = ceil(n / chunk). So block boundaries fall on chunk boundaries,
// whatever the number of parts, and per-chunk partial sums are the same for any split.
class Blocks {
 public:
  Blocks(std::size_t n, std::size_t chunk, int parts);

  std::size_t size() const { return m_n; }
  std::size_t chunk() const { return m_chunk; }
  std::size_t chunks() const { return m_chunks; }
  int parts() const { return m_parts; }
  // Items of block r: [begin(r), end(r)); chunks of block r: [first_chunk(r), first_chunk(r + 1)).
  std::size_t first_chunk(int r) const { return m_chunks * std::size_t(r) / std::size_t(m_parts); }
  std::size_t begin(int r) const { return std::min(m_n, first_chunk(r) * m_chunk); }
  std::size_t end(int r) const { return std::min(m_n, first_chunk(r + 1) * m_chunk); }
  // The block that holds item i.
  int owner(std::size_t i) const;

 private:
  std::size_t m_n, m_chunk, m_chunks;
  int m_parts;
};

// The active group of ranks. `ranks()` is MPI's world when the process was started by a launcher and
// built with SYLVA_WITH_MPI, else one rank; a LocalRanks scope makes it one rank for the work inside it
// (the runs of a sweep, split across ranks by combination).
class Ranks {
 public:
  int rank() const { return m_local ? 0 : m_rank; }
  int size() const { return m_local ? 1 : m_size; }
  bool distributed() const { return size() > 1; }
  bool root() const { return rank() == 0; }

  // After every rank filled its own block (Blocks::begin/end(rank) items of `width` elements each, item
  // i at data[i * width]), every rank holds every block. Exact.
  template <typename T>
  void share_blocks(std::span<T> data, const Blocks& blocks, std::size_t width) const {
    share_bytes(reinterpret_cast<unsigned char*>(data.data()), blocks, width * sizeof(T));
  }
  // Per-chunk partials (blocks.chunks() x width, this rank's chunks filled) summed over all chunks in
  // chunk order: the same doubles on every rank and for any number of ranks.
  std::vector<double> ordered_sum(std::vector<double>& partials, const Blocks& blocks, std::size_t width) const;
  // Element-wise sums over the ranks, in place.
  void sum_exact(std::span<std::int64_t> values) const;
  void sum_exact(std::span<std::uint64_t> values) const;
  // Whether every rank passes true.
  bool all(bool ok) const;
  // send[r] goes to rank r; returns what each rank sent to this one, in rank order.
  std::vector<std::vector<std::uint64_t>> exchange(const std::vector<std::vector<std::uint64_t>>& send) const;
  // Every rank's string, in rank order, on the root (empty on the others).
  std::vector<std::string> gather(const std::string& mine) const;
  // Ends every rank of the job with `code` after printing `message` on this rank's stderr.
  [[noreturn]] void abort(const std::string& message, int code) const;

 private:
  friend class LocalRanks;
  friend bool start_ranks(int& argc, char**& argv);
  friend void stop_ranks();
  void share_bytes(unsigned char* data, const Blocks& blocks, std::size_t item_bytes) const;

  int m_rank = 0, m_size = 1;
  bool m_mpi = false;   // MPI was initialised by start_ranks()
  int m_local = 0;      // LocalRanks scopes open
};

Ranks& ranks();

// Starts MPI if this process was started by an MPI launcher (and sylva was built with it); returns
// whether it did. Call once, first thing in main. Idempotent.
bool start_ranks(int& argc, char**& argv);
// Ends MPI if start_ranks started it. Collective.
void stop_ranks();
// Whether this build can run under MPI (SYLVA_WITH_MPI).
bool built_with_mpi();
// The number of ranks on this node (the launcher's local size), 1 without MPI.
int ranks_on_this_node();

// Inside this scope the active group is this rank alone.
class LocalRanks {
 public:
  LocalRanks() { ++ranks().m_local; }
  ~LocalRanks() { --ranks().m_local; }
  LocalRanks(const LocalRanks&) = delete;
  LocalRanks& operator=(const LocalRanks&) = delete;
};

}  // namespace sylva

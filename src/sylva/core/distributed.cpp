#include <sylva/core/distributed.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fmt/format.h>

#include <sylva/core/error.hpp>

#ifdef SYLVA_WITH_MPI
#include <mpi.h>
#endif

namespace sylva {

Blocks::Blocks(std::size_t n, std::size_t chunk, int parts)
    : m_n(n), m_chunk(std::max<std::size_t>(1, chunk)), m_chunks((n + m_chunk - 1) / m_chunk), m_parts(std::max(1, parts)) {}

int Blocks::owner(std::size_t i) const {
  const std::size_t c = i / m_chunk;
  // The largest r with first_chunk(r) <= c.
  int r = int(std::min<std::size_t>(std::size_t(m_parts) - 1, (c * std::size_t(m_parts)) / std::max<std::size_t>(1, m_chunks)));
  while (r + 1 < m_parts && first_chunk(r + 1) <= c) ++r;
  while (r > 0 && first_chunk(r) > c) --r;
  return r;
}

namespace {

Ranks g_ranks;
int g_node_ranks = 1;

#ifdef SYLVA_WITH_MPI
// The launchers' environment: OpenMPI's mpirun, and PMI/PMIx (Slurm's srun, MPICH's hydra).
bool started_by_a_launcher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

// Counts above INT_MAX are sent in pieces of this many elements.
constexpr std::size_t k_piece = std::size_t(1) << 30;

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw IoError(fmt::format("MPI {} failed: {}", what, std::string(text, std::size_t(len))));
}
#endif

}  // namespace

Ranks& ranks() { return g_ranks; }

bool built_with_mpi() {
#ifdef SYLVA_WITH_MPI
  return true;
#else
  return false;
#endif
}

int ranks_on_this_node() { return g_node_ranks; }

bool start_ranks(int& argc, char**& argv) {
#ifdef SYLVA_WITH_MPI
  if (g_ranks.m_mpi) return true;
  if (!started_by_a_launcher()) return false;
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "init");
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_ranks.m_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_ranks.m_size);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, g_ranks.m_rank, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &g_node_ranks);
  MPI_Comm_free(&node);
  g_ranks.m_mpi = true;
  return true;
#else
  (void)argc;
  (void)argv;
  return false;
#endif
}

void stop_ranks() {
#ifdef SYLVA_WITH_MPI
  if (!g_ranks.m_mpi) return;
  MPI_Finalize();
  g_ranks.m_mpi = false;
  g_ranks.m_rank = 0;
  g_ranks.m_size = 1;
#endif
}

void Ranks::share_bytes(unsigned char* data, const Blocks& blocks, std::size_t item_bytes) const {
  if (!distributed() || item_bytes == 0) return;
  SYLVA_CHECK(blocks.parts() == size(), "blocks in {} parts shared over {} ranks", blocks.parts(), size());
#ifdef SYLVA_WITH_MPI
  // Items of item_bytes bytes, in pieces of whole items below INT_MAX bytes... as one datatype per item.
  MPI_Datatype item;
  check(MPI_Type_contiguous(int(item_bytes), MPI_BYTE, &item), "type");
  MPI_Type_commit(&item);
  std::vector<int> counts(static_cast<std::size_t>(size())), displs(static_cast<std::size_t>(size()));
  for (int r = 0; r < size(); ++r) {
    counts[std::size_t(r)] = int(blocks.end(r) - blocks.begin(r));
    displs[std::size_t(r)] = int(blocks.begin(r));
  }
  const int rc = MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, data, counts.data(), displs.data(), item, MPI_COMM_WORLD);
  MPI_Type_free(&item);
  check(rc, "allgatherv");
#else
  (void)data;
#endif
}

std::vector<double> Ranks::ordered_sum(std::vector<double>& partials, const Blocks& blocks, std::size_t width) const {
  SYLVA_CHECK(partials.size() == blocks.chunks() * width, "{} partials for {} chunks of {}", partials.size(), blocks.chunks(), width);
  share_blocks(std::span<double>(partials), Blocks(blocks.chunks(), 1, blocks.parts()), width);
  std::vector<double> total(width, 0.0);
  for (std::size_t c = 0; c < blocks.chunks(); ++c)
    for (std::size_t k = 0; k < width; ++k) total[k] += partials[c * width + k];
  return total;
}

#ifdef SYLVA_WITH_MPI
namespace {
// Element-wise sums over MPI's world, in place, in pieces below INT_MAX elements.
template <typename T>
void sum_in_place(std::span<T> values, MPI_Datatype type) {
  for (std::size_t at = 0; at < values.size(); at += k_piece)
    check(MPI_Allreduce(MPI_IN_PLACE, values.data() + at, int(std::min(k_piece, values.size() - at)), type, MPI_SUM,
                        MPI_COMM_WORLD),
          "allreduce");
}
}  // namespace
#endif

void Ranks::sum_exact([[maybe_unused]] std::span<std::int64_t> values) const {
  if (!distributed()) return;
#ifdef SYLVA_WITH_MPI
  sum_in_place(values, MPI_INT64_T);
#endif
}

void Ranks::sum_exact([[maybe_unused]] std::span<std::uint64_t> values) const {
  if (!distributed()) return;
#ifdef SYLVA_WITH_MPI
  sum_in_place(values, MPI_UINT64_T);
#endif
}

bool Ranks::all(bool ok) const {
  if (!distributed()) return ok;
#ifdef SYLVA_WITH_MPI
  int mine = ok ? 1 : 0, every = 0;
  check(MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD), "allreduce");
  return every == 1;
#else
  return ok;
#endif
}

std::vector<std::vector<std::uint64_t>> Ranks::exchange(const std::vector<std::vector<std::uint64_t>>& send) const {
  SYLVA_CHECK(send.size() == std::size_t(size()), "{} send buffers for {} ranks", send.size(), size());
  if (!distributed()) return send;
  std::vector<std::vector<std::uint64_t>> received(static_cast<std::size_t>(size()));
#ifdef SYLVA_WITH_MPI
  const std::size_t r_n = std::size_t(size());
  std::vector<long long> out_counts(r_n), in_counts(r_n);
  for (std::size_t r = 0; r < r_n; ++r) out_counts[r] = (long long)send[r].size();
  check(MPI_Alltoall(out_counts.data(), 1, MPI_LONG_LONG, in_counts.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD), "alltoall");
  for (std::size_t r = 0; r < r_n; ++r) received[r].resize(std::size_t(in_counts[r]));
  // Point to point, in pieces below INT_MAX elements: rank r sends to r + d and receives from r - d.
  for (int d = 0; d < size(); ++d) {
    const int to = (rank() + d) % size(), from = (rank() - d + size()) % size();
    const auto& out = send[std::size_t(to)];
    auto& in = received[std::size_t(from)];
    if (d == 0) {
      in = out;
      continue;
    }
    const std::size_t pieces = std::max((out.size() + k_piece - 1) / k_piece, (in.size() + k_piece - 1) / k_piece);
    // Both sides must agree on the number of pieces: send it first.
    unsigned long long mine = pieces, theirs = 0;
    check(MPI_Sendrecv(&mine, 1, MPI_UNSIGNED_LONG_LONG, to, 1, &theirs, 1, MPI_UNSIGNED_LONG_LONG, from, 1, MPI_COMM_WORLD,
                       MPI_STATUS_IGNORE),
          "sendrecv");
    const std::size_t n_out = std::size_t(mine), n_in = std::size_t(theirs);
    for (std::size_t p = 0; p < std::max(n_out, n_in); ++p) {
      const std::size_t so = std::min(out.size(), p * k_piece), eo = std::min(out.size(), (p + 1) * k_piece);
      const std::size_t si = std::min(in.size(), p * k_piece), ei = std::min(in.size(), (p + 1) * k_piece);
      check(MPI_Sendrecv(out.data() + so, int(eo - so), MPI_UINT64_T, to, 2, in.data() + si, int(ei - si), MPI_UINT64_T, from, 2,
                         MPI_COMM_WORLD, MPI_STATUS_IGNORE),
            "sendrecv");
    }
  }
#endif
  return received;
}

std::vector<std::string> Ranks::gather(const std::string& mine) const {
  if (!distributed()) return {mine};
  std::vector<std::string> out;
#ifdef SYLVA_WITH_MPI
  SYLVA_CHECK(mine.size() < k_piece, "{} bytes gathered from one rank", mine.size());
  int n = int(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(size())), displs(static_cast<std::size_t>(size()));
  check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "gather");
  std::size_t total = 0;
  for (std::size_t r = 0; r < counts.size(); ++r) displs[r] = int(total), total += std::size_t(counts[r]);
  std::string all(root() ? total : 0, '\0');
  check(MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), counts.data(), displs.data(), MPI_CHAR, 0, MPI_COMM_WORLD), "gatherv");
  if (root())
    for (std::size_t r = 0; r < counts.size(); ++r) out.push_back(all.substr(std::size_t(displs[r]), std::size_t(counts[r])));
#endif
  return out;
}

void Ranks::abort(const std::string& message, int code) const {
  std::fputs(message.c_str(), stderr);
  if (message.empty() || message.back() != '\n') std::fputc('\n', stderr);
  std::fflush(stderr);
#ifdef SYLVA_WITH_MPI
  if (m_mpi) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::_Exit(code);
}

}  // namespace sylva

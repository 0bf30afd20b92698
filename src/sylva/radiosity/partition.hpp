#pragma once
// Which rank owns which patches in a radiosity solve spread over ranks (core/distributed.hpp,
// docs/distributed.md). The patches in spatial (Morton) order are cut into chunks of `chunk` patches and
// the chunks into one block per rank, so that a rank's patches are spatially coherent and its rays meet the
// same parts of the scene. A patch's two sides belong to its owner, which casts their form-factor and sun
// rays, keeps the hit lists of the rays that reached them, and scatters and gathers their light.
// Sums over the patches are taken per chunk and added in chunk order (Ranks::ordered_sum), so they are the
// same doubles for any number of ranks, and the single-process solve sums the same way.

#include <cstdint>
#include <span>
#include <vector>

#include <sylva/core/distributed.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva {

class PatchPartition {
 public:
  static constexpr std::size_t default_chunk = 128;

  // Over the active ranks().
  explicit PatchPartition(const Scene& scene, std::size_t chunk = default_chunk);

  std::size_t patch_count() const { return m_order.size(); }
  int parts() const { return m_blocks.parts(); }
  const Blocks& blocks() const { return m_blocks; }
  // Positions in the spatial order: this rank's are [begin(), end()), chunks [first_chunk(), last_chunk()).
  std::size_t begin() const { return m_blocks.begin(m_rank); }
  std::size_t end() const { return m_blocks.end(m_rank); }
  std::size_t first_chunk() const { return m_blocks.first_chunk(m_rank); }
  std::size_t last_chunk() const { return m_blocks.first_chunk(m_rank + 1); }
  std::size_t own_patches() const { return end() - begin(); }
  PatchId patch_at(std::size_t position) const { return m_order[position]; }
  std::span<const PatchId> order() const { return m_order; }
  std::uint32_t position_of(PatchId p) const { return m_position[p]; }
  bool distributed() const { return m_blocks.parts() > 1; }

  // After every rank set its own patches' `width` values (patch p's at data[p * width]), every rank holds
  // all patches' values. Exact; nothing happens on one rank. Returns the bytes this rank received.
  template <typename T>
  std::size_t share(std::span<T> data, std::size_t width) const {
    if (!distributed()) return 0;
    std::vector<T> packed(m_order.size() * width);
    for (std::size_t at = begin(); at < end(); ++at)
      std::copy_n(data.data() + std::size_t(m_order[at]) * width, width, packed.data() + at * width);
    ranks().share_blocks(std::span<T>(packed), m_blocks, width);
    for (std::size_t at = 0; at < m_order.size(); ++at)
      if (at < begin() || at >= end()) std::copy_n(packed.data() + at * width, width, data.data() + std::size_t(m_order[at]) * width);
    return (m_order.size() - own_patches()) * width * sizeof(T);
  }

 private:
  std::vector<PatchId> m_order;
  std::vector<std::uint32_t> m_position;
  Blocks m_blocks;
  int m_rank;
};

}  // namespace sylva

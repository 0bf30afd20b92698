#include <sylva/radiosity/partition.hpp>

#include <sylva/radiosity/form_factors.hpp>

namespace sylva {

PatchPartition::PatchPartition(const Scene& scene, std::size_t chunk)
    : m_order(spatial_patch_order(scene)), m_position(m_order.size()), m_blocks(m_order.size(), chunk, ranks().size()),
      m_rank(ranks().rank()) {
  for (std::size_t at = 0; at < m_order.size(); ++at) m_position[m_order[at]] = std::uint32_t(at);
}

}  // namespace sylva

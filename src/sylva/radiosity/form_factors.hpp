#pragma once
// View (form) factors between patch sides, estimated by Monte Carlo ray casting and stored as hit lists.
//
// A patch side is index 2*patch + side (side 0 = front, the side the normal points to; 1 = back).
// From each emitting side, K rays leave from stratified points of the patch in stratified
// cosine-weighted directions around the side's normal, through the periodic tile. Each ray records what
// it reaches: a side, the sky (it left through the top), nothing (it left through the bottom, or was
// lost after the wrap limit), or its own side again: the scene's caster may return a ray to the side it
// left (HitKind::returned: a porous crown facet's emission, crowns/porous_caster.hpp), which is no
// interaction but light to be emitted again (raycast/emission.hpp). Such a ray is drawn again (new
// point, new direction) up to 64 times, so
// that K rays leave; rays(i) then counts every draw and returned_hits(i) the returns, and
// F(i -> j) = (rays of i reaching j) / rays(i). A side none of whose rays leave has them counted lost.
// A ray that meets the inside of a closed solid (Patch::back_interior, opaque optics) left from a part of
// the side buried in the solid (a branch's foot in its parent, the soil under a trunk), which is no surface,
// or passes through an open end: it is drawn again on the side and not counted (buried_rays()), so the
// side's flux leaves through its exposed part.
// The lists are kept inverted, per receiving side (in the order of the patches' slots, below), so that a gather over them moves all bands at once
// and conserves energy exactly: every ray of side i carries the same share B_i A_i / K of its flux. A list's
// sources, in increasing order and near the receiver in the spatial order, are stored delta-coded: the first
// as its signed distance from the receiver's slot (zig-zagged), each next one as its step from the one before,
// every number in 16 bits, or for one of 65,535 or more an escape and 48 bits: most rays take two bytes, not
// four, and the gather reads them without a branch it cannot predict.
// They depend only on geometry: computed once, reused for every band, iteration and optical property.
// Over several ranks (radiosity/partition.hpp) each rank casts the rays of the sides it owns; the rays are
// then exchanged so that each rank keeps the lists of its own receivers only (every list the same as on one
// rank: sources in increasing order), while the per-side counts (rays, sky, lost, returned) are on every rank.

#include <cstdint>
#include <span>
#include <vector>

#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/radiative/radiative_scene.hpp>

namespace sylva {

class PatchPartition;

// The patches in Morton (Z-curve) order of their centroids within the scene's bounds: work done patch
// after patch in this order casts rays that start near each other and meet the same parts of the
// acceleration structure, which stay in cache. Only the sequence of the work changes, not its results.
std::vector<PatchId> spatial_patch_order(const Scene& scene);

inline std::uint32_t side_index(PatchId patch, Side side) { return 2 * patch + (side == Side::back ? 1 : 0); }

// The most rays a side casts: 255^2, so that a request rounded up to a full stratification grid
// (core/sampling.hpp) still counts in 16 bits.
inline constexpr int max_rays_per_side = 255 * 255;

struct FormFactorOptions {
  int rays_per_side = 64;     // K, in [1, max_rays_per_side]; rounded up to a full stratification grid
  std::uint64_t seed = 1;

  bool operator==(const FormFactorOptions&) const = default;
};

class FormFactors {
 public:
  // Casts through the scene's caster. emits[s] == 0 marks a side that casts no rays (the black back of a
  // one-sided soil). With a partition over several ranks, a collective call: incoming() holds the lists of
  // this rank's receivers only.
  static FormFactors build(const RadiativeScene& scene, const FormFactorOptions& options,
                           std::span<const std::uint8_t> emits, Progress* progress = nullptr,
                           const PatchPartition* partition = nullptr);

  // Everything is stored by slot: slot 2 * position + side bit, position the patch's place in the spatial
  // (Morton) order of the partition, so that the solver reads the lists and counts in the order it works.
  std::size_t side_count() const { return m_rays.size(); }
  std::uint32_t slot_of(std::uint32_t side) const { return 2 * m_position[side / 2] + (side & 1u); }
  std::uint32_t side_at(std::uint32_t slot) const { return 2 * m_order[slot / 2] + (slot & 1u); }

  std::uint32_t rays(std::uint32_t side) const { return m_rays[slot_of(side)]; }
  std::uint32_t sky_hits(std::uint32_t side) const { return m_sky[slot_of(side)]; }
  std::uint32_t lost_hits(std::uint32_t side) const { return m_lost[slot_of(side)]; }
  // Rays returned to the side they left, and their share of its K.
  std::uint32_t returned_hits(std::uint32_t side) const { return m_returned[slot_of(side)]; }
  double returned_fraction(std::uint32_t side) const {
    const std::uint32_t t = slot_of(side);
    return m_rays[t] ? double(m_returned[t]) / m_rays[t] : 0.0;
  }
  // Cosine-weighted fraction of the side's hemisphere that sees the sky.
  double sky_fraction(std::uint32_t side) const {
    const std::uint32_t t = slot_of(side);
    return m_rays[t] ? double(m_sky[t]) / m_rays[t] : 0.0;
  }
  // The sides whose rays reached `side`, one entry per ray, in increasing order of their slots (so the rays
  // of one source are consecutive). Over several ranks, for this rank's sides only (else it throws).
  std::vector<std::uint32_t> incoming(std::uint32_t side) const;

  // By slot, for the solver: the counts, and fn(source slot) for every ray that reached `slot`, the sources
  // in increasing order (over several ranks, of this rank's slots only).
  std::uint32_t rays_at(std::size_t slot) const { return m_rays[slot]; }
  std::uint32_t sky_at(std::size_t slot) const { return m_sky[slot]; }
  std::uint32_t lost_at(std::size_t slot) const { return m_lost[slot]; }
  template <typename Fn>
  void for_each_source(std::size_t slot, Fn&& fn) const {
    const std::uint16_t* p = m_lists.data() + m_offsets[slot - m_first_slot];
    const std::uint16_t* const end = m_lists.data() + m_offsets[slot - m_first_slot + 1];
    if (p == end) return;
    const std::uint64_t z = read_step(p);
    std::uint64_t source = std::uint64_t(std::int64_t(slot) + ((z & 1u) ? -std::int64_t(z >> 1) - 1 : std::int64_t(z >> 1)));
    fn(std::uint32_t(source));
    while (p != end) {
      source += read_step(p);
      fn(std::uint32_t(source));
    }
  }
  // Bytes of the lists alone.
  std::size_t list_bytes() const { return m_lists.size() * sizeof(std::uint16_t); }
  // F(from -> to) estimated from the lists.
  double factor(std::uint32_t from, std::uint32_t to) const;

  std::uint64_t total_rays() const { return m_total_rays; }
  // Rays drawn again because they met the inside of a closed solid (from a buried point, or through an
  // open end): not counted in rays() or total_rays(); see above.
  std::uint64_t buried_rays() const { return m_buried; }
  // Wall seconds of the build's two stages: casting the rays, inverting them into per-receiver lists.
  double seconds_casting() const { return m_seconds_casting; }
  double seconds_inversion() const { return m_seconds_inversion; }
  // Bytes of this rank's hit lists and counts.
  std::size_t memory_bytes() const;
  // Bytes this rank received from the others while building (0 on one rank).
  std::uint64_t exchanged_bytes() const { return m_exchanged; }
  int rays_per_side() const { return m_k; }

 private:
  static constexpr std::uint16_t escape = 0xFFFFu;
  static std::uint64_t read_step(const std::uint16_t*& p) {
    const std::uint16_t v = *p++;
    if (v != escape) [[likely]]
      return v;
    const std::uint64_t x = std::uint64_t(p[0]) | std::uint64_t(p[1]) << 16 | std::uint64_t(p[2]) << 32;
    p += 3;
    return x;
  }

  int m_k = 0;
  std::vector<std::uint32_t> m_order;      // per position, its patch
  std::vector<std::uint32_t> m_position;   // per patch, its position
  std::vector<std::uint64_t> m_offsets;    // per slot of this rank's (from m_first_slot), and one past the end: into m_lists
  std::size_t m_first_slot = 0;
  UninitVector<std::uint16_t> m_lists;     // the receivers' delta-coded source slots, one after the other
  std::vector<std::uint16_t> m_rays, m_sky, m_lost, m_returned;  // per slot
  std::uint64_t m_total_rays = 0, m_buried = 0, m_exchanged = 0;
  double m_seconds_casting = 0, m_seconds_inversion = 0;
};

}  // namespace sylva

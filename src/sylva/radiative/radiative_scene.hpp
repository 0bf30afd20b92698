#pragma once
// The radiative scene: everything a solver or a sensor needs to know about the scene's radiation regime,
// owned in one object: the geometry (patches in the periodic tile), the optics of its components, the
// sun and sky, the simplified crowns whose facets are porous, and the ray caster that sees all of them.
//
// Solvers and sensors take a RadiativeScene and cast through its caster() (or a make_caster() of it):
// there is no way to hand them a caster that ignores part of the scene (porous crowns cast as opaque
// shells). make_ray_caster(Scene) (raycast/ray_caster.hpp) stays for the geometry alone: structure
// pictures, gap fractions of realistic trees.
//
// The geometry, with its casters, is shared between copies and between scenes made by with_sources():
// a sweep over the sun or the materials reuses it, and solvers reuse their geometry-only work (form
// factors, sunlit fractions) for any scene that shares_geometry() with the last one they solved.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <sylva/crowns/crown.hpp>
#include <sylva/radiative/illumination.hpp>
#include <sylva/raycast/ray_caster.hpp>
#include <sylva/scene/elements.hpp>
#include <sylva/scene/optics.hpp>
#include <sylva/scene/scene.hpp>

namespace sylva {

class RadiativeScene {
 public:
  // An empty scene (no patches, no bands): assign a real one before use.
  RadiativeScene();
  // Throws InputError if a component of the geometry has no optics or the light does not fit the bands.
  // `crowns` (may be null) are the simplified trees of the geometry; with the porous scheme their facets
  // let light through (crowns/porous_caster.hpp), their trials drawn from `seed`. `elements` says which
  // patches of the geometry are elements of a split input patch (scene/elements.hpp); empty: none.
  RadiativeScene(Scene geometry, OpticalTable optics, Illumination light, std::shared_ptr<const CrownSet> crowns = nullptr,
                 std::uint64_t seed = 1, ElementMap elements = {});

  // The same geometry (and casters) under other optics and light.
  RadiativeScene with_sources(OpticalTable optics, Illumination light) const;

  // The geometry the solvers work on: its patches are the elements (input patches, some split).
  const Scene& geometry() const;
  // The input patches behind the elements: per-patch outputs are written per input patch.
  const ElementMap& elements() const;
  const OpticalTable& optics() const { return m_optics; }
  const BandSet& bands() const { return m_optics.bands(); }
  const Illumination& light() const { return m_light; }
  // Per component (ComponentId order), as the materials give them.
  std::span<const ComponentOptics* const> component_optics() const { return m_resolved; }
  // The optics a patch can have, by slot: [0, n) the n components' as given, [n, 2n) the same on the
  // sides of a closed solid (ComponentOptics::interior_backed: back black if opaque), for patches whose back
  // is the solid's inside (Patch::back_interior). optics_slot is the one place that choice is made.
  std::size_t optics_slots() const { return 2 * m_resolved.size(); }
  const ComponentOptics& slot_optics(std::size_t slot) const {
    return slot < m_resolved.size() ? *m_resolved[slot] : m_interior[slot - m_resolved.size()];
  }
  std::size_t optics_slot(PatchId patch) const {
    const Patch& p = geometry().patch(patch);
    return p.back_interior ? m_resolved.size() + p.component : p.component;
  }
  // The optics of one patch, as every solver and the sensor read them.
  const ComponentOptics& optics_of(PatchId patch) const { return slot_optics(optics_slot(patch)); }
  // Whether some patch's back is the inside of a closed solid (Patch::back_interior): when none is, a ray's
  // hit needs no look at its patch to know it did not enter one.
  bool has_solids() const;
  // The simplified crowns, or null.
  const CrownSet* crowns() const;
  // Whether light passes the crowns' facets with their gap probability (porous scheme crowns present).
  bool has_porous_crowns() const;
  std::uint64_t seed() const;

  // The periodic caster of the whole scene, built on first use (thread-safe) and kept.
  const RayCaster& caster() const;
  // Another caster of the whole scene, e.g. open instead of periodic.
  std::unique_ptr<RayCaster> make_caster(const RayCasterOptions& options) const;

  bool shares_geometry(const RadiativeScene& other) const { return m_geometry == other.m_geometry; }

 private:
  struct Geometry;
  RadiativeScene(std::shared_ptr<Geometry> geometry, OpticalTable optics, Illumination light);

  std::shared_ptr<Geometry> m_geometry;
  OpticalTable m_optics;
  std::vector<const ComponentOptics*> m_resolved;
  std::vector<ComponentOptics> m_interior;  // per component, ComponentId order
  Illumination m_light;
};

}  // namespace sylva

#include <sylva/radiative/radiative_scene.hpp>

#include <mutex>

#include <sylva/core/error.hpp>
#include <sylva/crowns/porous_caster.hpp>

namespace sylva {

struct RadiativeScene::Geometry {
  Geometry() = default;
  Geometry(Scene s, std::shared_ptr<const CrownSet> c, std::uint64_t sd, ElementMap e)
      : scene(std::move(s)), crowns(std::move(c)), seed(sd), elements(std::move(e)) {
    if (elements.patches == 0) elements = ElementMap::identity(scene.patch_count());
    SYLVA_CHECK(elements.elements() == scene.patch_count(), "an element map of {} elements for a scene of {} patches",
                elements.elements(), scene.patch_count());
    for (std::size_t i = 0; i < scene.patch_count() && !solids; ++i) solids = scene.patch(PatchId(i)).back_interior;
  }

  Scene scene;
  std::shared_ptr<const CrownSet> crowns;
  std::uint64_t seed = 1;
  ElementMap elements;
  bool solids = false;  // some patch's back is the inside of a closed solid
  std::once_flag built;
  std::unique_ptr<RayCaster> caster;

  bool porous() const { return crowns && crowns->scheme == CrownScheme::porous && crowns->size(); }
  std::unique_ptr<RayCaster> make(const RayCasterOptions& options) const {
    auto c = make_ray_caster(scene, options);
    return porous() ? make_porous_caster(std::move(c), scene, crowns, seed) : std::move(c);
  }
};

RadiativeScene::RadiativeScene() : m_geometry(std::make_shared<Geometry>()) {}

RadiativeScene::RadiativeScene(Scene geometry, OpticalTable optics, Illumination light,
                               std::shared_ptr<const CrownSet> crowns, std::uint64_t seed, ElementMap elements)
    : RadiativeScene(std::make_shared<Geometry>(std::move(geometry), std::move(crowns), seed, std::move(elements)), std::move(optics),
                     std::move(light)) {}

RadiativeScene::RadiativeScene(std::shared_ptr<Geometry> geometry, OpticalTable optics, Illumination light)
    : m_geometry(std::move(geometry)), m_optics(std::move(optics)), m_light(std::move(light)) {
  m_resolved = m_optics.resolve(m_geometry->scene);
  for (const ComponentOptics* c : m_resolved) m_interior.push_back(c->interior_backed());
  m_light.validate(m_optics.bands());
}

RadiativeScene RadiativeScene::with_sources(OpticalTable optics, Illumination light) const {
  return RadiativeScene(m_geometry, std::move(optics), std::move(light));
}

const Scene& RadiativeScene::geometry() const { return m_geometry->scene; }
const ElementMap& RadiativeScene::elements() const { return m_geometry->elements; }
const CrownSet* RadiativeScene::crowns() const { return m_geometry->crowns.get(); }
bool RadiativeScene::has_porous_crowns() const { return m_geometry->porous(); }
std::uint64_t RadiativeScene::seed() const { return m_geometry->seed; }
bool RadiativeScene::has_solids() const { return m_geometry->solids; }

const RayCaster& RadiativeScene::caster() const {
  Geometry& g = *m_geometry;
  std::call_once(g.built, [&g] { g.caster = g.make({}); });
  return *g.caster;
}

std::unique_ptr<RayCaster> RadiativeScene::make_caster(const RayCasterOptions& options) const {
  return m_geometry->make(options);
}

}  // namespace sylva

#pragma once
// The `crowns:` entries of a scene section (docs/experiment.md, "Simplified crowns"): simplified
// ellipsoidal trees, given directly or converted from the realistic trees of the `plants:` entries.

#include <memory>
#include <vector>

#include <sylva/crowns/crown.hpp>
#include <sylva/experiment/assembly/scene_file.hpp>
#include <sylva/input/yaml_input.hpp>
#include <sylva/radiative/illumination.hpp>
#include <sylva/scene/optics.hpp>

namespace sylva {

// Builds the trees of the `crowns:` entries into `scene`. An entry with `from: plants` replaces the trees
// grown so far from `plants:` entries by simplified ones (same envelope, same leaf area): `scene` is
// rebuilt without them. Records the crowns in report.crowns.
void build_crowns(std::vector<YamlMap> entries, Scene& scene, SceneReport& report);

// After the materials are read, before they are resolved: the optics of the crowns' mixed foliage (leaves
// and wood, crowns/crown.hpp crown_foliage_optics) unless a material of that name is given. InputError
// naming the missing material if leaf or bark has none.
void add_crown_optics(SceneReport& report, OpticalTable& optics);

// After the whole experiment is read (the paper scheme needs the sun): labels the facets.
void finish_crowns(Scene& scene, SceneReport& report, const Illumination& light, std::uint64_t seed);

}  // namespace sylva

#pragma once
// The world of an experiment: its scene built from `scene:`, the materials, and the geometry's last steps
// (grounds turned up, the paper scheme's labels, elements), as the one RadiativeScene solvers and sensors
// are given; taken from a BuildCache where building would give the same geometry (experiment.hpp).

#include <sylva/experiment/experiment.hpp>
#include <sylva/input/yaml_input.hpp>

namespace sylva {

// Builds it from the file's top mapping (its `scene` and `materials`) under `light`; fills x.scene_report and
// x.element_size_m. InputError names file:line:column, the key and the value.
RadiativeScene read_world(YamlMap& top, Experiment& x, const Illumination& light, BuildCache* cache);

// Reads and checks every material of `materials` without a scene (a sweep's check of its combinations
// before any work): the errors read_world would give for them, but that of a ground's back side.
void check_material_entries(YamlMap& top, const BandSet& bands);

}  // namespace sylva

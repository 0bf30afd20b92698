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

}  // namespace sylva

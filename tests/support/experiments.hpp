#pragma once
// Experiment-level fixtures shared by the test programs: a small experiment file and the error of parsing
// a text.

#include <string>

#include <sylva/experiment/experiment.hpp>

#include "support/fixtures.hpp"

namespace sylva::test {

// The error of parsing an experiment text read as file `name`, or "no error".
inline std::string experiment_error(const std::string& text, const std::string& name = "x.yaml") {
  return error_of([&] { parse_experiment(text, name); });
}

// A small experiment that solves in a fraction of a second: random disc leaves of LAI 1 in a 0.7 m layer
// over a faceted soil, red and near infrared (Table 1 aspen leaf and soil, rounded), sun at zenith 30 in
// the south, 16 rays per side and a five-view principal-plane sweep. Seed 3.
inline const char* const small_canopy_yaml = R"(seed: 3
bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tile: [1.0, 1.0]
  random_leaves: {lai: 1.0, size: 0.05, layer: [0.3, 1.0]}
  ground: {facet: 0.25}
sun: {zenith: 30, azimuth: 180}
radiosity: {rays_per_side: 16}
sensor: {zenith: {from: -60, to: 60, step: 30}, rays: 256}
)";

}  // namespace sylva::test

#pragma once
// The settings of an experiment file, read and checked before any geometry is built: the seed, bands, sun and
// sky, the solvers and their options (through their option tables, core/options.hpp), the sensor and its
// views, pictures and outputs (docs/experiment.md lists every key).

#include <sylva/experiment/experiment.hpp>
#include <sylva/input/yaml_input.hpp>

namespace sylva {

// Reads them from the file's top mapping into `x`, and returns the sun and sky, which the world takes when
// it is built. InputError names file:line:column, the key and the value.
Illumination read_settings(YamlMap& top, Experiment& x);

}  // namespace sylva

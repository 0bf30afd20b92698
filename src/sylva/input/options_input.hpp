#pragma once
// Reading an options struct from its section of an experiment file through its table (core/options.hpp):
// each key present is read by its row's kind and range; an error names file:line:column, the key, the
// value and the accepted range from the table. Keys absent keep the struct's values.

#include <span>

#include <sylva/core/options.hpp>
#include <sylva/input/yaml_input.hpp>

namespace sylva {

// The value of one row's key in `m` (which has it): a number in range, true/false, a choice's index, or
// a keyword's value.
double read_option(YamlMap& m, const OptionInfo& row);

template <class S> void read_options(YamlMap& m, S& s, std::span<const Option<S>> table) {
  for (const Option<S>& o : table)
    if (m.has(std::string(o.info.key))) o.set(s, read_option(m, o.info));
}

}  // namespace sylva

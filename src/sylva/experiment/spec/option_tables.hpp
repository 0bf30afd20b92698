#pragma once
// The option tables of an experiment file's sections, as documents show them: each section's rows from
// the tables of its options structs (core/options.hpp), then the rows of its keys that hold structure
// (a list per band, a plane sweep) and are read by code of their own. docs/experiment.md holds these
// tables as generated here (a test compares them).

#include <string>
#include <string_view>
#include <vector>

#include <sylva/core/options.hpp>

namespace sylva {

// The sections that have tables: sun, sky, radiosity, photon, sensor.
std::vector<std::string_view> option_sections();
// InputError for a section without a table.
std::vector<OptionRow> section_option_rows(std::string_view section);
std::string section_options_markdown(std::string_view section);

}  // namespace sylva

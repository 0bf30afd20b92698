// sylva options [SECTION...] [--columns]: prints the option tables of the experiment file's sections (key,
// default, accepted values, unit, meaning) as docs/experiment.md shows them; --columns prints the columns of
// every table a run writes, with units, as docs/formats.md shows them.

#include <fmt/format.h>

#include <memory>
#include <sylva/experiment/spec/option_tables.hpp>
#include <sylva/formats/outputs.hpp>

#include "commands.hpp"

namespace sylva::cli {

Command add_options_command(CLI::App& app, const GlobalOptions&) {
  auto sections = std::make_shared<std::vector<std::string>>();
  auto columns = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand("options", "Print the options of the experiment file's sections, with defaults and ranges");
  sub->add_option("sections", *sections, "Sections to print (sun, sky, radiosity, photon, sensor; default: all)");
  sub->add_flag("--columns", *columns, "Print the columns of the tables a run writes instead, with their units");
  return {sub, [sections, columns] {
            if (*columns) {
              fmt::print("{}", output_columns_markdown());
              return;
            }
            std::vector<std::string> names = *sections;
            if (names.empty())
              for (std::string_view s : option_sections()) names.emplace_back(s);
            for (std::size_t i = 0; i < names.size(); ++i)
              fmt::print("{}## {}\n\n{}", i ? "\n" : "", names[i], section_options_markdown(names[i]));
          }};
}

}  // namespace sylva::cli

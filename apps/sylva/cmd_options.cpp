// sylva options [SECTION...]: prints the option tables of the experiment file's sections (key, default,
// accepted values, unit, meaning) as docs/experiment.md shows them.

#include <fmt/format.h>

#include <memory>
#include <sylva/experiment/option_tables.hpp>

#include "commands.hpp"

namespace sylva::cli {

Command add_options_command(CLI::App& app, const GlobalOptions&) {
  auto sections = std::make_shared<std::vector<std::string>>();
  CLI::App* sub = app.add_subcommand("options", "Print the options of the experiment file's sections, with defaults and ranges");
  sub->add_option("sections", *sections, "Sections to print (sun, sky, radiosity, photon, sensor; default: all)");
  return {sub, [sections] {
            std::vector<std::string> names = *sections;
            if (names.empty())
              for (std::string_view s : option_sections()) names.emplace_back(s);
            for (std::size_t i = 0; i < names.size(); ++i)
              fmt::print("{}## {}\n\n{}", i ? "\n" : "", names[i], section_options_markdown(names[i]));
          }};
}

}  // namespace sylva::cli

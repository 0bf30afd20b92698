#pragma once
// The files of a run folder, as data: each file's name (or name pattern), the `outputs:` name that selects
// it, what it holds and, for tables, every column with its unit. The writers (experiment/output/writers.cpp), the
// choice of outputs (experiment/spec/outputs.hpp), the report's reader (report/run_folder.cpp), Python and
// docs/formats.md (a test compares) all take their names and columns from here.

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sylva {

enum class OutputKind { table, netcdf, mesh, plot, picture, record };

struct ColumnFormat {
  std::string_view name;  // "brf"; a pattern "absorbed_<component>", "h_front_<band>" stands for one per name
  std::string_view unit;  // "1" for a ratio, "W", "W/m^2", "degrees", "m^2", "nm"; "" for text and ids
  std::string_view doc;
  bool text = false;      // a name (band, component), not a number
  bool required = false;  // always present: the report refuses a table without it
};

struct OutputFormat {
  // The file's name; a pattern with <band> or <n> stands for one file per band or per picture
  // ("brf_polar_<band>.png", "image_<n>_<band>.png").
  std::string_view name;
  // What `outputs:` selects it by: its own name, a group ("plots", "images"), or "" when it is always
  // written (run.json) or written by another command (nd.csv by sylva compare).
  std::string_view selection;
  OutputKind kind = OutputKind::table;
  std::string_view doc;
  std::span<const ColumnFormat> columns = {};  // tables: in the file's order
  bool per_patch = false;    // one row or face per patch: left out of the default for large scenes
  bool photon_twin = false;  // with `solver: both`, a <stem>_photon twin holds the photons' own
};

// Every file, in the order a run writes them (sylva compare's nd.csv last).
std::span<const OutputFormat> output_formats();
// The format of a file name of a run folder: "brf_photon.csv" is brf.csv's twin, "image_0_rgb.png" is
// image_<n>_<band>.png; null for a file sylva does not write.
const OutputFormat* format_of_file(std::string_view file);
// The format named exactly (as output_formats() names it); InternalError for another name.
const OutputFormat& output_format(std::string_view name);
// The distinct `outputs:` selections, in the order of output_formats().
std::vector<std::string> output_selections();

// The columns of every table as Markdown: for each a heading and | column | unit | meaning |.
std::string output_columns_markdown();

}  // namespace sylva

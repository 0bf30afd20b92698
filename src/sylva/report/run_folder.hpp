#pragma once
// What a report shows, read from a folder: the output of `sylva run` (run.json, its tables, pictures and
// scene.ply; docs/experiment.md), of a sweep's `sylva run` (run.json with a "sweep", brf.csv and energy.csv
// with the swept keys' columns first; sweep_folder.hpp) or of `sylva compare` (nd.csv). Every file but
// run.json (nd.csv for a comparison) is optional: what is missing is a section the report leaves out.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <sylva/report/csv_table.hpp>
#include <sylva/report/sweep_folder.hpp>
#include <vector>

namespace sylva {

struct Picture {
  std::string name;  // file name in the folder
  std::vector<char> png;
  std::uint32_t width = 0, height = 0;  // pixels, from the PNG header
};

struct RunFolder {
  std::filesystem::path dir;
  std::string run_json;  // the text of run.json (a JSON object with a "sylva" key); empty in a comparison folder
  // By file stem: brf, brf_photon, energy, energy_photon, fractions, compare (the two solvers), nd.
  std::map<std::string, CsvTable> tables;
  std::vector<Picture> pictures;  // image_<n>_<band>.png by n, then scene.png and scene_top.png
  std::optional<std::filesystem::path> scene_ply;
  std::optional<SweepFolder> sweep;  // a sweep's folder: its axes and where each table row sits among them
};

// Throws InputError naming the folder if it does not exist, is not a folder, or has neither run.json nor
// nd.csv; naming the file if run.json is not a sylva run.json, a sweep's run.json or tables do not agree
// (sweep_folder.hpp), a table is malformed (csv_table.hpp) or a picture is not a PNG. IoError if a file
// cannot be read.
RunFolder read_run_folder(const std::filesystem::path& dir);

}  // namespace sylva

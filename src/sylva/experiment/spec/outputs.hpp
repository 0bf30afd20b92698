#pragma once
// Which files a run writes: the experiment's `outputs:` key, or the CLI's --outputs, over a default that
// leaves out the per-patch files of large scenes (docs/experiment.md, "Outputs of sylva run").
//
// Names are the files' own (brf.csv, scene.ply, ...) and two groups: `plots` (brf.png, brf.svg,
// brf_polar_BAND.png, compare.png) and `images` (image_N_BAND.png). The photon tables of `solver: both`
// follow their names (brf.csv selects brf_photon.csv too). `default` stands for the default choice and
// `all` for every file. run.json is always written.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <sylva/core/error.hpp>

namespace sylva {

// Above this many patches (input patches, not elements) the default leaves out patches.csv and
// scene.ply: 10^5 patches make a scene.ply of about 10 MB; 10^7, gigabytes.
inline constexpr std::size_t per_patch_output_limit = 100000;

// The files and groups `outputs:` names, in the order they are written (formats/outputs.hpp); it also
// takes `default` and `all`.
const std::vector<std::string>& output_names();

// What was asked for, checked against output_names().
struct OutputSelection {
  std::vector<std::string> names;  // empty: the default
};

// Throws InputError naming `where` ("exp.yaml:12:10" or "--outputs"), the entry and the accepted names.
OutputSelection parse_output_selection(std::vector<std::string> names, const SourceLocation& where);
// "brf.csv,energy.csv" (the --outputs flag's form): entries separated by commas, blanks ignored.
OutputSelection parse_output_flag(const std::string& list);

// The name that selects a file of a run's folder: "brf.csv" for brf_photon.csv, "plots" for brf.png,
// "images" for image_0_rgb.png; the file's own name otherwise.
std::string output_of(std::string_view file);

// The choice for a scene of `patches` input patches.
class OutputPlan {
 public:
  OutputPlan(const OutputSelection& selection, std::size_t patches);
  bool has(std::string_view name) const;
  bool writes(std::string_view file) const { return has(output_of(file)); }
  // One line per file the default left out, with how to ask for it; empty when nothing was left out.
  const std::vector<std::string>& skipped() const { return m_skipped; }

 private:
  std::vector<std::string> m_chosen, m_skipped;
};

}  // namespace sylva

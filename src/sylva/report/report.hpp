#pragma once
// The report of a run folder: one self-contained HTML file (report.html in the folder) that opens offline
// in a browser. It shows the experiment (inputs, version, seed, timings), the scene's pictures, the BRF
// against view zenith per band with standard errors (polar maps for hemisphere runs), the energy budget,
// the photon/radiosity comparison when both ran, the normal difference of a `sylva compare` folder, and an
// interactive 3D view of scene.ply coloured by a per-patch quantity; for a sweep's folder, the BRF, the
// canopy's absorption and the albedo against each swept parameter (sweep_page.hpp). The data, the pictures
// (as data URIs), three.js (from Debian's libjs-three, read when the report is written, for a 3D view) and
// the page's own script are all inlined; the page loads nothing. docs/report.md.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sylva {

struct ReportOptions {
  std::size_t max_patches = 200'000;  // the 3D view shows at most this many patches (report/scene_view.hpp)
  // Where libjs-three is: three.min.js and examples/js/controls/OrbitControls.js are read from there.
  // When they are missing, the page says so in place of the 3D view.
  std::filesystem::path three_js_dir = default_three_js_dir();

  static std::filesystem::path default_three_js_dir();  // the build's SYLVA_THREE_JS_DIR
};

struct ReportResult {
  std::filesystem::path path;  // <folder>/report.html
  std::uintmax_t bytes = 0;
  std::size_t patches_total = 0, patches_shown = 0;  // of the 3D view (0 without scene.ply)
  std::vector<std::string> notes;                    // what the page says is missing, for the command line
  double seconds = 0;
};

// Writes <dir>/report.html whole or not at all (core/atomic_file.hpp), replacing an earlier report.
// Errors: those of read_run_folder (run_folder.hpp) and read_patch_ply (ply_reader.hpp); IoError if the
// report cannot be written.
ReportResult write_report(const std::filesystem::path& dir, const ReportOptions& options = {});

}  // namespace sylva

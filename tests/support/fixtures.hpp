#pragma once
// Fixtures shared by the test programs: progress off, the message of a thrown error, text edits, fresh
// temporary folders, the paper's bands and random disc canopies. Header-only; every test target has tests/
// on its include path (tests/CMakeLists.txt). Experiment-level fixtures: support/experiments.hpp.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <sylva/core/error.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/spectral.hpp>
#include <sylva/scene/random_canopy.hpp>

namespace sylva::test {

// Progress output off for the whole test program, before any test runs.
inline const bool quiet_progress = (Progress::set_default_mode(ProgressMode::Quiet), true);

// The message of the sylva Error that fn throws, or "no error".
template <typename Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// `text` with its first `from` replaced by `to`; a text without `from` is a defect of the test itself.
inline std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test text lacks '" + from + "'");
  return text.replace(at, from.size(), to);
}

// A new, empty folder under the system's temporary folder, named by `tag` and the process id.
inline std::filesystem::path fresh_temp_dir(const std::string& tag) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / ("sylva_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The whole content of a file.
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The four bands of the paper's Table 1.
inline BandSet paper_bands() { return BandSet({{"blue", 446, {}}, {"green", 557, {}}, {"red", 671, {}}, {"nir", 867, {}}}); }

// A square tile of side `tile_m` holding disc leaves of radius `leaf_m` at leaf area index `lai` with
// centres in [z_bottom, z_top] m, over a soil of facets `facet_m` (0: no ground).
inline Scene random_discs(double tile_m, double leaf_m, double lai, double z_bottom, double z_top, double facet_m,
                          std::uint64_t seed = 1) {
  RandomCanopyParams p;
  p.tile = Tile::centred(tile_m, tile_m);
  p.leaf_size = leaf_m;
  p.leaves = std::size_t(std::llround(lai * tile_m * tile_m / (leaf_area(LeafShape::disc, leaf_m))));
  p.z_bottom = z_bottom;
  p.z_top = z_top;
  p.ground_facet = facet_m;
  p.seed = seed;
  return make_random_canopy(p);
}

}  // namespace sylva::test

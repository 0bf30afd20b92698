#pragma once
// An experiment: its settings and its world, built from a specification (spec/spec.hpp) by build(). The
// experiment layer's folders: spec/ (what a file says: the specification, settings, option tables, spectra,
// the outputs chosen), assembly/ (the world built from it: scenes, plants, crowns, materials, elements),
// run/ (solving and sensing, sweeps, estimates, comparisons) and output/ (the files of a run folder).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <optional>
#include <string>
#include <vector>

#include <sylva/core/spectral.hpp>
#include <sylva/experiment/spec/outputs.hpp>
#include <sylva/experiment/spec/spec.hpp>
#include <sylva/experiment/assembly/scene_file.hpp>
#include <sylva/input/yaml_input.hpp>
#include <sylva/photon/tracer.hpp>
#include <sylva/radiative/radiative_scene.hpp>
#include <sylva/radiosity/solver.hpp>
#include <sylva/sensors/brf.hpp>

namespace sylva {

// A false-colour picture of the scene's radiance seen from one direction.
struct ImageSpec {
  ViewDirection view;
  int width = 512, height = 512;  // pixels
  std::string band;               // a band name, or "rgb" for a composite of bands named red, green, blue
};

// How a run's views are laid out, which decides how brf.png is drawn.
// How the views were given: zeniths in one or more planes, a hemispherical grid, or an explicit list.
enum class ViewLayout { plane, hemisphere, list };
const char* view_layout_name(ViewLayout layout);  // "plane", "hemisphere", "list"

// Which solver a run uses: the radiosity model, photon tracing (docs/photon.md), or both side by side.
enum class SolverKind { radiosity, photon, both };
const char* solver_kind_name(SolverKind kind);  // "radiosity", "photon", "both": the names `solver:` takes

// What the `radiosity:` section sets beside the solver's own options (RadiosityOptions).
struct RadiositySetup {
  // R independent radiosity solutions (form factors and sunlit fractions from other streams, each with
  // 1/R of the rays) whose spread puts the solution's noise in the BRF's standard error; 1: the sensor's
  // error alone (radiative/replicates.hpp).
  int replicates = 2;
  // Patches larger than this (m, squared) are split into elements for every solver (scene/elements.hpp);
  // < 0: automatic (auto_element_size), 0: off.
  double element_size = -1;

  bool operator==(const RadiositySetup&) const = default;
};
std::span<const Option<RadiositySetup>> radiosity_setup_options();

struct Experiment {
  std::string name;          // the file's stem
  std::filesystem::path path;
  std::string source;        // the file's text, kept in run.json
  std::uint64_t seed = 1;
  BandSet bands;
  // The scene as solvers and sensors see it: geometry, optics, sun and sky, crowns and their caster.
  RadiativeScene world;
  SolverKind solver = SolverKind::radiosity;
  RadiosityOptions radiosity;
  RadiositySetup setup;
  double element_size_m = 0;  // the element size used (setup.element_size, or the automatic one)
  PhotonOptions photon;
  BrfSensorOptions sensor;
  std::vector<ViewDirection> views;
  ViewLayout view_layout = ViewLayout::plane;
  double grid_zenith_step = 5, grid_azimuth_step = 15;  // hemisphere: the grid's spacing, degrees
  std::vector<ImageSpec> images;
  OutputSelection outputs;  // `outputs:`; empty names: the default (experiment/outputs.hpp)
  // Where the file's `sweep:` section is, if it has one: its scene and settings are the sweep's base
  // values, which run_experiment refuses to run as if they were the experiment (run_sweep runs it).
  std::optional<SourceLocation> sweep_section;
  SceneReport scene_report;

  // Replicate r in [0, replicates): 1/R of the form-factor rays per side and of the sun samples (rounded
  // up), from streams of its own; replicate 0 of one is the options as read. The sensor is not split: it
  // takes the BRF once, over the replicates' mean (experiment/run.hpp).
  RadiosityOptions radiosity_replicate(int r) const;
};

// What consecutive builds may reuse (a sweep's combinations): the last world's geometry with its caster,
// taken again when building the scene would read the same values of the file (input/yaml_input.hpp,
// ReadLog) and the geometry's finishing steps would get the same inputs (the components' sidedness and
// transmission, the sun for paper-scheme crowns, the seed, the element size). Optics and light are read
// afresh by every build.
class BuildCache {
 public:
  BuildCache();
  ~BuildCache();
  BuildCache(const BuildCache&) = delete;
  BuildCache& operator=(const BuildCache&) = delete;
  std::size_t scenes_built() const { return m_scenes_built; }

  // The last world and what made it (defined where worlds are built); keep() replaces it.
  struct Entry;
  Entry* last() const { return m_last.get(); }
  void keep(std::unique_ptr<Entry> entry);
  // The InputError the last scene's building would give for `spec`'s numbers at the places it read them
  // with a range (input/yaml_input.hpp, ReadLog::check_ranges); none without a last scene.
  void check_ranges(const ExperimentSpec& spec) const;

 private:
  std::unique_ptr<Entry> m_last;
  std::size_t m_scenes_built = 0;
};

// Reads and checks the whole specification, then assembles the world (reusing the cache's where that is
// valid). InputError names file:line:column, key and value; every unknown key is reported at once.
Experiment build(const ExperimentSpec& spec, BuildCache* cache = nullptr);

// Reads and checks everything build() would but the scene: the settings and the materials (fast; a sweep
// checks every combination with it before any work).
void check_settings(const ExperimentSpec& spec);

// build() of a file or a text.
Experiment load_experiment(const std::filesystem::path& file);
Experiment parse_experiment(const std::string& text, const std::string& name);

}  // namespace sylva

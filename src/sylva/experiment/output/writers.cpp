#include <sylva/experiment/output/writers.hpp>

#include <algorithm>
#include <memory>
#include <optional>
#include <span>

#include <fmt/format.h>

#include <sylva/core/cancel.hpp>
#include <sylva/core/error.hpp>
#include <sylva/formats/outputs.hpp>
#include <sylva/experiment/output/netcdf_output.hpp>
#include <sylva/experiment/output/plots.hpp>
#include <sylva/experiment/output/tables.hpp>
#include <sylva/photon/compare.hpp>
#include <sylva/radiative/patch_results.hpp>
#include <sylva/sensors/image.hpp>
#include <sylva/sensors/radiance.hpp>

namespace sylva {
namespace {

void write_image(const Experiment& x, const RadianceField& field, const ImageSpec& im, const std::filesystem::path& path) {
  const RadianceImage img = render_radiance(field, im.view, im.width, im.height);
  const BandSet& bands = x.bands;
  if (im.band == "rgb")
    write_true_colour_png(img, *bands.find("red"), *bands.find("green"), *bands.find("blue"), path);
  else
    write_false_colour_png(img, *bands.find(im.band), path);
}


// What the writers of a run's files read: the experiment, the solvers' runs, the folder.
struct OutputJob {
  const Experiment& x;
  const RunResult& res;
  std::filesystem::path out;
  // Made by the first writer that needs them.
  std::optional<std::vector<SolverComparison>> comparison;
  std::unique_ptr<RadianceField> field;

  const std::vector<SolverComparison>& compared() {
    if (!comparison) comparison = compare_solvers(res.primary().brf, res.photon()->brf);
    return *comparison;
  }
  const RadianceField& radiance(const SolverRun& run) {
    if (!field) field = std::make_unique<RadianceField>(x.world, run.solution);
    return *field;
  }
};

// One file (or one pattern of files) of a run: its format in the catalogue (formats/outputs.hpp), whose
// run it holds (the _photon twin of `solver: both` holds the photons'), when it applies, and its writer.
// planned_outputs() and run_experiment() both walk output_rows(), in its order.
struct OutputRow {
  std::string_view format;
  bool photon = false;
  bool (*applies)(const Experiment&);
  void (*write)(OutputJob& job, const SolverRun& run, const std::filesystem::path& file, std::size_t index);
};

bool always(const Experiment&) { return true; }
bool with_radiosity(const Experiment& x) { return x.solver != SolverKind::photon; }
bool with_both(const Experiment& x) { return x.solver == SolverKind::both; }
bool in_planes(const Experiment& x) { return x.view_layout == ViewLayout::plane; }
bool both_in_planes(const Experiment& x) { return with_both(x) && in_planes(x); }
bool on_a_grid(const Experiment& x) { return x.view_layout == ViewLayout::hemisphere; }

void write_brf_table(OutputJob& j, const SolverRun& run, const std::filesystem::path& f, std::size_t) {
  write_text(f, brf_csv_header() + brf_csv_rows(j.x.bands, run.brf));
}
void write_brf_nc(OutputJob& j, const SolverRun& run, const std::filesystem::path& f, std::size_t) { write_brf_netcdf(j.x, run, f); }
void write_fractions(OutputJob&, const SolverRun& run, const std::filesystem::path& f, std::size_t) {
  write_text(f, fractions_csv(run.brf));
}
void write_energy(OutputJob& j, const SolverRun& run, const std::filesystem::path& f, std::size_t) {
  write_text(f, energy_csv(j.x.bands, run.solution.energy));
}
void write_patches(OutputJob& j, const SolverRun& run, const std::filesystem::path& f, std::size_t) {
  write_patch_csv(j.x.world, run.solution, f);
}
void write_ply(OutputJob& j, const SolverRun& run, const std::filesystem::path& f, std::size_t) {
  write_patch_ply(j.x.world, run.solution, f);
}
void write_compare_table(OutputJob& j, const SolverRun&, const std::filesystem::path& f, std::size_t) {
  write_text(f, comparison_csv(j.x.bands, j.compared()));
}
void write_compare_png(OutputJob& j, const SolverRun&, const std::filesystem::path& f, std::size_t) {
  write_compare_plot(j.x, j.compared(), f);
}
void write_brf_png(OutputJob& j, const SolverRun& run, const std::filesystem::path& f, std::size_t) {
  write_brf_plot(j.x, run.brf, f, {});
}
void write_brf_svg(OutputJob& j, const SolverRun& run, const std::filesystem::path& f, std::size_t) {
  write_brf_plot(j.x, run.brf, {}, f);
}
void write_polar(OutputJob& j, const SolverRun& run, const std::filesystem::path& f, std::size_t band) {
  write_polar_plot(j.x, run.brf, band, f);
}
void write_picture(OutputJob& j, const SolverRun& run, const std::filesystem::path& f, std::size_t image) {
  write_image(j.x, j.radiance(run), j.x.images[image], f);
}

std::span<const OutputRow> output_rows() {
  static const OutputRow rows[] = {
      {"brf.csv", false, always, write_brf_table},
      {"brf.nc", false, always, write_brf_nc},
      {"fractions.csv", false, with_radiosity, write_fractions},
      {"energy.csv", false, always, write_energy},
      {"patches.csv", false, always, write_patches},
      {"scene.ply", false, always, write_ply},
      {"brf.csv", true, with_both, write_brf_table},
      {"brf.nc", true, with_both, write_brf_nc},
      {"energy.csv", true, with_both, write_energy},
      {"patches.csv", true, with_both, write_patches},
      {"compare.csv", false, with_both, write_compare_table},
      {"compare.png", false, both_in_planes, write_compare_png},
      {"brf.png", false, in_planes, write_brf_png},
      {"brf.svg", false, in_planes, write_brf_svg},
      {"brf_polar_<band>.png", false, on_a_grid, write_polar},
      {"image_<n>_<band>.png", false, with_radiosity, write_picture},
  };
  return rows;
}

// The files of a row in a run of `x`: its name (with _photon for the twin), or one per band or picture.
std::vector<std::string> files_of(const OutputRow& row, const Experiment& x) {
  const std::string name(row.format);
  if (name == "brf_polar_<band>.png") {
    std::vector<std::string> out;
    for (const Band& b : x.bands) out.push_back(fmt::format("brf_polar_{}.png", b.name));
    return out;
  }
  if (name == "image_<n>_<band>.png") {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < x.images.size(); ++i) out.push_back(fmt::format("image_{}_{}.png", i, x.images[i].band));
    return out;
  }
  if (!row.photon) return {name};
  const std::size_t dot = name.rfind('.');
  return {name.substr(0, dot) + "_photon" + name.substr(dot)};
}

}  // namespace

void write_outputs(const Experiment& x, const RunOptions& o, RunResult& res) {
  const OutputPlan plan(o.outputs_of(x), x.world.elements().patches);
  res.skipped = plan.skipped();
  OutputJob job{x, res, o.out, std::nullopt, nullptr};
  for (const OutputRow& row : output_rows()) {
    if (!row.applies(x)) continue;
    const std::vector<std::string> files = files_of(row, x);
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (!plan.writes(files[i])) continue;
      row.write(job, row.photon ? *res.photon() : res.primary(), o.out / files[i], i);
      res.files.push_back(o.out / files[i]);
      // An interruption while the outputs are written stops between two files: those written are complete.
      throw_if_cancelled("writing the outputs");
    }
  }
}


std::vector<std::string> planned_outputs(const Experiment& x, const RunOptions& o) {
  const OutputPlan plan(o.outputs_of(x), x.world.elements().patches);
  std::vector<std::string> f;
  for (const OutputRow& row : output_rows())
    if (row.applies(x))
      for (const std::string& file : files_of(row, x))
        if (plan.writes(file)) f.push_back(file);
  f.push_back("run.json");
  return f;
}

std::vector<std::string> remove_stale_outputs(const std::filesystem::path& dir,
                                              const std::vector<std::filesystem::path>& written) {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  for (const fs::path& p : written) names.push_back(p.lexically_relative(dir).begin()->string());
  const auto kept = [&](const std::string& name) { return std::find(names.begin(), names.end(), name) != names.end(); };
  std::vector<std::string> stale;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const bool ours = e.is_directory(ec) ? name == "combinations"
                                         : format_of_file(name) || name == "lut.nc" || name == "report.html";
    if (ours && !kept(name)) stale.push_back(name);
  }
  std::sort(stale.begin(), stale.end());
  for (const std::string& name : stale) {
    fs::remove_all(dir / name, ec);
    if (ec) throw IoError(fmt::format("cannot remove '{}', a file of an earlier run: {}", (dir / name).string(), ec.message()));
  }
  return stale;
}

}  // namespace sylva

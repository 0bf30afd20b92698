#include <sylva/experiment/run.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sylva/core/atomic_file.hpp>
#include <sylva/core/cancel.hpp>
#include <sylva/core/distributed.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/experiment/estimate.hpp>
#include <sylva/experiment/netcdf_output.hpp>
#include <sylva/experiment/plot.hpp>
#include <sylva/photon/compare.hpp>
#include <sylva/radiative/patch_results.hpp>
#include <sylva/radiative/replicates.hpp>
#include <sylva/radiosity/replicates.hpp>
#include <sylva/radiative/sun_check.hpp>
#include <sylva/sensors/image.hpp>
#include <sylva/version_info.hpp>

namespace sylva {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void write_text(const std::filesystem::path& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

void prepare_folder(const std::filesystem::path& out, bool force) {
  namespace fs = std::filesystem;
  if (fs::exists(out)) {
    if (!fs::is_directory(out)) throw InputError(fmt::format("output '{}' exists and is not a folder", out.string()));
    if (!fs::is_empty(out) && !force)
      throw InputError(fmt::format("output folder '{}' exists and is not empty; use --force to write into it", out.string()));
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw IoError(fmt::format("cannot create '{}': {}", out.string(), ec.message()));
}

std::string fractions_csv(const std::vector<BrfView>& brf) {
  std::string s = "vza_deg,vaa_deg,sunlit_leaf,shaded_leaf,sunlit_soil,shaded_soil,other\n";
  for (const BrfView& v : brf)
    fmt::format_to(std::back_inserter(s), "{:g},{:g},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", v.view.vza_deg, v.view.vaa_deg,
                   v.fractions.sunlit_leaf, v.fractions.shaded_leaf, v.fractions.sunlit_soil, v.fractions.shaded_soil,
                   v.fractions.other);
  return s;
}

std::string band_label(const Band& b) { return fmt::format("{} {:g} nm", b.name, b.centre_nm); }

// The two solvers' BRFs as a relative difference per band, with +-1 combined standard error.
// The azimuths of the planes the views lie in, in the order they first appear.
std::vector<double> planes_of(const std::vector<ViewDirection>& views) {
  std::vector<double> out;
  for (const ViewDirection& v : views) {
    const double p = plane_of(v);
    if (std::find_if(out.begin(), out.end(), [&](double q) { return std::abs(q - p) < 1e-9; }) == out.end()) out.push_back(p);
  }
  return out;
}

// A series' label: the band's, and with several planes the band's name and the plane's azimuth.
std::string series_label(const Experiment& x, std::size_t band, const std::vector<double>& planes, double plane) {
  return planes.size() < 2 ? band_label(x.bands[band]) : fmt::format("{}, az {:g}", x.bands[band].name, plane);
}

bool in_plane(const ViewDirection& v, double plane) { return std::abs(plane_of(v) - plane) < 1e-9; }

// The series' points in order of view zenith (a list of zeniths may be given in any order).
void sort_by_x(PlotSeries& s) {
  std::vector<std::size_t> order(s.x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
  PlotSeries sorted{s.label, {}, {}, {}};
  for (std::size_t i : order) {
    sorted.x.push_back(s.x[i]);
    sorted.y.push_back(s.y[i]);
    if (!s.error.empty()) sorted.error.push_back(s.error[i]);
  }
  s = std::move(sorted);
}

// One series per plane and band, its points in order of view zenith: point(row, band) gives a row's
// (value, error) in the band, or nothing when the row is not the band's.
template <typename Row, typename Point>
std::vector<PlotSeries> series_per_plane(const Experiment& x, const std::vector<Row>& rows, Point&& point) {
  std::vector<PlotSeries> out;
  const std::vector<double> planes = planes_of(x.views);
  for (double plane : planes)
    for (std::size_t b = 0; b < x.bands.size(); ++b) {
      PlotSeries s;
      s.label = series_label(x, b, planes, plane);
      for (const Row& r : rows) {
        const std::optional<std::pair<double, double>> y = point(r, b);
        if (!y || !in_plane(r.view, plane)) continue;
        s.x.push_back(r.view.vza_deg);
        s.y.push_back(y->first);
        s.error.push_back(y->second);
      }
      sort_by_x(s);
      out.push_back(std::move(s));
    }
  return out;
}

std::string zenith_axis(const Experiment& x) {
  return planes_of(x.views).size() > 1 ? "view zenith (degrees; > 0 toward the plane's azimuth)"
                                       : "view zenith (degrees; > 0 on the sun's side)";
}

void write_compare_plot(const Experiment& x, const std::vector<SolverComparison>& rows, const std::filesystem::path& png) {
  PlotSpec p;
  p.title = fmt::format("{}: radiosity against photon tracing, sun zenith {:g}", x.name, x.world.light().sun_zenith_deg);
  p.x_label = zenith_axis(x);
  p.y_label = "(radiosity - photon) / photon, %";
  p.series = series_per_plane(x, rows, [](const SolverComparison& c, std::size_t b) -> std::optional<std::pair<double, double>> {
    if (c.band != b || !(c.brf_photon > 0)) return std::nullopt;
    return std::pair{100 * c.difference / c.brf_photon, 100 * c.combined_stderr / c.brf_photon};
  });
  p.marker_x = x.world.light().sun_zenith_deg;
  p.marker_label = "sun";
  write_plot(p, png);
}

std::string brf_kind(const Experiment& x) { return x.world.light().diffuse_fraction > 0 ? "HDRF" : "BRF"; }

void write_brf_plot(const Experiment& x, const std::vector<BrfView>& brf, const std::filesystem::path& png,
                    const std::filesystem::path& svg) {
  const Illumination& light = x.world.light();
  PlotSpec p;
  p.title = fmt::format("{}: BRF, sun zenith {:g}, azimuth {:g}", x.name, light.sun_zenith_deg, light.sun_azimuth_deg);
  p.x_label = zenith_axis(x);
  p.y_label = brf_kind(x);
  p.series = series_per_plane(x, brf, [](const BrfView& v, std::size_t b) -> std::optional<std::pair<double, double>> {
    return std::pair{v.bands[b].brf, v.bands[b].standard_error};
  });
  p.marker_x = light.sun_zenith_deg;
  p.marker_label = "sun";
  write_plot(p, png, svg);
}

// A hemispherical grid: one polar map per band.
void write_polar_plot(const Experiment& x, const std::vector<BrfView>& brf, std::size_t b, const std::filesystem::path& path) {
  const Illumination& light = x.world.light();
  PolarSpec p;
  p.title = fmt::format("{}: {}, sun zenith {:g}, azimuth {:g}", x.name, band_label(x.bands[b]), light.sun_zenith_deg,
                        light.sun_azimuth_deg);
  p.value_label = brf_kind(x);
  for (const BrfView& v : brf) {
    p.zenith.push_back(v.view.zenith_deg());
    p.azimuth.push_back(v.view.vaa_deg);
    p.value.push_back(v.bands[b].brf);
  }
  p.zenith_step = x.grid_zenith_step;
  p.azimuth_step = x.grid_azimuth_step;
  p.marker = std::pair{light.sun_zenith_deg, light.sun_azimuth_deg};
  write_polar_plot(p, path);
}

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

// Writes the files of the run's OutputPlan in the order planned_outputs() names them; `wrote` records each.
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

const char* solver_kind_name(SolverKind k) {
  return k == SolverKind::radiosity ? "radiosity" : (k == SolverKind::photon ? "photon" : "both");
}


// The values of an options struct by key, as the file writes them: numbers, booleans, and names for
// choices and keywords ("perspective", "auto").
template <class S> void add_options(nlohmann::ordered_json& j, const S& s, std::span<const Option<S>> table) {
  for (const OptionValue& v : option_values(s, table)) {
    const OptionInfo& row = *v.info;
    const std::string key(row.key);
    const bool named = row.kind == OptionKind::choice ||
                       std::any_of(row.keywords.begin(), row.keywords.end(), [&](const OptionKeyword& k) { return k.value == v.value; });
    if (named) j[key] = row.format(v.value);
    else if (row.kind == OptionKind::boolean) j[key] = v.value != 0;
    else if (row.kind == OptionKind::integer) j[key] = static_cast<long long>(v.value);
    else j[key] = v.value;
  }
}

// Every value of the option tables the run used, section by section (docs/experiment.md).
nlohmann::ordered_json options_json(const Experiment& x) {
  nlohmann::ordered_json j;
  add_options(j["sun"], x.world.light(), sun_options());
  add_options(j["sky"], x.world.light(), sky_options());
  if (x.solver != SolverKind::photon) {
    add_options(j["radiosity"], x.radiosity, radiosity_options());
    add_options(j["radiosity"], x.setup, radiosity_setup_options());
  }
  if (x.solver != SolverKind::radiosity) add_options(j["photon"], x.photon, photon_options());
  add_options(j["sensor"], x.sensor, sensor_options());
  return j;
}

nlohmann::ordered_json run_json(const Experiment& x, const RunResult& res) {
  const Scene& scene = x.world.geometry();
  nlohmann::ordered_json j;
  j["sylva"] = {{"version", SYLVA_VERSION_STRING}, {"git", SYLVA_GIT_REVISION}};
  j["experiment"] = {{"file", x.path.string()}, {"seed", x.seed}, {"text", x.source}};
  j["scene"] = {{"patches", x.world.elements().patches}, {"elements", scene.patch_count()},
                {"element_size_m", x.element_size_m}, {"triangles", scene.triangles().size()}, {"discs", scene.discs().size()},
                {"copies", scene.copies().size() - scene.copy_groups().size()},
                {"tile_m", {scene.world_tile().x0, scene.world_tile().x1, scene.world_tile().y0, scene.world_tile().y1}}, {"notes", x.scene_report.lines}};
  nlohmann::ordered_json area;
  for (std::size_t c = 0; c < scene.components().size(); ++c) area[scene.components()[c]] = scene.area_index(ComponentId(c));
  j["scene"]["area_index"] = area;
  j["solver"] = solver_kind_name(x.solver);
  j["options"] = options_json(x);
  if (const SolverRun* p = res.photon()) {
    const PhotonReport& r = *p->solution.photon;
    j["photon"] = {{"photons", r.photons}, {"batches", r.batches}, {"stream", x.photon.stream},
                   {"max_scatterings", x.photon.max_scatterings}, {"collisions", r.collisions},
                   {"path_rays", r.path_rays}, {"visibility_rays", r.visibility_rays}, {"seconds", r.seconds}};
  }
  const RadiosityReport r = res.primary().solution.radiosity.value_or(RadiosityReport{});
  if (res.primary().solution.radiosity)
    j["radiosity"] = {{"replicates", x.setup.replicates}, {"rays_per_side", r.rays_per_side}, {"form_factor_rays", r.form_factor_rays},
                      {"buried_rays", r.buried_rays}, {"sun_rays", r.sun_rays}, {"iterations", r.iterations},
                      {"accelerate", x.radiosity.accelerate}, {"chebyshev_rho", r.chebyshev_rho}, {"converged", r.converged},
                      {"residual", r.residual}, {"form_factor_bytes", r.form_factor_bytes},
                      {"exchanged_bytes", {{"form_factors", r.exchanged_bytes_form_factors}, {"iteration", r.exchanged_bytes_iteration}}}};
  j["sensor"] = {{"projection", x.sensor.projection == Projection::orthographic ? "orthographic" : "perspective"},
                 {"rays_per_view", x.sensor.rays_per_view}, {"views", x.views.size()},
                 {"layout", view_layout_name(x.view_layout)}};
  const Illumination& light = x.world.light();
  j["light"] = {{"sun_zenith_deg", light.sun_zenith_deg}, {"sun_azimuth_deg", light.sun_azimuth_deg},
                {"diffuse_fraction", light.diffuse_fraction}};
  j["timing_s"] = {{"scene", res.seconds_scene}, {"form_factors", r.seconds_form_factors},
                   {"form_factor_inversion", r.seconds_inversion}, {"sunlit", r.seconds_sun},
                   {"iteration", r.seconds_iteration}, {"brf", res.primary().seconds_brf}, {"total", res.seconds_total}};
  // What the run held, against the estimate printed before it started (per rank over several ranks): the
  // process's peak resident memory so far, and Embree's own count of its structures.
  j["memory"] = {{"estimate_bytes", estimate_run(x).total_bytes()}, {"peak_bytes", peak_memory_bytes()},
                 {"ray_caster_bytes", x.world.caster().memory_bytes()}};
  j["threads"] = thread_count();
  j["ranks"] = ranks().size();
  j["warnings"] = res.warnings;
  j["skipped"] = res.skipped;
  nlohmann::ordered_json files = nlohmann::json::array();
  for (const auto& f : res.files) files.push_back(f.filename().string());
  j["files"] = files;
  return j;
}

}  // namespace

const SolverRun* RunResult::photon() const {
  for (const SolverRun& r : runs)
    if (r.solution.photon) return &r;
  return nullptr;
}

std::vector<std::unique_ptr<Solver>> make_solvers(const Experiment& x) {
  std::vector<std::unique_ptr<Solver>> out;
  if (x.solver != SolverKind::photon) {
    if (x.setup.replicates < 2) {
      out.push_back(std::make_unique<RadiositySolver>(x.radiosity));
    } else {
      std::vector<RadiosityOptions> replicates;
      for (int r = 0; r < x.setup.replicates; ++r) replicates.push_back(x.radiosity_replicate(r));
      out.push_back(std::make_unique<ReplicatedRadiositySolver>(replicates));
    }
  }
  if (x.solver != SolverKind::radiosity) out.push_back(std::make_unique<PhotonTracer>(x.photon));
  return out;
}

SolverRun solve_and_sense(Solver& solver, const Experiment& x, const RadiativeScene& scene) {
  const auto t0 = Clock::now();
  SolverRun run;
  run.solution = solver.solve(scene, x.views);
  if (!run.solution.brf_estimates.empty()) {
    run.brf = run.solution.brf_estimates;
    run.seconds_brf = since(t0);
    return run;
  }
  // One BRF with the whole sensor budget; over replicates, it also follows each replicate along the same
  // rays for the solution's noise.
  const auto t1 = Clock::now();
  run.brf = compute_brf(scene, run.solution, x.views, x.sensor, solver.replicates());
  if (!solver.replicates().empty()) add_solution_noise(run.brf);
  run.seconds_brf = since(t1);
  return run;
}

std::string brf_csv_header(const std::string& prefix) {
  return prefix + "band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple\n";
}

std::string brf_csv_rows(const BandSet& bands, const std::vector<BrfView>& brf, const std::string& prefix) {
  std::string s;
  for (std::size_t b = 0; b < bands.size(); ++b)
    for (const BrfView& v : brf) {
      const BrfBand& r = v.bands[b];
      fmt::format_to(std::back_inserter(s), "{}{},{:g},{:g},{:g},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", prefix,
                     bands[b].name, bands[b].centre_nm, v.view.vza_deg, v.view.vaa_deg, r.brf, r.standard_error,
                     r.single_canopy, r.single_ground, r.multiple_and_sky);
    }
  return s;
}

void write_brf_csv(const Experiment& x, const std::vector<BrfView>& brf, const std::filesystem::path& path) {
  write_text(path, brf_csv_header() + brf_csv_rows(x.bands, brf));
}

std::string energy_csv_header(const EnergyBudget& e, const std::string& prefix) {
  std::string s = prefix + "band,wavelength_nm,incident_w,nominal_incident_w,albedo";
  for (const auto& c : e.components) s += ",absorbed_" + c;
  s += ",lost,unconverged,closure";
  if (e.has_stderr()) {
    s += ",albedo_stderr";
    for (const auto& c : e.components) s += ",absorbed_" + c + "_stderr";
  }
  return s + "\n";
}

std::string energy_csv(const BandSet& bands, const EnergyBudget& e) { return energy_csv_header(e) + energy_csv_rows(bands, e); }

std::string energy_csv_rows(const BandSet& bands, const EnergyBudget& e, const std::string& prefix) {
  std::string s;
  for (std::size_t b = 0; b < bands.size(); ++b) {
    fmt::format_to(std::back_inserter(s), "{}{},{:g},{:.9g},{:.9g},{:.7f}", prefix, bands[b].name, bands[b].centre_nm, e.incident[b],
                   e.nominal_incident[b], e.albedo(b));
    for (std::size_t c = 0; c < e.components.size(); ++c) fmt::format_to(std::back_inserter(s), ",{:.7f}", e.absorbed_fraction(c, b));
    fmt::format_to(std::back_inserter(s), ",{:.3e},{:.3e},{:.3e}", e.lost[b] / e.incident[b], e.unconverged[b] / e.incident[b],
                   e.closure(b) / e.incident[b]);
    if (e.has_stderr()) {
      fmt::format_to(std::back_inserter(s), ",{:.7f}", e.albedo_stderr[b]);
      for (std::size_t c = 0; c < e.components.size(); ++c) fmt::format_to(std::back_inserter(s), ",{:.7f}", e.absorbed_stderr[c][b]);
    }
    s += "\n";
  }
  return s;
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

RunResult run_experiment(const Experiment& x, const RunOptions& o) {
  if (x.sweep_section)
    throw InputError(*x.sweep_section, "sweep: this file is a sweep; run_sweep (sylva run, sylva.run_sweep) runs its "
                                       "combinations, and a single run would run its base values only");
  check_run_memory(x, o.outputs_of(x));  // refuse up front, before the folder is touched
  const auto t0 = Clock::now();
  // Over several ranks (core/distributed.hpp) every rank solves its share and holds the whole result; rank 0
  // alone touches the folder and writes.
  const bool writes = ranks().root();
  if (writes) prepare_folder(o.out, o.force);
  RunResult res;
  x.world.caster();  // the acceleration structure, built now so that its time counts as the scene's
  res.seconds_scene = since(t0);
  for (const auto& solver : make_solvers(x)) res.runs.push_back(solve_and_sense(*solver, x, x.world));
  if (!writes) {
    res.seconds_total = since(t0);
    return res;
  }
  if (res.primary().solution.radiosity) {
    const SunFluxCheck sun = check_sun_flux(x.world, res.primary().solution, 0.005, 1 << 16, x.seed);
    if (!sun.warning.empty()) res.warnings.push_back(sun.warning);
  }

  write_outputs(x, o, res);
  res.seconds_total = since(t0);
  write_text(o.out / "run.json", run_json(x, res).dump(2) + "\n");
  res.files.push_back(o.out / "run.json");
  return res;
}

}  // namespace sylva

#include <sylva/experiment/run.hpp>

#include <chrono>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sylva/core/atomic_file.hpp>
#include <sylva/core/cancel.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/experiment/crowns_file.hpp>
#include <sylva/experiment/estimate.hpp>
#include <sylva/experiment/plot.hpp>
#include <sylva/photon/compare.hpp>
#include <sylva/photon/patch_results.hpp>
#include <sylva/radiosity/patch_results.hpp>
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

// With `photon`, its standard errors follow as albedo_stderr and absorbed_<component>_stderr.
std::string energy_csv(const Experiment& x, const EnergyBudget& e, const PhotonSolution* photon = nullptr) {
  std::string s = "band,wavelength_nm,incident_w,nominal_incident_w,albedo";
  for (const auto& c : e.components) s += ",absorbed_" + c;
  s += ",lost,unconverged,closure";
  if (photon) {
    s += ",albedo_stderr";
    for (const auto& c : e.components) s += ",absorbed_" + c + "_stderr";
  }
  s += "\n";
  for (std::size_t b = 0; b < x.bands.size(); ++b) {
    fmt::format_to(std::back_inserter(s), "{},{:g},{:.9g},{:.9g},{:.7f}", x.bands[b].name, x.bands[b].centre_nm, e.incident[b],
                   e.nominal_incident[b], e.albedo(b));
    for (std::size_t c = 0; c < e.components.size(); ++c) fmt::format_to(std::back_inserter(s), ",{:.7f}", e.absorbed_fraction(c, b));
    fmt::format_to(std::back_inserter(s), ",{:.3e},{:.3e},{:.3e}", e.lost[b] / e.incident[b], e.unconverged[b] / e.incident[b],
                   e.closure(b) / e.incident[b]);
    if (photon) {
      fmt::format_to(std::back_inserter(s), ",{:.7f}", photon->albedo_stderr[b]);
      for (std::size_t c = 0; c < e.components.size(); ++c) fmt::format_to(std::back_inserter(s), ",{:.7f}", photon->absorbed_stderr[c][b]);
    }
    s += "\n";
  }
  return s;
}

// The two solvers' BRFs as a relative difference per band, with +-1 combined standard error.
void write_compare_plot(const Experiment& x, const std::vector<SolverComparison>& rows, const std::filesystem::path& png) {
  PlotSpec p;
  p.title = fmt::format("{}: radiosity against photon tracing, sun zenith {:g}", x.name, x.light.sun_zenith_deg);
  p.x_label = "view zenith (degrees; > 0 on the sun's side)";
  p.y_label = "(radiosity - photon) / photon, %";
  for (std::size_t b = 0; b < x.bands.size(); ++b) {
    PlotSeries s;
    s.label = fmt::format("{} {:g} nm", x.bands[b].name, x.bands[b].centre_nm);
    for (const SolverComparison& c : rows) {
      if (c.band != b || !(c.brf_photon > 0)) continue;
      s.x.push_back(c.view.vza_deg);
      s.y.push_back(100 * c.difference / c.brf_photon);
      s.error.push_back(100 * c.combined_stderr / c.brf_photon);
    }
    p.series.push_back(std::move(s));
  }
  p.marker_x = x.light.sun_zenith_deg;
  p.marker_label = "sun";
  write_plot(p, png);
}

void write_brf_plot(const Experiment& x, const std::vector<BrfView>& brf, const std::filesystem::path& out) {
  PlotSpec p;
  p.title = fmt::format("{}: BRF, sun zenith {:g}, azimuth {:g}", x.name, x.light.sun_zenith_deg, x.light.sun_azimuth_deg);
  p.x_label = "view zenith (degrees; > 0 on the sun's side)";
  p.y_label = x.light.diffuse_fraction > 0 ? "HDRF" : "BRF";
  for (std::size_t b = 0; b < x.bands.size(); ++b) {
    PlotSeries s;
    s.label = fmt::format("{} {:g} nm", x.bands[b].name, x.bands[b].centre_nm);
    for (const BrfView& v : brf) {
      s.x.push_back(v.view.vza_deg);
      s.y.push_back(v.bands[b].brf);
      s.error.push_back(v.bands[b].standard_error);
    }
    p.series.push_back(std::move(s));
  }
  p.marker_x = x.light.sun_zenith_deg;
  p.marker_label = "sun";
  write_plot(p, out / "brf.png", out / "brf.svg");
}

}  // namespace

void write_brf_csv(const Experiment& x, const std::vector<BrfView>& brf, const std::filesystem::path& path) {
  std::string s = "band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple\n";
  for (std::size_t b = 0; b < x.bands.size(); ++b)
    for (const BrfView& v : brf) {
      const BrfBand& r = v.bands[b];
      fmt::format_to(std::back_inserter(s), "{},{:g},{:g},{:g},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", x.bands[b].name,
                     x.bands[b].centre_nm, v.view.vza_deg, v.view.vaa_deg, r.brf, r.standard_error, r.single_leaf,
                     r.single_soil, r.multiple);
    }
  write_text(path, s);
}

std::vector<std::string> planned_outputs(const Experiment& x) {
  std::vector<std::string> f{"brf.csv"};
  if (x.solver != SolverKind::photon) f.insert(f.end(), {"fractions.csv"});
  f.insert(f.end(), {"energy.csv", "patches.csv", "scene.ply"});
  if (x.solver == SolverKind::both) {
    f.insert(f.end(), {"brf_photon.csv", "energy_photon.csv", "patches_photon.csv", "compare.csv"});
    if (x.view_layout == ViewLayout::plane) f.push_back("compare.png");
  }
  if (x.view_layout == ViewLayout::plane) f.insert(f.end(), {"brf.png", "brf.svg"});
  else
    for (const Band& b : x.bands) f.push_back(fmt::format("brf_polar_{}.png", b.name));
  for (std::size_t i = 0; i < x.images.size(); ++i) f.push_back(fmt::format("image_{}_{}.png", i, x.images[i].band));
  f.push_back("run.json");
  return f;
}

RunResult run_experiment(const Experiment& x, const RunOptions& o) {
  check_run_memory(x);  // refuse up front, before the folder is touched
  const auto t0 = Clock::now();
  prepare_folder(o.out, o.force);
  RunResult res;
  const Scene& scene = x.scene;
  const auto caster = make_experiment_caster(scene, x.scene_report, x.seed);
  res.seconds_scene = since(t0);

  const bool use_radiosity = x.solver != SolverKind::photon, use_photon = x.solver != SolverKind::radiosity;
  RadiositySolver solver(scene, *caster, x.radiosity);
  if (use_radiosity) {
    res.radiosity = solver.solve(x.optics, x.light);
    const auto t1 = Clock::now();
    Progress progress("BRF", std::uint64_t(x.views.size()) * x.sensor.rays_per_view, "rays");
    res.brf = compute_brf(scene, *caster, x.optics, res.radiosity, x.light, x.views, x.sensor, &progress);
    res.seconds_brf = since(t1);
  }
  if (use_photon) {
    Progress progress("photons", x.photon.traced(), "photons");
    res.photon = trace_photons(scene, *caster, x.optics, x.light, x.views, x.photon, &progress);
  }
  if (!use_radiosity) {
    res.brf = res.photon->brf;
    res.seconds_brf = res.photon->seconds;
    res.radiosity.bands = x.bands;
    res.radiosity.energy = res.photon->energy;
    res.radiosity.residual.assign(x.bands.size(), 0.0);
  }

  const auto& out = o.out;
  // An interruption while the outputs are written stops between two files: those written are complete.
  auto wrote = [&](const std::filesystem::path& p) {
    res.files.push_back(p);
    throw_if_cancelled("writing the outputs");
  };
  write_brf_csv(x, res.brf, out / "brf.csv");
  wrote(out / "brf.csv");
  if (use_radiosity) {
    write_text(out / "fractions.csv", fractions_csv(res.brf));
    wrote(out / "fractions.csv");
    write_text(out / "energy.csv", energy_csv(x, res.radiosity.energy));
    wrote(out / "energy.csv");
    write_patch_csv(scene, x.optics, res.radiosity, out / "patches.csv");
    wrote(out / "patches.csv");
    write_patch_ply(scene, x.optics, res.radiosity, out / "scene.ply");
    wrote(out / "scene.ply");
  } else {
    write_text(out / "energy.csv", energy_csv(x, res.photon->energy, &*res.photon));
    wrote(out / "energy.csv");
    write_patch_csv(scene, x.optics, *res.photon, out / "patches.csv");
    wrote(out / "patches.csv");
    write_patch_ply(scene, x.optics, *res.photon, out / "scene.ply");
    wrote(out / "scene.ply");
  }
  if (x.solver == SolverKind::both) {
    write_brf_csv(x, res.photon->brf, out / "brf_photon.csv");
    wrote(out / "brf_photon.csv");
    write_text(out / "energy_photon.csv", energy_csv(x, res.photon->energy, &*res.photon));
    wrote(out / "energy_photon.csv");
    write_patch_csv(scene, x.optics, *res.photon, out / "patches_photon.csv");
    wrote(out / "patches_photon.csv");
    const auto rows = compare_solvers(res.brf, res.photon->brf);
    write_text(out / "compare.csv", comparison_csv(x.bands, rows));
    wrote(out / "compare.csv");
    if (x.view_layout == ViewLayout::plane) {
      write_compare_plot(x, rows, out / "compare.png");
      wrote(out / "compare.png");
    }
  }
  if (x.view_layout == ViewLayout::plane) {
    write_brf_plot(x, res.brf, out);
    wrote(out / "brf.png");
    wrote(out / "brf.svg");
  } else {
    // A hemispherical grid: one polar map per band.
    for (std::size_t b = 0; b < x.bands.size(); ++b) {
      PolarSpec p;
      p.title = fmt::format("{}: {} {:g} nm, sun zenith {:g}, azimuth {:g}", x.name, x.bands[b].name, x.bands[b].centre_nm,
                            x.light.sun_zenith_deg, x.light.sun_azimuth_deg);
      p.value_label = x.light.diffuse_fraction > 0 ? "HDRF" : "BRF";
      for (const BrfView& v : res.brf) {
        p.zenith.push_back(v.view.zenith_deg());
        p.azimuth.push_back(v.view.vaa_deg);
        p.value.push_back(v.bands[b].brf);
      }
      p.zenith_step = x.grid_zenith_step;
      p.azimuth_step = x.grid_azimuth_step;
      p.marker = std::pair{x.light.sun_zenith_deg, x.light.sun_azimuth_deg};
      const auto path = out / fmt::format("brf_polar_{}.png", x.bands[b].name);
      write_polar_plot(p, path);
      wrote(path);
    }
  }
  if (!x.images.empty()) {
    const RadianceEvaluator eval(scene, *caster, x.optics, res.radiosity, x.light);
    const double z_top = scene.bounds().hi.z + 1.0;
    for (std::size_t i = 0; i < x.images.size(); ++i) {
      const ImageSpec& im = x.images[i];
      const RadianceImage img = render_radiance(eval, scene.tile(), z_top, im.view, im.width, im.height);
      const auto path = out / fmt::format("image_{}_{}.png", i, im.band);
      if (im.band == "rgb")
        write_true_colour_png(img, *x.bands.find("red"), *x.bands.find("green"), *x.bands.find("blue"), path);
      else
        write_false_colour_png(img, *x.bands.find(im.band), path);
      wrote(path);
    }
  }
  res.seconds_total = since(t0);

  nlohmann::ordered_json j;
  j["sylva"] = {{"version", SYLVA_VERSION_STRING}, {"git", SYLVA_GIT_REVISION}};
  j["experiment"] = {{"file", x.path.string()}, {"seed", x.seed}, {"text", x.source}};
  j["scene"] = {{"patches", scene.patch_count()}, {"triangles", scene.triangles().size()}, {"discs", scene.discs().size()},
                {"tile_m", {scene.tile().x0, scene.tile().x1, scene.tile().y0, scene.tile().y1}}, {"notes", x.scene_report.lines}};
  nlohmann::ordered_json area;
  for (std::size_t c = 0; c < scene.components().size(); ++c) area[scene.components()[c]] = scene.area_index(ComponentId(c));
  j["scene"]["area_index"] = area;
  const RadiositySolution& r = res.radiosity;
  j["solver"] = x.solver == SolverKind::radiosity ? "radiosity" : (x.solver == SolverKind::photon ? "photon" : "both");
  if (res.photon) {
    const PhotonSolution& p = *res.photon;
    j["photon"] = {{"photons", p.photons}, {"batches", p.batches}, {"stream", x.photon.stream},
                   {"max_scatterings", x.photon.max_scatterings}, {"collisions", p.collisions},
                   {"path_rays", p.path_rays}, {"visibility_rays", p.visibility_rays}, {"seconds", p.seconds}};
  }
  if (use_radiosity)
    j["radiosity"] = {{"rays_per_side", solver.form_factors()->rays_per_side()}, {"form_factor_rays", r.form_factor_rays},
                      {"sun_rays", r.sun_rays}, {"iterations", r.iterations}, {"converged", r.converged},
                      {"residual", r.residual}, {"form_factor_bytes", r.form_factor_bytes}};
  j["sensor"] = {{"projection", x.sensor.projection == Projection::orthographic ? "orthographic" : "perspective"},
                 {"rays_per_view", x.sensor.rays_per_view}, {"views", x.views.size()}};
  j["timing_s"] = {{"scene", res.seconds_scene}, {"form_factors", r.seconds_form_factors}, {"sunlit", r.seconds_sun},
                   {"iteration", r.seconds_iteration}, {"brf", res.seconds_brf}, {"total", res.seconds_total}};
  j["threads"] = thread_count();
  nlohmann::ordered_json files = nlohmann::json::array();
  for (const auto& f : res.files) files.push_back(f.filename().string());
  j["files"] = files;
  write_text(out / "run.json", j.dump(2) + "\n");
  res.files.push_back(out / "run.json");
  return res;
}

}  // namespace sylva

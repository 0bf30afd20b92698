#include <sylva/experiment/output/run_record.hpp>

#include <algorithm>

#include <nlohmann/json.hpp>

#include <sylva/core/distributed.hpp>
#include <sylva/core/parallel.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/experiment/run/estimate.hpp>
#include <sylva/experiment/run/solvers.hpp>
#include <sylva/version_info.hpp>

namespace sylva {
namespace {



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

std::string run_record(const Experiment& x, const RunResult& result) { return run_json(x, result).dump(2) + "\n"; }

}  // namespace sylva

#include <sylva/experiment/sweep.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sylva/core/atomic_file.hpp>
#include <sylva/experiment/estimate.hpp>
#include <sylva/experiment/crowns_file.hpp>
#include <sylva/version_info.hpp>

namespace sylva {
namespace {

using Clock = std::chrono::steady_clock;

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw IoError(fmt::format("cannot open '{}'", file.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<SweepAxis> axes_of(YamlMap& top) {
  std::vector<SweepAxis> axes;
  if (!top.has("sweep")) return axes;
  YamlMap sweep = top.map("sweep");
  for (const std::string& key : sweep.keys()) {
    SweepAxis axis{key, {}};
    const YAML::Node v = sweep.node()[key];
    if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos || key.rfind("sweep", 0) == 0)
      sweep.fail(key, "is not a key path such as sun.zenith");
    if (v.IsSequence()) {
      for (const auto& item : v) {
        if (!item.IsScalar()) sweep.fail(key, "a swept list holds plain values");
        axis.values.push_back(item.Scalar());
      }
      sweep.mark_read(key);
    } else if (v.IsMap()) {
      YamlMap r = sweep.map(key);
      const double from = r.get<double>("from"), to = r.get<double>("to"), step = r.get<double>("step");
      if (!(step > 0) || !(to >= from)) sweep.fail(key, fmt::format("range from {} to {} by {} is empty", from, to, step));
      const int n = int(std::floor((to - from) / step + 1e-9));
      if (n > 10000) sweep.fail(key, "more than 10^4 values");
      for (int i = 0; i <= n; ++i) axis.values.push_back(fmt::format("{:.12g}", from + i * step));
    } else {
      sweep.fail(key, "expected a list of values or {from, to, step}");
    }
    if (axis.values.empty()) sweep.fail(key, "no values");
    axes.push_back(std::move(axis));
  }
  sweep.finish();
  if (axes.empty()) top.fail("sweep", "the sweep section is empty");
  return axes;
}

// Sets a dotted key path of a YAML document to a scalar, creating missing mappings.
void set_path(YAML::Node root, const std::string& path, const std::string& value) {
  YAML::Node n;
  n.reset(root);
  std::stringstream ss(path);
  std::vector<std::string> parts;
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = n[parts[i]];
    if (next.IsDefined() && !next.IsMap() && !next.IsNull())
      throw InputError(fmt::format("sweep key '{}': '{}' is not a mapping", path, parts[i]));
    n.reset(next);
  }
  n[parts.back()] = YAML::Load(value);
}

std::string csv_prefix(const std::vector<SweepAxis>& axes, const std::vector<std::size_t>& at) {
  std::string s;
  for (std::size_t a = 0; a < axes.size(); ++a) s += axes[a].values[at[a]] + ",";
  return s;
}

}  // namespace

std::vector<SweepAxis> read_sweep(const std::filesystem::path& file) {
  YamlMap top = YamlMap::load_string(read_text(file), file.string());
  return axes_of(top);
}

SweepResult run_sweep(const std::filesystem::path& file, const RunOptions& o) {
  const auto t0 = Clock::now();
  const std::string text = read_text(file);
  YamlMap top = YamlMap::load_string(text, file.string());
  const std::vector<SweepAxis> axes = axes_of(top);
  namespace fs = std::filesystem;
  if (fs::exists(o.out) && (!fs::is_directory(o.out) || (!fs::is_empty(o.out) && !o.force)))
    throw InputError(fmt::format("output folder '{}' exists and is not empty; use --force to write into it", o.out.string()));
  fs::create_directories(o.out);

  std::string header;
  for (const SweepAxis& a : axes) header += a.key + ",";
  std::string brf_csv = header + "band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple\n";
  std::string energy_csv;

  SweepResult res;
  std::vector<std::size_t> at(axes.size(), 0);
  // The current scene and what depends on it, reused while the scene section is unchanged.
  std::unique_ptr<Experiment> scene_owner;
  std::unique_ptr<RayCaster> caster;
  std::unique_ptr<RadiositySolver> solver;
  std::string scene_key;
  nlohmann::ordered_json runs = nlohmann::json::array();
  while (true) {
    YAML::Node root = YAML::Clone(top.node());
    root.remove("sweep");
    for (std::size_t a = 0; a < axes.size(); ++a) set_path(root, axes[a].key, axes[a].values[at[a]]);
    Experiment parsed = parse_experiment(root, text, file.string());
    parsed.path = file;
    parsed.name = file.stem().string();
    const std::string key = YAML::Dump(root["scene"]);
    const Experiment* current = &parsed;
    if (!solver || key != scene_key) {
      scene_owner = std::make_unique<Experiment>(std::move(parsed));
      current = scene_owner.get();
      caster = make_experiment_caster(scene_owner->scene, scene_owner->scene_report, scene_owner->seed);
      solver = std::make_unique<RadiositySolver>(scene_owner->scene, *caster, scene_owner->radiosity);
      scene_key = key;
      ++res.scenes_built;
    }
    const Experiment& x = *current;
    const Scene& scene = scene_owner->scene;
    check_run_memory(x);  // each combination's estimate, before its work
    const RadiositySolution r = solver->solve(x.optics, x.light);
    const auto brf = compute_brf(scene, *caster, x.optics, r, x.light, x.views, x.sensor);
    const std::string prefix = csv_prefix(axes, at);
    for (std::size_t b = 0; b < x.bands.size(); ++b)
      for (const BrfView& v : brf) {
        const BrfBand& q = v.bands[b];
        brf_csv += prefix + fmt::format("{},{:g},{:g},{:g},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", x.bands[b].name,
                                        x.bands[b].centre_nm, v.view.vza_deg, v.view.vaa_deg, q.brf, q.standard_error,
                                        q.single_leaf, q.single_soil, q.multiple);
      }
    if (energy_csv.empty()) {
      energy_csv = header + "band,wavelength_nm,albedo";
      for (const auto& c : r.energy.components) energy_csv += ",absorbed_" + c;
      energy_csv += "\n";
    }
    for (std::size_t b = 0; b < x.bands.size(); ++b) {
      energy_csv += prefix + fmt::format("{},{:g},{:.7f}", x.bands[b].name, x.bands[b].centre_nm, r.energy.albedo(b));
      for (std::size_t c = 0; c < r.energy.components.size(); ++c) energy_csv += fmt::format(",{:.7f}", r.energy.absorbed_fraction(c, b));
      energy_csv += "\n";
    }
    nlohmann::ordered_json run;
    for (std::size_t a = 0; a < axes.size(); ++a) run[axes[a].key] = axes[a].values[at[a]];
    run["iterations"] = r.iterations;
    run["converged"] = r.converged;
    run["scene"] = res.scenes_built;
    runs.push_back(run);
    ++res.runs;
    // Next combination: the last axis varies fastest.
    bool done = true;
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++at[a] < axes[a].values.size()) {
        done = false;
        break;
      }
      at[a] = 0;
    }
    if (done) break;
  }
  auto write = [&](const std::string& name, const std::string& content) {
    AtomicFile f(o.out / name);
    f.stream() << content;
    f.commit();
    res.files.push_back(o.out / name);
  };
  write("brf.csv", brf_csv);
  write("energy.csv", energy_csv);
  res.seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
  nlohmann::ordered_json j;
  j["sylva"] = {{"version", SYLVA_VERSION_STRING}, {"git", SYLVA_GIT_REVISION}};
  j["experiment"] = {{"file", file.string()}, {"text", text}};
  nlohmann::ordered_json ax = nlohmann::json::array();
  for (const SweepAxis& a : axes) ax.push_back({{"key", a.key}, {"values", a.values}});
  j["sweep"] = {{"axes", ax}, {"runs", res.runs}, {"scenes_built", res.scenes_built}, {"seconds", res.seconds_total}};
  j["runs"] = runs;
  write("run.json", j.dump(2) + "\n");
  return res;
}

}  // namespace sylva

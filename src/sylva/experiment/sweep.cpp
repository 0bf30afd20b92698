#include <sylva/experiment/sweep.hpp>

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sylva/core/atomic_file.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/experiment/estimate.hpp>
#include <sylva/version_info.hpp>

namespace sylva {
namespace {

using Clock = std::chrono::steady_clock;

// An experiment file's text; the YAML tree of it takes many times the text.
std::string read_text(const std::filesystem::path& file) { return read_text_file(file, 16.0); }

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

// What the scene depends on: its section and the seed (porous trials), and for crowns labelled by the
// paper's scheme the sun too.
std::string scene_key_of(const YAML::Node& root, const Experiment& x) {
  std::string key = YAML::Dump(root["scene"]) + "\n" + std::to_string(x.seed);
  const CrownSet* crowns = x.world.crowns();
  if (crowns && crowns->scheme == CrownScheme::paper) key += "\n" + YAML::Dump(root["sun"]);
  return key;
}

// The next combination (the last axis varies fastest); false after the last.
bool next_combination(const std::vector<SweepAxis>& axes, std::vector<std::size_t>& at) {
  for (std::size_t a = axes.size(); a-- > 0;) {
    if (++at[a] < axes[a].values.size()) return true;
    at[a] = 0;
  }
  return false;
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
  std::string brf_table = brf_csv_header(header);
  std::string energy_table;

  SweepResult res;
  std::vector<std::size_t> at(axes.size(), 0);
  // The scene and the primary solver (with its geometry-only work), kept while what they depend on is
  // unchanged: the scene section and the seed for the scene, and the solver sections for the solver.
  std::optional<RadiativeScene> geometry;
  std::unique_ptr<Solver> solver;
  std::string scene_key, solver_key;
  nlohmann::ordered_json runs = nlohmann::json::array();
  while (true) {
    YAML::Node root = YAML::Clone(top.node());
    root.remove("sweep");
    for (std::size_t a = 0; a < axes.size(); ++a) set_path(root, axes[a].key, axes[a].values[at[a]]);
    Experiment x = parse_experiment(root, text, file.string());
    x.path = file;
    x.name = file.stem().string();
    const std::string key = scene_key_of(root, x);
    if (!geometry || key != scene_key) {
      geometry = x.world;
      scene_key = key;
      ++res.scenes_built;
    }
    const std::string skey = YAML::Dump(root["solver"]) + YAML::Dump(root["radiosity"]) + YAML::Dump(root["photon"]);
    if (!solver || skey != solver_key) {
      solver = std::move(make_solvers(x).front());
      solver_key = skey;
    }
    check_run_memory(x);  // each combination's estimate, before its work
    const SolverRun r = solve_and_sense(*solver, x, geometry->with_sources(x.world.optics(), x.world.light()));
    const std::string prefix = csv_prefix(axes, at);
    brf_table += brf_csv_rows(x.bands, r.brf, prefix);
    const EnergyBudget& e = r.solution.energy;
    if (energy_table.empty()) {
      energy_table = header + "band,wavelength_nm,albedo";
      for (const auto& c : e.components) energy_table += ",absorbed_" + c;
      energy_table += "\n";
    }
    for (std::size_t b = 0; b < x.bands.size(); ++b) {
      energy_table += prefix + fmt::format("{},{:g},{:.7f}", x.bands[b].name, x.bands[b].centre_nm, e.albedo(b));
      for (std::size_t c = 0; c < e.components.size(); ++c) energy_table += fmt::format(",{:.7f}", e.absorbed_fraction(c, b));
      energy_table += "\n";
    }
    nlohmann::ordered_json run;
    for (std::size_t a = 0; a < axes.size(); ++a) run[axes[a].key] = axes[a].values[at[a]];
    if (r.solution.radiosity) {
      run["iterations"] = r.solution.radiosity->iterations;
      run["converged"] = r.solution.radiosity->converged;
    }
    run["scene"] = res.scenes_built;
    runs.push_back(run);
    ++res.runs;
    if (!next_combination(axes, at)) break;
  }
  auto write = [&](const std::string& name, const std::string& content) {
    AtomicFile f(o.out / name);
    f.stream() << content;
    f.commit();
    res.files.push_back(o.out / name);
  };
  write("brf.csv", brf_table);
  write("energy.csv", energy_table);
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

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
#include <sylva/core/distributed.hpp>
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

// The number of combinations, and combination i's value indices (the last axis varies fastest).
std::size_t combinations(const std::vector<SweepAxis>& axes) {
  std::size_t n = 1;
  for (const SweepAxis& a : axes) n *= a.values.size();
  return n;
}

std::vector<std::size_t> combination(const std::vector<SweepAxis>& axes, std::size_t i) {
  std::vector<std::size_t> at(axes.size(), 0);
  for (std::size_t a = axes.size(); a-- > 0;) {
    at[a] = i % axes[a].values.size();
    i /= axes[a].values.size();
  }
  return at;
}

std::string csv_prefix(const std::vector<SweepAxis>& axes, const std::vector<std::size_t>& at) {
  std::string s;
  for (std::size_t a = 0; a < axes.size(); ++a) s += axes[a].values[at[a]] + ",";
  return s;
}

// What one rank's block of consecutive combinations produced, in combination order: its brf.csv and
// energy.csv rows (and energy.csv's header, from its first combination), its run.json entries (each
// with "scene", the count of scenes this rank had built by then), the scenes it built.
struct SweepPart {
  std::string brf_rows, energy_header, energy_rows;
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  std::size_t scenes_built = 0;

  std::string to_json() const {
    nlohmann::ordered_json j;
    j["brf"] = brf_rows;
    j["energy_header"] = energy_header;
    j["energy"] = energy_rows;
    j["runs"] = runs;
    j["scenes_built"] = scenes_built;
    return j.dump();
  }
  static SweepPart from_json(const std::string& text) {
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
    SweepPart p;
    p.brf_rows = j["brf"].get<std::string>();
    p.energy_header = j["energy_header"].get<std::string>();
    p.energy_rows = j["energy"].get<std::string>();
    p.runs = j["runs"];
    p.scenes_built = j["scenes_built"].get<std::size_t>();
    return p;
  }
};

// Runs combinations [begin, end) of the sweep in `top` (the file's tree, whose text is `text`), on this
// rank alone. Consecutive combinations reuse what they share (see sweep.hpp).
SweepPart run_combinations(const YamlMap& top, const std::string& text, const std::filesystem::path& file,
                           const std::vector<SweepAxis>& axes, std::size_t begin, std::size_t end) {
  const LocalRanks local;  // a combination's solver and sensor do not split again
  SweepPart part;
  // The scene and the primary solver (with its geometry-only work), kept while what they depend on is
  // unchanged: the scene section and the seed for the scene, and the solver sections for the solver.
  std::optional<RadiativeScene> geometry;
  std::unique_ptr<Solver> solver;
  std::string scene_key, solver_key;
  for (std::size_t i = begin; i < end; ++i) {
    const std::vector<std::size_t> at = combination(axes, i);
    YAML::Node root = YAML::Clone(top.node());
    root.remove("sweep");
    for (std::size_t a = 0; a < axes.size(); ++a) set_path(root, axes[a].key, axes[a].values[at[a]]);
    Experiment x = parse_experiment(root, text, file.string());
    x.radiosity.keep_form_factors = true;  // the next combination may solve the same geometry
    x.path = file;
    x.name = file.stem().string();
    const std::string key = scene_key_of(root, x);
    if (!geometry || key != scene_key) {
      geometry = x.world;
      scene_key = key;
      ++part.scenes_built;
    }
    const std::string skey = YAML::Dump(root["solver"]) + YAML::Dump(root["radiosity"]) + YAML::Dump(root["photon"]);
    if (!solver || skey != solver_key) {
      solver = std::move(make_solvers(x).front());
      solver_key = skey;
    }
    check_run_memory(x);  // each combination's estimate, before its work
    const SolverRun r = solve_and_sense(*solver, x, geometry->with_sources(x.world.optics(), x.world.light()));
    const std::string prefix = csv_prefix(axes, at);
    part.brf_rows += brf_csv_rows(x.bands, r.brf, prefix);
    const EnergyBudget& e = r.solution.energy;
    if (part.energy_header.empty()) {
      for (const SweepAxis& a : axes) part.energy_header += a.key + ",";
      part.energy_header += "band,wavelength_nm,albedo";
      for (const auto& c : e.components) part.energy_header += ",absorbed_" + c;
      part.energy_header += "\n";
    }
    for (std::size_t b = 0; b < x.bands.size(); ++b) {
      part.energy_rows += prefix + fmt::format("{},{:g},{:.7f}", x.bands[b].name, x.bands[b].centre_nm, e.albedo(b));
      for (std::size_t c = 0; c < e.components.size(); ++c) part.energy_rows += fmt::format(",{:.7f}", e.absorbed_fraction(c, b));
      part.energy_rows += "\n";
    }
    nlohmann::ordered_json run;
    for (std::size_t a = 0; a < axes.size(); ++a) run[axes[a].key] = axes[a].values[at[a]];
    if (r.solution.radiosity) {
      run["iterations"] = r.solution.radiosity->iterations;
      run["converged"] = r.solution.radiosity->converged;
    }
    run["scene"] = part.scenes_built;
    part.runs.push_back(run);
  }
  return part;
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
  // Every rank checks the folder before any work, so that the error is the same on all; rank 0 alone
  // creates it and writes (an empty folder that rank 0 made passes the check).
  const Ranks& group = ranks();
  if (fs::exists(o.out) && (!fs::is_directory(o.out) || (!fs::is_empty(o.out) && !o.force)))
    throw InputError(fmt::format("output folder '{}' exists and is not empty; use --force to write into it", o.out.string()));
  if (group.root()) fs::create_directories(o.out);

  // Each rank runs a block of consecutive combinations, so that they still share its scene and solver.
  SweepResult res;
  res.runs = combinations(axes);
  const Blocks blocks(res.runs, 1, group.size());
  const SweepPart mine = run_combinations(top, text, file, axes, blocks.begin(group.rank()), blocks.end(group.rank()));
  std::uint64_t scenes = mine.scenes_built;
  group.sum_exact(std::span<std::uint64_t>(&scenes, 1));
  res.scenes_built = std::size_t(scenes);
  const std::vector<std::string> parts = group.gather(mine.to_json());
  if (!group.root()) {
    res.seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
    return res;
  }

  // The ranks' parts in rank order are the combinations in order; a run's scene is numbered over all ranks.
  std::string header;
  for (const SweepAxis& a : axes) header += a.key + ",";
  std::string brf_table = brf_csv_header(header);
  std::string energy_table;
  nlohmann::ordered_json runs = nlohmann::json::array();
  std::size_t scenes_before = 0;
  for (const std::string& text_of_part : parts) {
    const SweepPart p = SweepPart::from_json(text_of_part);
    brf_table += p.brf_rows;
    if (energy_table.empty()) energy_table = p.energy_header;
    energy_table += p.energy_rows;
    for (nlohmann::ordered_json run : p.runs) {
      run["scene"] = run["scene"].get<std::size_t>() + scenes_before;
      runs.push_back(run);
    }
    scenes_before += p.scenes_built;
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

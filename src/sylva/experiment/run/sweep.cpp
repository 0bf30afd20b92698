#include <sylva/experiment/run/sweep.hpp>

#include <sylva/experiment/output/tables.hpp>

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
#include <sylva/experiment/run/estimate.hpp>
#include <sylva/version_info.hpp>

namespace sylva {
namespace {

using Clock = std::chrono::steady_clock;


// One step of a swept key path: `plants` or `plants[0]` (a key, then an entry of the list it holds).
struct KeyStep {
  std::string key;
  std::optional<std::size_t> index;
};

std::vector<KeyStep> key_steps(const std::string& path) {
  std::vector<KeyStep> steps;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) {
    KeyStep s;
    const std::size_t open = p.find('[');
    s.key = p.substr(0, open);
    if (open != std::string::npos) {
      const std::string inside = p.substr(open + 1, p.size() - open - 2);
      if (p.back() != ']' || inside.empty() || inside.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(fmt::format("'{}' is not a key or key[index]", p));
      s.index = std::stoul(inside);
    }
    steps.push_back(std::move(s));
  }
  return steps;
}

// Sets a key path of a YAML document (`sun.zenith`, `scene.plants[0].lai`) to a value, creating missing
// mappings; a list entry must exist. Whether it can depends on the path alone, not on the value.
void set_path(YAML::Node root, const std::string& path, const std::string& value) {
  YAML::Node n;
  n.reset(root);
  const std::vector<KeyStep> steps = key_steps(path);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const KeyStep& s = steps[i];
    if (n.IsDefined() && !n.IsMap() && !n.IsNull())
      throw InputError(fmt::format("'{}' is not a mapping", i ? steps[i - 1].key : s.key));
    const bool last = i + 1 == steps.size();
    if (last && !s.index) {
      n[s.key] = YAML::Load(value);
      return;
    }
    YAML::Node next = n[s.key];
    if (s.index) {
      if (!next.IsSequence())
        throw InputError(fmt::format("'{}' is not a list", s.key));
      if (*s.index >= next.size())
        throw InputError(fmt::format("{}[{}] is past the end of a list of {}", s.key, *s.index, next.size()));
      if (last) {
        next[*s.index] = YAML::Load(value);
        return;
      }
      YAML::Node entry = next[*s.index];
      n.reset(entry);
      continue;
    }
    n.reset(next);
  }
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
      // A value may itself be a list or a mapping (a reflectance per band): it is kept as YAML flow text.
      for (const auto& item : v) {
        if (item.IsScalar()) {
          axis.values.push_back(item.Scalar());
          continue;
        }
        YAML::Emitter flow;
        flow << YAML::Flow << item;
        axis.values.emplace_back(flow.c_str());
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
  // Each key must lead to a place of the file before any work: a list index past its end, a key below a
  // number, are named here with the key's line.
  for (const SweepAxis& a : axes) {
    YAML::Node copy = YAML::Clone(top.node());
    try {
      set_path(copy, a.key, a.values.front());
    } catch (const InputError& e) {
      sweep.fail(a.key, e.what());
    }
  }
  return axes;
}

// What the primary solver is made from: a solver with equal options, given a scene of the same geometry,
// reuses its geometry-only work (form factors, sunlit fractions) and gives what a new one would.
struct SolverInputs {
  SolverKind kind;
  RadiosityOptions radiosity;
  RadiositySetup setup;
  PhotonOptions photon;

  explicit SolverInputs(const Experiment& x) : kind(x.solver), radiosity(x.radiosity), setup(x.setup), photon(x.photon) {}
  bool operator==(const SolverInputs&) const = default;
};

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

// The swept values that start a combination's rows, a value with a comma or a quote quoted (RFC 4180).
std::string csv_prefix(const std::vector<SweepAxis>& axes, const std::vector<std::size_t>& at) {
  std::string s;
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const std::string& v = axes[a].values[at[a]];
    if (v.find_first_of(",\"") == std::string::npos) {
      s += v + ",";
      continue;
    }
    std::string quoted = "\"";
    for (char c : v) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    s += quoted + "\",";
  }
  return s;
}

// What one rank's block of consecutive combinations produced, in combination order: its brf.csv and
// energy.csv rows (and energy.csv's header, from its first combination), its run.json entries (each
// with "scene", the count of scenes this rank had built by then), the scenes it built.
struct SweepPart {
  std::string brf_rows, energy_header, energy_rows;
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  std::size_t scenes_built = 0, solvers_made = 0;

  std::string to_json() const {
    nlohmann::ordered_json j;
    j["brf"] = brf_rows;
    j["energy_header"] = energy_header;
    j["energy"] = energy_rows;
    j["runs"] = runs;
    j["scenes_built"] = scenes_built;
    j["solvers_made"] = solvers_made;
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
    p.solvers_made = j["solvers_made"].get<std::size_t>();
    return p;
  }
};

// The specification of combination `at`: the base without its sweep section, each key set to its value.
ExperimentSpec combination_spec(const ExperimentSpec& base, const std::vector<SweepAxis>& axes, const std::vector<std::size_t>& at) {
  ExperimentSpec spec = base;
  // reset() binds this copy's handle to a clone: assigning to a YAML::Node would write into the base's tree.
  spec.root.reset(YAML::Clone(base.root));
  spec.root.remove("sweep");
  for (std::size_t a = 0; a < axes.size(); ++a) set_path(spec.root, axes[a].key, axes[a].values[at[a]]);
  return spec;
}

// Runs combinations [begin, end) of a sweep on this rank alone, consecutive ones reusing what they share
// (sweep.hpp): the world while building it would read the same values (BuildCache), the primary solver
// with its geometry-only work while its options are the same. `done(at, experiment, run)` takes each.
template <typename Done>
void for_each_combination(const ExperimentSpec& base, const std::vector<SweepAxis>& axes, std::size_t begin, std::size_t end,
                          BuildCache& worlds, std::size_t& solvers_made, Done&& done) {
  const LocalRanks local;  // a combination's solver and sensor do not split again
  std::unique_ptr<Solver> solver;
  std::optional<SolverInputs> solver_inputs;
  for (std::size_t i = begin; i < end; ++i) {
    const std::vector<std::size_t> at = combination(axes, i);
    Experiment x = build(combination_spec(base, axes, at), &worlds);
    x.radiosity.keep_form_factors = true;  // the next combination may solve the same geometry
    if (!solver || !(SolverInputs(x) == *solver_inputs)) {
      solver = std::move(make_solvers(x).front());
      solver_inputs.emplace(x);
      ++solvers_made;
    }
    check_run_memory(x);  // each combination's estimate, before its work
    SolverRun r = solve_and_sense(*solver, x, x.world);
    done(at, std::move(x), std::move(r));
  }
}

// The tables' rows and run.json's entries of combinations [begin, end), run on this rank.
SweepPart run_combinations(const ExperimentSpec& base, const std::vector<SweepAxis>& axes, std::size_t begin,
                           std::size_t end) {
  SweepPart part;
  BuildCache worlds;
  for_each_combination(base, axes, begin, end, worlds, part.solvers_made,
                       [&](const std::vector<std::size_t>& at, const Experiment& x, const SolverRun& r) {
    const std::string prefix = csv_prefix(axes, at);
    part.brf_rows += brf_csv_rows(x.bands, r.brf, prefix);
    const EnergyBudget& e = r.solution.energy;
    if (part.energy_header.empty()) {
      std::string keys;
      for (const SweepAxis& a : axes) keys += a.key + ",";
      part.energy_header = energy_csv_header(e, keys);
    }
    part.energy_rows += energy_csv_rows(x.bands, e, prefix);
    nlohmann::ordered_json run;
    for (std::size_t a = 0; a < axes.size(); ++a) run[axes[a].key] = axes[a].values[at[a]];
    if (r.solution.radiosity) {
      run["iterations"] = r.solution.radiosity->iterations;
      run["converged"] = r.solution.radiosity->converged;
    }
    run["scene"] = worlds.scenes_built();
    part.runs.push_back(run);
  });
  part.scenes_built = worlds.scenes_built();
  return part;
}

}  // namespace

std::vector<SweepAxis> read_sweep(const std::filesystem::path& file) { return read_sweep(ExperimentSpec::load(file)); }

std::vector<SweepAxis> read_sweep(const ExperimentSpec& spec) {
  YamlMap top = YamlMap::from_node(spec.root, spec.file);
  return axes_of(top);
}

std::vector<SweepRun> solve_sweep(const ExperimentSpec& spec, SweepResult* counts) {
  const auto t0 = Clock::now();
  const std::vector<SweepAxis> axes = read_sweep(spec);
  if (axes.empty()) throw InputError(fmt::format("{}: has no sweep section", spec.file));
  std::vector<SweepRun> out;
  BuildCache worlds;
  std::size_t solvers = 0;
  for_each_combination(spec, axes, 0, combinations(axes), worlds, solvers,
                       [&](const std::vector<std::size_t>& at, Experiment&& x, SolverRun&& r) {
                         SweepRun run;
                         for (std::size_t a = 0; a < axes.size(); ++a) run.values.push_back(axes[a].values[at[a]]);
                         run.experiment = std::make_shared<Experiment>(std::move(x));
                         run.result.runs.push_back(std::move(r));
                         out.push_back(std::move(run));
                       });
  if (counts) {
    counts->runs = out.size();
    counts->scenes_built = worlds.scenes_built();
    counts->solvers_made = solvers;
    counts->seconds_total = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return out;
}

SweepResult run_sweep(const std::filesystem::path& file, const RunOptions& o) { return run_sweep(ExperimentSpec::load(file), o); }

SweepResult run_sweep(const ExperimentSpec& spec, const RunOptions& o) {
  const auto t0 = Clock::now();
  const std::filesystem::path file = spec.path.empty() ? std::filesystem::path(spec.file) : spec.path;
  const std::string& text = spec.text;
  YamlMap top = YamlMap::from_node(spec.root, spec.file);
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
  const SweepPart mine = run_combinations(spec, axes, blocks.begin(group.rank()), blocks.end(group.rank()));
  std::uint64_t counts[2] = {mine.scenes_built, mine.solvers_made};
  group.sum_exact(std::span<std::uint64_t>(counts, 2));
  res.scenes_built = std::size_t(counts[0]);
  res.solvers_made = std::size_t(counts[1]);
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
  j["sweep"] = {{"axes", ax},
                {"runs", res.runs},
                {"scenes_built", res.scenes_built},
                {"solvers_made", res.solvers_made},
                {"seconds", res.seconds_total}};
  j["runs"] = runs;
  write("run.json", j.dump(2) + "\n");
  return res;
}

}  // namespace sylva

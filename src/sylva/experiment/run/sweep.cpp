#include <sylva/experiment/run/sweep.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sylva/core/distributed.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/experiment/output/lut_netcdf.hpp>
#include <sylva/experiment/output/tables.hpp>
#include <sylva/experiment/output/writers.hpp>
#include <sylva/experiment/run/estimate.hpp>
#include <sylva/experiment/run/solvers.hpp>
#include <sylva/experiment/run/sweep_record.hpp>
#include <sylva/version_info.hpp>

namespace sylva {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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

// An error in combination i, at the place it names, saying which combination it is.
InputError in_combination(const InputError& e, const SweepPlan& plan, std::size_t i) {
  const std::string context = fmt::format(" (sweep combination {} of {}: {})", i + 1, plan.combinations(), plan.describe(i));
  if (!e.where()) return InputError(e.what() + context);
  const std::string prefix = e.where()->to_string() + ": ";
  std::string message = e.what();
  if (message.rfind(prefix, 0) == 0) message = message.substr(prefix.size());
  return InputError(*e.where(), message + context);
}

// Whether building the scene reads a key: its dimension's combinations are run together.
bool shapes_the_scene(const std::string& key) {
  return key == "seed" || key.rfind("scene.", 0) == 0 || key.rfind("scene[", 0) == 0 || key == "radiosity.element_size";
}

// The combinations in the order they run: those of one scene together (the dimensions whose keys the
// scene reads vary slowest), else in the section's order. The results do not depend on it.
std::vector<std::size_t> execution_order(const SweepPlan& plan) {
  std::vector<std::size_t> slow, fast;
  for (std::size_t d = 0; d < plan.dimensions().size(); ++d) {
    bool scene = false;
    for (std::size_t a : plan.dimensions()[d].axes) scene = scene || shapes_the_scene(plan.axes()[a].key);
    (scene ? slow : fast).push_back(d);
  }
  slow.insert(slow.end(), fast.begin(), fast.end());
  std::vector<std::size_t> order(plan.combinations());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const std::vector<std::size_t> ia = plan.indices(a), ib = plan.indices(b);
    for (std::size_t d : slow)
      if (ia[d] != ib[d]) return ia[d] < ib[d];
    return false;
  });
  return order;
}

// What the sensor's kept rays may take: 1 GiB, and no more than a quarter of the memory cap or of the
// memory available when the sweep starts.
std::size_t sensor_paths_budget() {
  std::uint64_t budget = std::uint64_t(1) << 30;
  for (std::uint64_t limit : {memory_cap(), available_memory_bytes()})
    if (limit > 0) budget = std::min(budget, limit / 4);
  return std::size_t(budget);
}

// "combination k of N" lines with the elapsed and remaining time, on this process's share.
class SweepProgress {
 public:
  SweepProgress(const SweepPlan& plan, std::size_t here) : m_plan(plan), m_here(here), m_quiet(Progress::default_mode() == ProgressMode::Quiet) {}

  void done(std::size_t i, double seconds) {
    ++m_done;
    if (m_quiet) return;
    const double elapsed = since(m_start);
    const double left = elapsed / double(m_done) * double(m_here - m_done);
    const std::string share = ranks().distributed() ? fmt::format(" of this rank's {}", m_here) : "";
    fmt::print(stderr, "sweep: combination {} of {} ({}) in {:.1f} s; {} done{}, elapsed {}, about {} left\n", i + 1,
               m_plan.combinations(), m_plan.describe(i), seconds, m_done, share, Progress::clock(elapsed),
               Progress::clock(left));
  }

 private:
  const SweepPlan& m_plan;
  std::size_t m_here, m_done = 0;
  bool m_quiet;
  Clock::time_point m_start = Clock::now();
};

// Runs the combinations `order` on this rank alone, consecutive ones reusing what they share (sweep.hpp):
// the world while building it would read the same values (BuildCache), the primary solver with its
// geometry-only work while its options are the same, the sensor's rays while they are the same
// (BrfSensorPaths). `done(i, experiment, run, seconds)` takes each.
template <typename Done>
void for_each_combination(const ExperimentSpec& base, const SweepPlan& plan, const std::vector<std::size_t>& order,
                          BuildCache& worlds, std::size_t& solvers_made, Done&& done) {
  const LocalRanks local;  // a combination's solver and sensor do not split again
  std::unique_ptr<Solver> solver;
  std::optional<SolverInputs> solver_inputs;
  BrfSensorPaths paths(sensor_paths_budget());  // the sensor's rays, played back while they are the same
  SweepProgress progress(plan, order.size());
  for (std::size_t i : order) {
    const auto t0 = Clock::now();
    std::optional<Experiment> built_x;
    try {
      built_x.emplace(build(plan.spec_of(base, i), &worlds));
    } catch (const InputError& e) {
      throw in_combination(e, plan, i);
    }
    Experiment& x = *built_x;
    x.radiosity.keep_form_factors = true;  // the next combination may solve the same geometry
    if (!solver || !(SolverInputs(x) == *solver_inputs)) {
      solver = std::move(make_solvers(x).front());
      solver_inputs.emplace(x);
      ++solvers_made;
    }
    check_run_memory(x);  // each combination's estimate, before its work
    SolverRun r = solve_and_sense(*solver, x, x.world, &paths);
    const double seconds = since(t0);
    progress.done(i, seconds);
    done(i, std::move(x), std::move(r), seconds);
  }
}

// The swept values that start a combination's rows, a value with a comma or a quote quoted (RFC 4180).
std::string csv_prefix(const std::vector<std::string>& values) {
  std::string s;
  for (const std::string& v : values) {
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

std::string keys_prefix(const SweepPlan& plan) {
  std::string keys;
  for (const SweepAxis& a : plan.axes()) keys += a.key + ",";
  return keys;
}

CombinationRecord record_of(const SweepPlan& plan, std::size_t i, const Experiment& x, const SolverRun& r,
                            double seconds) {
  CombinationRecord rec;
  rec.index = i;
  rec.values = plan.values(i);
  const std::string prefix = csv_prefix(rec.values);
  rec.brf_rows = brf_csv_rows(x.bands, r.brf, prefix);
  rec.energy_header = energy_csv_header(r.solution.energy, keys_prefix(plan));
  rec.energy_rows = energy_csv_rows(x.bands, r.solution.energy, prefix);
  nlohmann::ordered_json run;
  run["combination"] = i + 1;
  for (std::size_t a = 0; a < plan.axes().size(); ++a) run[plan.axes()[a].key] = rec.values[a];
  if (r.solution.radiosity) {
    run["iterations"] = r.solution.radiosity->iterations;
    run["converged"] = r.solution.radiosity->converged;
  }
  run["seconds"] = seconds;
  rec.run_entry = run.dump();
  rec.cell = lut_cell(x, r, seconds);
  return rec;
}

// The folder before any work: every rank checks it, so that the error is the same on all.
void check_folder(const ExperimentSpec& spec, const RunOptions& o, const SweepRecords& records) {
  namespace fs = std::filesystem;
  if (o.resume) {
    if (!fs::is_directory(o.out))
      throw InputError(fmt::format("--resume: '{}' is not a folder a sweep was started in", o.out.string()));
    const std::string changed = records.changes(spec);
    if (!changed.empty())
      throw InputError(fmt::format("--resume: {} is not the experiment the sweep in '{}' was started with: {}; run "
                                   "without --resume (with --force) to start again",
                                   spec.file, o.out.string(), changed));
    return;
  }
  if (fs::exists(o.out) && (!fs::is_directory(o.out) || (!fs::is_empty(o.out) && !o.force)))
    throw InputError(fmt::format("output folder '{}' exists and is not empty; use --force to write into it{}", o.out.string(),
                                 fs::exists(records.dir() / "sweep.json") ? ", or --resume to continue its sweep" : ""));
}

// Which combinations the folder's record holds, as rank 0 sees it, on every rank.
std::vector<bool> recorded(const SweepRecords& records, std::size_t n) {
  const Ranks& group = ranks();
  std::vector<std::uint64_t> flags(n, 0);
  if (group.root()) {
    const std::vector<bool> done = records.done(n);
    for (std::size_t i = 0; i < n; ++i) flags[i] = done[i];
  }
  group.sum_exact(std::span<std::uint64_t>(flags));
  std::vector<bool> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = flags[i] != 0;
  return out;
}

// Writes the folder's files from the records of every combination, in order, and returns them.
std::vector<std::filesystem::path> write_tables(const ExperimentSpec& spec, const SweepPlan& plan, const RunOptions& o,
                                                const std::vector<CombinationRecord>& all, nlohmann::ordered_json summary) {
  std::string brf = brf_csv_header(keys_prefix(plan)), energy = all.front().energy_header;
  nlohmann::ordered_json runs = nlohmann::json::array();
  std::vector<LutCell> cells;
  for (const CombinationRecord& r : all) {
    brf += r.brf_rows;
    energy += r.energy_rows;
    runs.push_back(nlohmann::ordered_json::parse(r.run_entry));
    cells.push_back(r.cell);
  }
  std::vector<std::filesystem::path> files{o.out / "brf.csv", o.out / "energy.csv"};
  write_text(files[0], brf);
  write_text(files[1], energy);
  const std::string mismatch = lut_mismatch(plan, cells);
  if (mismatch.empty()) {
    write_lut_netcdf(plan, spec, cells, o.out / "lut.nc");
    files.push_back(o.out / "lut.nc");
  } else {
    summary["lut_nc"] = "not written: " + mismatch;
  }
  nlohmann::ordered_json j;
  j["sylva"] = {{"version", SYLVA_VERSION_STRING}, {"git", SYLVA_GIT_REVISION}};
  j["experiment"] = {{"file", spec.path.empty() ? spec.file : spec.path.string()}, {"text", spec.text}};
  nlohmann::ordered_json axes = nlohmann::json::array();
  for (const SweepAxis& a : plan.axes()) axes.push_back({{"key", a.key}, {"values", a.values}, {"dimension", a.dimension}});
  nlohmann::ordered_json sweep{{"axes", axes}};
  sweep.update(summary);
  j["sweep"] = sweep;
  j["runs"] = runs;
  files.push_back(o.out / "run.json");
  write_text(files.back(), j.dump(2) + "\n");
  return files;
}

}  // namespace

std::vector<SweepAxis> read_sweep(const std::filesystem::path& file) { return read_sweep(ExperimentSpec::load(file)); }

std::vector<SweepAxis> read_sweep(const ExperimentSpec& spec) { return SweepPlan::read(spec).axes(); }

void check_combinations(const SweepPlan& plan, const ExperimentSpec& base, const BuildCache* built) {
  for (std::size_t i = 0; i < plan.combinations(); ++i) {
    try {
      const ExperimentSpec spec = plan.spec_of(base, i);
      check_settings(spec);
      if (built) built->check_ranges(spec);
    } catch (const InputError& e) {
      throw in_combination(e, plan, i);
    }
  }
}

std::vector<SweepRun> solve_sweep(const ExperimentSpec& spec, SweepResult* counts) {
  const auto t0 = Clock::now();
  const SweepPlan plan = SweepPlan::read(spec);
  if (plan.empty()) throw InputError(fmt::format("{}: has no sweep section", spec.file));
  check_combinations(plan, spec, nullptr);
  std::vector<SweepRun> out(plan.combinations());
  BuildCache worlds;
  std::size_t solvers = 0;
  for_each_combination(spec, plan, execution_order(plan), worlds, solvers,
                       [&](std::size_t i, Experiment&& x, SolverRun&& r, double seconds) {
                         SweepRun& run = out[i];
                         run.values = plan.values(i);
                         run.experiment = std::make_shared<Experiment>(std::move(x));
                         run.result.runs.push_back(std::move(r));
                         run.seconds = seconds;
                       });
  if (counts) {
    counts->runs = out.size();
    counts->scenes_built = worlds.scenes_built();
    counts->solvers_made = solvers;
    counts->seconds_total = since(t0);
  }
  return out;
}

SweepResult run_sweep(const std::filesystem::path& file, const RunOptions& o) { return run_sweep(ExperimentSpec::load(file), o); }

SweepResult run_sweep(const ExperimentSpec& spec, const RunOptions& o) {
  const auto t0 = Clock::now();
  const SweepPlan plan = SweepPlan::read(spec);
  if (plan.empty()) throw InputError(fmt::format("{}: has no sweep section", spec.file));
  check_combinations(plan, spec, nullptr);
  const SweepRecords records(o.out);
  check_folder(spec, o, records);
  const Ranks& group = ranks();
  group.all(true);  // every rank has checked the folder before rank 0 changes it

  // The combinations still to run, in their order; each rank runs a block of consecutive ones, so that they
  // still share its scene and solver.
  SweepResult res;
  res.runs = plan.combinations();
  const std::vector<bool> done = o.resume ? recorded(records, res.runs) : std::vector<bool>(res.runs, false);
  std::vector<std::size_t> todo;
  for (std::size_t i : execution_order(plan))
    if (!done[i]) todo.push_back(i);
  res.resumed = res.runs - todo.size();
  const Blocks blocks(todo.size(), 1, group.size());
  const std::vector<std::size_t> mine(todo.begin() + std::ptrdiff_t(blocks.begin(group.rank())),
                                      todo.begin() + std::ptrdiff_t(blocks.end(group.rank())));
  // Every combination's numbers that the scene reads with a range, checked against those of a first scene
  // built before anything is written (the combinations' own run reuses it).
  BuildCache worlds;
  if (!mine.empty()) {
    try {
      build(plan.spec_of(spec, mine.front()), &worlds);
    } catch (const InputError& e) {
      throw in_combination(e, plan, mine.front());
    }
    check_combinations(plan, spec, &worlds);
  }
  if (group.root()) {
    std::filesystem::create_directories(o.out);
    if (!o.resume) records.start(spec);
  }
  group.all(true);  // the record is started before any rank adds to it
  std::string made;  // this rank's records, one JSON line each
  std::size_t solvers = 0;
  for_each_combination(spec, plan, mine, worlds, solvers,
                       [&](std::size_t i, Experiment&& x, SolverRun&& r, double seconds) {
                         const CombinationRecord rec = record_of(plan, i, x, r, seconds);
                         records.write(rec);
                         made += rec.to_json();
                       });
  std::uint64_t counts[2] = {worlds.scenes_built(), solvers};
  group.sum_exact(std::span<std::uint64_t>(counts, 2));
  res.scenes_built = std::size_t(counts[0]);
  res.solvers_made = std::size_t(counts[1]);
  const std::vector<std::string> parts = group.gather(made);
  if (!group.root()) {
    res.seconds_total = since(t0);
    return res;
  }

  // Every combination's record: those made now (a rank whose folder is not this one's wrote its own), the
  // others from the folder.
  std::map<std::size_t, CombinationRecord> fresh;
  for (const std::string& part : parts) {
    std::istringstream lines(part);
    for (std::string line; std::getline(lines, line);) {
      CombinationRecord r = CombinationRecord::from_json(line, "a rank's record");
      if (!records.has(r.index)) records.write(r);
      fresh.emplace(r.index, std::move(r));
    }
  }
  std::vector<CombinationRecord> all;
  for (std::size_t i = 0; i < res.runs; ++i) {
    const auto it = fresh.find(i);
    all.push_back(it != fresh.end() ? std::move(it->second) : records.read(i));
  }
  res.seconds_total = since(t0);
  const nlohmann::ordered_json summary{{"runs", res.runs},         {"resumed", res.resumed},
                                       {"scenes_built", res.scenes_built}, {"solvers_made", res.solvers_made},
                                       {"seconds", res.seconds_total}, {"ranks", group.size()}};
  res.files = write_tables(spec, plan, o, all, summary);
  std::vector<std::filesystem::path> kept = res.files;
  kept.push_back(records.dir());
  res.removed = remove_stale_outputs(o.out, kept);
  return res;
}

}  // namespace sylva

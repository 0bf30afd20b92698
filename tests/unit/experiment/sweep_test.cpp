// Sweeps: every combination's rows equal a separate run of the file with its values, whichever section
// the swept key is in, and what may be reused (the scene, the solver's form factors) is, where it is valid.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <sylva/core/error.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/run/run.hpp>
#include <sylva/experiment/run/sweep.hpp>

#include "support/experiments.hpp"

using namespace sylva;
namespace fs = std::filesystem;

namespace {

using test::replace_once;

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// One swept key over two values, with the texts of the two separate runs and what the sweep must reuse.
struct SweepCase {
  std::string name, base, key;
  std::vector<std::string> values;  // YAML scalars, as the sweep lists them
  std::vector<std::string> singles;  // the base with each value written in
  std::size_t scenes, solvers;       // built and made by the sweep
};

// The sweep's brf.csv and energy.csv, cut into its combinations' rows with the leading value removed,
// equal the tables of the separate runs, line for line (the columns' printed digits); the same sweep run
// in memory gives the separate runs' doubles exactly.
void expect_sweep_equals_runs(const SweepCase& c) {
  SCOPED_TRACE(c.name);
  const fs::path dir = test::fresh_temp_dir("sweep_" + c.name);
  std::string list;
  for (const std::string& v : c.values) list += (list.empty() ? "" : ", ") + ("\"" + v + "\"");
  std::ofstream(dir / "s.yaml") << c.base + "sweep:\n  " + c.key + ": [" + list + "]\n";
  const SweepResult r = run_sweep(dir / "s.yaml", {dir / "sweep", false});
  EXPECT_EQ(r.runs, c.values.size());
  EXPECT_EQ(r.scenes_built, c.scenes);
  EXPECT_EQ(r.solvers_made, c.solvers);
  std::vector<RunResult> alone;
  for (std::size_t i = 0; i < c.values.size(); ++i)
    alone.push_back(run_experiment(parse_experiment(c.singles[i], (dir / "x.yaml").string()),
                                   {dir / ("single_" + std::to_string(i)), false}));
  // The same sweep in memory: every BRF and budget term equal to the separate run's, bit for bit.
  const std::vector<SweepRun> in_memory = solve_sweep(ExperimentSpec::load(dir / "s.yaml"));
  ASSERT_EQ(in_memory.size(), c.values.size());
  for (std::size_t i = 0; i < c.values.size(); ++i) {
    const SolverRun& a = alone[i].primary();
    const SolverRun& b = in_memory[i].result.primary();
    ASSERT_EQ(a.brf.size(), b.brf.size());
    for (std::size_t v = 0; v < a.brf.size(); ++v)
      for (std::size_t band = 0; band < a.brf[v].bands.size(); ++band) {
        EXPECT_EQ(a.brf[v].bands[band].brf, b.brf[v].bands[band].brf) << c.values[i] << " view " << v;
        EXPECT_EQ(a.brf[v].bands[band].standard_error, b.brf[v].bands[band].standard_error) << c.values[i] << " view " << v;
      }
    EXPECT_EQ(a.solution.energy.absorbed, b.solution.energy.absorbed) << c.values[i];
    EXPECT_EQ(a.solution.energy.incident, b.solution.energy.incident) << c.values[i];
  }
  for (const char* table : {"brf.csv", "energy.csv"}) {
    const std::vector<std::string> swept = lines_of(dir / "sweep" / table);
    ASSERT_FALSE(swept.empty());
    const std::size_t rows = (swept.size() - 1) / c.values.size();
    ASSERT_EQ(swept.size(), 1 + rows * c.values.size()) << table;
    for (std::size_t i = 0; i < c.values.size(); ++i) {
      const std::vector<std::string> single = lines_of(dir / ("single_" + std::to_string(i)) / table);
      ASSERT_EQ(single.size(), rows + 1) << table;
      EXPECT_EQ(swept[0], c.key + "," + single[0]) << table;
      const std::string prefix = "\"" + c.values[i] + "\",";
      for (std::size_t k = 0; k < rows; ++k) {
        std::string row = swept[1 + i * rows + k];
        const std::string plain = c.values[i] + ",";
        ASSERT_TRUE(row.rfind(plain, 0) == 0 || row.rfind(prefix, 0) == 0) << row;
        row.erase(0, row.rfind(plain, 0) == 0 ? plain.size() : prefix.size());
        EXPECT_EQ(row, single[1 + k]) << table << ", value " << c.values[i];
      }
    }
  }
  fs::remove_all(dir);
}

// Each value replaces `from` in the base (the separate runs' files).
SweepCase make_case(std::string name, std::string base, std::string key, std::vector<std::string> values,
                    const std::string& from, std::vector<std::string> to, std::size_t scenes, std::size_t solvers) {
  std::vector<std::string> singles;
  for (const std::string& t : to) singles.push_back(replace_once(base, from, t));
  return {std::move(name), std::move(base), std::move(key), std::move(values), std::move(singles), scenes, solvers};
}

const std::string small = test::small_canopy_yaml;

// Aspen trees and grass grown by the L-system on a 3 m tile, kept small.
const std::string plants = R"(seed: 2
bands:
  - {name: red, nm: 671}
  - {name: nir, nm: 867}
materials:
  leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}
  bark: {reflectance: [0.22, 0.54]}
  grass: {reflectance: [0.074, 0.48], transmittance: [0.011, 0.46]}
  soil: {reflectance: [0.19, 0.56]}
scene:
  tile: [3, 3]
  plants:
    - {model: aspen, count: 1, seed: 4, lai: 0.3, parameters: {height: 3.0, dbh: 0.04, crown_base: 1.6, crown_diameter: 1.2}}
  understory:
    - {model: grass, density: 3, seed: 5, lai: 0.2}
  ground: {facet: 0.5}
sun: {zenith: 30, azimuth: 180}
radiosity: {rays_per_side: 9}
sensor: {zenith: [-30, 0, 30], rays: 256}
)";

// Porous ellipsoid crowns, or the paper's labelled crowns, on a 9 m tile.
std::string crowns(const std::string& scheme) {
  return R"(bands:
  - {name: visible, nm: 550}
  - {name: nir, nm: 860}
materials:
  leaf: {reflectance: [0.122, 0.5143], transmittance: [0.081, 0.4324]}
  bark: {reflectance: [0.2, 0.5434]}
  transmitted_leaf: {kind: leaf, reflectance: [0, 0], transmittance: [1, 1]}
  absorbed_leaf: {reflectance: [0, 0]}
  shaded_soil: {reflectance: [0, 0]}
  soil: {reflectance: [0.10775, 0.22015]}
scene:
  tile: [9, 9]
  crowns:
    - {count: 3, seed: 3, height: 6, crown_base: 3, horizontal_radius: 1.2, lai: 2.0, facets: [6, 12], scheme: )" +
         scheme + R"(}
  ground: {facet: 0.75}
sun: {zenith: 45, azimuth: 180}
radiosity: {rays_per_side: 16}
sensor: {zenith: [-30, 0, 30], rays: 256}
)";
}

}  // namespace

TEST(Sweep, RowsEqualSeparateRunsInEverySection) {
  const std::string photon = replace_once(small, "radiosity: {rays_per_side: 16}", "solver: photon\nphoton: {photons: 4096, photons_per_batch: 512}");
  const std::vector<SweepCase> cases = {
      // The scene's own keys build it again; the solver's form factors follow the new geometry.
      make_case("scene", small, "scene.random_leaves.lai", {"0.5", "1.0"}, "lai: 1.0", {"lai: 0.5", "lai: 1.0"}, 2, 1),
      // Optics alone reuse the scene; a material's kind that makes the soil two-sided changes the geometry.
      make_case("optics", small, "materials.leaf.reflectance", {"[0.07, 0.51]", "[0.09, 0.45]"}, "[0.07, 0.51], trans",
                {"[0.07, 0.51], trans", "[0.09, 0.45], trans"}, 1, 1),
      make_case("kind", small, "materials.soil.kind", {"ground", "opaque"}, "soil: {reflectance",
                {"soil: {kind: ground, reflectance", "soil: {kind: opaque, reflectance"}, 2, 1),
      // The reported stale scene: the elements are part of the geometry.
      make_case("elements", small, "radiosity.element_size", {"off", "0.05"}, "radiosity: {rays_per_side: 16}",
                {"radiosity: {rays_per_side: 16, element_size: off}", "radiosity: {rays_per_side: 16, element_size: 0.05}"}, 2, 2),
      make_case("rays", small, "radiosity.rays_per_side", {"16", "25"}, "rays_per_side: 16", {"rays_per_side: 16", "rays_per_side: 25"}, 1, 2),
      make_case("replicates", small, "radiosity.replicates", {"1", "2"}, "rays_per_side: 16",
                {"rays_per_side: 16, replicates: 1", "rays_per_side: 16, replicates: 2"}, 1, 2),
      make_case("sun", small, "sun.zenith", {"20", "40"}, "zenith: 30, azimuth: 180", {"zenith: 20, azimuth: 180", "zenith: 40, azimuth: 180"}, 1, 1),
      make_case("sky", small, "sky.diffuse_fraction", {"0", "0.3"}, "sun: {", {"sky: {diffuse_fraction: 0}\nsun: {", "sky: {diffuse_fraction: 0.3}\nsun: {"}, 1, 1),
      make_case("sensor", small, "sensor.rays", {"256", "512"}, "rays: 256}", {"rays: 256}", "rays: 512}"}, 1, 1),
      make_case("seed", small, "seed", {"3", "4"}, "seed: 3", {"seed: 3", "seed: 4"}, 2, 2),
      make_case("photon", photon, "photon.photons", {"4096", "8192"}, "photons: 4096", {"photons: 4096", "photons: 8192"}, 1, 2),
      make_case("plants", plants, "scene.plants[0].lai", {"0.3", "0.5"}, "lai: 0.3, parameters", {"lai: 0.3, parameters", "lai: 0.5, parameters"}, 2, 1),
      make_case("understory", plants, "scene.understory[0].density", {"3", "5"}, "density: 3", {"density: 3", "density: 5"}, 2, 1),
      make_case("plants_sun", plants, "sun.zenith", {"20", "40"}, "zenith: 30", {"zenith: 20", "zenith: 40"}, 1, 1),
      make_case("crowns", crowns("porous"), "scene.crowns[0].lai", {"2.0", "3.0"}, "lai: 2.0", {"lai: 2.0", "lai: 3.0"}, 2, 1),
      make_case("crowns_sun", crowns("porous"), "sun.zenith", {"40", "50"}, "zenith: 45", {"zenith: 40", "zenith: 50"}, 1, 1),
      // The paper's scheme labels the crowns' facets for the sun: a sun sweep builds its scene again.
      make_case("paper_sun", crowns("paper"), "sun.zenith", {"40", "50"}, "zenith: 45", {"zenith: 40", "zenith: 50"}, 2, 1),
  };
  for (const SweepCase& c : cases) expect_sweep_equals_runs(c);
}

TEST(Sweep, AKeyThatLeadsNowhereIsNamedBeforeAnyWork) {
  const fs::path dir = test::fresh_temp_dir("sweep_bad");
  const auto error = [&](const std::string& sweep) {
    std::ofstream(dir / "s.yaml") << plants + "sweep:\n" + sweep;
    return test::error_of([&] { run_sweep(dir / "s.yaml", {dir / "out", false}); });
  };
  EXPECT_EQ(error("  scene.plants[1].lai: [0.3, 0.5]\n"),
            (dir / "s.yaml").string() +
                ":21:24: sweep.scene.plants[1].lai: plants[1] is past the end of a list of 1");
  EXPECT_EQ(error("  scene.tile.x: [1, 2]\n"),
            (dir / "s.yaml").string() + ":21:17: sweep.scene.tile.x: 'tile' is not a mapping");
  EXPECT_EQ(error("  scene.plants[x].lai: [1, 2]\n"),
            (dir / "s.yaml").string() +
                ":21:24: sweep.scene.plants[x].lai: 'plants[x]' is not a key or key[index]");
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(BuildCache, ReusesTheWorldOnlyWhereTheScenesReadsAgree) {
  BuildCache cache;
  const Experiment a = build(ExperimentSpec::parse(small, "x.yaml"), &cache);
  const Experiment b = build(ExperimentSpec::parse(replace_once(small, "zenith: 30", "zenith: 50"), "x.yaml"), &cache);
  EXPECT_EQ(cache.scenes_built(), 1u);
  EXPECT_TRUE(a.world.shares_geometry(b.world));
  EXPECT_EQ(b.world.light().sun_zenith_deg, 50);
  // A key the scene reads, even one it reads as absent (a random canopy's seed), builds it again.
  const Experiment c = build(ExperimentSpec::parse(replace_once(small, "size: 0.05", "size: 0.05, seed: 1"), "x.yaml"), &cache);
  EXPECT_EQ(cache.scenes_built(), 2u);
  EXPECT_FALSE(c.world.shares_geometry(b.world));
  EXPECT_EQ(c.world.geometry().patch_count(), a.world.geometry().patch_count());  // the same default seed
  // The same values: reused, with the scene's notes of a fresh build.
  const Experiment d = build(ExperimentSpec::parse(replace_once(small, "size: 0.05", "size: 0.05, seed: 1"), "x.yaml"), &cache);
  EXPECT_EQ(cache.scenes_built(), 2u);
  EXPECT_EQ(d.scene_report.lines, c.scene_report.lines);
  EXPECT_EQ(d.element_size_m, c.element_size_m);
}

TEST(Sweep, ASweepFileIsNotRunAsOneExperiment) {
  const fs::path dir = test::fresh_temp_dir("sweep_single");
  const Experiment x = parse_experiment(small + "sweep:\n  sun.zenith: [20, 40]\n", "x.yaml");
  EXPECT_EQ(test::error_of([&] { run_experiment(x, {dir / "out", false}); }),
            "x.yaml:16:3: sweep: this file is a sweep; run_sweep (sylva run, sylva.run_sweep) runs its combinations, and "
            "a single run would run its base values only");
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

// In memory: the same numbers as separate runs, nothing written, and the specification left as it was.
TEST(Sweep, SolvedInMemoryLeavesItsSpecificationWhole) {
  const ExperimentSpec spec = ExperimentSpec::parse(small + "sweep:\n  sun.zenith: [20, 40]\n", "x.yaml");
  SweepResult counts;
  const std::vector<SweepRun> runs = solve_sweep(spec, &counts);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(counts.scenes_built, 1u);
  EXPECT_TRUE(spec.is_sweep());
  EXPECT_EQ(read_sweep(spec).size(), 1u);
  EXPECT_EQ(runs[1].values, std::vector<std::string>{"40"});
  const Experiment single = parse_experiment(replace_once(small, "zenith: 30", "zenith: 40"), "x.yaml");
  const RunResult alone = solve_experiment(single);
  ASSERT_EQ(alone.primary().brf.size(), runs[1].result.primary().brf.size());
  for (std::size_t v = 0; v < alone.primary().brf.size(); ++v)
    for (std::size_t b = 0; b < 2; ++b)
      EXPECT_EQ(alone.primary().brf[v].bands[b].brf, runs[1].result.primary().brf[v].bands[b].brf) << v << " " << b;
}

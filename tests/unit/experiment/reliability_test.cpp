// Bad input, resource guards and interruptions of whole runs (docs/reliability.md lists each case and
// the test that shows it).

#include <gtest/gtest.h>

#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include <sylva/core/cancel.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/progress.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/experiment/run/estimate.hpp>
#include <sylva/experiment/experiment.hpp>
#include <sylva/experiment/output/writers.hpp>
#include <sylva/experiment/run/run.hpp>

#include "support/experiments.hpp"

using namespace sylva;
namespace fs = std::filesystem;

namespace {
using test::replace_once;

// The small canopy with 40 leaves, a unit sun and no seed line.
const std::string base = replace_once(
    replace_once(replace_once(test::small_canopy_yaml, "seed: 3\n", ""), "lai: 1.0,", "count: 40,"), "azimuth: 180}",
    "azimuth: 180, irradiance: [1, 1]}");

std::string error_of(const std::string& text, const std::string& name = "x.yaml") {
  return test::error_of([&] {
    try {
      parse_experiment(text, name);
    } catch (const InternalError& e) {
      throw InputError(std::string("internal error: ") + e.what());
    }
  });
}

fs::path temp_dir(const std::string& tag) { return test::fresh_temp_dir(tag); }

struct Reliability : ::testing::Test {
  void TearDown() override {
    set_memory_cap(0);
    reset_cancel();
  }
};
}  // namespace

TEST_F(Reliability, ListsOfTheWrongLengthNameTheKey) {
  EXPECT_EQ(error_of(replace_once(base, "irradiance: [1, 1]", "irradiance: [1]")),
            "x.yaml:11:45: sun.irradiance: expected 2 numbers, found 1");
  EXPECT_EQ(error_of(replace_once(base, "transmittance: [0.03, 0.43]", "transmittance: [0.03, 0.43, 0.2]")),
            "x.yaml:5:52: materials.leaf.transmittance: has 3 values for 2 bands (red, nir)");
  EXPECT_EQ(error_of(replace_once(base, "layer: [0.3, 1.0]", "layer: [0.3]")),
            "x.yaml:9:49: scene.random_leaves.layer: expected 2 numbers, found 1");
}

TEST_F(Reliability, NegativeSizesNameTheKeyAndValue) {
  EXPECT_EQ(error_of(replace_once(base, "size: 0.05", "size: -0.05")),
            "x.yaml:9:36: scene.random_leaves.size: -0.05 is outside [1e-06, 1000]");
  EXPECT_EQ(error_of(replace_once(base, "count: 40", "count: -40")), "x.yaml:9:26: scene.random_leaves.count: -40 is outside [0, 10^8]");
  EXPECT_EQ(error_of(replace_once(base, "layer: [0.3, 1.0]", "layer: [1.0, 0.3]")),
            "x.yaml:9:49: scene.random_leaves.layer: [1, 0.3] m is empty");
  EXPECT_EQ(error_of(replace_once(base, "rays: 256", "rays: -256")), "x.yaml:13:55: sensor.rays: -256 is outside [1, 67108864]");
}

TEST_F(Reliability, NonFiniteNumbersAreRefused) {
  EXPECT_EQ(error_of(replace_once(base, "zenith: 30", "zenith: .nan")), "x.yaml:11:15: sun.zenith: .nan is not a finite number");
  EXPECT_EQ(error_of(replace_once(base, "size: 0.05", "size: .inf")), "x.yaml:9:36: scene.random_leaves.size: .inf is not a finite number");
  EXPECT_EQ(error_of(replace_once(base, "[0.07, 0.51]", "[0.07, .nan]")),
            "x.yaml:5:30: materials.leaf.reflectance[1]: expected a number, found '.nan'");
}

TEST_F(Reliability, PlantPositionsThatAreNotNumbers) {
  const std::string grass = replace_once(base, "  random_leaves: {count: 40, size: 0.05, layer: [0.3, 1.0]}\n",
                                    "  understory:\n    - {model: grass, positions: [[0, x]]}\n");
  EXPECT_EQ(error_of(grass), "x.yaml:10:38: scene.understory[0].positions[0][1]: expected a number, found 'x'");
}

TEST_F(Reliability, AMeshThatIsNotARegularFileIsRefused) {
  const std::string mesh = replace_once(base, "  random_leaves: {count: 40, size: 0.05, layer: [0.3, 1.0]}\n",
                                   "  mesh: {file: /dev/zero}\n");
  EXPECT_EQ(error_of(mesh), "x.yaml:9:16: scene.mesh.file: cannot read '/dev/zero': not a regular file");
}

TEST_F(Reliability, ATwoGigabyteMeshIsRefusedUpFront) {
  const fs::path dir = temp_dir("big_mesh");
  {
    std::ofstream(dir / "big.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  }
  fs::resize_file(dir / "big.obj", 2ull << 30);  // sparse: no disk space used
  const std::string mesh = replace_once(base, "  random_leaves: {count: 40, size: 0.05, layer: [0.3, 1.0]}\n",
                                   "  mesh: {file: big.obj}\n");
  set_memory_cap(1ull << 30);
  const std::string e = error_of(mesh, (dir / "x.yaml").string());
  EXPECT_NE(e.find("big.obj' (2.0 GB) needs about 8.0 GB of memory, more than the cap of 1.0 GB (--max-memory)"),
            std::string::npos)
      << e;
  fs::remove_all(dir);
}

TEST_F(Reliability, AHugeGroundIsRefusedBeforeItIsBuilt) {
  set_memory_cap(256u << 20);
  const std::string e = error_of(replace_once(base, "tile: [1.0, 1.0]", "tile: [1000, 1000]"));
  EXPECT_EQ(e, "a ground of 4000 x 4000 facets of 0.25 m needs about 8.9 GB of memory, more than the cap of 256.0 MB (--max-memory)");
}

TEST_F(Reliability, ARunAboveTheMemoryCapIsRefusedWithItsEstimate) {
  // Patches as they are (the ground's 25 cm facets would be split into elements under these leaves).
  const Experiment x = parse_experiment(
      replace_once(base, "rays_per_side: 16", "rays_per_side: 65025, element_size: off, replicates: 1"), "x.yaml");
  const RunEstimate est = estimate_run(x);
  // 40 leaves + 16 ground facets, two sides each, 65025 rays per side; rays are cast from 96 of the sides
  // (not the soil's black backs): a 4-byte target per ray and 2.85 bytes a ray of coded list (the lists are
  // coded as the targets are read, with a receiver's last source in four bytes a side).
  EXPECT_EQ(est.form_factor_rays, (2u * 40 + 16) * 65025);
  EXPECT_GE(est.form_factor_bytes, std::uint64_t(2 * 40 + 16) * 65025 * 685 / 100);
  EXPECT_LE(est.form_factor_bytes, std::uint64_t(2 * 40 + 16) * 65025 * 685 / 100 + (1u << 20));
  // Two replicates (the default) cast about the same rays in all, 32,513 per side each (a 181 x 180 grid),
  // and hold about the same coded lists; the first's are released when its iteration ends (a run solves
  // once), so the second builds its own alone, from its own targets: (2.85 + 4) / 2 of 6.85 bytes a ray,
  // half of one replicate's peak.
  const Experiment two = parse_experiment(replace_once(base, "rays_per_side: 16", "rays_per_side: 65025, element_size: off"), "x.yaml");
  EXPECT_EQ(two.setup.replicates, 2);
  const RunEstimate est2 = estimate_run(two);
  EXPECT_EQ(est2.form_factor_rays, 2u * (2 * 40 + 16) * 181 * 180);
  EXPECT_NEAR(double(est2.form_factor_bytes), 0.5 * double(est.form_factor_bytes), 0.01 * double(est.form_factor_bytes));
  // A sweep keeps every replicate's lists for its next combination: the second builds beside the first's,
  // (2 x 2.85 + 4) / 2 of 6.85 bytes a ray.
  Experiment kept = two;
  kept.radiosity.keep_form_factors = true;
  EXPECT_NEAR(double(estimate_run(kept).form_factor_bytes), 0.708 * double(est.form_factor_bytes),
              0.01 * double(est.form_factor_bytes));
  set_memory_cap(16u << 20);
  try {
    run_experiment(two, {temp_dir("capped2") / "out", false});
    FAIL();
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("for 112 patch sides x 32513 rays in each of 2 replicates)"), std::string::npos)
        << e.what();
  }
  fs::remove_all(temp_dir("capped2"));
  // A photon run speaks of what it holds: the batches' tallies, not form factors.
  const Experiment photons =
      parse_experiment(std::string(base) + "solver: photon\nphoton: {photons: 100000000, photons_per_batch: 1000}\n", "x.yaml");
  try {
    check_run_memory(photons);
    FAIL();
  } catch (const LimitError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("; photon tallies 42.7 MB for 100000 batches) needs about"), std::string::npos) << m;
    EXPECT_EQ(m.find("form factors"), m.find("form factors 0 B")) << m;
  }
  set_memory_cap(16u << 20);
  const fs::path out = temp_dir("capped") / "out";
  try {
    run_experiment(x, {out, false});
    FAIL();
  } catch (const LimitError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the run (estimate: 56 patches, "), std::string::npos) << m;
    EXPECT_NE(m.find("; form factors 40.8 MB for 112 patch sides x 65025 rays) needs about"), std::string::npos) << m;
    EXPECT_NE(m.find("more than the cap of 16.0 MB (--max-memory)"), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(out));  // refused before the folder is made
  fs::remove_all(out.parent_path());
}

TEST_F(Reliability, AnInterruptedRunLeavesNoPartialFile) {
  const Experiment x = parse_experiment(base, "x.yaml");
  const fs::path out = temp_dir("interrupted");
  request_cancel(SIGINT);
  try {
    run_experiment(x, {out, true});
    FAIL();
  } catch (const Cancelled& e) {
    EXPECT_EQ(e.signal(), SIGINT);
    EXPECT_EQ(std::string(e.what()).rfind("interrupted by SIGINT", 0), 0u) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(out));
  reset_cancel();
  // Once the request is cleared the same experiment runs to the end.
  EXPECT_EQ(run_experiment(x, {out, true}).files.size(), planned_outputs(x).size());
  fs::remove_all(out);
}

// With many bands the peak comes after the form factors' lists are released: the estimate's parts are the
// peak's, and the lists are named beside them rather than shown as 0 B.
TEST(Estimate, NamesTheFormFactorListsReleasedBeforeThePeak) {
  std::string text = replace_once(test::small_canopy_yaml, "  - {name: red, nm: 671}\n  - {name: nir, nm: 867}\n",
                                  "  {from: 400, to: 2400, step: 50}\n");
  text = replace_once(text, "bands:\n", "bands:");
  text = replace_once(text, "leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}", "leaf: {reflectance: 0.1, transmittance: 0.05}");
  text = replace_once(text, "soil: {reflectance: [0.19, 0.56]}", "soil: {reflectance: 0.2}");
  text = replace_once(text, "rays_per_side: 16", "rays_per_side: 4");
  const Experiment x = parse_experiment(text, "x.yaml");
  ASSERT_EQ(x.bands.size(), 41u);
  const RunEstimate e = estimate_run(x, x.outputs);
  ASSERT_GT(e.form_factor_list_bytes, e.form_factor_bytes);
  const std::string s = e.summary(x.world.elements());
  EXPECT_NE(s.find(" of memory at its peak (scene "), std::string::npos) << s;
  EXPECT_NE(s.find("; the form-factor lists, " + format_bytes(e.form_factor_list_bytes) + ", are released before it)"),
            std::string::npos) << s;
  // With few bands the lists are the peak, and nothing is said beside them.
  const Experiment two = parse_experiment(test::small_canopy_yaml, "x.yaml");
  const RunEstimate f = estimate_run(two, two.outputs);
  EXPECT_EQ(f.summary(two.world.elements()).find("released before it"), std::string::npos);
}

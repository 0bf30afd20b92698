#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sylva/core/error.hpp>
#include <sylva/experiment/run/compare.hpp>

using namespace sylva;

TEST(Compare, NormalDifferenceIsEquation3) {
  const std::vector<BrfRow> a = {{"red", 671, 0, 180, 0.06, 0.001}, {"red", 671, 45, 180, 0.12, 0.002}};
  const std::vector<BrfRow> b = {{"red", 671, 45, 180, 0.10, 0.002}, {"red", 671, 0, 180, 0.04, 0.001}};
  const auto nd = normal_difference(a, b);
  ASSERT_EQ(nd.size(), 2u);
  EXPECT_NEAR(nd[0].nd, (0.06 - 0.04) / (0.06 + 0.04), 1e-15);
  EXPECT_NEAR(nd[1].nd, (0.12 - 0.10) / 0.22, 1e-15);
  EXPECT_NEAR(nd[0].nd_stderr, 2 * std::hypot(0.04 * 0.001, 0.06 * 0.001) / 0.01, 1e-12);
  const std::vector<BrfRow> c = {{"nir", 867, 0, 180, 0.5, 0.0}};
  try {
    normal_difference(c, b);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "run B has no BRF for band nir at vza 0, vaa 180");
  }
}

TEST(Compare, ReadingABadTableNamesTheLine) {
  namespace fs = std::filesystem;
  const fs::path p = fs::temp_directory_path() / ("sylva_cmp_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(p) << "band,wavelength_nm,vza_deg,vaa_deg,brf,stderr\nred,671,0,180,0.1,0.001\nred,671,5,x,0.1,0.001\n";
  try {
    read_brf_csv(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + ":3: a value of 'red,671,5,x,0.1,0.001' is not a number");
  }
  std::ofstream(p) << "a,b\n";
  try {
    read_brf_csv(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + ":1: not a sylva brf.csv: the header is 'a,b'");
  }
  fs::remove(p);
}

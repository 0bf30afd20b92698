// The photon tracer's options: batches, validation and the errors they give.

#include <gtest/gtest.h>

#include <sylva/core/error.hpp>
#include <sylva/photon/tracer.hpp>

#include "support/fixtures.hpp"

using namespace sylva;
using namespace sylva::test;

namespace {
PhotonOptions options(std::uint64_t photons, int per_batch) {
  PhotonOptions o;
  o.photons = photons;
  o.photons_per_batch = per_batch;
  return o;
}
}  // namespace

TEST(PhotonOptions, PhotonsAreRoundedUpToWholeBatchesAndAtLeastTwo) {
  EXPECT_EQ(options(5000, 1000).batches(), 5u);
  EXPECT_EQ(options(5000, 1000).traced(), 5000u);
  EXPECT_EQ(options(5001, 1000).batches(), 6u);
  EXPECT_EQ(options(5001, 1000).traced(), 6000u);
  EXPECT_EQ(options(1, 4096).batches(), 2u);  // two batches are the least that give a standard error
  EXPECT_EQ(options(1, 4096).traced(), 8192u);
}

TEST(PhotonOptions, BadValuesNameThemselves) {
  EXPECT_EQ(error_of([] { options(1000, 8).validate(); }), "photon.photons_per_batch = 8 is outside [16, 16777216]");
  EXPECT_EQ(error_of([] { options(0, 1024).validate(); }), "photon.photons = 0 is outside [1, 17179869184]");
  PhotonOptions o;
  o.max_scatterings = 0;
  EXPECT_EQ(error_of([&] { o.validate(); }), "photon.max_scatterings = 0 is outside [1, 1000000000]");
  // The solver refuses them when it is made, before any scene is given.
  EXPECT_EQ(error_of([] { PhotonTracer t(options(1000, 8)); }), "photon.photons_per_batch = 8 is outside [16, 16777216]");
  EXPECT_EQ(error_of([] { PhotonTracer t(options(1000, 1024)); }), "no error");
}

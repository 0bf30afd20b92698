#include <gtest/gtest.h>

#include <sylva/core/error.hpp>
#include <sylva/scene/optics.hpp>
#include <sylva/scene/scene.hpp>

#include "support/fixtures.hpp"

using namespace sylva;

namespace {
using test::paper_bands;

using test::error_of;
}  // namespace

TEST(Optics, AcceptsThePapersTable1) {
  OpticalTable t(paper_bands());
  t.add(ComponentOptics::ground("soil", {0.0506, 0.1455, 0.1880, 0.5624}));
  t.add(ComponentOptics::two_sided("leaf", {0.0537, 0.1220, 0.0702, 0.5143}, {0.095, 0.081, 0.033, 0.4324}));
  t.add(ComponentOptics::opaque("bark", {0.1368, 0.20, 0.2215, 0.5434}));
  t.add(ComponentOptics::two_sided("grass", {0.07913, 0.14279, 0.07361, 0.47712}, {0.01109, 0.08633, 0.01142, 0.46115}));
  EXPECT_EQ(t.components().size(), 4u);
  EXPECT_DOUBLE_EQ(t.find("leaf")->side(Side::back).transmittance[3], 0.4324);
  EXPECT_EQ(t.find("soil")->back.reflectance[0], 0.0);
}

TEST(Optics, ValidationErrorsNameComponentBandAndValue) {
  OpticalTable t(paper_bands());
  EXPECT_EQ(error_of([&] { t.add(ComponentOptics::two_sided("leaf", {0.1, 0.1, 0.7, 0.5}, {0.1, 0.1, 0.5, 0.4})); }),
            "component 'leaf', band red (671 nm): front reflectance 0.7 + transmittance 0.5 = 1.2 is above 1");
  EXPECT_EQ(error_of([&] { t.add(ComponentOptics::opaque("bark", {0.1, 1.3, 0.2, 0.5})); }),
            "component 'bark', band green (557 nm): front reflectance = 1.3 is outside [0, 1]");
  EXPECT_EQ(error_of([&] { t.add(ComponentOptics::opaque("bark", {0.1, -0.01, 0.2, 0.5})); }),
            "component 'bark', band green (557 nm): front reflectance = -0.01 is outside [0, 1]");
  EXPECT_EQ(error_of([&] { t.add(ComponentOptics::opaque("soil", {0.1, 0.2, 0.3})); }),
            "component 'soil': front reflectance has 3 values for 4 bands");
  ComponentOptics back = ComponentOptics::two_sided("leaf", {0.1, 0.1, 0.1, 0.5}, {0.1, 0.1, 0.1, 0.4});
  back.back.transmittance[3] = 0.6;
  EXPECT_EQ(error_of([&] { t.add(back); }),
            "component 'leaf', band nir (867 nm): back reflectance 0.5 + transmittance 0.6 = 1.1 is above 1");
  t.add(ComponentOptics::opaque("bark", {0.1, 0.2, 0.2, 0.5}));
  EXPECT_EQ(error_of([&] { t.add(ComponentOptics::opaque("bark", {0.1, 0.2, 0.2, 0.5})); }),
            "component 'bark' has optical properties twice");
}

TEST(Optics, ResolveNamesAMissingComponent) {
  OpticalTable t(paper_bands());
  t.add(ComponentOptics::ground("soil", {0.05, 0.15, 0.19, 0.56}));
  Scene s;
  s.add_component("soil");
  s.add_component("leaf");
  EXPECT_EQ(error_of([&] { t.resolve(s); }), "component 'leaf' of the scene has no optical properties (defined: soil)");
  t.add(ComponentOptics::two_sided("leaf", {0.05, 0.12, 0.07, 0.51}, {0.09, 0.08, 0.03, 0.43}));
  const auto r = t.resolve(s);
  EXPECT_EQ(r[1]->component, "leaf");
}

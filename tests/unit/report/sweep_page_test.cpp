#include <gtest/gtest.h>

#include <sylva/core/error.hpp>
#include <sylva/report/sweep_page.hpp>

#include "test_folder.hpp"

using namespace sylva;

TEST(SweepPage, NumericAndCategoricalAxesWithTheirUnitsAndTheCanopy) {
  const sylva::test::TempFolder dir;
  sylva::test::write_sweep(dir);
  const SweepPage p = make_sweep_page(read_run_folder(dir.path()));
  ASSERT_EQ(p.axes.size(), 2u);
  EXPECT_EQ(p.axes[0].label, "scene.plants[0].lai (m\u00b2/m\u00b2)");
  EXPECT_EQ(p.axes[0].x, (std::vector<double>{0.5, 2}));
  EXPECT_EQ(p.axes[0].x_key, "scene.plants[0].lai");
  // A list is no number: the axis is categorical, its values in order.
  EXPECT_TRUE(p.axes[1].x.empty());
  EXPECT_EQ(p.axes[1].label, "materials.soil.reflectance");
  EXPECT_EQ(p.axes[1].value_labels, (std::vector<std::string>{"[0.1, 0.5]", "[0.2, 0.6]"}));
  EXPECT_EQ(p.ground, "soil");
  EXPECT_EQ(p.canopy, (std::vector<std::string>{"leaf", "bark"}));
}

TEST(SweepPage, KeysThatVaryTogetherShareAnAxis) {
  const sylva::test::TempFolder dir;
  dir.write("run.json", R"({"sylva": {}, "sweep": {"axes": [
    {"key": "scene.crowns[0].file", "values": ["a.yaml", "b.yaml", "c.yaml"], "dimension": "stand"},
    {"key": "sun.zenith", "values": ["20", "40", "60"], "dimension": "stand"},
    {"key": "sky.diffuse_fraction", "values": ["0", "0"]}]}})");
  dir.write("energy.csv",
            "scene.crowns[0].file,sun.zenith,sky.diffuse_fraction,band,wavelength_nm,incident_w,"
            "nominal_incident_w,albedo,absorbed_foliage,absorbed_forest_floor,lost,unconverged,closure\n"
            "b.yaml,40,0,red,671,1,1,0.1,0.5,0.4,0,0,0\n");
  const SweepPage p = make_sweep_page(read_run_folder(dir.path()));
  ASSERT_EQ(p.axes.size(), 2u);
  EXPECT_EQ(p.axes[0].name, "stand");
  EXPECT_EQ(p.axes[0].x_key, "sun.zenith");  // the first key whose values are numbers
  EXPECT_EQ(p.axes[0].x, (std::vector<double>{20, 40, 60}));
  EXPECT_EQ(p.axes[0].label, "scene.crowns[0].file, sun.zenith (sun.zenith in degrees)");
  EXPECT_EQ(p.axes[0].value_labels[1], "b.yaml, 40");
  EXPECT_TRUE(p.axes[1].x.empty()) << "equal numbers are no axis";
  EXPECT_EQ(p.ground, "forest_floor");
  EXPECT_EQ(p.canopy, (std::vector<std::string>{"foliage"}));
}

TEST(SweepPage, UnitsOfSweptKeys) {
  EXPECT_EQ(swept_key_unit("sun.zenith"), "degrees");
  EXPECT_EQ(swept_key_unit("scene.plants[2].height"), "m");
  EXPECT_EQ(swept_key_unit("scene.random_leaves.lai"), "m\u00b2/m\u00b2");
  EXPECT_EQ(swept_key_unit("sky.diffuse_fraction"), "");
  EXPECT_EQ(swept_key_unit("materials.leaf.reflectance"), "");
}

TEST(SweepPage, ARunThatIsNoSweepIsAnInternalError) {
  RunFolder f;
  EXPECT_THROW(make_sweep_page(f), InternalError);
}

#include <gtest/gtest.h>

#include <sylva/core/error.hpp>
#include <sylva/report/report.hpp>
#include <sylva/scene/mesh_io.hpp>

#include "test_folder.hpp"

using namespace sylva;
using sylva::test::error_of;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = 0; (at = text.find(what, at)) != std::string::npos; at += what.size()) ++n;
  return n;
}

void write_run(const sylva::test::TempFolder& dir) {
  dir.write("run.json", R"({"sylva": {"version": "0.1.0", "git": "abc"},
    "experiment": {"file": "/x/tiny run.yaml", "seed": 3, "text": "seed: 3\n# </script><b>not markup</b>\n"}})");
  dir.write("brf.csv",
            "band,wavelength_nm,vza_deg,vaa_deg,brf,stderr,single_leaf,single_soil,multiple\n"
            "red,671,-30,0,0.03,0.001,0.01,0.01,0.01\nred,671,30,180,0.04,0.001,0.01,0.01,0.02\n");
  Scene s;
  const ComponentId leaf = s.add_component("leaf");
  s.add_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, leaf);
  const std::vector<PatchAttribute> attrs = {{"sunlit_fraction", {0.5f}}, {"absorbed_red", {0.25f}}};
  write_ply(s, dir.path() / "scene.ply", {}, attrs);
}

}  // namespace

TEST(Report, WritesOneSelfContainedFile) {
  const sylva::test::TempFolder dir;
  write_run(dir);
  const ReportResult r = write_report(dir.path());
  EXPECT_EQ(r.path, dir.path() / "report.html");
  EXPECT_EQ(r.patches_total, 1u);
  EXPECT_EQ(r.patches_shown, 1u);
  const std::string html = test::read_text(r.path);
  EXPECT_EQ(html.size(), r.bytes);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<title>sylva report: tiny run</title>"), std::string::npos);
  // The experiment's text cannot end the data's <script> nor add markup: '<' is \u003c in the JSON.
  EXPECT_NE(html.find(R"(# \u003c/script>\u003cb>not markup\u003c/b>)"), std::string::npos);
  EXPECT_EQ(count(html, "<script"), count(html, "</script>"));
  EXPECT_NE(html.find("\"absorbed_area_red\""), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  if (std::filesystem::exists(ReportOptions::default_three_js_dir() / "three.min.js")) {
    EXPECT_TRUE(r.notes.empty());
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "report.html.tmp"));
}

TEST(Report, SaysWhatIsMissingInsteadOfFailing) {
  const sylva::test::TempFolder dir;
  write_run(dir);
  ReportOptions o;
  o.three_js_dir = dir.path() / "no-three";
  ReportResult r = write_report(dir.path(), o);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.notes[0],
            "no 3D view: " + (dir.path() / "no-three/three.min.js").string() + " is missing (Debian's libjs-three)");
  EXPECT_NE(test::read_text(r.path).find("\"three_missing\""), std::string::npos);

  std::filesystem::remove(dir.path() / "scene.ply");
  r = write_report(dir.path());
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_EQ(r.notes[0], "no scene.ply: the report has no 3D view");
  EXPECT_NE(test::read_text(r.path).find("\"absent\":\"the folder has no scene.ply\""), std::string::npos);
}

TEST(Report, AMalformedSceneIsAnErrorAndLeavesNoReport) {
  const sylva::test::TempFolder dir;
  write_run(dir);
  const std::string ply = test::read_text(dir.path() / "scene.ply");
  dir.write("scene.ply", ply.substr(0, ply.size() - 1));
  const std::string f = (dir.path() / "scene.ply").string();
  EXPECT_EQ(error_of([&] { write_report(dir.path()); }).substr(0, f.size() + 12), f + ": truncated:");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "report.html"));
}

TEST(Report, ASweepsPageHoldsItsAxesAndRowsAndSaysNothingIsMissing) {
  const sylva::test::TempFolder dir;
  sylva::test::write_sweep(dir);
  const ReportResult r = write_report(dir.path());
  EXPECT_TRUE(r.notes.empty()) << "a sweep writes no scene.ply: nothing is missing";
  EXPECT_EQ(r.patches_total, 0u);
  const std::string html = test::read_text(r.path);
  EXPECT_NE(html.find("<title>sylva report: lai sweep</title>"), std::string::npos);
  EXPECT_NE(html.find(R"("kind":"sweep")"), std::string::npos);
  EXPECT_EQ(html.find(R"("scene":)"), std::string::npos);
  EXPECT_EQ(html.find("REVISION"), std::string::npos) << "no 3D view, no three.js";
  EXPECT_NE(html.find(R"j("axes":[{"name":"scene.plants[0].lai","keys":["scene.plants[0].lai"],"label":)j"
                      R"j("scene.plants[0].lai (m²/m²)","values":["0.5","2"],"x":[0.5,2.0],"x_key":"scene.plants[0].lai"})j"),
            std::string::npos);
  EXPECT_NE(html.find(R"("values":["[0.1, 0.5]","[0.2, 0.6]"],"x":null,"x_key":"")"), std::string::npos);
  EXPECT_NE(html.find(R"("combinations":4,"ground":"soil","canopy":["leaf","bark"])"), std::string::npos);
  EXPECT_NE(html.find(R"("energy":[[0,0],[0,0],[0,1],[0,1],[1,0],[1,0],[1,1],[1,1]])"), std::string::npos);
  EXPECT_NE(html.find(R"(["0.5","[0.1, 0.5]","red",671.0,-30.0,0.0,0.05)"), std::string::npos);
}

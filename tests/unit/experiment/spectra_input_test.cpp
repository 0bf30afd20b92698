#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sylva/core/error.hpp>
#include <sylva/experiment/experiment.hpp>

#include "support/experiments.hpp"

using namespace sylva;

namespace {

using test::replace_once;

// An experiment in a fresh folder, with its spectrum and response files beside it.
struct Folder {
  std::filesystem::path dir = test::fresh_temp_dir("spectra");
  ~Folder() { std::filesystem::remove_all(dir); }
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  Experiment load(const std::string& yaml) const { return load_experiment(file("x.yaml", yaml)); }
  // The error of loading `yaml`, the experiment's folder left out of its places.
  std::string error(const std::string& yaml) const {
    std::string e = test::error_of([&] { load(yaml); });
    for (std::size_t at; (at = e.find(dir.string() + "/")) != std::string::npos;) e.erase(at, dir.string().size() + 1);
    return e;
  }
};

// The small canopy over `bands`, its leaf from `leaf` (a YAML mapping).
std::string canopy(const std::string& bands, const std::string& leaf, const std::string& soil = "{reflectance: 0.2}") {
  std::string text = replace_once(test::small_canopy_yaml, "  - {name: red, nm: 671}\n  - {name: nir, nm: 867}\n", "");
  text = replace_once(text, "bands:\n", "bands: " + bands + "\n");
  text = replace_once(text, "leaf: {reflectance: [0.07, 0.51], transmittance: [0.03, 0.43]}", "leaf: " + leaf);
  return replace_once(text, "soil: {reflectance: [0.19, 0.56]}", "soil: " + soil);
}

// A flat leaf spectrum, 350-2500 nm.
const char* const flat_leaf = "wavelength_nm,reflectance,transmittance\n350,0.3,0.2\n1000,0.3,0.2\n2500,0.3,0.2\n";

}  // namespace

TEST(SpectraInput, ASpectrumFileGivesEveryBandOfANamedSet) {
  const Folder f;
  f.file("leaf.csv", flat_leaf);
  // A ramp soil: each Gaussian band gives the ramp at its centre.
  f.file("soil.csv", "# a comment line\nwavelength_nm, reflectance\n\n350,0.035\n2500,0.25\n");
  const Experiment x = f.load(canopy("sentinel2a-msi", "{spectrum: leaf.csv}", "{spectrum: soil.csv}"));
  ASSERT_EQ(x.bands.size(), 13u);
  const ComponentOptics& leaf = *x.world.optics().find("leaf");
  EXPECT_FALSE(leaf.one_sided);  // a leaf by default: the file has a transmittance column
  for (std::size_t b = 0; b < 13; ++b) {
    EXPECT_NEAR(leaf.front.reflectance[b], 0.3, 1e-12);
    EXPECT_NEAR(leaf.front.transmittance[b], 0.2, 1e-12);
    EXPECT_NEAR(x.world.optics().find("soil")->front.reflectance[b], 0.035 + 1e-4 * (x.bands[b].centre_nm - 350), 1e-12);
  }
}

TEST(SpectraInput, SelectedBandsAGridAndOneNumberForEveryBand) {
  const Folder f;
  f.file("leaf.csv", flat_leaf);
  const Experiment s = f.load(replace_once(canopy("{set: landsat8-oli, select: [B5, B4]}", "{spectrum: leaf.csv}"),
                                           "sun: {zenith: 30, azimuth: 180}", "sun: {zenith: 30, azimuth: 180, irradiance: 2.5}"));
  ASSERT_EQ(s.bands.size(), 2u);
  EXPECT_EQ(s.bands[0].name, "B5");
  EXPECT_DOUBLE_EQ(s.bands[1].centre_nm, 654.5);
  EXPECT_EQ(s.world.light().horizontal_irradiance, BandValues({2.5, 2.5}));
  const Experiment grid = f.load(canopy("{from: 400, to: 2390, step: 10, width_nm: 10}", "{spectrum: leaf.csv}"));
  ASSERT_EQ(grid.bands.size(), 200u);
  EXPECT_EQ(grid.bands[199].name, "2390nm");
  EXPECT_EQ(grid.world.optics().find("soil")->front.reflectance, BandValues(200, 0.2));
}

TEST(SpectraInput, ABandResponseFile) {
  const Folder f;
  f.file("leaf.csv", "wavelength_nm,reflectance\n500,0.0\n620,0.6\n800,0.6\n");
  f.file("box.csv", "wavelength_nm,response\n600,1\n650,1\n");
  const Experiment x = f.load(canopy("[{name: box, response: box.csv}]", "{spectrum: leaf.csv, kind: opaque}"));
  EXPECT_DOUBLE_EQ(x.bands[0].centre_nm, 625);  // the response's centroid when nm is not given
  EXPECT_EQ(x.bands[0].response.shape, ResponseShape::sampled);
  EXPECT_NEAR(x.world.optics().find("leaf")->front.reflectance[0], 0.58, 1e-14);  // (20 * 0.55 + 30 * 0.6) / 50
}

TEST(SpectraInput, BadSpectrumFilesNameTheFileLineAndValue) {
  const Folder f;
  const std::string yaml = canopy("sentinel2a-msi", "{spectrum: leaf.csv}");
  const auto error_with = [&](const std::string& csv) {
    f.file("leaf.csv", csv);
    return f.error(yaml);
  };
  const std::string at = "x.yaml:4:20: materials.leaf.spectrum: leaf.csv";
  EXPECT_EQ(error_with("wavelength,reflectance\n400,0.1\n2500,0.1\n"),
            at + ":1: the header is 'wavelength,reflectance', expected wavelength_nm,reflectance or "
                 "wavelength_nm,reflectance,transmittance");
  EXPECT_EQ(error_with("wavelength_nm,reflectance\n350,0.1\n2500,0.1,0.2\n"),
            at + ":3: 3 columns, the header has 2 (wavelength_nm,reflectance)");
  EXPECT_EQ(error_with("wavelength_nm,reflectance\n350,0.1\n900,abc\n2500,0.1\n"), at + ":3: reflectance: 'abc' is not a number");
  EXPECT_EQ(error_with("wavelength_nm,reflectance\n350,0.1\n# dips\n510,0.1\n500,0.1\n2500,0.1\n"),
            at + ":5: wavelength 500 nm does not follow 510 nm (line 4): wavelengths must increase strictly");
  EXPECT_EQ(error_with("wavelength_nm,reflectance\n350,0.1\n700,1.3\n2500,0.1\n"), at + ":3: reflectance 1.3 at 700 nm is outside [0, 1]");
  EXPECT_EQ(error_with("wavelength_nm,reflectance,transmittance\n350,0.1,0.1\n800,0.4,-0.2\n2500,0.1,0.1\n"),
            at + ":3: transmittance -0.2 at 800 nm is outside [0, 1]");
  EXPECT_EQ(error_with("wavelength_nm,reflectance,transmittance\n350,0.1,0.1\n800,0.6,0.5\n2500,0.1,0.1\n"),
            at + ":3: reflectance 0.6 + transmittance 0.5 = 1.1 at 800 nm is above 1");
  EXPECT_EQ(error_with("wavelength_nm,reflectance\n350,0.1\n"), at + ": needs at least two wavelengths, found 1");
  // B1's Gaussian (FWHM 21 nm) reaches below 435 nm.
  EXPECT_EQ(error_with("wavelength_nm,reflectance\n435,0.1\n2500,0.1\n"),
            at + " covers 435-2500 nm; band B1 (442.7 nm) responds over 415.946-469.454 nm "
                 "(gaussian response)");
  std::filesystem::remove(f.dir / "leaf.csv");
  EXPECT_EQ(f.error(yaml), "x.yaml:4:20: materials.leaf.spectrum: cannot open 'leaf.csv': No such file or directory");
}

TEST(SpectraInput, ASpectrumAndPerBandListsAtOnceAreRefused) {
  const Folder f;
  f.file("leaf.csv", flat_leaf);
  EXPECT_EQ(f.error(canopy("sentinel2a-msi", "{spectrum: leaf.csv, transmittance: 0.1}")),
            "x.yaml:4:45: materials.leaf.transmittance: per-band values and spectrum: leaf.csv at once; give one or the other");
  EXPECT_EQ(f.error(canopy("sentinel2a-msi", "{reflectance: 0.1, back_spectrum: leaf.csv, back_reflectance: 0.2}")),
            "x.yaml:4:71: materials.leaf.back_reflectance: per-band values and back_spectrum: leaf.csv at once; give one or the "
            "other");
  // A soil spectrum with a transmittance column that transmits.
  EXPECT_EQ(f.error(canopy("sentinel2a-msi", "{spectrum: leaf.csv}", "{spectrum: leaf.csv}")),
            "x.yaml:5:20: materials.soil.spectrum: a ground material transmits nothing; use kind: leaf");
}

TEST(SpectraInput, BadBandsNameTheirPlace) {
  const Folder f;
  f.file("leaf.csv", flat_leaf);
  const std::string leaf = "{spectrum: leaf.csv}";
  EXPECT_EQ(f.error(canopy("sentinel-2", leaf)),
            "x.yaml:2:8: bands: 'sentinel-2' is not a known band set (sentinel2a-msi, landsat8-oli)");
  EXPECT_EQ(f.error(canopy("{set: landsat8-oli, select: [B4, B10]}", leaf)),
            "x.yaml:2:36: bands.select: landsat8-oli has no band 'B10' (its bands: B1, B2, B3, B4, B5, B6, B7, B8, B9)");
  f.file("r.csv", "wavelength_nm,response\n600,0.5\n610,-0.1\n620,0\n");
  EXPECT_EQ(f.error(canopy("[{name: r, response: r.csv}]", leaf)),
            "x.yaml:2:29: bands[0].response: r.csv:3: response -0.1 at 610 nm is negative");
  EXPECT_EQ(f.error(canopy("[{name: r, response: r.csv, width_nm: 10}]", leaf)),
            "x.yaml:2:46: bands[0].width_nm: a band has a width (a Gaussian response) or a response file, not both");
}

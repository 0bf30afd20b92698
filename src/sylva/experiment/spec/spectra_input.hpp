#pragma once
// The spectral parts of an experiment file: `bands` (a list, a named set, a selection of one, or a regular
// grid), band response files, per-band value lists, and material spectrum files. Wavelengths in nm,
// reflectances and transmittances as fractions in [0, 1]. docs/experiment.md describes the keys.

#include <filesystem>
#include <optional>
#include <string>

#include <sylva/core/band_response.hpp>
#include <sylva/core/spectral.hpp>
#include <sylva/input/yaml_input.hpp>

namespace sylva {

// A material spectrum file (CSV: wavelength_nm,reflectance[,transmittance] after a header line; '#' lines
// and blank lines are skipped): the curves at strictly increasing wavelengths, each value in [0, 1] and
// reflectance + transmittance <= 1 at every wavelength.
struct MaterialSpectrum {
  std::string file;
  SampledCurve reflectance;
  std::optional<SampledCurve> transmittance;  // when the file has the column
};

// Throws IoError on a file that cannot be read and InputError at file:line on a bad header, a row of the
// wrong width, a value that is not a number, wavelengths not strictly increasing, a value outside [0, 1],
// or reflectance + transmittance above 1.
MaterialSpectrum read_material_spectrum(const std::filesystem::path& file);
// A band response file (CSV: wavelength_nm,response): relative response >= 0 at strictly increasing
// wavelengths; the same errors as read_material_spectrum, at file:line.
BandResponse read_response_file(const std::filesystem::path& file);

// One value per band, the band response-weighted mean of the spectrum (band_mean); throws InputError when a
// band's response reaches outside the wavelengths the spectrum covers. `what` names the curve in messages.
BandValues spectrum_band_values(const SampledCurve& spectrum, const BandSet& bands, const std::string& what);

// The top-level `bands`: a list of {name, nm, width_nm, response}, a set's name (`sentinel2a-msi`), a
// mapping {set, select}, or a grid {from, to, step, width_nm}. Errors name the file and line.
BandSet read_bands(YamlMap& top);

// m[key]: one value per band in [0, 1], or one number for every band.
BandValues read_band_values(YamlMap& m, const std::string& key, const BandSet& bands);

// One side of a material: from its spectrum file (`spectrum`, `back_spectrum`) or from its per-band lists
// (`reflectance`, `transmittance`, `back_...`); each value absent when neither gives it. A spectrum given
// together with a list of the same side is an InputError at the list's key.
struct MaterialSide {
  std::optional<BandValues> reflectance, transmittance;
  std::string reflectance_key, transmittance_key;  // the keys they came from, for messages
};
MaterialSide read_material_side(YamlMap& m, bool back, const BandSet& bands);

}  // namespace sylva

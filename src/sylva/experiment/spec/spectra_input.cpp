#include <sylva/experiment/spec/spectra_input.hpp>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <sylva/core/band_sets.hpp>
#include <sylva/core/resources.hpp>

namespace sylva {
namespace {

// A CSV file of numbers: the header's column names, then one row of numbers a line, with its line number.
struct NumericCsv {
  std::string file;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;  // 1-based, one per row
  SourceLocation at(std::size_t row) const { return {file, lines[row], 0}; }
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(trim(f));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double parse_field(const std::string& f, const std::string& column, const SourceLocation& where) {
  errno = 0;
  char* end = nullptr;
  const double v = f.empty() ? 0 : std::strtod(f.c_str(), &end);
  if (f.empty() || end != f.c_str() + f.size() || !std::isfinite(v) || errno == ERANGE)
    throw InputError(where, fmt::format("{}: '{}' is not a number", column, f));
  return v;
}

// Reads `path`: '#' and blank lines are skipped; the first other line is the header, one of `headers`.
NumericCsv read_numeric_csv(const std::filesystem::path& path, const std::vector<std::vector<std::string>>& headers) {
  NumericCsv csv;
  csv.file = path.string();
  std::stringstream text(read_text_file(path, 4.0));
  int line_no = 0;
  for (std::string line; std::getline(text, line);) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const SourceLocation where{csv.file, line_no, 0};
    std::vector<std::string> fields = split_fields(t);
    if (csv.columns.empty()) {
      bool known = false;
      for (const auto& h : headers) known = known || h == fields;
      std::vector<std::string> expected;
      for (const auto& h : headers) expected.push_back(fmt::format("{}", fmt::join(h, ",")));
      if (!known) throw InputError(where, fmt::format("the header is '{}', expected {}", t, fmt::join(expected, " or ")));
      csv.columns = std::move(fields);
      continue;
    }
    if (fields.size() != csv.columns.size())
      throw InputError(where, fmt::format("{} columns, the header has {} ({})", fields.size(), csv.columns.size(),
                                          fmt::join(csv.columns, ",")));
    std::vector<double> row;
    for (std::size_t c = 0; c < fields.size(); ++c) row.push_back(parse_field(fields[c], csv.columns[c], where));
    csv.rows.push_back(std::move(row));
    csv.lines.push_back(line_no);
  }
  if (csv.columns.empty()) throw InputError(SourceLocation{csv.file, 0, 0}, "no header line (the file is empty)");
  if (csv.rows.size() < 2)
    throw InputError(SourceLocation{csv.file, 0, 0}, fmt::format("needs at least two wavelengths, found {}", csv.rows.size()));
  return csv;
}

// Column 0 as wavelengths: positive, strictly increasing.
std::vector<double> wavelengths(const NumericCsv& csv) {
  std::vector<double> out;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const double nm = csv.rows[r][0];
    if (!(nm > 0)) throw InputError(csv.at(r), fmt::format("wavelength {} nm is not positive", nm));
    if (!out.empty() && !(nm > out.back()))
      throw InputError(csv.at(r), fmt::format("wavelength {} nm does not follow {} nm (line {}): wavelengths must increase "
                                              "strictly", nm, out.back(), csv.lines[r - 1]));
    out.push_back(nm);
  }
  return out;
}

// Column c as fractions in [0, 1].
SampledCurve fraction_curve(const NumericCsv& csv, std::size_t c, const std::vector<double>& nm) {
  SampledCurve curve{nm, {}};
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const double v = csv.rows[r][c];
    if (v < 0 || v > 1)
      throw InputError(csv.at(r), fmt::format("{} {} at {} nm is outside [0, 1]", csv.columns[c], v, nm[r]));
    curve.value.push_back(v);
  }
  return curve;
}

std::string band_names(const BandSet& bands) {
  std::string s;
  for (const Band& b : bands) s += (s.empty() ? "" : ", ") + b.name;
  return s;
}

// bands[i]: {name, nm, width_nm} or {name, nm (default: the response's centroid), response: file.csv}.
Band read_band(YamlMap& b) {
  Band band;
  band.name = b.get<std::string>("name");
  if (b.has("response")) {
    if (b.has("width_nm")) b.fail("width_nm", "a band has a width (a Gaussian response) or a response file, not both");
    try {
      band.response = read_response_file(b.resolve_path(b.get<std::string>("response")));
    } catch (const Error& e) {
      b.fail("response", e.what());
    }
    const SampledCurve& w = band.response.curve;
    const double centroid = band_mean(SampledCurve{{w.first_nm(), w.last_nm()}, {w.first_nm(), w.last_nm()}}, band.response, 0);
    band.centre_nm = b.get_number_or("nm", centroid, 1, 1e6);
    return band;
  }
  band.centre_nm = b.get_number("nm", 1, 1e6);
  if (b.has("width_nm")) band.width_nm = b.get_number("width_nm", 1e-3, 1e6);
  return band;
}

// bands: {set: NAME, select: [B2, B3, ...]}
BandSet read_band_set(YamlMap& m) {
  const std::string set = m.get<std::string>("set");
  if (!m.has("select")) {
    try {
      return named_band_set(set);
    } catch (const InputError& e) {
      m.fail("set", e.what());
    }
  }
  const YAML::Node n = m.node()["select"];
  m.mark_read("select");
  std::vector<std::string> select;
  for (std::size_t i = 0; n.IsSequence() && i < n.size(); ++i) select.push_back(n[i].IsScalar() ? n[i].Scalar() : "");
  if (select.empty()) m.fail("select", "expected a non-empty list of band names");
  try {
    named_band_set(set);  // an unknown set is named at `set`
  } catch (const InputError& e) {
    m.fail("set", e.what());
  }
  try {
    return named_band_set(set, select);
  } catch (const InputError& e) {
    m.fail("select", e.what());
  }
}

// bands: {from: 400, to: 2390, step: 10, width_nm: 10}: bands named by their centre, "400nm".
BandSet read_band_grid(YamlMap& m) {
  const double from = m.get_number("from", 1, 1e6), to = m.get_number("to", from, 1e6);
  const double step = m.get_number("step", 1e-3, 1e6);
  const std::optional<double> width = m.has("width_nm") ? std::optional(m.get_number("width_nm", 1e-3, 1e6)) : std::nullopt;
  const double count = std::floor((to - from) / step + 1e-9) + 1;
  if (count > 10000) m.fail("step", fmt::format("{:.0f} bands from {} to {} nm; at most 10000", count, from, to));
  std::vector<Band> bands;
  for (int i = 0; i < int(count); ++i) {
    const double nm = from + i * step;
    bands.push_back({fmt::format("{:g}nm", nm), nm, width, {}});
  }
  return BandSet(std::move(bands));
}

}  // namespace

MaterialSpectrum read_material_spectrum(const std::filesystem::path& file) {
  const NumericCsv csv = read_numeric_csv(file, {{"wavelength_nm", "reflectance"}, {"wavelength_nm", "reflectance", "transmittance"}});
  const std::vector<double> nm = wavelengths(csv);
  MaterialSpectrum s{csv.file, fraction_curve(csv, 1, nm), std::nullopt};
  if (csv.columns.size() < 3) return s;
  s.transmittance = fraction_curve(csv, 2, nm);
  for (std::size_t r = 0; r < nm.size(); ++r) {
    const double rho = s.reflectance.value[r], tau = s.transmittance->value[r];
    if (rho + tau > 1)
      throw InputError(csv.at(r), fmt::format("reflectance {} + transmittance {} = {} at {} nm is above 1", rho, tau, rho + tau, nm[r]));
  }
  return s;
}

BandResponse read_response_file(const std::filesystem::path& file) {
  const NumericCsv csv = read_numeric_csv(file, {{"wavelength_nm", "response"}});
  SampledCurve curve{wavelengths(csv), {}};
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const double w = csv.rows[r][1];
    if (w < 0) throw InputError(csv.at(r), fmt::format("response {} at {} nm is negative", w, curve.wavelength_nm[r]));
    curve.value.push_back(w);
  }
  try {
    return sampled_response(std::move(curve), csv.file);
  } catch (const InputError& e) {
    throw InputError(SourceLocation{csv.file, 0, 0}, e.what());
  }
}

BandValues spectrum_band_values(const SampledCurve& spectrum, const BandSet& bands, const std::string& what) {
  BandValues out(bands.size());
  for (std::size_t b = 0; b < bands.size(); ++b) {
    const ResponseSpan span = response_span(bands[b].response, bands[b].centre_nm);
    if (span.lo_nm < spectrum.first_nm() || span.hi_nm > spectrum.last_nm())
      throw InputError(fmt::format("{} covers {:g}-{:g} nm; band {} responds over {:.6g}-{:.6g} nm ({} response)", what,
                                   spectrum.first_nm(), spectrum.last_nm(), bands.label(b), span.lo_nm, span.hi_nm,
                                   response_shape_name(bands[b].response.shape)));
    out[b] = band_mean(spectrum, bands[b].response, bands[b].centre_nm);
  }
  return out;
}

BandSet read_bands(YamlMap& top) {
  if (!top.has("bands")) throw InputError(top.where(), top.key_path("bands") + " is missing");
  const YAML::Node n = top.node()["bands"];
  if (n.IsScalar()) {
    try {
      return named_band_set(top.get<std::string>("bands"));
    } catch (const InputError& e) {
      if (e.where()) throw;
      top.fail("bands", e.what());
    }
  }
  try {
    if (n.IsMap()) {
      YamlMap m = top.map("bands");
      return m.has("set") ? read_band_set(m) : read_band_grid(m);
    }
    std::vector<Band> bands;
    for (YamlMap b : top.maps("bands")) bands.push_back(read_band(b));
    if (bands.empty()) top.fail("bands", "the list of bands is empty");
    return BandSet(std::move(bands));
  } catch (const InputError& e) {
    if (e.where()) throw;
    throw InputError(top.where("bands"), e.what());
  }
}

BandValues read_band_values(YamlMap& m, const std::string& key, const BandSet& bands) {
  const bool one = m.has(key) && m.node()[key].IsScalar();
  const std::vector<double> v = one ? std::vector<double>(bands.size(), m.get_number(key, 0, 1)) : m.get_numbers(key, 0);
  if (v.size() != bands.size())
    m.fail(key, fmt::format("has {} values for {} bands ({})", v.size(), bands.size(), band_names(bands)));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] < 0 || v[i] > 1)
      throw InputError(m.where(key), fmt::format("{}[{}] = {} ({}) is outside [0, 1]", m.key_path(key), i, v[i], bands.label(i)));
  return BandValues(v);
}

MaterialSide read_material_side(YamlMap& m, bool back, const BandSet& bands) {
  const std::string prefix = back ? "back_" : "";
  const std::string spectrum = prefix + "spectrum", rho = prefix + "reflectance", tau = prefix + "transmittance";
  MaterialSide side;
  if (!m.has(spectrum)) {
    if (m.has(rho)) side.reflectance = read_band_values(m, rho, bands);
    if (m.has(tau)) side.transmittance = read_band_values(m, tau, bands);
    side.reflectance_key = rho;
    side.transmittance_key = tau;
    return side;
  }
  const std::string file = m.get<std::string>(spectrum);
  for (const std::string& list : {rho, tau})
    if (m.has(list)) m.fail(list, fmt::format("per-band values and {}: {} at once; give one or the other", spectrum, file));
  try {
    const MaterialSpectrum s = read_material_spectrum(m.resolve_path(file));
    side.reflectance = spectrum_band_values(s.reflectance, bands, s.file);
    if (s.transmittance) side.transmittance = spectrum_band_values(*s.transmittance, bands, s.file);
  } catch (const Error& e) {
    m.fail(spectrum, e.what());
  }
  side.reflectance_key = side.transmittance_key = spectrum;
  return side;
}

}  // namespace sylva

#include <sylva/models/goms_file.hpp>

#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include <sylva/core/angles.hpp>
#include <sylva/core/atomic_file.hpp>
#include <sylva/core/error.hpp>
#include <sylva/input/yaml_input.hpp>

namespace sylva {
namespace {

constexpr std::size_t max_views = 100000;

bool valid_band_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '+')) return false;
  return true;
}

// A reflectance factor in [0, 1].
double signature(YamlMap& m, const char* key) { return m.get_number(key, 0.0, 1.0); }

GomsBand read_band(YamlMap m) {
  GomsBand b;
  b.name = m.get<std::string>("name");
  if (!valid_band_name(b.name))
    m.fail("name", fmt::format("'{}' is not a band name (letters, digits, '_', '-', '.', '+')", b.name));
  b.signatures.c = signature(m, "rc");
  b.signatures.g = signature(m, "rg");
  b.signatures.z = signature(m, "rz");
  // LS92 gives one shadow signature; a shaded crown defaults to the shaded background's.
  b.signatures.t = m.has("rt") ? signature(m, "rt") : b.signatures.z;
  return b;
}

std::vector<GomsBand> read_bands(YamlMap& g) {
  if (!g.has("bands")) throw InputError(g.where(), "goms.bands is missing: give a list of {name, rc, rg, rz} mappings");
  const std::vector<YamlMap> items = g.maps("bands");
  if (items.empty()) g.fail("bands", "expected a non-empty list of {name, rc, rg, rz} mappings");
  std::vector<GomsBand> out;
  std::set<std::string> names;
  for (const YamlMap& item : items) {
    GomsBand b = read_band(item);
    if (!names.insert(b.name).second) item.fail("name", fmt::format("band '{}' is given twice", b.name));
    out.push_back(std::move(b));
  }
  return out;
}

GomsParameters read_parameters(YamlMap& g) {
  GomsParameters p;
  p.lambda_r2 = g.get_number("lambda_r2", 0.0, 1000.0);
  p.b_over_r = g.get_number("b_over_r", 0.0, 1000.0);
  if (!(p.b_over_r > 0)) g.fail("b_over_r", fmt::format("{} must be > 0", p.b_over_r));
  p.h_over_b = g.get_number("h_over_b", 1.0, 1000.0);
  p.dh_over_b = g.get_number_or("dh_over_b", 0.0, 0.0, 1000.0);
  if (p.h_over_b - 0.5 * p.dh_over_b < 1.0)
    g.fail(g.has("dh_over_b") ? "dh_over_b" : "h_over_b",
           fmt::format(
               "h_over_b {} and dh_over_b {} put the lowest crown centres at {:.6g} b: crowns would reach into the "
               "ground (need h_over_b - dh_over_b / 2 >= 1)",
               p.h_over_b, p.dh_over_b, p.h_over_b - 0.5 * p.dh_over_b));
  p.mutual_shadowing = g.get_or<bool>("mutual_shadowing", true);
  validate(p);
  return p;
}

double zenith(YamlMap& m, const char* key) {
  const double z = m.get_number(key, 0.0, 90.0);
  if (z >= 90.0) m.fail(key, fmt::format("{} deg puts the sun on the horizon: it must be below 90", z));
  return z;
}

std::vector<ViewDirection> read_views(YamlMap& v, double plane) {
  const std::vector<double> r = v.get_numbers("zenith_deg", 3);
  const double from = r[0], to = r[1], step = r[2];
  const auto bad = [&](const std::string& why) {
    v.fail("zenith_deg", fmt::format("[{}, {}, {}] (from, to, step): {}", from, to, step, why));
  };
  if (!(from > -90 && from < 90 && to > -90 && to < 90)) bad("view zeniths must lie in (-90, 90) deg");
  if (!(to >= from)) bad("'to' is below 'from'");
  if (!(step > 0)) bad("the step must be > 0 deg");
  if ((to - from) / step + 1 > double(max_views)) bad(fmt::format("more than {} view directions", max_views));
  return plane_sweep(plane, from, to, step);
}

GomsSweep read_sweep(const std::string& text, const std::string& name) {
  YamlMap top = YamlMap::load_string(text, name);  // YAML syntax errors with their line and column
  GomsSweep s;
  YamlMap sun = top.map("sun");
  s.sun_zenith_deg = zenith(sun, "zenith_deg");
  s.sun_azimuth_deg = sun.get_number("azimuth_deg", 0.0, 360.0);
  YamlMap view = top.map("view");
  s.plane_azimuth_deg = view.get_number_or("plane_azimuth_deg", s.sun_azimuth_deg, 0.0, 360.0);
  s.views = read_views(view, s.plane_azimuth_deg);
  YamlMap g = top.map("goms");
  s.parameters = read_parameters(g);
  s.bands = read_bands(g);
  top.finish();
  return s;
}

}  // namespace

GomsSweep load_goms_string(const std::string& text, const std::string& name) { return read_sweep(text, name); }

GomsSweep load_goms_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw IoError(fmt::format("cannot open '{}'", file.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return read_sweep(ss.str(), file.string());
}

std::vector<GomsRow> run_goms(const GomsSweep& sweep) {
  const Vec3 sun = direction_from_angles(radians(sweep.sun_zenith_deg), radians(sweep.sun_azimuth_deg));
  std::vector<Vec3> views;
  for (const ViewDirection& v : sweep.views) views.push_back(v.direction());
  const std::vector<GomsProportions> k = goms_proportions(sweep.parameters, sun, views);
  std::vector<GomsRow> rows;
  for (const GomsBand& band : sweep.bands)
    for (std::size_t i = 0; i < views.size(); ++i)
      rows.push_back(
          {band.name, sweep.views[i].vza_deg, sweep.views[i].vaa_deg, k[i], goms_brf(k[i], band.signatures)});
  return rows;
}

void write_goms_csv(std::span<const GomsRow> rows, const std::filesystem::path& file) {
  AtomicFile out(file);
  std::ostream& os = out.stream();
  os << "band,vza_deg,vaa_deg,kc,kt,kg,kz,brf\n";
  for (const GomsRow& r : rows)
    os << fmt::format("{},{:.10g},{:.10g},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", r.band, r.vza_deg, r.vaa_deg, r.k.kc,
                      r.k.kt, r.k.kg, r.k.kz, r.brf);
  out.commit();
}

}  // namespace sylva

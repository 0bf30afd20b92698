#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <regex>
#include <string_view>
#include <sylva/core/error.hpp>
#include <sylva/report/sweep_page.hpp>

namespace sylva {
namespace {

bool as_number(const std::string& s, double& x) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  const auto [end, ec] = std::from_chars(first, last, x);
  return ec == std::errc() && end == last && first != last && std::isfinite(x);
}

// The values as positions on an axis: all distinct finite numbers, or none.
std::vector<double> positions(const std::vector<std::string>& values) {
  std::vector<double> x(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!as_number(values[i], x[i])) return {};
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return {};
  return x;
}

SweepAxisView axis_view(const SweepDimension& d) {
  SweepAxisView a;
  a.name = d.name;
  a.keys = d.keys;
  for (std::size_t k = 0; k < d.keys.size() && a.x.empty(); ++k) {
    a.x = positions(d.values[k]);
    if (!a.x.empty()) a.x_key = d.keys[k];
  }
  for (std::size_t i = 0; i < d.size(); ++i) {
    std::string v;
    for (std::size_t k = 0; k < d.keys.size(); ++k) v += (k ? ", " : "") + d.values[k][i];
    a.value_labels.push_back(v);
  }
  std::string keys;
  for (const std::string& k : d.keys) keys += (keys.empty() ? "" : ", ") + k;
  const std::string unit = a.x_key.empty() ? "" : swept_key_unit(a.x_key);
  a.label = unit.empty() ? keys : fmt::format("{} ({})", keys, d.keys.size() > 1 ? a.x_key + " in " + unit : unit);
  return a;
}

}  // namespace

std::string swept_key_unit(const std::string& key) {
  std::string last = key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1);
  last = last.substr(0, last.find('['));
  // The keys of docs/experiment.md that take a number with a unit.
  const auto in = [&](std::initializer_list<std::string_view> names) {
    return std::find(names.begin(), names.end(), last) != names.end();
  };
  if (in({"zenith", "azimuth", "max_zenith", "zenith_step", "azimuth_step", "fov"}) ||
      (last.size() > 4 && last.ends_with("_deg")))
    return "degrees";
  if (last == "lai") return "m\u00b2/m\u00b2";
  if (in({"height", "size", "facet", "z", "radius", "spacing", "element_size"}) ||
      (last.size() > 2 && last.ends_with("_m")))
    return "m";
  if (last == "nm") return "nm";
  return "";
}

SweepPage make_sweep_page(const RunFolder& folder) {
  if (!folder.sweep) throw InternalError(fmt::format("'{}' holds no sweep", folder.dir.string()));
  SweepPage p;
  for (const SweepDimension& d : folder.sweep->dimensions) p.axes.push_back(axis_view(d));
  const auto energy = folder.tables.find("energy");
  if (energy == folder.tables.end()) return p;
  std::vector<std::string> components;
  for (const std::string& c : energy->second.columns)
    if (c.starts_with("absorbed_") && !c.ends_with("_stderr")) components.push_back(c.substr(9));
  // run.json does not name the ground's component: the file's default ("soil"), else one named for it
  // (soil, ground, floor).
  static const std::regex ground_name("soil|ground|floor", std::regex::icase);
  if (std::find(components.begin(), components.end(), "soil") != components.end())
    p.ground = "soil";
  else if (const auto g = std::find_if(components.begin(), components.end(),
                                       [](const std::string& c) { return std::regex_search(c, ground_name); });
           g != components.end())
    p.ground = *g;
  for (const std::string& c : components)
    if (c != p.ground) p.canopy.push_back(c);
  return p;
}

}  // namespace sylva

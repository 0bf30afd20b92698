#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <nlohmann/json.hpp>
#include <sylva/core/error.hpp>
#include <sylva/report/sweep_folder.hpp>

namespace sylva {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::json;

// A value of an axis as run.json holds it: the YAML text, or a number or list written as JSON.
std::string value_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

bool as_number(const std::string& s, double& x) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

// A cell holds the value as the sweep wrote it; "1.0" and "1" are taken as one number too.
bool same_value(const std::string& cell, const std::string& value) {
  double a = 0, b = 0;
  return cell == value || (as_number(cell, a) && as_number(value, b) && a == b);
}

std::string listed(const std::vector<std::string>& values) {
  constexpr std::size_t shown = 8;
  std::vector<std::string> v(values.begin(), values.begin() + std::min(values.size(), shown));
  return fmt::format("{}{}", fmt::join(v, ", "),
                     values.size() > shown ? fmt::format(", ... ({} in all)", values.size()) : "");
}

// The axis entries of run.json's sweep: key, values and dimension of each.
struct Axis {
  std::string key, dimension;
  std::vector<std::string> values;
};

std::vector<Axis> axes_of(const fs::path& path, const json& sweep) {
  if (!sweep.is_object() || !sweep.contains("axes") || !sweep["axes"].is_array() || sweep["axes"].empty())
    throw InputError(fmt::format("{}: sweep.axes is missing or empty (a list of {{key, values}})", path.string()));
  std::vector<Axis> axes;
  for (std::size_t i = 0; i < sweep["axes"].size(); ++i) {
    const json& a = sweep["axes"][i];
    const std::string where = fmt::format("{}: sweep.axes[{}]", path.string(), i);
    if (!a.is_object() || !a.contains("key") || !a["key"].is_string() || a["key"].get<std::string>().empty())
      throw InputError(where + " has no key");
    Axis axis{a["key"].get<std::string>(), {}, {}};
    if (!a.contains("values") || !a["values"].is_array() || a["values"].empty())
      throw InputError(fmt::format("{} ('{}') has no values", where, axis.key));
    for (const json& v : a["values"]) axis.values.push_back(value_text(v));
    if (a.contains("dimension") && !a["dimension"].is_null()) {
      if (!a["dimension"].is_string() || a["dimension"].get<std::string>().empty())
        throw InputError(
            fmt::format("{} ('{}'): dimension = {} is not a name", where, axis.key, a["dimension"].dump()));
      axis.dimension = a["dimension"].get<std::string>();
    }
    for (const Axis& b : axes)
      if (b.key == axis.key) throw InputError(fmt::format("{}: the key '{}' is swept twice", where, axis.key));
    axes.push_back(std::move(axis));
  }
  return axes;
}

}  // namespace

SweepFolder read_sweep_axes(const fs::path& path, const std::string& text) {
  const json j = json::parse(text);  // read_run_folder has checked it parses
  const json& sweep = j["sweep"];
  SweepFolder f;
  for (Axis& a : axes_of(path, sweep)) {
    f.keys.push_back(a.key);
    const std::string name = a.dimension.empty() ? a.key : a.dimension;
    auto d =
        std::find_if(f.dimensions.begin(), f.dimensions.end(), [&](const SweepDimension& x) { return x.name == name; });
    if (d == f.dimensions.end()) {
      f.dimensions.push_back({name, {}, {}});
      d = f.dimensions.end() - 1;
    } else if (d->size() != a.values.size()) {
      throw InputError(
          fmt::format("{}: the keys '{}' ({} values) and '{}' ({} values) vary together (dimension '{}') "
                      "but have different numbers of values",
                      path.string(), d->keys.front(), d->size(), a.key, a.values.size(), name));
    }
    d->keys.push_back(a.key);
    d->values.push_back(std::move(a.values));
  }
  f.combinations = 1;
  for (const SweepDimension& d : f.dimensions) f.combinations *= d.size();
  if (sweep.contains("runs")) {
    const json& runs = sweep["runs"];
    if (!runs.is_number_unsigned() || runs.get<std::size_t>() != f.combinations) {
      std::vector<std::string> sizes;
      for (const SweepDimension& d : f.dimensions) sizes.push_back(std::to_string(d.size()));
      throw InputError(fmt::format("{}: sweep.runs = {}, but its axes make {} combinations ({})", path.string(),
                                   runs.dump(), f.combinations, fmt::join(sizes, " x ")));
    }
  }
  return f;
}

void check_sweep_header(const SweepFolder& sweep, const CsvTable& t, std::string_view first_column) {
  const auto header = [&](std::string msg) {
    return InputError(SourceLocation{t.path.string(), 1, 0}, std::move(msg));
  };
  const std::size_t n = sweep.keys.size();
  for (std::size_t c = 0; c < n; ++c)
    if (c >= t.columns.size() || t.columns[c] != sweep.keys[c])
      throw header(
          fmt::format("column {} is '{}' where run.json's sweep has the key '{}' (a sweep's table starts with "
                      "one column per swept key, in run.json's order: {})",
                      c + 1, c < t.columns.size() ? t.columns[c] : "", sweep.keys[c], fmt::join(sweep.keys, ",")));
  if (t.columns.size() <= n || t.columns[n] != first_column)
    throw header(
        fmt::format("column {} is '{}' where '{}' follows run.json's {} swept keys (is it a swept key that "
                    "run.json does not list?)",
                    n + 1, n < t.columns.size() ? t.columns[n] : "", first_column, n));
}

void locate_sweep_rows(SweepFolder& sweep, const std::string& stem, const CsvTable& t) {
  std::vector<std::vector<std::uint32_t>>& coords = sweep.coordinates[stem];
  coords.assign(t.cells.size(), std::vector<std::uint32_t>(sweep.dimensions.size(), 0));
  for (std::size_t r = 0; r < t.cells.size(); ++r) {
    const SourceLocation at{t.path.string(), t.lines[r], 0};
    for (std::size_t d = 0; d < sweep.dimensions.size(); ++d) {
      const SweepDimension& dim = sweep.dimensions[d];
      const auto cell = [&](std::size_t k) -> const std::string& { return t.cells[r][t.column(dim.keys[k])]; };
      // The value index where the first `keys` keys hold the row's values.
      const auto find = [&](std::size_t keys) {
        std::size_t i = 0;
        for (; i < dim.size(); ++i) {
          std::size_t k = 0;
          while (k < keys && same_value(cell(k), dim.values[k][i])) ++k;
          if (k == keys) break;
        }
        return i;
      };
      if (find(1) == dim.size())
        throw InputError(at, fmt::format("column '{}' = '{}' is not one of its values in run.json ({})", dim.keys[0],
                                         cell(0), listed(dim.values[0])));
      for (std::size_t k = 1; k < dim.keys.size(); ++k)
        if (find(k + 1) == dim.size())
          throw InputError(at, fmt::format("column '{}' = '{}' does not go with '{}' = '{}': they vary together "
                                           "(dimension '{}') and run.json pairs '{}' with '{}'",
                                           dim.keys[k], cell(k), dim.keys[0], cell(0), dim.name, dim.values[0][find(1)],
                                           dim.values[k][find(1)]));
      const std::size_t i = find(dim.keys.size());
      coords[r][d] = std::uint32_t(i);
    }
  }
}

}  // namespace sylva

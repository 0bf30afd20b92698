#include <sylva/input/options_input.hpp>

#include <cmath>

#include <fmt/format.h>

namespace sylva {

double read_option(YamlMap& m, const OptionInfo& row) {
  const std::string key(row.key);
  if (row.kind == OptionKind::boolean) return m.get<bool>(key) ? 1 : 0;
  if (row.kind == OptionKind::choice || !row.keywords.empty()) {
    const YAML::Node n = m.node()[key];
    const std::string text = n.IsScalar() ? n.Scalar() : std::string();
    for (const OptionKeyword& k : row.keywords)
      if (text == k.name) {
        m.mark_read(key);
        return k.value;
      }
    if (row.kind == OptionKind::choice) {
      const std::string name = m.get<std::string>(key);
      for (std::size_t i = 0; i < row.choices.size(); ++i)
        if (name == row.choices[i]) return double(i);
      m.fail(key, fmt::format("'{}' is not one of {}", name, row.range_text()));
    }
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v))
      m.fail(key, fmt::format("expected {}, found '{}'", row.range_text(), text.empty() ? "a list or mapping" : text));
  }
  const double v = m.get<double>(key);
  if (v < row.lo || v > row.hi || (row.open_hi && v == row.hi)) m.fail(key, fmt::format("{} is outside {}", v, row.range_text()));
  if (row.kind == OptionKind::integer && v != std::floor(v)) m.fail(key, fmt::format("{} is not a whole number", v));
  return v;
}

}  // namespace sylva

#include <sylva/core/options.hpp>

#include <fmt/format.h>

namespace sylva {

bool OptionInfo::accepts(double v) const {
  for (const OptionKeyword& k : keywords)
    if (v == k.value) return true;
  switch (kind) {
    case OptionKind::boolean: return v == 0 || v == 1;
    case OptionKind::choice: return v >= 0 && v < double(choices.size()) && v == std::floor(v);
    case OptionKind::integer: return v >= lo && v <= hi && v == std::floor(v);
    case OptionKind::real: return v >= lo && (open_hi ? v < hi : v <= hi);
  }
  return false;
}

std::string OptionInfo::format(double v) const {
  for (const OptionKeyword& k : keywords)
    if (v == k.value) return std::string(k.name);
  if (kind == OptionKind::boolean) return v != 0 ? "true" : "false";
  if (kind == OptionKind::choice && v >= 0 && v < double(choices.size())) return std::string(choices[std::size_t(v)]);
  return fmt::format("{}", v);
}

std::string OptionInfo::range_text() const {
  std::string named;
  for (const OptionKeyword& k : keywords) named += fmt::format("{}{}", named.empty() ? "" : ", ", k.name);
  switch (kind) {
    case OptionKind::boolean: return "true, false";
    case OptionKind::choice: {
      std::string s;
      for (std::string_view c : choices) s += fmt::format("{}{}", s.empty() ? "" : ", ", c);
      return s;
    }
    case OptionKind::integer:
    case OptionKind::real: break;
  }
  const std::string range = fmt::format("[{}, {}{}", lo, hi, open_hi ? ")" : "]");
  return named.empty() ? range : named + " or " + range;
}

std::string options_markdown(const std::vector<OptionRow>& rows, std::string_view section) {
  std::string s = "| key | default | accepted | unit | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const OptionRow& r : rows)
    s += fmt::format("| `{}.{}` | {} | {} | {} | {} |\n", section, r.key, r.default_value, r.range, r.unit.empty() ? "-" : r.unit,
                     r.doc);
  return s;
}

}  // namespace sylva

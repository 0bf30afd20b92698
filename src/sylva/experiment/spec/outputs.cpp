#include <sylva/experiment/spec/outputs.hpp>

#include <algorithm>
#include <array>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <sylva/formats/outputs.hpp>

namespace sylva {
namespace {

constexpr std::string_view k_default = "default", k_all = "all";

// Whether the files a selection names have one row or face per patch (formats/outputs.hpp).
bool per_patch(std::string_view selection) {
  for (const OutputFormat& f : output_formats())
    if (f.selection == selection && f.per_patch) return true;
  return false;
}

std::string accepted() {
  return fmt::format("{}, {}, {}", fmt::join(output_names(), ", "), k_default, k_all);
}

}  // namespace

const std::vector<std::string>& output_names() {
  static const std::vector<std::string> names = output_selections();
  return names;
}

OutputSelection parse_output_selection(std::vector<std::string> names, const SourceLocation& where) {
  if (names.empty()) throw InputError(where, fmt::format("outputs: the list is empty (names: {})", accepted()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    if (n != k_all && n != k_default && std::find(output_names().begin(), output_names().end(), n) == output_names().end())
      throw InputError(where, fmt::format("outputs[{}] = '{}' is not an output (names: {})", i, n, accepted()));
  }
  return {std::move(names)};
}

OutputSelection parse_output_flag(const std::string& list) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    std::string item = list.substr(start, comma - start);
    item.erase(0, item.find_first_not_of(" \t"));
    item.erase(item.find_last_not_of(" \t") + 1);
    if (!item.empty()) names.push_back(item);
    start = comma + 1;
  }
  return parse_output_selection(std::move(names), SourceLocation{"--outputs"});
}

std::string output_of(std::string_view file) {
  const OutputFormat* f = format_of_file(file);
  return f ? std::string(f->selection) : std::string(file);
}

OutputPlan::OutputPlan(const OutputSelection& selection, std::size_t patches) {
  const auto asked = [&](std::string_view n) {
    return std::find(selection.names.begin(), selection.names.end(), n) != selection.names.end();
  };
  const bool all = asked(k_all), by_default = selection.names.empty() || asked(k_default);
  const bool large = patches > per_patch_output_limit;
  std::vector<std::string> left_out;
  for (const std::string& n : output_names()) {
    if (all || asked(n)) m_chosen.emplace_back(n);
    else if (by_default && !(large && per_patch(n))) m_chosen.emplace_back(n);
    else if (by_default) left_out.emplace_back(n);
  }
  if (left_out.empty()) return;
  const std::string files = fmt::format("{}", fmt::join(left_out, " and "));
  m_skipped.push_back(fmt::format("{} not written: {} patches, above {} (ask for them with `outputs: [default, {}]` or "
                                  "--outputs default,{})",
                                  files, patches, per_patch_output_limit, fmt::join(left_out, ", "),
                                  fmt::join(left_out, ",")));
}

bool OutputPlan::has(std::string_view name) const {
  return std::find(m_chosen.begin(), m_chosen.end(), name) != m_chosen.end();
}

}  // namespace sylva

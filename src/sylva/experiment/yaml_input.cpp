#include <sylva/experiment/yaml_input.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include <sylva/core/resources.hpp>

namespace sylva {
namespace {
SourceLocation location(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}
std::string show(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}
}  // namespace

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : m_node(std::move(node)), m_file(std::move(file)), m_path(std::move(path)) {
  if (!m_node.IsMap())
    throw InputError(location(m_file, m_node.Mark()),
                     fmt::format("{} must be a mapping of keys to values, found {}", m_path.empty() ? "the file" : m_path, show(m_node)));
}

YamlMap YamlMap::load_string(const std::string& text, const std::string& name) {
  try {
    return YamlMap(YAML::Load(text), name, "");
  } catch (const YAML::ParserException& e) {
    throw InputError(location(name, e.mark), "YAML syntax: " + e.msg);
  }
}

YamlMap YamlMap::load_file(const std::filesystem::path& file) {
  return load_string(read_text_file(file, 16.0), file.string());  // the YAML tree takes many times the text
}

bool YamlMap::has(const std::string& key) const { return bool(m_node[key]); }

YAML::Node YamlMap::value(const std::string& key) {
  YAML::Node n = m_node[key];
  if (!n) throw InputError(where(), fmt::format("{} is missing", key_path(key)));
  m_used.insert(key);
  return n;
}

SourceLocation YamlMap::where() const { return location(m_file, m_node.Mark()); }
SourceLocation YamlMap::where(const std::string& key) const {
  const YAML::Node n = m_node[key];
  return n ? location(m_file, n.Mark()) : where();
}

void YamlMap::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key), fmt::format("{}: {}", key_path(key), message));
}

template <> std::string YamlMap::get<std::string>(const std::string& key) {
  const YAML::Node n = value(key);
  if (!n.IsScalar()) fail(key, fmt::format("expected a text value, found {}", show(n)));
  return n.Scalar();
}

template <> double YamlMap::get<double>(const std::string& key) {
  const YAML::Node n = value(key);
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) fail(key, fmt::format("expected a number, found {}", show(n)));
  if (!std::isfinite(v)) fail(key, fmt::format("{} is not a finite number", n.Scalar()));
  return v;
}

template <> long long YamlMap::get<long long>(const std::string& key) {
  const YAML::Node n = value(key);
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v))
    fail(key, fmt::format("expected a whole number, found {}", show(n)));
  return v;
}

template <> bool YamlMap::get<bool>(const std::string& key) {
  const YAML::Node n = value(key);
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, fmt::format("expected true or false, found {}", show(n)));
  return v;
}

double YamlMap::get_number(const std::string& key, double lo, double hi) {
  const double v = get<double>(key);
  if (v < lo || v > hi) fail(key, fmt::format("{} is outside [{}, {}]", v, lo, hi));
  return v;
}

std::vector<double> YamlMap::get_numbers(const std::string& key, std::size_t count) {
  const YAML::Node n = value(key);
  if (!n.IsSequence()) fail(key, fmt::format("expected a list of numbers, found {}", show(n)));
  if (count && n.size() != count) fail(key, fmt::format("expected {} numbers, found {}", count, n.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v))
      throw InputError(location(m_file, n[i].Mark()),
                       fmt::format("{}[{}]: expected a number, found {}", key_path(key), i, show(n[i])));
    out.push_back(v);
  }
  return out;
}

YamlMap YamlMap::map(const std::string& key) {
  const YAML::Node n = value(key);
  if (!n.IsMap()) fail(key, fmt::format("expected a mapping, found {}", show(n)));
  return YamlMap(n, m_file, key_path(key));
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) {
  const YAML::Node n = value(key);
  if (!n.IsSequence()) fail(key, fmt::format("expected a list of mappings, found {}", show(n)));
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap())
      throw InputError(location(m_file, n[i].Mark()), fmt::format("{}[{}]: expected a mapping, found {}", key_path(key), i, show(n[i])));
    out.emplace_back(n[i], m_file, fmt::format("{}[{}]", key_path(key), i));
  }
  return out;
}

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : m_node) out.push_back(kv.first.Scalar());
  return out;
}

void YamlMap::finish(std::initializer_list<const char*> known) const {
  for (const auto& kv : m_node) {
    const std::string k = kv.first.Scalar();
    if (m_used.count(k)) continue;
    std::string list;
    for (const char* s : known) list += (list.empty() ? "" : ", ") + std::string(s);
    throw InputError(location(m_file, kv.first.Mark()),
                     fmt::format("unknown key '{}' in {} (known keys: {})", key_path(k), m_path.empty() ? "the file" : m_path, list));
  }
}

std::filesystem::path YamlMap::resolve_path(const std::string& value) const {
  std::filesystem::path p(value);
  if (p.is_absolute()) return p;
  return std::filesystem::path(m_file).parent_path() / p;
}

}  // namespace sylva

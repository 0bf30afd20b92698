#include <sylva/input/yaml_input.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include <sylva/core/resources.hpp>

namespace sylva {

namespace input_detail {

// What the code did with the keys of one mapping of the document.
struct Record {
  YAML::Node node;
  std::size_t parent;                   // index of the enclosing mapping's record (itself for a root)
  std::string file, path;
  std::vector<std::string> looked_up;   // in the order the code asked, without repeats
  std::vector<std::string> read;
  bool reported = false;                // its unread keys were reported by a finish()
};

struct Document {
  std::vector<Record> records;
  std::vector<ReadLog*> logs;  // the open ReadScopes' logs
  std::multimap<int, std::size_t> by_position;  // a node's source position -> its records

  // The record of a mapping node, made when the node is first opened; a node opened twice (read_lad
  // opens a key after testing it) keeps one record.
  std::size_t record(const YAML::Node& node, std::size_t parent, const std::string& file, const std::string& path) {
    const int pos = node.Mark().pos;
    const auto [lo, hi] = by_position.equal_range(pos);
    for (auto it = lo; it != hi; ++it)
      if (records[it->second].node.is(node)) return it->second;
    const std::size_t i = records.size();
    records.push_back({node, parent == no_parent ? i : parent, file, path, {}, {}, false});
    by_position.emplace(pos, i);
    return i;
  }
  static constexpr std::size_t no_parent = std::size_t(-1);
};

namespace {
void add_once(std::vector<std::string>& v, const std::string& key) {
  if (std::find(v.begin(), v.end(), key) == v.end()) v.push_back(key);
}
}  // namespace

}  // namespace input_detail

namespace {

using input_detail::Document;
using input_detail::Record;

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

// Edit distance, for "did you mean" on a misspelt key.
std::size_t distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// "unknown key 'scene.tyle' in scene (did you mean 'tile'? known keys: tile, ...)"
std::string unknown_key_message(const Record& r, const std::string& key) {
  const std::string where = r.path.empty() ? "the file" : r.path;
  const std::string full = r.path.empty() ? key : r.path + "." + key;
  std::string hint;
  std::size_t best = std::max<std::size_t>(1, key.size() / 4) + 1;
  for (const std::string& k : r.looked_up)
    if (const std::size_t d = distance(key, k); d < best && d < key.size()) {
      best = d;
      hint = fmt::format("did you mean '{}'? ", k);
    }
  std::string known;
  for (const std::string& k : r.looked_up) known += (known.empty() ? "" : ", ") + k;
  return fmt::format("unknown key '{}' in {} ({}known keys: {})", full, where, hint, known.empty() ? "none" : known);
}

// Whether record i lies at or below record top.
bool within(const Document& d, std::size_t i, std::size_t top) {
  for (;;) {
    if (i == top) return true;
    const std::size_t p = d.records[i].parent;
    if (p == i) return false;
    i = p;
  }
}

}  // namespace

YamlMap::YamlMap(std::shared_ptr<Document> doc, std::size_t parent, YAML::Node node, std::string file, std::string path,
                 std::vector<input_detail::PathStep> steps)
    : m_doc(std::move(doc)), m_node(std::move(node)), m_file(std::move(file)), m_path(std::move(path)), m_steps(std::move(steps)) {
  if (!m_node.IsMap())
    throw InputError(location(m_file, m_node.Mark()), fmt::format("{} must be a mapping of keys to values, found {}",
                                                                  m_path.empty() ? "the file" : m_path, show(m_node)));
  m_record = m_doc->record(m_node, parent, m_file, m_path);
}

YamlMap YamlMap::from_node(YAML::Node node, const std::string& file, const std::string& path) {
  return YamlMap(std::make_shared<Document>(), Document::no_parent, std::move(node), file, path, {});
}

YamlMap YamlMap::load_string(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(location(name, e.mark), "YAML syntax: " + e.msg);
  }
  return from_node(root, name);
}

YamlMap YamlMap::load_file(const std::filesystem::path& file) {
  return load_string(read_text_file(file, 16.0), file.string());  // the YAML tree takes many times the text
}

void YamlMap::log_read(const std::string& key, const YAML::Node& value) const {
  if (m_doc->logs.empty()) return;
  std::vector<input_detail::PathStep> path = m_steps;
  if (!key.empty()) path.push_back({key, 0, false});
  for (ReadLog* log : m_doc->logs) log->m_entries.push_back({path, value});
}

bool YamlMap::has(const std::string& key) const {
  input_detail::add_once(m_doc->records[m_record].looked_up, key);
  const YAML::Node n = m_node[key];
  log_read(key, n);
  return bool(n);
}

void YamlMap::mark_read(const std::string& key) {
  Record& r = m_doc->records[m_record];
  input_detail::add_once(r.looked_up, key);
  input_detail::add_once(r.read, key);
  log_read(key, std::as_const(m_node)[key]);
}

YAML::Node YamlMap::value(const std::string& key) {
  YAML::Node n = m_node[key];
  input_detail::add_once(m_doc->records[m_record].looked_up, key);
  log_read(key, n);
  if (!n) throw InputError(where(), fmt::format("{} is missing", key_path(key)));
  mark_read(key);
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
  for (ReadLog* log : m_doc->logs) log->m_entries.back().range = std::pair{lo, hi};  // get() logged it last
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
  std::vector<input_detail::PathStep> steps = m_steps;
  steps.push_back({key, 0, false});
  return YamlMap(m_doc, m_record, n, m_file, key_path(key), std::move(steps));
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) {
  const YAML::Node n = value(key);
  if (!n.IsSequence()) fail(key, fmt::format("expected a list of mappings, found {}", show(n)));
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap())
      throw InputError(location(m_file, n[i].Mark()), fmt::format("{}[{}]: expected a mapping, found {}", key_path(key), i, show(n[i])));
    std::vector<input_detail::PathStep> steps = m_steps;
    steps.push_back({key, 0, false});
    steps.push_back({"", i, true});
    out.push_back(YamlMap(m_doc, m_record, n[i], m_file, fmt::format("{}[{}]", key_path(key), i), std::move(steps)));
  }
  return out;
}

std::vector<std::string> YamlMap::keys() const {
  log_read("", m_node);
  std::vector<std::string> out;
  for (const auto& kv : m_node) out.push_back(kv.first.Scalar());
  return out;
}

void YamlMap::collect_unread(std::vector<std::pair<SourceLocation, std::string>>& out) const {
  for (std::size_t i = 0; i < m_doc->records.size(); ++i) {
    Record& r = m_doc->records[i];
    if (r.reported || !within(*m_doc, i, m_record)) continue;
    r.reported = true;
    for (const auto& kv : r.node) {
      const std::string k = kv.first.Scalar();
      if (std::find(r.read.begin(), r.read.end(), k) == r.read.end())
        out.emplace_back(location(r.file, kv.first.Mark()), unknown_key_message(r, k));
    }
  }
}

void YamlMap::finish() const { finish_all({*this}); }

void YamlMap::finish_all(const std::vector<YamlMap>& maps) {
  std::vector<std::pair<SourceLocation, std::string>> unread;
  for (const YamlMap& m : maps) m.collect_unread(unread);
  if (unread.empty()) return;
  std::stable_sort(unread.begin(), unread.end(), [](const auto& a, const auto& b) {
    return std::tuple{a.first.file, a.first.line, a.first.column} < std::tuple{b.first.file, b.first.line, b.first.column};
  });
  std::string message = unread[0].second;
  for (std::size_t i = 1; i < unread.size(); ++i)
    message.append("\n").append(unread[i].first.to_string()).append(": ").append(unread[i].second);
  throw InputError(unread[0].first, message);
}

namespace {

// Two YAML trees with the same structure and the same scalar texts.
bool same_tree(const YAML::Node& a, const YAML::Node& b) {
  if (!a.IsDefined() || !b.IsDefined()) return a.IsDefined() == b.IsDefined();
  if (a.Type() != b.Type()) return false;
  switch (a.Type()) {
    case YAML::NodeType::Scalar: return a.Scalar() == b.Scalar();
    case YAML::NodeType::Sequence:
      if (a.size() != b.size()) return false;
      for (std::size_t i = 0; i < a.size(); ++i)
        if (!same_tree(a[i], b[i])) return false;
      return true;
    case YAML::NodeType::Map:
      if (a.size() != b.size()) return false;
      for (const auto& kv : a) {
        const YAML::Node other = b[kv.first.Scalar()];
        if (!other.IsDefined() || !same_tree(kv.second, other)) return false;
      }
      return true;
    default: return true;  // null (and undefined, handled above)
  }
}

// The node at `path` below `root`, or an undefined node where a step is missing.
YAML::Node at_path(const YAML::Node& root, const std::vector<input_detail::PathStep>& path) {
  YAML::Node n;
  n.reset(root);
  for (const input_detail::PathStep& s : path) {
    const YAML::Node& here = n;  // const: looking a key up adds nothing
    const bool fits = s.is_index ? (here.IsSequence() && s.index < here.size()) : here.IsMap();
    if (!fits) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node next = s.is_index ? here[s.index] : here[s.key];  // a missing key: not valid, not defined
    if (!next.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    n.reset(next);
  }
  return n;
}

}  // namespace

bool ReadLog::same_in(const YAML::Node& root) const {
  for (const Entry& e : m_entries)
    if (!same_tree(e.value, at_path(root, e.path))) return false;
  return true;
}

void ReadLog::check_ranges(const YAML::Node& root, const std::string& file) const {
  for (const Entry& e : m_entries) {
    if (!e.range) continue;
    const YAML::Node n = at_path(root, e.path);
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) continue;  // reading it names what it is instead
    if (v >= e.range->first && v <= e.range->second) continue;
    std::string path;
    for (const input_detail::PathStep& s : e.path) path += s.is_index ? fmt::format("[{}]", s.index) : (path.empty() ? "" : ".") + s.key;
    throw InputError(location(file, n.Mark()), fmt::format("{}: {} is outside [{}, {}]", path, v, e.range->first, e.range->second));
  }
}

ReadScope::ReadScope(const YamlMap& map, ReadLog& log) : m_doc(map.m_doc), m_log(&log) { m_doc->logs.push_back(m_log); }

ReadScope::~ReadScope() { std::erase(m_doc->logs, m_log); }

std::filesystem::path YamlMap::resolve_path(const std::string& value) const {
  std::filesystem::path p(value);
  if (p.is_absolute()) return p;
  return std::filesystem::path(m_file).parent_path() / p;
}

}  // namespace sylva

#include <sylva/experiment/run/sweep_plan.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/input/yaml_input.hpp>

namespace sylva {
namespace {

// One step of a swept key path: `plants` or `plants[0]` (a key, then an entry of the list it holds).
struct KeyStep {
  std::string key;
  std::optional<std::size_t> index;
};

std::vector<KeyStep> key_steps(const std::string& path) {
  std::vector<KeyStep> steps;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) {
    KeyStep s;
    const std::size_t open = p.find('[');
    s.key = p.substr(0, open);
    if (open != std::string::npos) {
      const std::string inside = p.substr(open + 1, p.size() - open - 2);
      if (p.back() != ']' || inside.empty() || inside.find_first_not_of("0123456789") != std::string::npos)
        throw InputError(fmt::format("'{}' is not a key or key[index]", p));
      s.index = std::stoul(inside);
    }
    steps.push_back(std::move(s));
  }
  return steps;
}

// A node parsed from YAML text as if it stood at `mark` of the file, so that an error in it names that
// place (yaml-cpp gives no way to set a node's mark).
YAML::Node node_at(const std::string& yaml, const YAML::Mark& mark) {
  if (mark.is_null()) return YAML::Load(yaml);
  return YAML::Load(std::string(std::size_t(mark.line), '\n') + std::string(std::size_t(mark.column), ' ') + yaml);
}

// Sets a key path of a YAML document (`sun.zenith`, `scene.plants[0].lai`) to a value, creating missing
// mappings (their keys placed at `key_mark`); a list entry must exist. Whether it can depends on the path
// alone, not on the value.
void set_path(YAML::Node root, const std::string& path, const YAML::Node& value, const YAML::Mark& key_mark) {
  YAML::Node n;
  n.reset(root);
  const std::vector<KeyStep> steps = key_steps(path);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const KeyStep& s = steps[i];
    if (n.IsDefined() && !n.IsMap() && !n.IsNull())
      throw InputError(fmt::format("'{}' is not a mapping", i ? steps[i - 1].key : s.key));
    const bool last = i + 1 == steps.size();
    const YAML::Node& cn = n;
    if (!cn[s.key]) n[node_at(s.key, key_mark)] = s.index || !last ? YAML::Node() : value;
    if (last && !s.index) {
      n[s.key] = value;
      return;
    }
    YAML::Node next = n[s.key];
    if (s.index) {
      if (!next.IsSequence()) throw InputError(fmt::format("'{}' is not a list", s.key));
      if (*s.index >= next.size())
        throw InputError(fmt::format("{}[{}] is past the end of a list of {}", s.key, *s.index, next.size()));
      if (last) {
        next[*s.index] = value;
        return;
      }
      YAML::Node entry = next[*s.index];
      n.reset(entry);
      continue;
    }
    n.reset(next);
  }
}

std::string flow_text(const YAML::Node& n) {
  YAML::Emitter flow;
  flow << YAML::Flow << n;
  return flow.c_str();
}

// One key's values from its entry (a list, or {from, to, step}), each with its YAML text and place.
struct ReadAxis {
  SweepAxis axis;
  std::vector<std::string> yaml;
  std::vector<YAML::Mark> marks;
  YAML::Mark key_mark;
  SourceLocation where;  // of its entry's value
  std::string key_path;  // "sweep.sun.zenith"
};

ReadAxis read_axis(YamlMap& section, const std::string& key, const std::string& dimension) {
  ReadAxis r;
  r.axis = {key, {}, dimension};
  r.where = section.where(key);
  r.key_path = section.key_path(key);
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos || key.rfind("sweep", 0) == 0)
    section.fail(key, "is not a key path such as sun.zenith");
  for (const auto& kv : section.node())
    if (kv.first.Scalar() == key) r.key_mark = kv.first.Mark();
  const YAML::Node v = section.node()[key];
  if (v.IsSequence()) {
    // A value may itself be a list or a mapping (a reflectance per band): it is kept as YAML flow text.
    for (const auto& item : v) {
      r.axis.values.push_back(item.IsScalar() ? item.Scalar() : flow_text(item));
      r.yaml.push_back(r.axis.values.back());
      r.marks.push_back(item.Mark());
    }
    section.mark_read(key);
  } else if (v.IsMap()) {
    YamlMap range = section.map(key);
    const double from = range.get<double>("from"), to = range.get<double>("to"), step = range.get<double>("step");
    if (!(step > 0) || !(to >= from)) section.fail(key, fmt::format("range from {} to {} by {} is empty", from, to, step));
    const int n = int(std::floor((to - from) / step + 1e-9));
    if (n > 10000) section.fail(key, "more than 10^4 values");
    for (int i = 0; i <= n; ++i) {
      r.axis.values.push_back(fmt::format("{:.12g}", from + i * step));
      r.yaml.push_back(r.axis.values.back());
      r.marks.push_back(v.Mark());
    }
  } else {
    section.fail(key, "expected a list of values or {from, to, step}");
  }
  if (r.axis.values.empty()) section.fail(key, "no values");
  return r;
}

}  // namespace

bool is_zip_group(const std::string& key) {
  if (key == "zip") return true;
  if (key.rfind("zip_", 0) != 0 || key.size() == 4) return false;
  return std::all_of(key.begin() + 4, key.end(), [](char c) { return std::isalnum((unsigned char)c) || c == '_'; });
}


namespace {

// The sweep section's entries: a key's own dimension, or a zipped group's keys on one dimension.
void read_entries(YamlMap& sweep, std::vector<ReadAxis>& axes, std::vector<SweepPlan::Dimension>& dims) {
  for (const std::string& key : sweep.keys()) {
    SweepPlan::Dimension d{key, {}, 0};
    if (!is_zip_group(key)) {
      d.axes.push_back(axes.size());
      axes.push_back(read_axis(sweep, key, key));
      d.size = axes.back().axis.values.size();
      dims.push_back(std::move(d));
      continue;
    }
    YamlMap group = sweep.map(key);
    const std::vector<std::string> keys = group.keys();
    if (keys.size() < 2) sweep.fail(key, "a zipped group varies two or more keys together");
    for (const std::string& k : keys) {
      d.axes.push_back(axes.size());
      axes.push_back(read_axis(group, k, key));
      const std::size_t n = axes.back().axis.values.size();
      if (d.size && n != d.size)
        group.fail(k, fmt::format("has {} values and {} has {}: the keys of {} vary together and need as many values each",
                                  n, keys.front(), d.size, key));
      d.size = n;
    }
    group.finish();
    dims.push_back(std::move(d));
  }
}

}  // namespace

SweepPlan SweepPlan::read(const ExperimentSpec& spec) {
  SweepPlan plan;
  YamlMap top = YamlMap::from_node(spec.root, spec.file);
  if (!top.has("sweep")) return plan;
  YamlMap sweep = top.map("sweep");
  std::vector<ReadAxis> read;
  read_entries(sweep, read, plan.m_dimensions);
  sweep.finish();
  if (read.empty()) top.fail("sweep", "the sweep section is empty");
  for (std::size_t a = 0; a < read.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (read[a].axis.key == read[b].axis.key)
        throw InputError(SourceLocation{spec.file, read[a].key_mark.line + 1, read[a].key_mark.column + 1},
                         fmt::format("sweep: {} is swept twice", read[a].axis.key));
  for (ReadAxis& r : read) plan.m_axes.push_back(r.axis);
  // Each key must lead to a place of the file before any work: a list index past its end, a key below a
  // number, are named here with the key's line.
  for (const ReadAxis& r : read) {
    YAML::Node copy = YAML::Clone(spec.root);
    try {
      set_path(copy, r.axis.key, node_at(r.yaml.front(), r.marks.front()), r.key_mark);
    } catch (const InputError& e) {
      throw InputError(r.where, fmt::format("{}: {}", r.key_path, e.what()));
    }
  }
  return plan;
}

std::size_t SweepPlan::combinations() const {
  std::size_t n = m_dimensions.empty() ? 0 : 1;
  for (const Dimension& d : m_dimensions) n *= d.size;
  return n;
}

std::vector<std::size_t> SweepPlan::indices(std::size_t i) const {
  std::vector<std::size_t> at(m_dimensions.size(), 0);
  for (std::size_t d = m_dimensions.size(); d-- > 0;) {
    at[d] = i % m_dimensions[d].size;
    i /= m_dimensions[d].size;
  }
  return at;
}

std::vector<std::string> SweepPlan::values(std::size_t i) const {
  const std::vector<std::size_t> at = indices(i);
  std::vector<std::string> out(m_axes.size());
  for (std::size_t d = 0; d < m_dimensions.size(); ++d)
    for (std::size_t a : m_dimensions[d].axes) out[a] = m_axes[a].values[at[d]];
  return out;
}

std::string SweepPlan::describe(std::size_t i) const {
  const std::vector<std::string> v = values(i);
  std::string s;
  for (std::size_t a = 0; a < m_axes.size(); ++a) s += (a ? ", " : "") + m_axes[a].key + "=" + v[a];
  return s;
}

ExperimentSpec SweepPlan::spec_of(const ExperimentSpec& base, std::size_t i) const {
  ExperimentSpec spec = base;
  // A fresh parse of the text: its nodes keep their places in the file (YAML::Clone's do not), and
  // assigning to it cannot write into the base's tree.
  spec.root.reset(YAML::Load(base.text));
  YAML::Node sweep = spec.root["sweep"];
  const std::vector<std::size_t> at = indices(i);
  for (std::size_t d = 0; d < m_dimensions.size(); ++d) {
    const Dimension& dim = m_dimensions[d];
    for (std::size_t a : dim.axes) {
      const SweepAxis& axis = m_axes[a];
      const bool zipped = axis.dimension != axis.key;
      YAML::Node entry = zipped ? YAML::Node(sweep[axis.dimension][axis.key]) : YAML::Node(sweep[axis.key]);
      YAML::Mark key_mark;
      for (const auto& kv : zipped ? YAML::Node(sweep[axis.dimension]) : sweep)
        if (kv.first.Scalar() == axis.key) key_mark = kv.first.Mark();
      // A listed list or mapping is the file's own node; a listed scalar is read as YAML (a quoted
      // "[0.07, 0.51]" is a list), at its place; a value of a range stands at the range's place.
      YAML::Node value;
      if (!entry.IsSequence()) value = node_at(axis.values[at[d]], entry.Mark());
      else if (entry[at[d]].IsScalar()) value = node_at(entry[at[d]].Scalar(), entry[at[d]].Mark());
      else value.reset(entry[at[d]]);
      set_path(spec.root, axis.key, value, key_mark);
    }
  }
  spec.root.remove("sweep");
  return spec;
}

}  // namespace sylva

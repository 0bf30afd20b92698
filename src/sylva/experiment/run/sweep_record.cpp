#include <sylva/experiment/run/sweep_record.hpp>

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <sylva/core/atomic_file.hpp>
#include <sylva/core/error.hpp>
#include <sylva/core/resources.hpp>

namespace sylva {
namespace {

using Json = nlohmann::ordered_json;

// JSON has no NaN: a NaN (a white ground's transmittance) is written as null and read back as NaN. Every
// other double is written with 17 significant digits and so read back exactly.
Json numbers(const std::vector<double>& v) {
  Json a = Json::array();
  for (double x : v) a.push_back(std::isnan(x) ? Json(nullptr) : Json(x));
  return a;
}

std::vector<double> numbers(const Json& a) {
  std::vector<double> v;
  for (const Json& x : a) v.push_back(x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>());
  return v;
}

// The cell's members by name, for both directions (Cell: LutCell or const LutCell).
template <class Cell, class F> void for_each_series(Cell& c, F&& f) {
  f("wavelength", c.wavelength), f("vza", c.vza), f("vaa", c.vaa), f("brf", c.brf), f("stderr", c.brf_stderr);
  f("single_leaf", c.single_leaf), f("single_soil", c.single_soil), f("multiple", c.multiple);
  f("incident", c.incident), f("nominal_incident", c.nominal_incident), f("albedo", c.albedo), f("lost", c.lost);
  f("unconverged", c.unconverged), f("closure", c.closure), f("absorbed_canopy", c.absorbed_canopy);
  f("transmitted", c.transmitted), f("absorbed", c.absorbed), f("albedo_stderr", c.albedo_stderr);
  f("absorbed_stderr", c.absorbed_stderr);
}

// What differs between two YAML trees, key by key: "sun.zenith: 45 -> 50".
void differences(const YAML::Node& a, const YAML::Node& b, const std::string& path, std::vector<std::string>& out) {
  const auto show = [](const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return std::string("(absent)");
    YAML::Emitter e;
    e << YAML::Flow << n;
    return std::string(e.c_str());
  };
  if (a.IsMap() && b.IsMap()) {
    for (const auto& kv : a) {
      const std::string k = kv.first.Scalar();
      differences(kv.second, b[k], path.empty() ? k : path + "." + k, out);
    }
    for (const auto& kv : b)
      if (!a[kv.first.Scalar()]) differences(YAML::Node(), kv.second, path.empty() ? kv.first.Scalar() : path + "." + kv.first.Scalar(), out);
    return;
  }
  if (a.IsSequence() && b.IsSequence() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i) differences(a[i], b[i], fmt::format("{}[{}]", path, i), out);
    return;
  }
  if (show(a) != show(b)) out.push_back(fmt::format("{}: {} -> {}", path, show(a), show(b)));
}

}  // namespace

std::string CombinationRecord::to_json() const {
  Json j;
  j["index"] = index;
  j["values"] = values;
  j["brf"] = brf_rows;
  j["energy_header"] = energy_header;
  j["energy"] = energy_rows;
  j["run"] = Json::parse(run_entry);
  Json c;
  c["bands"] = cell.bands;
  c["components"] = cell.components;
  for_each_series(cell, [&](const char* name, const std::vector<double>& v) { c[name] = numbers(v); });
  c["seed"] = cell.seed;
  c["seconds"] = cell.seconds;
  j["cell"] = c;
  return j.dump() + "\n";
}

CombinationRecord CombinationRecord::from_json(const std::string& text, const std::string& where) {
  try {
    const Json j = Json::parse(text);
    CombinationRecord r;
    r.index = j.at("index").get<std::size_t>();
    r.values = j.at("values").get<std::vector<std::string>>();
    r.brf_rows = j.at("brf").get<std::string>();
    r.energy_header = j.at("energy_header").get<std::string>();
    r.energy_rows = j.at("energy").get<std::string>();
    r.run_entry = j.at("run").dump();
    const Json& c = j.at("cell");
    r.cell.bands = c.at("bands").get<std::vector<std::string>>();
    r.cell.components = c.at("components").get<std::vector<std::string>>();
    for_each_series(r.cell, [&](const char* name, std::vector<double>& v) { v = numbers(c.at(name)); });
    r.cell.seed = c.at("seed").get<std::uint64_t>();
    r.cell.seconds = c.at("seconds").get<double>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a combination's record: {}", where, e.what()));
  }
}

std::filesystem::path SweepRecords::file(std::size_t index) const { return m_dir / fmt::format("{:06}.json", index + 1); }

void SweepRecords::start(const ExperimentSpec& spec) const {
  std::error_code ec;
  std::filesystem::remove_all(m_dir, ec);
  std::filesystem::create_directories(m_dir, ec);
  if (ec) throw IoError(fmt::format("cannot create '{}': {}", m_dir.string(), ec.message()));
  AtomicFile f(m_dir / "sweep.json");
  f.stream() << Json{{"experiment", {{"file", spec.file}, {"text", spec.text}}}}.dump(2) << "\n";
  f.commit();
}

std::string SweepRecords::changes(const ExperimentSpec& spec) const {
  const std::filesystem::path p = m_dir / "sweep.json";
  if (!std::filesystem::exists(p))
    throw InputError(fmt::format("--resume: '{}' holds no record of a sweep ({} is missing); run without --resume to start one",
                                 m_dir.parent_path().string(), p.string()));
  std::string text;
  try {
    text = Json::parse(read_text_file(p)).at("experiment").at("text").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a sweep's record: {}", p.string(), e.what()));
  }
  if (text == spec.text) return "";
  std::vector<std::string> diff;
  differences(YAML::Load(text), YAML::Load(spec.text), "", diff);
  std::string s;
  for (std::size_t i = 0; i < diff.size() && i < 8; ++i) s += (i ? "; " : "") + diff[i];
  if (diff.size() > 8) s += fmt::format("; and {} more", diff.size() - 8);
  return s;
}

std::vector<bool> SweepRecords::done(std::size_t n) const {
  std::vector<bool> out(n, false);
  for (std::size_t i = 0; i < n; ++i) out[i] = has(i);
  return out;
}

bool SweepRecords::has(std::size_t index) const { return std::filesystem::exists(file(index)); }

void SweepRecords::write(const CombinationRecord& record) const {
  AtomicFile f(file(record.index));
  f.stream() << record.to_json();
  f.commit();
}

CombinationRecord SweepRecords::read(std::size_t index) const {
  const std::filesystem::path p = file(index);
  CombinationRecord r = CombinationRecord::from_json(read_text_file(p), p.string());
  if (r.index != index) throw InputError(fmt::format("{}: holds combination {}, not {}", p.string(), r.index + 1, index + 1));
  return r;
}

}  // namespace sylva

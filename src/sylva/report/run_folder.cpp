#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include <sylva/formats/outputs.hpp>
#include <sylva/core/error.hpp>
#include <sylva/report/run_folder.hpp>

namespace sylva {
namespace {
namespace fs = std::filesystem;

std::vector<char> read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot open '{}'", path.string()));
  std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw IoError(fmt::format("cannot read '{}'", path.string()));
  return bytes;
}

// Whether the run.json is a sweep's.
bool check_run_json(const fs::path& path, const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(fmt::format("{}: not valid JSON: {}", path.string(), e.what()));
  }
  if (!j.is_object() || !j.contains("sylva"))
    throw InputError(fmt::format("{}: not a sylva run.json (no 'sylva' key at the top)", path.string()));
  return j.contains("sweep");
}

// The tables a report reads, with their text and required columns, as the catalogue of a run folder's
// files gives them (formats/outputs.hpp); patches.csv is not read (the 3D view reads scene.ply). In a sweep's
// folder every table starts with the swept keys' columns (text), which are checked and located.
void read_tables(const fs::path& dir, std::map<std::string, CsvTable>& tables, std::optional<SweepFolder>& sweep) {
  for (const OutputFormat& f : output_formats()) {
    if (f.kind != OutputKind::table || f.per_patch) continue;
    std::vector<std::string_view> text, required;
    if (sweep) text.assign(sweep->keys.begin(), sweep->keys.end());
    for (const ColumnFormat& c : f.columns) {
      if (c.text) text.push_back(c.name);
      if (c.required) required.push_back(c.name);
    }
    const std::string stem(f.name.substr(0, f.name.rfind('.')));
    for (const std::string& s : {stem, stem + "_photon"}) {
      if (s != stem && !f.photon_twin) continue;
      const fs::path p = dir / (s + ".csv");
      if (!fs::is_regular_file(p)) continue;
      std::function<void(const CsvTable&)> header;
      if (sweep) header = [&](const CsvTable& t) { check_sweep_header(*sweep, t, f.columns.front().name); };
      const CsvTable& t = tables.emplace(s, read_csv_table(p, text, required, header)).first->second;
      if (sweep) locate_sweep_rows(*sweep, s, t);
    }
  }
}

Picture read_picture(const fs::path& path) {
  Picture p{path.filename().string(), read_file(path), 0, 0};
  static constexpr unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (p.png.size() < 24 || std::memcmp(p.png.data(), signature, 8) != 0 ||
      std::memcmp(p.png.data() + 12, "IHDR", 4) != 0)
    throw InputError(fmt::format("{}: not a PNG file (no PNG signature and IHDR chunk)", path.string()));
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = v << 8 | std::uint8_t(p.png[at + i]);
    return v;
  };
  p.width = be32(16);
  p.height = be32(20);
  return p;
}

// image_<n>_<band>.png in the order of n, then the pictures of `sylva scene`.
std::vector<fs::path> picture_files(const fs::path& dir) {
  std::vector<std::pair<long, fs::path>> images;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name.rfind("image_", 0) != 0 || e.path().extension() != ".png") continue;
    char* end = nullptr;
    const long n = std::strtol(name.c_str() + 6, &end, 10);
    if (end != name.c_str() + 6 && *end == '_') images.emplace_back(n, e.path());
  }
  std::sort(images.begin(), images.end());
  std::vector<fs::path> out;
  for (auto& [n, p] : images) out.push_back(p);
  for (const char* name : {"scene.png", "scene_top.png"})
    if (fs::is_regular_file(dir / name)) out.push_back(dir / name);
  return out;
}

}  // namespace

RunFolder read_run_folder(const fs::path& dir) {
  if (!fs::exists(dir)) throw InputError(fmt::format("'{}' does not exist", dir.string()));
  if (!fs::is_directory(dir)) throw InputError(fmt::format("'{}' is not a folder", dir.string()));
  const bool run = fs::is_regular_file(dir / "run.json"), comparison = fs::is_regular_file(dir / "nd.csv");
  if (!run && !comparison)
    throw InputError(fmt::format("'{}' is not a sylva run folder: it has no run.json (nor the nd.csv of sylva compare)",
                                 dir.string()));
  RunFolder f;
  f.dir = dir;
  if (run) {
    const std::vector<char> text = read_file(dir / "run.json");
    f.run_json.assign(text.begin(), text.end());
    if (check_run_json(dir / "run.json", f.run_json)) f.sweep = read_sweep_axes(dir / "run.json", f.run_json);
  }
  read_tables(dir, f.tables, f.sweep);
  for (const fs::path& p : picture_files(dir)) f.pictures.push_back(read_picture(p));
  if (fs::is_regular_file(dir / "scene.ply")) f.scene_ply = dir / "scene.ply";
  return f;
}

}  // namespace sylva

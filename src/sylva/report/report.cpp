#include <fmt/chrono.h>
#include <fmt/format.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sylva/core/atomic_file.hpp>
#include <sylva/core/error.hpp>
#include <sylva/report/assets.hpp>
#include <sylva/report/base64.hpp>
#include <sylva/report/report.hpp>
#include <sylva/report/run_folder.hpp>
#include <sylva/report/scene_view.hpp>
#include <sylva/report/sweep_page.hpp>
#include <sylva/version_info.hpp>

namespace sylva {
namespace {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

json table_json(const CsvTable& t) {
  json rows = json::array();
  for (std::size_t r = 0; r < t.cells.size(); ++r) {
    json row = json::array();
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const double v = t.numbers[r][c];
      if (t.text[c])
        row.push_back(t.cells[r][c]);
      else if (std::isfinite(v))
        row.push_back(v);
      else
        row.push_back(nullptr);  // JSON has no NaN; the page shows a dash
    }
    rows.push_back(std::move(row));
  }
  return {{"file", t.path.filename().string()}, {"columns", t.columns}, {"rows", std::move(rows)}};
}

template <typename T>
std::string encode(const std::vector<T>& v) {
  return base64_encode(v.data(), v.size() * sizeof(T));
}

// The 3D view's arrays, each base64 of little-endian values (scene_view.hpp says what they hold).
json scene_json(const SceneView& v, std::size_t budget) {
  json q = json::array();
  for (const ViewQuantity& x : v.quantities)
    q.push_back({{"name", x.name},
                 {"label", x.label},
                 {"unit", x.unit},
                 {"lo", x.lo},
                 {"hi", x.hi},
                 {"values", encode(x.values)}});
  json j = {{"components", v.components},
            {"patches_total", v.patches_total},
            {"patches_shown", v.patches_shown()},
            {"faces_total", v.faces_total},
            {"faces_shown", v.loop_sizes.size()},
            {"budget", budget},
            {"keep_all_area_m2", v.keep_all_area_m2},
            {"lo", {v.lo.x, v.lo.y, v.lo.z}},
            {"hi", {v.hi.x, v.hi.y, v.hi.z}},
            {"positions", encode(v.positions)},
            {"loop_sizes", encode(v.loop_sizes)},
            {"patch_faces", encode(v.patch_faces)},
            {"patch_id", encode(v.patch_id)},
            {"patch_component", encode(v.patch_component)},
            {"patch_area", encode(v.patch_area)},
            {"quantities", std::move(q)}};
  if (v.tile) j["tile"] = *v.tile;
  return j;
}

// The sweep's axes and, per table, each row's index along each of them (sweep_page.hpp); the page filters
// the rows by these.
json sweep_json(const RunFolder& f) {
  const SweepPage page = make_sweep_page(f);
  json axes = json::array();
  for (const SweepAxisView& a : page.axes) {
    json x = json::array();
    for (double v : a.x) x.push_back(v);
    axes.push_back({{"name", a.name},
                    {"keys", a.keys},
                    {"label", a.label},
                    {"values", a.value_labels},
                    {"x", a.x.empty() ? json() : std::move(x)},
                    {"x_key", a.x_key}});
  }
  json rows = json::object();
  for (const auto& [stem, coords] : f.sweep->coordinates) rows[stem] = coords;
  return {{"axes", std::move(axes)},
          {"combinations", f.sweep->combinations},
          {"ground", page.ground},
          {"canopy", page.canopy},
          {"rows", std::move(rows)}};
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Inlined script text must not close its <script> element early: "</script" (any case) becomes "<\/script",
// the same text inside a JavaScript string or regular expression, the only places it can appear.
std::string script_safe(std::string js) {
  const auto closes = [&](std::size_t at) {
    static constexpr char tag[] = "</script";
    for (std::size_t i = 0; i + 1 < sizeof tag; ++i)
      if (at + i >= js.size() || std::tolower(static_cast<unsigned char>(js[at + i])) != tag[i]) return false;
    return true;
  };
  for (std::size_t at = 0; (at = js.find("</", at)) != std::string::npos; at += 2)
    if (closes(at)) js.insert(at + 1, "\\");
  return js;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string page_title(const RunFolder& f, const json& run) {
  if (run.is_object() && run.contains("experiment") && run["experiment"].contains("file"))
    return fs::path(run["experiment"]["file"].get<std::string>()).stem().string();
  return "comparison in " + fs::absolute(f.dir).lexically_normal().filename().string();
}

struct Three {
  std::string three, controls;  // empty when missing
  std::string missing;          // the file not found
};

Three read_three(const fs::path& dir) {
  Three t;
  const fs::path three = dir / "three.min.js", controls = dir / "examples/js/controls/OrbitControls.js";
  t.three = read_text(three);
  t.controls = read_text(controls);
  if (t.three.empty())
    t.missing = three.string();
  else if (t.controls.empty())
    t.missing = controls.string();
  return t;
}

std::string assemble(const std::string& title, const json& data, const Three& three) {
  // '<' appears in the JSON text only inside strings, where \u003c stands for it.
  std::string payload = data.dump(-1, ' ', false, json::error_handler_t::replace);
  for (std::size_t at = 0; (at = payload.find('<', at)) != std::string::npos;) payload.replace(at, 1, "\\u003c");
  std::string html;
  html.reserve(payload.size() + three.three.size() + 200'000);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  // Nothing from outside: every script, style and picture is inline.
  html +=
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline'; "
      "style-src 'unsafe-inline'; img-src data:\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<link rel=\"icon\" href=\"data:,\">\n";
  html += fmt::format("<title>sylva report: {}</title>\n", html_escape(title));
  html += fmt::format("<style>\n{}</style>\n</head>\n<body>\n", report_assets::report_css);
  html +=
      "<noscript><p>This report draws its tables, charts and 3D view with JavaScript: allow scripts to see them."
      "</p></noscript>\n<main id=\"report\"></main>\n";
  html += "<script type=\"application/json\" id=\"sylva-data\">" + payload + "</script>\n";
  if (!three.three.empty() && !three.controls.empty()) {
    html += "<script>\n" + script_safe(three.three) + "\n</script>\n";
    html += "<script>\n" + script_safe(three.controls) + "\n</script>\n";
  }
  html += "<script>\n" + script_safe(std::string(report_assets::report_js)) + "</script>\n</body>\n</html>\n";
  return html;
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  return fmt::format("{:%Y-%m-%d %H:%M:%S} UTC", fmt::gmtime(now));
}

}  // namespace

fs::path ReportOptions::default_three_js_dir() { return SYLVA_THREE_JS_DIR; }

ReportResult write_report(const fs::path& dir, const ReportOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const RunFolder folder = read_run_folder(dir);
  ReportResult res;
  res.path = dir / "report.html";
  const json run = folder.run_json.empty() ? json() : json::parse(folder.run_json);
  json data = {{"title", page_title(folder, run)},
               {"kind", folder.run_json.empty() ? "comparison" : folder.sweep ? "sweep" : "run"},
               {"folder", fs::absolute(dir).lexically_normal().string()},
               {"written_by", fmt::format("sylva {} (git {})", SYLVA_VERSION_STRING, SYLVA_GIT_REVISION)},
               {"written_at", utc_now()},
               {"run", run}};
  json tables = json::object();
  for (const auto& [stem, t] : folder.tables) tables[stem] = table_json(t);
  data["tables"] = std::move(tables);
  json pictures = json::array();
  for (const Picture& p : folder.pictures)
    pictures.push_back({{"name", p.name},
                        {"width", p.width},
                        {"height", p.height},
                        {"src", "data:image/png;base64," + base64_encode(p.png.data(), p.png.size())}});
  data["pictures"] = std::move(pictures);
  if (folder.sweep) data["sweep"] = sweep_json(folder);

  if (folder.scene_ply) {
    const SceneView view = make_scene_view(read_patch_ply(*folder.scene_ply), {.max_patches = options.max_patches});
    res.patches_total = view.patches_total;
    res.patches_shown = view.patches_shown();
    data["scene"] = scene_json(view, options.max_patches);
  } else if (!folder.run_json.empty() && !folder.sweep) {  // a sweep writes no scene.ply
    data["scene"] = {{"absent", "the folder has no scene.ply"}};
    res.notes.push_back("no scene.ply: the report has no 3D view");
  }
  // three.js only for a 3D view: a sweep's or a comparison's page has none.
  const Three three = folder.scene_ply ? read_three(options.three_js_dir) : Three{};
  if (!three.missing.empty()) {
    data["three_missing"] = three.missing;
    if (folder.scene_ply)
      res.notes.push_back(fmt::format("no 3D view: {} is missing (Debian's libjs-three)", three.missing));
  }

  const std::string html = assemble(data["title"].get<std::string>(), data, three);
  AtomicFile file(res.path, std::ios::binary);
  file.stream() << html;
  file.commit();
  res.bytes = html.size();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace sylva

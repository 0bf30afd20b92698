#include "outputs.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace sylva::cli {
namespace fs = std::filesystem;

OutputWatch::OutputWatch(fs::path dir) : m_dir(std::move(dir)) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(m_dir, ec))
    if (e.is_regular_file(ec)) m_before[e.path().filename().string()] = e.last_write_time(ec);
}

std::string OutputWatch::report(const std::vector<std::string>& expected) const {
  std::vector<std::string> written, missing, stale;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(m_dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    const std::string name = e.path().filename().string();
    const auto it = m_before.find(name);
    if (it == m_before.end() || it->second != e.last_write_time(ec)) written.push_back(name);
  }
  std::sort(written.begin(), written.end());
  for (const std::string& name : expected) {
    if (std::binary_search(written.begin(), written.end(), name)) continue;
    missing.push_back(name);
    if (m_before.count(name)) stale.push_back(name);
  }
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  std::string out = written.empty() ? fmt::format("nothing was written in {}", m_dir.string())
                                    : fmt::format("kept the complete files {} in {}", join(written), m_dir.string());
  if (!missing.empty()) out += fmt::format("; not written: {}", join(missing));
  if (!stale.empty()) out += fmt::format(" ({} still holds older copies of {})", m_dir.string(), join(stale));
  // A sweep's record of its completed combinations (experiment/run/sweep_record.hpp), from which it resumes.
  const fs::path record = m_dir / "combinations";
  if (fs::is_directory(record, ec)) {
    std::size_t done = 0;
    for (const auto& e : fs::directory_iterator(record, ec))
      done += e.path().extension() == ".json" && e.path().filename() != "sweep.json";
    out += fmt::format("; the sweep's record {} holds {} completed combination{}: `sylva run --resume` continues from them",
                       record.string(), done, done == 1 ? "" : "s");
  }
  return out;
}

}  // namespace sylva::cli

// Scene generation: the study's 4 m aspen + grass plot, and a 27 m x 27 m aspen stand at LAI 3.1 with about
// 10^6 leaves (examples/aspen-stand-27m.yaml): wall time of growth, structure control and assembly, and the
// peak memory of the process (the stand is built last, so the peak is the stand's). No files are written.
// Results: docs/performance.md.

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include <sylva/core/progress.hpp>
#include <sylva/experiment/assembly/scene_file.hpp>

using namespace sylva;

int main(int argc, char** argv) {
  Progress::set_default_mode(ProgressMode::Quiet);
  const std::filesystem::path dir = std::filesystem::path(SYLVA_SOURCE_DIR) / "examples";
  std::vector<std::filesystem::path> files = {dir / "paper-aspen-grass.yaml", dir / "aspen-stand-27m.yaml"};
  if (argc > 1) files.assign(argv + 1, argv + argc);
  for (const auto& f : files) {
    const auto t0 = std::chrono::steady_clock::now();
    const Scene s = load_scene_file(f);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::size_t leaves = 0;
    if (const auto leaf = s.find_component("leaf")) {
      for (std::size_t i = 0; i < s.patch_count(); ++i) leaves += s.patch(PatchId(i)).component == *leaf;
    }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("%s: %zu patches (%zu aspen leaves), %zu triangles, built in %.2f s; peak memory so far %.0f MB\n",
                f.filename().c_str(), s.patch_count(), leaves, s.triangles().size(), t, ru.ru_maxrss / 1024.0);
  }
  return 0;
}

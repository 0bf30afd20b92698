#pragma once
// What a command wrote into its output folder, for the message of an interrupted run: the folder is
// listed before the work starts, and afterwards each expected output is reported as written (new or
// changed since), not written, or left as an older copy from an earlier run.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sylva::cli {

class OutputWatch {
 public:
  explicit OutputWatch(std::filesystem::path dir);
  // "wrote brf.csv, energy.csv in out/x; not written: run.json (out/x still holds a copy from an earlier
  // run)". `expected` are file names inside the folder; an empty list reports only what was written.
  std::string report(const std::vector<std::string>& expected) const;

 private:
  std::filesystem::path m_dir;
  std::map<std::string, std::filesystem::file_time_type> m_before;
};

// Runs `work`; an interruption (Cancelled) is rethrown with the watch's report appended.
template <typename Work, typename Expected>
void watch_outputs(const std::filesystem::path& dir, Expected&& expected, Work&& work);

}  // namespace sylva::cli

#include <sylva/core/cancel.hpp>

template <typename Work, typename Expected>
void sylva::cli::watch_outputs(const std::filesystem::path& dir, Expected&& expected, Work&& work) {
  const OutputWatch watch(dir);
  try {
    work();
  } catch (const Cancelled& e) {
    throw Cancelled(e.signal(), std::string(e.what()) + "; " + watch.report(expected()));
  }
}

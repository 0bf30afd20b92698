#pragma once
// The record a sweep keeps in its folder as it runs, from which it resumes: OUT/combinations/ holds
// sweep.json (the experiment's text) and one file per completed combination (000001.json for the first),
// each written whole or not at all as that combination completes (core/atomic_file.hpp). The folder's
// tables and lut.nc are put together from these records, so that a sweep killed and resumed (`--resume`,
// on any number of ranks) ends with the tables of an uninterrupted one, byte for byte.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <sylva/experiment/output/lut_netcdf.hpp>
#include <sylva/experiment/spec/spec.hpp>

namespace sylva {

// One combination's results as the folder's files take them.
struct CombinationRecord {
  std::size_t index = 0;  // 0-based, in the sweep's order
  std::vector<std::string> values;
  std::string brf_rows, energy_header, energy_rows;  // brf.csv's and energy.csv's, with the swept values first
  std::string run_entry;                             // run.json's entry for it (JSON text)
  LutCell cell;                                      // lut.nc's

  std::string to_json() const;
  // InputError naming `where` for a record that is not one.
  static CombinationRecord from_json(const std::string& text, const std::string& where);
};

class SweepRecords {
 public:
  explicit SweepRecords(std::filesystem::path out) : m_dir(std::move(out) / "combinations") {}
  const std::filesystem::path& dir() const { return m_dir; }

  // Starts a record for `spec` (sweep.json), removing an earlier one.
  void start(const ExperimentSpec& spec) const;
  // "" when the record was started for the same experiment (the same YAML tree: comments and layout may
  // differ), else what changed, key by key ("sun.zenith: 45 -> 50; sweep.scene.plants[0].lai: ..."). InputError
  // when the folder holds no record of a sweep.
  std::string changes(const ExperimentSpec& spec) const;
  // Which of the n combinations have a record.
  std::vector<bool> done(std::size_t n) const;
  bool has(std::size_t index) const;
  void write(const CombinationRecord& record) const;
  CombinationRecord read(std::size_t index) const;

 private:
  std::filesystem::path file(std::size_t index) const;
  std::filesystem::path m_dir;
};

}  // namespace sylva

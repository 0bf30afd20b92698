#pragma once
// The sweep of a sweep's folder (what `sylva run` writes for an experiment with a `sweep:` section;
// experiment/run/sweep.hpp): run.json's axes, grouped into the dimensions of the parameter space, and where
// each row of the folder's tables sits in it. run.json lists each swept key with its values (as the file
// gives them, YAML text) and, optionally, the dimension it belongs to: keys of one dimension vary together
// (value i of each goes with value i of the others), so they are one parameter axis; a key without a
// dimension is its own. The combinations are the product of the dimensions' lengths. Every table of the
// folder starts with one column per swept key, in run.json's order, holding the row's values as text.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <sylva/report/csv_table.hpp>
#include <vector>

namespace sylva {

struct SweepDimension {
  std::string name;                              // run.json's "dimension", or the key when it has none
  std::vector<std::string> keys;                 // the swept keys that vary together, in run.json's order
  std::vector<std::vector<std::string>> values;  // per key, its values in order; all of one length
  std::size_t size() const { return values.empty() ? 0 : values.front().size(); }
};

struct SweepFolder {
  std::vector<std::string> keys;           // every swept key, in run.json's order (the tables' leading columns)
  std::vector<SweepDimension> dimensions;  // in the order of their first key
  std::size_t combinations = 0;            // the product of the dimensions' sizes
  // By table stem (brf, energy, ...): per row, its value's index along each dimension.
  std::map<std::string, std::vector<std::vector<std::uint32_t>>> coordinates;
};

// run.json's "sweep" of `path` (its text given). InputError naming the file: no axes, an axis without a key
// or values, a key twice, keys of one dimension with different numbers of values, "runs" that is not the
// number of combinations.
SweepFolder read_sweep_axes(const std::filesystem::path& path, const std::string& text);

// Checks that a table's header starts with the sweep's keys as columns and then `first_column` (the table's
// own first column, "band"). InputError naming file:1 and the column: a leading column that is not the key
// run.json has there (so a table with more or fewer key columns than run.json has keys).
void check_sweep_header(const SweepFolder& sweep, const CsvTable& table, std::string_view first_column);

// Finds each row's coordinates (stored under `stem`) of a table whose header passed check_sweep_header.
// InputError naming file:line and the column: a value that is not one of its key's, values of one
// dimension's keys that do not go together.
void locate_sweep_rows(SweepFolder& sweep, const std::string& stem, const CsvTable& table);

}  // namespace sylva

#pragma once
// The CSV tables of a run folder (brf.csv, energy.csv, compare.csv, nd.csv, ...; their columns are listed in
// docs/experiment.md), read strictly: a header row, then rows with exactly as many cells as the header,
// every cell a number except in the columns named as text. Units are those of each file's columns. A cell
// may be quoted as RFC 4180 quotes it (a sweep's value "[0.1, 0.5]"; "" is a quote inside), on one line.

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace sylva {

struct CsvTable {
  std::filesystem::path path;
  std::vector<std::string> columns;
  std::vector<bool> text;                       // per column: kept as text, not a number
  std::vector<std::vector<std::string>> cells;  // per row, as read
  std::vector<std::vector<double>> numbers;     // per row; NaN in the text columns
  std::vector<int> lines;                       // per row, its line in the file (from 1, the header's)

  // The index of a column; InputError naming the file and its header when there is none.
  std::size_t column(std::string_view name) const;
  bool has_column(std::string_view name) const;
};

// Reads `path`. `text_columns` are kept as text; every other cell must be a number ("nan" and "inf" are
// numbers). `required` columns must be in the header. Throws IoError if the file cannot be read and
// InputError naming file:line and the cell on anything else: no header, a row of the wrong length, a cell
// that is not a number, a missing column, no rows. `check_header`, if given, sees the table with its
// columns (no rows yet) before the rows are read, to throw for a header it refuses.
CsvTable read_csv_table(const std::filesystem::path& path, const std::vector<std::string_view>& text_columns,
                        const std::vector<std::string_view>& required,
                        const std::function<void(const CsvTable&)>& check_header = {});

}  // namespace sylva

#pragma once
// The CSV tables of a run folder (brf.csv, energy.csv, compare.csv, nd.csv, ...; their columns are listed in
// docs/experiment.md), read strictly: a header row, then rows with exactly as many cells as the header,
// every cell a number except in the columns named as text. Units are those of each file's columns.

#include <filesystem>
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

  // The index of a column; InputError naming the file and its header when there is none.
  std::size_t column(std::string_view name) const;
  bool has_column(std::string_view name) const;
};

// Reads `path`. `text_columns` are kept as text; every other cell must be a number ("nan" and "inf" are
// numbers). `required` columns must be in the header. Throws IoError if the file cannot be read and
// InputError naming file:line and the cell on anything else: no header, a row of the wrong length, a cell
// that is not a number, a missing column, no rows.
CsvTable read_csv_table(const std::filesystem::path& path, const std::vector<std::string_view>& text_columns,
                        const std::vector<std::string_view>& required);

}  // namespace sylva

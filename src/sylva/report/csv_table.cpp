#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sylva/core/error.hpp>
#include <sylva/report/csv_table.hpp>

namespace sylva {
namespace {

// The cells of a line, RFC 4180: a cell that starts with a quote runs to the closing quote, "" standing for
// one quote inside it (a sweep's values: "[0.1, 0.5]"). Returns false for a quoted cell that does not end
// with its closing quote (left open, or text between it and the next comma).
bool split_cells(const std::string& line, std::vector<std::string>& out) {
  out.clear();
  std::string cell;
  std::size_t i = 0;
  while (true) {
    cell.clear();
    if (i < line.size() && line[i] == '"') {
      for (++i;; ++i) {
        if (i >= line.size()) return false;
        if (line[i] != '"') {
          cell += line[i];
        } else if (i + 1 < line.size() && line[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          ++i;
          break;
        }
      }
      if (i < line.size() && line[i] != ',') return false;
      if (i == line.size()) i = std::string::npos;
    } else {
      const std::size_t comma = line.find(',', i);
      cell = line.substr(i, comma == std::string::npos ? std::string::npos : comma - i);
      i = comma;
    }
    out.push_back(cell);
    if (i == std::string::npos) return true;
    ++i;
  }
}

// The whole cell as a double, or false.
bool parse_number(const std::string& cell, double& value) {
  const char* first = cell.data();
  const char* last = cell.data() + cell.size();
  if (first != last && *first == '+') ++first;  // from_chars refuses a leading '+'
  const auto [end, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && end == last && first != last;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace

bool CsvTable::has_column(std::string_view name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

std::size_t CsvTable::column(std::string_view name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end())
    throw InputError(SourceLocation{path.string(), 1, 0},
                     fmt::format("no column '{}' (the header is '{}')", name, join(columns)));
  return std::size_t(it - columns.begin());
}

CsvTable read_csv_table(const std::filesystem::path& path, const std::vector<std::string_view>& text_columns,
                        const std::vector<std::string_view>& required,
                        const std::function<void(const CsvTable&)>& check_header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot open '{}'", path.string()));
  CsvTable t;
  t.path = path;
  const auto where = [&](int line) { return SourceLocation{path.string(), line, 0}; };
  std::string line;
  if (!std::getline(in, line) || line.empty() || line == "\r")
    throw InputError(where(1), "empty, expected a header row");
  if (line.back() == '\r') line.pop_back();
  if (!split_cells(line, t.columns)) throw InputError(where(1), "a quoted cell does not end with its closing quote");
  for (const std::string& c : t.columns)
    t.text.push_back(std::find(text_columns.begin(), text_columns.end(), c) != text_columns.end());
  if (check_header) check_header(t);
  for (std::string_view name : required) t.column(name);
  for (int n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    if (!split_cells(line, cells)) throw InputError(where(n), "a quoted cell does not end with its closing quote");
    if (cells.size() != t.columns.size())
      throw InputError(where(n), fmt::format("{} cells, the header has {} columns", cells.size(), t.columns.size()));
    std::vector<double> numbers(cells.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t c = 0; c < cells.size(); ++c)
      if (!t.text[c] && !parse_number(cells[c], numbers[c]))
        throw InputError(where(n), fmt::format("column '{}' = '{}' is not a number", t.columns[c], cells[c]));
    t.cells.push_back(std::move(cells));
    t.numbers.push_back(std::move(numbers));
    t.lines.push_back(n);
  }
  if (in.bad()) throw IoError(fmt::format("cannot read '{}'", path.string()));
  if (t.cells.empty()) throw InputError(where(0), "a header but no rows");
  return t;
}

}  // namespace sylva

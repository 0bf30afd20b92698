#include <sylva/scene/leaf_cloud.hpp>

#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include <sylva/core/error.hpp>

namespace sylva {
namespace {

// The numbers of each non-empty line, with its 1-based line number, `count` per line exactly.
template <typename Row>
void read_rows(std::istream& in, const std::string& name, std::size_t count, const char* layout, Row&& row) {
  std::string line;
  int line_no = 0;
  std::vector<double> v;
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    v.clear();
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == ',')) ++i;
      if (i >= line.size()) break;
      std::size_t j = i;
      while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r' && line[j] != ',') ++j;
      const std::string_view tok(line.data() + i, j - i);
      double x = 0;
      const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), x);
      if (r.ec != std::errc() || r.ptr != tok.data() + tok.size())
        throw InputError(SourceLocation{name, line_no, int(i + 1)}, fmt::format("'{}' is not a number", tok));
      if (!std::isfinite(x)) throw InputError(SourceLocation{name, line_no, int(i + 1)}, fmt::format("{} is not finite", tok));
      v.push_back(x);
      i = j;
    }
    if (v.empty()) continue;
    if (v.size() != count)
      throw InputError(SourceLocation{name, line_no, 0}, fmt::format("{} numbers, expected {} ({})", v.size(), count, layout));
    row(v, line_no);
  }
  if (in.bad()) throw IoError(fmt::format("reading '{}' failed", name));
}

std::ifstream open(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot open '{}': {}", file.string(), std::strerror(errno)));
  return in;
}

}  // namespace

std::vector<Disc> read_leaf_cloud(std::istream& in, const std::string& name) {
  std::vector<Disc> out;
  read_rows(in, name, 7, "R Xc Yc Zc Dx Dy Dz", [&](const std::vector<double>& v, int line_no) {
    if (!(v[0] > 0)) throw InputError(SourceLocation{name, line_no, 0}, fmt::format("leaf radius {} is not positive", v[0]));
    const Vec3 n{v[4], v[5], v[6]};
    const double len = length(n);
    if (!(len > 0)) throw InputError(SourceLocation{name, line_no, 0}, "leaf normal (0, 0, 0) has no direction");
    out.push_back({Vec3f(Vec3{v[1], v[2], v[3]}), Vec3f(n / len), float(v[0]), no_patch});
  });
  if (out.empty()) throw InputError(SourceLocation{name, 0, 0}, "the leaf cloud has no leaves");
  return out;
}

std::vector<Disc> read_leaf_cloud(const std::filesystem::path& file) {
  std::ifstream in = open(file);
  return read_leaf_cloud(in, file.string());
}

std::vector<Vec3> read_positions(std::istream& in, const std::string& name) {
  std::vector<Vec3> out;
  read_rows(in, name, 3, "x y z", [&](const std::vector<double>& v, int) { out.push_back({v[0], v[1], v[2]}); });
  if (out.empty()) throw InputError(SourceLocation{name, 0, 0}, "the positions file has no positions");
  return out;
}

std::vector<Vec3> read_positions(const std::filesystem::path& file) {
  std::ifstream in = open(file);
  return read_positions(in, file.string());
}

}  // namespace sylva

#include <sylva/experiment/run/compare.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include <sylva/core/atomic_file.hpp>
#include <sylva/core/error.hpp>
#include <sylva/experiment/output/plot.hpp>

namespace sylva {
namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}
}  // namespace

std::vector<BrfRow> read_brf_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw IoError(fmt::format("cannot open '{}'", path.string()));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> want = {"band", "wavelength_nm", "vza_deg", "vaa_deg", "brf", "stderr"};
  const auto head = split(line);
  if (head.size() < want.size() || !std::equal(want.begin(), want.end(), head.begin()))
    throw InputError(SourceLocation{path.string(), 1, 0}, fmt::format("not a sylva brf.csv: the header is '{}'", line));
  std::vector<BrfRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const auto c = split(line);
    if (c.size() < want.size())
      throw InputError(SourceLocation{path.string(), n, 0}, fmt::format("{} columns, expected at least {}", c.size(), want.size()));
    BrfRow r;
    r.band = c[0];
    try {
      r.wavelength_nm = std::stod(c[1]);
      r.vza_deg = std::stod(c[2]);
      r.vaa_deg = std::stod(c[3]);
      r.brf = std::stod(c[4]);
      r.standard_error = std::stod(c[5]);
    } catch (const std::exception&) {
      throw InputError(SourceLocation{path.string(), n, 0}, fmt::format("a value of '{}' is not a number", line));
    }
    rows.push_back(r);
  }
  if (rows.empty()) throw InputError(SourceLocation{path.string(), 0, 0}, "no BRF rows");
  return rows;
}

std::vector<NdRow> normal_difference(const std::vector<BrfRow>& a, const std::vector<BrfRow>& b) {
  std::map<std::tuple<std::string, double, double>, const BrfRow*> index;
  for (const BrfRow& r : b) index[{r.band, r.vza_deg, r.vaa_deg}] = &r;
  std::vector<NdRow> out;
  for (const BrfRow& r : a) {
    const auto it = index.find({r.band, r.vza_deg, r.vaa_deg});
    if (it == index.end())
      throw InputError(fmt::format("run B has no BRF for band {} at vza {:g}, vaa {:g}", r.band, r.vza_deg, r.vaa_deg));
    const BrfRow& s = *it->second;
    NdRow n{r.band, r.wavelength_nm, r.vza_deg, r.vaa_deg, r.brf, s.brf, 0, 0};
    const double sum = r.brf + s.brf;
    if (sum > 0) {
      n.nd = (r.brf - s.brf) / sum;
      // d nd / d a = 2 b / (a + b)^2, d nd / d b = -2 a / (a + b)^2.
      n.nd_stderr = 2 * std::hypot(s.brf * r.standard_error, r.brf * s.standard_error) / (sum * sum);
    }
    out.push_back(n);
  }
  return out;
}

void write_comparison(const std::vector<NdRow>& rows, const std::string& title, const std::filesystem::path& out) {
  {
    AtomicFile f(out / "nd.csv");
    f.stream() << "band,wavelength_nm,vza_deg,vaa_deg,brf_a,brf_b,nd,nd_stderr\n";
    for (const NdRow& r : rows)
      f.stream() << fmt::format("{},{:g},{:g},{:g},{:.6f},{:.6f},{:.6f},{:.6f}\n", r.band, r.wavelength_nm, r.vza_deg,
                                r.vaa_deg, r.brf_a, r.brf_b, r.nd, r.nd_stderr);
    f.commit();
  }
  PlotSpec p;
  p.title = title;
  p.x_label = "view zenith (degrees; > 0 on the sun's side)";
  p.y_label = "normal difference (A - B) / (A + B)";
  std::vector<std::string> order;
  for (const NdRow& r : rows)
    if (std::find(order.begin(), order.end(), r.band) == order.end()) order.push_back(r.band);
  for (const std::string& band : order) {
    PlotSeries s;
    for (const NdRow& r : rows)
      if (r.band == band) {
        if (s.label.empty()) s.label = fmt::format("{} {:g} nm", band, r.wavelength_nm);
        s.x.push_back(r.vza_deg);
        s.y.push_back(r.nd);
        s.error.push_back(r.nd_stderr);
      }
    p.series.push_back(std::move(s));
  }
  write_plot(p, out / "nd.png", out / "nd.svg");
}

}  // namespace sylva

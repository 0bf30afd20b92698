// The figures and tables of docs/paper-simplified.md from the runs' outputs:
//   sylva_simplified_figures POROUS_RUN TABLE2_RUN GOMS_TABLE3.csv GOMS_MATCHED.csv ASPEN_SIMPLIFIED_RUN
//                            ASPEN_REALISTIC_RUN OUT_DIR
// (run folders hold brf.csv; the GOMS files are `sylva goms` outputs). Writes simplified-27m-BAND.png and
// simplified-aspen-BAND.png in OUT_DIR and prints the tables (markdown): BRF per view zenith and RMSE per
// band against each reference.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <sylva/experiment/output/plot.hpp>

namespace {

using Curves = std::map<std::string, std::vector<std::pair<double, double>>>;  // band -> (vza, value)

// Reads band, vza and one value column from a CSV with a header.
Curves read_csv(const std::filesystem::path& file, const std::string& vza_col, const std::string& value_col) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file.string());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  const auto col = [&](const std::string& n) {
    for (std::size_t i = 0; i < head.size(); ++i)
      if (head[i] == n) return i;
    throw std::runtime_error(file.string() + " has no column " + n);
  };
  const std::size_t ib = col("band"), iz = col(vza_col), iv = col(value_col);
  Curves out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
    if (f.size() < head.size()) continue;
    out[f[ib]].push_back({std::stod(f[iz]), std::stod(f[iv])});
  }
  return out;
}

struct Error {
  double rmse = 0, mean_reference = 0;
};
Error compare(const std::vector<std::pair<double, double>>& a, const std::vector<std::pair<double, double>>& ref) {
  Error e;
  int n = 0;
  for (const auto& [z, v] : a)
    for (const auto& [zr, vr] : ref)
      if (std::abs(z - zr) < 1e-6) {
        e.rmse += (v - vr) * (v - vr);
        e.mean_reference += vr;
        ++n;
      }
  if (n) {
    e.rmse = std::sqrt(e.rmse / n);
    e.mean_reference /= n;
  }
  return e;
}

sylva::PlotSeries series(const std::string& label, const std::vector<std::pair<double, double>>& v) {
  sylva::PlotSeries s;
  s.label = label;
  for (const auto& [z, y] : v) {
    s.x.push_back(z);
    s.y.push_back(y);
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 8) {
    std::fprintf(stderr, "usage: %s POROUS_RUN TABLE2_RUN GOMS_TABLE3.csv GOMS_MATCHED.csv ASPEN_SIMPLIFIED_RUN "
                 "ASPEN_REALISTIC_RUN OUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path out = argv[7];
    const Curves porous = read_csv(std::filesystem::path(argv[1]) / "brf.csv", "vza_deg", "brf");
    const Curves table2 = read_csv(std::filesystem::path(argv[2]) / "brf.csv", "vza_deg", "brf");
    const Curves goms3 = read_csv(argv[3], "vza_deg", "brf");
    const Curves gomsm = read_csv(argv[4], "vza_deg", "brf");
    std::printf("| band | run | RMSE vs GOMS (Table 3) | relative | RMSE vs GOMS (matched) | relative |\n|---|---|---|---|---|---|\n");
    for (const auto& [band, ref] : goms3) {
      sylva::PlotSpec p;
      p.title = "27 m x 27 m simplified stand against GOMS, " + band + ", principal plane";
      p.x_label = "view zenith (deg, > 0 on the sun's side)";
      p.y_label = "BRF";
      p.marker_x = 45;
      p.marker_label = "sun";
      p.series = {series("porous", porous.at(band)), series("Table 2 scheme", table2.at(band)),
                  series("GOMS T3", ref), series("GOMS matched", gomsm.at(band))};
      sylva::write_plot(p, out / ("simplified-27m-" + band + ".png"));
      for (const auto& [name, run] : {std::pair{"porous", &porous}, std::pair{"Table 2 scheme", &table2}}) {
        const Error a = compare(run->at(band), ref), b = compare(run->at(band), gomsm.at(band));
        std::printf("| %s | %s | %.4f | %.0f%% | %.4f | %.0f%% |\n", band.c_str(), name, a.rmse,
                    100 * a.rmse / a.mean_reference, b.rmse, 100 * b.rmse / b.mean_reference);
      }
    }
    std::printf("\n| vza | ");
    for (const auto& [band, ref] : goms3) std::printf("%s porous | %s Table 2 | %s GOMS T3 | %s GOMS matched | ", band.c_str(), band.c_str(), band.c_str(), band.c_str());
    std::printf("\n|---|");
    for (std::size_t i = 0; i < 4 * goms3.size(); ++i) std::printf("---|");
    std::printf("\n");
    const auto& first = goms3.begin()->second;
    for (std::size_t i = 0; i < first.size(); i += 1) {
      const double z = first[i].first;
      if (std::fmod(std::abs(z), 10.0) > 1e-6 && std::abs(std::abs(z) - 45) > 1e-6 && std::abs(z - 65) > 1e-6 && std::abs(z + 65) > 1e-6) continue;
      std::printf("| %g |", z);
      for (const auto& [band, ref] : goms3)
        std::printf(" %.4f | %.4f | %.4f | %.4f |", porous.at(band)[i].second, table2.at(band)[i].second, ref[i].second,
                    gomsm.at(band)[i].second);
      std::printf("\n");
    }

    const Curves simple = read_csv(std::filesystem::path(argv[5]) / "brf.csv", "vza_deg", "brf");
    const Curves real = read_csv(std::filesystem::path(argv[6]) / "brf.csv", "vza_deg", "brf");
    std::printf("\n| band | RMSE simplified vs realistic | relative (to the realistic mean) | mean simplified | mean realistic |\n|---|---|---|---|---|\n");
    for (const auto& [band, ref] : real) {
      const Error e = compare(simple.at(band), ref);
      double ms = 0;
      for (const auto& [z, v] : simple.at(band)) ms += v;
      ms /= double(simple.at(band).size());
      std::printf("| %s | %.4f | %.0f%% | %.4f | %.4f |\n", band.c_str(), e.rmse, 100 * e.rmse / e.mean_reference, ms,
                  e.mean_reference);
      if (band == "green" || band == "nir") {
        sylva::PlotSpec p;
        p.title = "4 m aspen plot: simplified against realistic trees, " + band;
        p.x_label = "view zenith (deg, > 0 on the sun's side)";
        p.y_label = "BRF";
        p.marker_x = 45;
        p.marker_label = "sun";
        p.series = {series("realistic", ref), series("simplified", simple.at(band))};
        sylva::write_plot(p, out / ("simplified-aspen-" + band + ".png"));
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}

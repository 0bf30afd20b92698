#pragma once
// The plots of a run: the BRF against view zenith per band (one curve per band and plane), a hemispherical
// grid's polar map per band, and the two solvers' relative difference (output/plot.hpp draws them).

#include <cstddef>
#include <filesystem>
#include <vector>

#include <sylva/experiment/experiment.hpp>
#include <sylva/photon/compare.hpp>
#include <sylva/radiative/brf_view.hpp>

namespace sylva {

// Either path may be empty (that file is not written).
void write_brf_plot(const Experiment& x, const std::vector<BrfView>& brf, const std::filesystem::path& png,
                    const std::filesystem::path& svg);
void write_polar_plot(const Experiment& x, const std::vector<BrfView>& brf, std::size_t band, const std::filesystem::path& png);
void write_compare_plot(const Experiment& x, const std::vector<SolverComparison>& rows, const std::filesystem::path& png);

}  // namespace sylva

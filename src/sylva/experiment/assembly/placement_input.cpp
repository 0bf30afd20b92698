#include <sylva/experiment/assembly/placement_input.hpp>

#include <cmath>

#include <fmt/format.h>

#include <sylva/core/error.hpp>
#include <sylva/plants/placement.hpp>

namespace sylva {

std::vector<Vec3> read_placement(YamlMap& e, const Scene& scene, double z, std::uint64_t seed, long long max_count) {
  const Tile& tile = scene.tile();  // local
  std::vector<Vec3> at;
  if (e.has("positions")) {
    const YAML::Node list = e.node()["positions"];
    if (!list.IsSequence()) e.fail("positions", "expected a list of [x, y] pairs in metres");
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (!list[i].IsSequence() || list[i].size() != 2)
        throw InputError(e.where("positions"), fmt::format("{}.positions[{}]: expected [x, y]", e.path(), i));
      double xy[2] = {0, 0};
      for (std::size_t k = 0; k < 2; ++k) {
        const YAML::Node n = list[i][k];
        if (!n.IsScalar() || !YAML::convert<double>::decode(n, xy[k]) || !std::isfinite(xy[k]))
          throw InputError(SourceLocation{e.file(), n.Mark().line + 1, n.Mark().column + 1},
                           fmt::format("{}.positions[{}][{}]: expected a number, found '{}'", e.path(), i, k,
                                       n.IsScalar() ? n.Scalar() : "a list or mapping"));
      }
      at.push_back(tile.wrap(scene.to_local({xy[0], xy[1], z})));
    }
    e.mark_read("positions");
  } else {
    std::size_t count = 0;
    if (e.has("count") && e.has("density")) e.fail("density", "give count or density, not both");
    if (e.has("density")) count = std::size_t(std::llround(e.get_number("density", 0, 1e5) * tile.area()));
    else {
      const long long c = e.get<long long>("count");
      if (c < 0 || c > max_count) e.fail("count", fmt::format("{} is outside [0, {}]", c, max_count));
      count = std::size_t(c);
    }
    const std::string placement = e.get_or<std::string>("placement", "random");
    if (placement == "grid") at = grid_positions(tile, count, z);
    else if (placement == "random") {
      try {
        at = random_positions(tile, count, e.get_number_or("min_spacing", 0, 0, 1e4), seed, z);
      } catch (const InputError& err) {
        if (err.where()) throw;
        throw InputError(e.where(e.has("min_spacing") ? "min_spacing" : "count"), err.what());
      }
    } else e.fail("placement", fmt::format("'{}' is not random or grid", placement));
  }
  return at;
}

}  // namespace sylva

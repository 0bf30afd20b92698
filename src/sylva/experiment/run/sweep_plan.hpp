#pragma once
// What a `sweep:` section asks for: its keys, their values, and how they combine (docs/experiment.md):
//   sweep:
//     scene.plants[0].lai: {from: 0.5, to: 3.0, step: 0.5}   # a dimension of its own
//     zip:                                                   # keys varying together: one dimension
//       sun.zenith: [32.1, 41.5, 55.0]
//       sun.azimuth: [151, 160, 171]
// Every dimension's values are combined with every other's (a grid, the first dimension slowest); the
// keys of a zipped group (`zip`, or `zip_NAME` for several groups) take their i-th values together. A key
// is a dotted path into the file, with an index for an entry of a list (`scene.plants[0].lai`).

#include <cstddef>
#include <string>
#include <vector>

#include <sylva/experiment/spec/spec.hpp>

namespace sylva {

struct SweepAxis {
  std::string key;                  // dotted path, e.g. "sun.zenith"
  std::vector<std::string> values;  // as YAML scalars, or YAML flow text for a list value
  std::string dimension;            // the key itself, or its zipped group's name ("zip", "zip_dates")
};

// The sweep of a specification: its axes (one per key, in the file's order) and dimensions.
class SweepPlan {
 public:
  struct Dimension {
    std::string name;               // the key, or the zipped group's name
    std::vector<std::size_t> axes;  // the keys varying along it
    std::size_t size = 0;           // its number of values
  };

  // The plan of the spec's sweep section; InputError at the line of a bad entry, among them a key that
  // leads nowhere in the file (an index past the end of its list, a key below a number). Empty without one.
  static SweepPlan read(const ExperimentSpec& spec);

  bool empty() const { return m_axes.empty(); }
  const std::vector<SweepAxis>& axes() const { return m_axes; }
  const std::vector<Dimension>& dimensions() const { return m_dimensions; }
  std::size_t combinations() const;
  // Combination i's value index along each dimension (the last dimension varies fastest).
  std::vector<std::size_t> indices(std::size_t i) const;
  // Combination i's value of each axis, in axis order.
  std::vector<std::string> values(std::size_t i) const;
  // "scene.plants[0].lai=1.5, sun.zenith=30" for messages.
  std::string describe(std::size_t i) const;

  // The specification of combination i: the base without its sweep section, each key set to its value.
  // Every value keeps the place of the sweep entry it came from, so that an error in it names that line.
  ExperimentSpec spec_of(const ExperimentSpec& base, std::size_t i) const;

 private:
  std::vector<SweepAxis> m_axes;
  std::vector<Dimension> m_dimensions;
};

// Whether a key of the sweep section names a zipped group (`zip`, `zip_NAME`) rather than a key path.
bool is_zip_group(const std::string& key);

}  // namespace sylva

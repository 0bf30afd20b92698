#pragma once
// What the report's charts of a sweep stand on (docs/report.md, "Sweeps"): for each dimension of the sweep
// (sweep_folder.hpp) an x axis, numeric or categorical, labelled with its keys and their unit; and which
// components of energy.csv are the canopy, whose absorption the page sums. The page itself filters the rows
// (one view, fixed values of the other dimensions) as its <select> controls choose.

#include <string>
#include <sylva/report/run_folder.hpp>
#include <vector>

namespace sylva {

struct SweepAxisView {
  std::string name;               // the dimension's name (its key when it has one key)
  std::vector<std::string> keys;  // its keys
  // The axis title: the keys, with the unit of the one the positions come from: "sun.zenith (degrees)".
  std::string label;
  std::vector<std::string> value_labels;  // per value: its keys' values, "0.5" or "0.5, 20"
  // Per value, its place on the axis: the values of the first key whose values are all distinct finite
  // numbers; empty when no key's are (a categorical axis: the values in order, evenly spaced).
  std::vector<double> x;
  std::string x_key;  // the key x comes from; empty for a categorical axis
};

struct SweepPage {
  std::vector<SweepAxisView> axes;  // one per dimension, in the sweep's order
  // The components of energy.csv's absorbed_<c> columns: the ground ("soil" when there is one, else the
  // first named soil or ground; empty when none is) and the others, the canopy.
  std::string ground;
  std::vector<std::string> canopy;
};

// The unit of a swept key, from its last part ("sun.zenith": degrees, "scene.plants[0].lai": m²/m²); empty
// when it is not known or the value is a pure number.
std::string swept_key_unit(const std::string& key);

// For a folder read by read_run_folder that holds a sweep (InternalError otherwise).
SweepPage make_sweep_page(const RunFolder& folder);

}  // namespace sylva

#include <sylva/experiment/spec/option_tables.hpp>

#include <fmt/format.h>

#include <sylva/experiment/experiment.hpp>

namespace sylva {
namespace {

template <class S> void append(std::vector<OptionRow>& rows, std::span<const Option<S>> table) {
  for (OptionRow& r : option_rows(table)) rows.push_back(std::move(r));
}

}  // namespace

std::vector<std::string_view> option_sections() { return {"sun", "sky", "radiosity", "photon", "sensor"}; }

std::vector<OptionRow> section_option_rows(std::string_view section) {
  std::vector<OptionRow> rows;
  if (section == "sun") {
    append(rows, sun_options());
    rows.push_back({"irradiance", "1 per band", "> 0", "W/m^2",
                    "E_h, total horizontal irradiance at the top: one per band, or one number meaning the same in every band"});
  } else if (section == "sky") {
    append(rows, sky_options());
  } else if (section == "radiosity") {
    append(rows, radiosity_options());
    append(rows, radiosity_setup_options());
  } else if (section == "photon") {
    append(rows, photon_options());
  } else if (section == "sensor") {
    append(rows, sensor_options());
    rows.push_back({"plane", "principal", "principal, cross or [0, 360)", "degrees",
                    "`principal` (the sun's azimuth), `cross` (+90), or an azimuth; or a list of them, `[principal, cross, "
                    "30]`, each swept over the same zeniths (listed plane after plane)"});
    rows.push_back({"zenith", "`{from: -65, to: 65, step: 5}`", "(-90, 90)", "degrees",
                    "signed view zeniths (> 0 toward the plane's azimuth): a range, a list (`[0, 20, -40]`) or one number"});
    rows.push_back({"hemisphere", "", "", "degrees", "instead of planes: `{max_zenith: 75, zenith_step: 5, azimuth_step: 15}`"});
    rows.push_back({"views", "", "zenith [0, 89.9], azimuth [0, 360)", "degrees",
                    "instead of planes: an explicit list `[{zenith: 10, azimuth: 45}, ...]` (the sensor's azimuth); "
                    "brf.csv holds them, no plot is drawn"});
  } else {
    throw InputError(fmt::format("'{}' is not a section with an option table", section));
  }
  return rows;
}

std::string section_options_markdown(std::string_view section) {
  return options_markdown(section_option_rows(section), section);
}

}  // namespace sylva

#include <sylva/experiment/spec/settings.hpp>

#include <cmath>

#include <fmt/format.h>

#include <sylva/experiment/spec/spectra_input.hpp>
#include <sylva/input/options_input.hpp>

namespace sylva {
namespace {

// The views of a sensor section: a plane sweep, or a hemispherical grid with its spacing (degrees).
struct ViewSet {
  std::vector<ViewDirection> views;
  ViewLayout layout = ViewLayout::plane;
  double zenith_step = 5, azimuth_step = 15;  // hemisphere only
};

void set_views(Experiment& x, ViewSet v) {
  x.views = std::move(v.views);
  x.view_layout = v.layout;
  x.grid_zenith_step = v.zenith_step;
  x.grid_azimuth_step = v.azimuth_step;
}


// One entry of sensor.plane: principal, cross, or an azimuth in degrees; `what` names it in errors.
double read_plane(YamlMap& s, const std::string& p, const std::string& what, const Illumination& light) {
  if (p == "principal") return light.sun_azimuth_deg;
  if (p == "cross") return std::fmod(light.sun_azimuth_deg + 90, 360);
  double plane = 0;
  try {
    std::size_t used = 0;
    plane = std::stod(p, &used);
    if (used != p.size()) throw std::invalid_argument(p);
  } catch (const std::exception&) {
    s.fail("plane", fmt::format("{}'{}' is not principal, cross, or an azimuth in degrees", what, p));
  }
  if (plane < 0 || plane >= 360) s.fail("plane", fmt::format("{}azimuth {} is outside [0, 360)", what, plane));
  return plane;
}

// sensor.plane: one plane or a list of them (default: the principal plane).
std::vector<double> read_planes(YamlMap& s, const Illumination& light) {
  if (!s.has("plane")) return {light.sun_azimuth_deg};
  const YAML::Node n = s.node()["plane"];
  if (!n.IsSequence()) return {read_plane(s, s.get<std::string>("plane"), "", light)};
  s.mark_read("plane");
  if (n.size() == 0) s.fail("plane", "an empty list of planes");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string what = fmt::format("[{}]: ", i);
    if (!n[i].IsScalar()) s.fail("plane", what + "expected principal, cross or an azimuth");
    const double p = read_plane(s, n[i].as<std::string>(), what, light);
    for (double q : out)
      if (std::abs(q - p) < 1e-9) s.fail("plane", fmt::format("{}the plane of azimuth {:g} is listed twice", what, p));
    out.push_back(p);
  }
  return out;
}

// sensor.zenith: a range {from, to, step}, a list of signed view zeniths, or one (degrees).
std::vector<double> read_zeniths(YamlMap& s) {
  double from = -65, to = 65, step = 5;
  if (s.has("zenith")) {
    const YAML::Node n = s.node()["zenith"];
    if (n.IsSequence()) {
      const std::vector<double> z = s.get_numbers("zenith", 0);
      if (z.empty()) s.fail("zenith", "an empty list of view zeniths");
      for (double v : z)
        if (!(std::abs(v) < 90)) s.fail("zenith", fmt::format("view zenith {} degrees reaches the horizon (|vza| must be below 90)", v));
      return z;
    }
    if (n.IsScalar()) return {s.get_number("zenith", -89.9, 89.9)};
    YamlMap z = s.map("zenith");
    from = z.get_number_or("from", from, -89.9, 89.9);
    to = z.get_number_or("to", to, -89.9, 89.9);
    step = z.get_number_or("step", step, 1e-3, 180);
  }
  std::vector<double> out;
  try {
    for (const ViewDirection& v : plane_sweep(0, from, to, step)) out.push_back(v.vza_deg);
  } catch (const InputError& e) {
    throw InputError(s.where("zenith"), std::string("sensor.zenith: ") + e.what());
  }
  return out;
}

// sensor.views: an explicit list of {zenith, azimuth} (degrees: zenith in [0, 89.9], the sensor's azimuth
// in [0, 360)), each view once: a key of another name, and a view listed twice, are errors at their line.
std::vector<ViewDirection> read_view_list(YamlMap& s) {
  std::vector<ViewDirection> out;
  std::vector<YamlMap> views = s.maps("views");
  for (std::size_t i = 0; i < views.size(); ++i) {
    YamlMap& v = views[i];
    for (const std::string& k : v.keys())
      if (k != "zenith" && k != "azimuth")
        v.fail(k, "is not a key of a view (known keys: zenith, azimuth; the zenith is unsigned, 0 to 89.9, the "
                  "sensor's azimuth gives its side)");
    const double zenith = v.get_number("zenith", 0, 89.9), azimuth = v.get_number("azimuth", 0, 360);
    if (azimuth == 360) v.fail("azimuth", "360 is outside [0, 360) (the same azimuth is 0)");
    out.push_back({zenith, azimuth});
    for (std::size_t j = 0; j < i; ++j)
      if (out[j].vza_deg == zenith && (zenith == 0 || out[j].vaa_deg == azimuth))
        v.fail("zenith", fmt::format("sensor.views[{}] is the same view as sensor.views[{}] (zenith {}{}): list each "
                                     "view once", i, j, zenith, zenith == 0 ? ", nadir at any azimuth" : fmt::format(", azimuth {}", azimuth)));
  }
  if (out.empty()) s.fail("views", "an empty list of views");
  return out;
}

ViewSet read_views(YamlMap& s, const Illumination& light) {
  ViewSet out;
  if (s.has("hemisphere")) {
    YamlMap h = s.map("hemisphere");
    const double zmax = h.get_number_or("max_zenith", 75, 0, 89);
    out.zenith_step = h.get_number_or("zenith_step", 5, 0.1, 90);
    out.azimuth_step = h.get_number_or("azimuth_step", 15, 0.1, 360);
    out.layout = ViewLayout::hemisphere;
    out.views = hemisphere_grid(zmax, out.zenith_step, out.azimuth_step);
    return out;
  }
  if (s.has("views")) {
    for (const char* k : {"plane", "zenith"})
      if (s.has(k)) s.fail(k, "sensor.views lists its views itself: leave out sensor.plane and sensor.zenith");
    out.layout = ViewLayout::list;
    out.views = read_view_list(s);
    return out;
  }
  const std::vector<double> planes = read_planes(s, light);
  const std::vector<double> zeniths = read_zeniths(s);
  out.layout = ViewLayout::plane;
  for (double p : planes) {
    const std::vector<ViewDirection> v = plane_views(p, zeniths);
    out.views.insert(out.views.end(), v.begin(), v.end());
  }
  return out;
}


Illumination read_light(YamlMap& top, const BandSet& bands) {
  Illumination light;
  if (top.has("sun")) {
    YamlMap s = top.map("sun");
    read_options(s, light, sun_options());
    if (s.has("irradiance")) {
      // One number a band, or one number for every band.
      const bool one = s.node()["irradiance"].IsScalar();
      const auto v = one ? std::vector<double>(bands.size(), s.get_number("irradiance", -1e300, 1e300))
                         : s.get_numbers("irradiance", bands.size());
      for (double e : v)
        if (!(e > 0)) s.fail("irradiance", fmt::format("{} W/m^2 is not positive", e));
      light.horizontal_irradiance = BandValues(v);
    }
  }
  if (top.has("sky")) {
    YamlMap sky = top.map("sky");
    read_options(sky, light, sky_options());
  }
  light.validate(bands);
  return light;
}

void read_solvers(YamlMap& top, Experiment& x) {
  x.radiosity.form_factors.seed = x.seed;
  x.radiosity.keep_form_factors = false;  // a run solves once (a sweep that solves again keeps them)
  if (top.has("radiosity")) {
    YamlMap r = top.map("radiosity");
    read_options(r, x.radiosity, radiosity_options());
    read_options(r, x.setup, radiosity_setup_options());
  }
  const std::string solver = top.get_or<std::string>("solver", "radiosity");
  bool known = false;
  for (SolverKind k : {SolverKind::radiosity, SolverKind::photon, SolverKind::both})
    if (solver == solver_kind_name(k)) {
      x.solver = k;
      known = true;
    }
  if (!known) top.fail("solver", fmt::format("'{}' is not radiosity, photon or both", solver));
  x.photon.seed = x.seed;
  if (top.has("photon")) {
    YamlMap p = top.map("photon");
    read_options(p, x.photon, photon_options());
  }
}

void read_sensor(YamlMap& top, const Illumination& light, Experiment& x) {
  x.sensor.seed = x.seed;
  if (!top.has("sensor")) {
    YamlMap empty = YamlMap::load_string("{}", top.file());
    set_views(x, read_views(empty, light));
    return;
  }
  YamlMap s = top.map("sensor");
  read_options(s, x.sensor, sensor_options());
  try {
    x.sensor.validate();
  } catch (const InputError& e) {
    throw InputError(s.where("batches"), e.what());
  }
  set_views(x, read_views(s, light));
}

void read_images(YamlMap& top, Experiment& x) {
  if (!top.has("images")) return;
  const bool rgb = x.bands.find("red") && x.bands.find("green") && x.bands.find("blue");
  for (YamlMap im : top.maps("images")) {
    ImageSpec spec;
    const double z = im.get_number_or("zenith", 0, 0, 89);
    spec.view = {z, im.get_number_or("azimuth", 0, 0, 359.999999)};
    spec.width = int(im.get_number_or("width", 512, 8, 8192));
    spec.height = int(im.get_number_or("height", spec.width, 8, 8192));
    spec.band = im.get_or<std::string>("band", rgb ? "rgb" : x.bands[0].name);
    if (spec.band != "rgb" && !x.bands.find(spec.band)) im.fail("band", fmt::format("'{}' is not a band of this experiment", spec.band));
    if (spec.band == "rgb" && !rgb) im.fail("band", "rgb needs bands named red, green and blue");
    x.images.push_back(spec);
  }
}


// `outputs: [brf.csv, plots]` or `outputs: all`.
void read_outputs(YamlMap& top, Experiment& x) {
  if (!top.has("outputs")) return;
  top.mark_read("outputs");
  const YAML::Node& n = top.node()["outputs"];
  std::vector<std::string> names;
  if (n.IsScalar()) names.push_back(n.Scalar());
  else if (n.IsSequence())
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) top.fail("outputs", fmt::format("[{}] is not a name (a file such as brf.csv, or plots)", i));
      names.push_back(n[i].Scalar());
    }
  else top.fail("outputs", "expected a name or a list of names (brf.csv, plots, ...)");
  x.outputs = parse_output_selection(std::move(names), top.where("outputs"));
}


}  // namespace

// The settings, in the order the file's reader checks them; the light is the world's.
Illumination read_settings(YamlMap& top, Experiment& x) {
  if (top.has("sweep")) {  // read by the sweep runner (experiment/run/sweep.hpp)
    top.mark_read("sweep");
    x.sweep_section = top.where("sweep");
  }
  const long long seed = top.get_or<long long>("seed", 1);
  if (seed < 0) top.fail("seed", fmt::format("{} is negative", seed));
  x.seed = std::uint64_t(seed);
  x.bands = read_bands(top);
  const Illumination light = read_light(top, x.bands);
  read_solvers(top, x);
  read_sensor(top, light, x);
  read_images(top, x);
  read_outputs(top, x);
  if (x.solver != SolverKind::radiosity && x.sensor.projection == Projection::perspective)
    top.fail("solver", "photon tracing estimates the orthographic BRF only; use sensor.type: orthographic");
  if (x.solver == SolverKind::photon && !x.images.empty())
    top.fail("solver", "images are rendered from the radiosity solution; use solver: radiosity or both");
  return light;
}

std::span<const Option<RadiositySetup>> radiosity_setup_options() {
  using O = RadiositySetup;
  static constexpr OptionKeyword sizes[] = {{"auto", -1}, {"off", 0}};
  static const Option<O> rows[] = {
      {{"replicates", OptionKind::integer, 1, 64, "solutions",
        "independent radiosity solutions that share the run's `rays_per_side` and `sun_samples` (each K/R and S/R, "
        "rounded up to a full stratification grid, from its own random streams; solved one at a time, so the cost and "
        "memory are about one solution's): outputs are their mean, and the BRF `stderr` adds the solution's noise, "
        "from the replicates' differences along the same sensor rays, to the sensor's (docs/physics.md, \"Elements, "
        "and the error bars of the solution\"); with 1 the stderr is the sensor's alone and leaves out the solution's "
        "noise (0.15% in the NIR on a 2 m tile of 5 cm leaves, against the sensor's 0.18%)"},
       SYLVA_OPTION_FIELD(O, replicates)},
      {{"element_size", OptionKind::real, 1e-4, 1e4, "m",
        "patches larger than this (squared: the element area) are split into triangular elements, each with its own "
        "sunlit fraction, form-factor rays and exitance, for every solver; `auto` is twice the leaf size (the square "
        "root of the area-weighted median area of the patches of transmitting components), `off` splits nothing. Crown "
        "facets and trunks stay whole. patches.csv sums the elements of each input patch; scene.ply shows the elements. "
        "The summary line `elements: ...` says what was split",
        {}, sizes},
       SYLVA_OPTION_FIELD(O, element_size)},
  };
  return rows;
}


}  // namespace sylva

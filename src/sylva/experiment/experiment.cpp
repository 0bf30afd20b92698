#include <sylva/experiment/experiment.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include <sylva/experiment/crowns_file.hpp>
#include <sylva/experiment/scene_file.hpp>

namespace sylva {
namespace {

BandSet read_bands(YamlMap& top) {
  std::vector<Band> bands;
  const std::vector<YamlMap> items = top.maps("bands");
  for (YamlMap b : items) {
    Band band;
    band.name = b.get<std::string>("name");
    band.centre_nm = b.get_number("nm", 1, 1e6);
    if (b.has("width_nm")) band.width_nm = b.get_number("width_nm", 1e-3, 1e6);
    b.finish({"name", "nm", "width_nm"});
    bands.push_back(band);
  }
  if (bands.empty()) top.fail("bands", "the list of bands is empty");
  try {
    return BandSet(std::move(bands));
  } catch (const InputError& e) {
    throw InputError(top.where("bands"), e.what());
  }
}

BandValues read_values(YamlMap& m, const std::string& key, const BandSet& bands) {
  const auto v = m.get_numbers(key, 0);
  if (v.size() != bands.size())
    m.fail(key, fmt::format("has {} values for {} bands ({})", v.size(), bands.size(), [&] {
             std::string s;
             for (const Band& b : bands) s += (s.empty() ? "" : ", ") + b.name;
             return s;
           }()));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] < 0 || v[i] > 1)
      throw InputError(m.where(key), fmt::format("{}[{}] = {} ({}) is outside [0, 1]", m.key_path(key), i, v[i], bands.label(i)));
  return BandValues(v);
}

ComponentOptics read_material(YamlMap m, const std::string& name, const BandSet& bands, bool is_ground) {
  std::string kind = m.get_or<std::string>("kind", is_ground ? "ground" : (m.has("transmittance") ? "leaf" : "opaque"));
  ComponentOptics c;
  const BandValues rho = read_values(m, "reflectance", bands);
  if (kind == "leaf") {
    const BandValues tau = m.has("transmittance") ? read_values(m, "transmittance", bands) : BandValues(bands.size(), 0.0);
    c = ComponentOptics::two_sided(name, rho, tau);
    if (m.has("back_reflectance")) c.back.reflectance = read_values(m, "back_reflectance", bands);
    if (m.has("back_transmittance")) c.back.transmittance = read_values(m, "back_transmittance", bands);
  } else if (kind == "opaque" || kind == "ground") {
    if (m.has("transmittance")) {
      const BandValues tau = read_values(m, "transmittance", bands);
      for (double t : tau)
        if (t != 0) m.fail("transmittance", fmt::format("a {} material transmits nothing; use kind: leaf", kind));
    }
    c = kind == "ground" ? ComponentOptics::ground(name, rho) : ComponentOptics::opaque(name, rho);
    if (kind == "opaque" && m.has("back_reflectance")) c.back.reflectance = read_values(m, "back_reflectance", bands);
  } else {
    m.fail("kind", fmt::format("'{}' is not one of leaf, opaque, ground", kind));
  }
  m.finish({"kind", "reflectance", "transmittance", "back_reflectance", "back_transmittance"});
  try {
    validate(c, bands);
  } catch (const InputError& e) {
    throw InputError(m.where(), fmt::format("materials.{}: {}", name, e.what()));
  }
  return c;
}

std::vector<ViewDirection> read_views(YamlMap& s, const Illumination& light, std::string& layout, double* steps) {
  if (s.has("hemisphere")) {
    YamlMap h = s.map("hemisphere");
    const double zmax = h.get_number_or("max_zenith", 75, 0, 89);
    const double zs = h.get_number_or("zenith_step", 5, 0.1, 90);
    const double as = h.get_number_or("azimuth_step", 15, 0.1, 360);
    h.finish({"max_zenith", "zenith_step", "azimuth_step"});
    layout = "hemisphere";
    steps[0] = zs;
    steps[1] = as;
    return hemisphere_grid(zmax, zs, as);
  }
  double plane = light.sun_azimuth_deg;
  if (s.has("plane")) {
    const std::string p = s.get<std::string>("plane");
    if (p == "principal") plane = light.sun_azimuth_deg;
    else if (p == "cross") plane = std::fmod(light.sun_azimuth_deg + 90, 360);
    else {
      try {
        std::size_t used = 0;
        plane = std::stod(p, &used);
        if (used != p.size()) throw std::invalid_argument(p);
      } catch (const std::exception&) {
        s.fail("plane", fmt::format("'{}' is not principal, cross, or an azimuth in degrees", p));
      }
      if (plane < 0 || plane >= 360) s.fail("plane", fmt::format("azimuth {} is outside [0, 360)", plane));
    }
  }
  double from = -65, to = 65, step = 5;
  if (s.has("zenith")) {
    YamlMap z = s.map("zenith");
    from = z.get_number_or("from", from, -89.9, 89.9);
    to = z.get_number_or("to", to, -89.9, 89.9);
    step = z.get_number_or("step", step, 1e-3, 180);
    z.finish({"from", "to", "step"});
  }
  layout = "plane";
  try {
    return plane_sweep(plane, from, to, step);
  } catch (const InputError& e) {
    throw InputError(s.where("zenith"), std::string("sensor.zenith: ") + e.what());
  }
}

}  // namespace

Experiment parse_experiment(const std::string& text, const std::string& name) {
  return parse_experiment(YamlMap::load_string(text, name).node(), text, name);
}

Experiment parse_experiment(const YAML::Node& root, const std::string& text, const std::string& name) {
  Experiment x;
  x.source = text;
  YamlMap top(root, name, "");
  if (top.has("sweep")) top.map("sweep");  // read by the sweep runner (experiment/sweep.hpp)
  const long long seed = top.get_or<long long>("seed", 1);
  if (seed < 0) top.fail("seed", fmt::format("{} is negative", seed));
  x.seed = std::uint64_t(seed);
  x.bands = read_bands(top);
  x.optics = OpticalTable(x.bands);

  // The scene first: it says which component is the ground.
  x.scene = build_scene(top.map("scene"), &x.scene_report);
  const std::string& ground = x.scene_report.ground_component;

  YamlMap materials = top.map("materials");
  for (const std::string& key : materials.keys()) {
    const bool is_ground = key == ground;
    x.optics.add(read_material(materials.map(key), key, x.bands, is_ground));
  }
  materials.finish({});
  add_crown_optics(x);
  x.optics.resolve(x.scene);  // every component of the scene has optics

  if (top.has("sun")) {
    YamlMap s = top.map("sun");
    x.light.sun_zenith_deg = s.get_number_or("zenith", 45, 0, 89);
    x.light.sun_azimuth_deg = s.get_number_or("azimuth", 180, 0, 359.999999);
    if (s.has("irradiance")) {
      const auto v = s.get_numbers("irradiance", x.bands.size());
      for (double e : v)
        if (!(e > 0)) s.fail("irradiance", fmt::format("{} W/m^2 is not positive", e));
      x.light.horizontal_irradiance = BandValues(v);
    }
    s.finish({"zenith", "azimuth", "irradiance"});
  }
  finish_crowns(x);  // the paper scheme's labels depend on the sun
  if (top.has("sky")) {
    YamlMap s = top.map("sky");
    x.light.diffuse_fraction = s.get_number_or("diffuse_fraction", 0, 0, 1);
    s.finish({"diffuse_fraction"});
  }
  x.radiosity.form_factors.seed = x.seed;
  if (top.has("radiosity")) {
    YamlMap r = top.map("radiosity");
    x.radiosity.form_factors.rays_per_side = int(r.get_number_or("rays_per_side", 64, 1, 65025));
    x.radiosity.sun_samples = int(r.get_number_or("sun_samples", 16, 1, 1 << 20));
    x.radiosity.tolerance = r.get_number_or("tolerance", 1e-6, 1e-12, 0.1);
    x.radiosity.max_iterations = int(r.get_number_or("max_iterations", 10000, 1, 1e7));
    r.finish({"rays_per_side", "sun_samples", "tolerance", "max_iterations"});
  }
  const std::string solver = top.get_or<std::string>("solver", "radiosity");
  if (solver == "radiosity") x.solver = SolverKind::radiosity;
  else if (solver == "photon") x.solver = SolverKind::photon;
  else if (solver == "both") x.solver = SolverKind::both;
  else top.fail("solver", fmt::format("'{}' is not radiosity, photon or both", solver));
  x.photon.seed = x.seed;
  if (top.has("photon")) {
    YamlMap p = top.map("photon");
    x.photon.photons = std::uint64_t(std::llround(p.get_number_or("photons", double(x.photon.photons), 32, 0x1.0p34)));
    x.photon.photons_per_batch = int(p.get_number_or("photons_per_batch", x.photon.photons_per_batch, 16, 1 << 24));
    x.photon.stream = std::uint64_t(std::llround(p.get_number_or("stream", 0, 0, 1e15)));
    x.photon.max_scatterings = int(p.get_number_or("max_scatterings", x.photon.max_scatterings, 1, 1e9));
    p.finish({"photons", "photons_per_batch", "stream", "max_scatterings"});
  }
  x.sensor.seed = x.seed;
  if (top.has("sensor")) {
    YamlMap s = top.map("sensor");
    const std::string type = s.get_or<std::string>("type", "orthographic");
    if (type == "orthographic") x.sensor.projection = Projection::orthographic;
    else if (type == "perspective") x.sensor.projection = Projection::perspective;
    else s.fail("type", fmt::format("'{}' is not orthographic or perspective", type));
    x.sensor.fov_deg = s.get_number_or("fov", 10, 1e-3, 89);
    x.sensor.distance_m = s.get_number_or("distance", 100, 1e-3, 1e7);
    x.sensor.rays_per_view = int(s.get_number_or("rays", 16384, 16, 1 << 26));
    x.sensor.batches = int(s.get_number_or("batches", 16, 2, 1024));
    x.sensor.gather_rays = int(s.get_number_or("final_gather", x.sensor.gather_rays, 0, 4096));
    x.views = read_views(s, x.light, x.view_layout, &x.grid_zenith_step);
    s.finish({"type", "fov", "distance", "rays", "batches", "final_gather", "plane", "zenith", "hemisphere"});
  } else {
    YamlMap empty = YamlMap::load_string("{}", name);
    x.views = read_views(empty, x.light, x.view_layout, &x.grid_zenith_step);
  }
  if (top.has("images")) {
    for (YamlMap im : top.maps("images")) {
      ImageSpec spec;
      const double z = im.get_number_or("zenith", 0, 0, 89);
      spec.view = {z, im.get_number_or("azimuth", 0, 0, 359.999999)};
      spec.width = int(im.get_number_or("width", 512, 8, 8192));
      spec.height = int(im.get_number_or("height", spec.width, 8, 8192));
      spec.band = im.get_or<std::string>("band", x.bands.find("red") && x.bands.find("green") && x.bands.find("blue") ? "rgb" : x.bands[0].name);
      if (spec.band != "rgb" && !x.bands.find(spec.band)) im.fail("band", fmt::format("'{}' is not a band of this experiment", spec.band));
      if (spec.band == "rgb" && !(x.bands.find("red") && x.bands.find("green") && x.bands.find("blue")))
        im.fail("band", "rgb needs bands named red, green and blue");
      im.finish({"zenith", "azimuth", "width", "height", "band"});
      x.images.push_back(spec);
    }
  }
  if (x.solver != SolverKind::radiosity && x.sensor.projection == Projection::perspective)
    top.fail("solver", "photon tracing estimates the orthographic BRF only; use sensor.type: orthographic");
  if (x.solver == SolverKind::photon && !x.images.empty())
    top.fail("solver", "images are rendered from the radiosity solution; use solver: radiosity or both");
  top.finish({"seed", "bands", "materials", "scene", "sun", "sky", "radiosity", "solver", "photon", "sensor", "images", "sweep"});
  x.light.validate(x.bands);
  return x;
}

Experiment load_experiment(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw IoError(fmt::format("cannot open '{}'", file.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  // Relative paths inside the file (meshes) resolve against its folder: YamlMap does it from the name.
  Experiment x = parse_experiment(ss.str(), file.string());
  x.path = file;
  x.name = file.stem().string();
  return x;
}

}  // namespace sylva

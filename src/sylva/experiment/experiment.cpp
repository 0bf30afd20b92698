#include <sylva/experiment/experiment.hpp>

#include <sylva/experiment/assembly/world.hpp>
#include <sylva/experiment/spec/settings.hpp>
#include <sylva/radiative/replicates.hpp>

namespace sylva {

Experiment build(const ExperimentSpec& spec, BuildCache* cache) {
  Experiment x;
  x.source = spec.text;
  x.path = spec.path;
  x.name = spec.name();
  // Relative paths inside the file (meshes) resolve against its folder: YamlMap does it from the name.
  YamlMap top = YamlMap::from_node(spec.root, spec.file);
  const Illumination light = read_settings(top, x);
  // Every key of the sections read so far is checked before the scene, the long part, is built; the
  // scene and the materials are read next (their own keys are checked at the end).
  for (const char* later : {"scene", "materials"})
    if (top.has(later)) top.mark_read(later);
  top.finish();
  x.world = read_world(top, x, light, cache);
  top.finish();
  return x;
}

void check_settings(const ExperimentSpec& spec) {
  Experiment x;
  YamlMap top = YamlMap::from_node(spec.root, spec.file);
  read_settings(top, x);
  check_material_entries(top, x.bands);
  if (top.has("scene")) top.mark_read("scene");
  top.finish();
}

Experiment parse_experiment(const std::string& text, const std::string& name) {
  return build(ExperimentSpec::parse(text, name));
}

Experiment load_experiment(const std::filesystem::path& file) { return build(ExperimentSpec::load(file)); }

namespace {

int share(int total, int replicates) { return (total + replicates - 1) / replicates; }

}  // namespace

RadiosityOptions Experiment::radiosity_replicate(int r) const {
  RadiosityOptions o = radiosity;
  o.form_factors.rays_per_side = share(radiosity.form_factors.rays_per_side, setup.replicates);
  o.sun_samples = share(radiosity.sun_samples, setup.replicates);
  o.form_factors.seed = replicate_seed(radiosity.form_factors.seed, r);
  return o;
}


const char* solver_kind_name(SolverKind k) {
  return k == SolverKind::radiosity ? "radiosity" : (k == SolverKind::photon ? "photon" : "both");
}

const char* view_layout_name(ViewLayout l) {
  return l == ViewLayout::plane ? "plane" : l == ViewLayout::hemisphere ? "hemisphere" : "list";
}

}  // namespace sylva

#include <sylva/experiment/spec/spec.hpp>

#include <sylva/core/resources.hpp>
#include <sylva/input/yaml_input.hpp>

namespace sylva {

ExperimentSpec ExperimentSpec::parse(const std::string& text, const std::string& file) {
  ExperimentSpec spec;
  spec.root.reset(YamlMap::load_string(text, file).node());
  spec.text = text;
  spec.file = file;
  return spec;
}

ExperimentSpec ExperimentSpec::load(const std::filesystem::path& file) {
  // A folder or a device is refused by name; the YAML tree takes many times the text.
  ExperimentSpec spec = parse(read_text_file(file, 16.0), file.string());
  spec.path = file;
  return spec;
}

bool ExperimentSpec::is_sweep() const { return root.IsMap() && root["sweep"]; }

std::string ExperimentSpec::name() const {
  return path.empty() ? std::string() : path.stem().string();
}


}  // namespace sylva

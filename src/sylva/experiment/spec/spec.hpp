#pragma once
// The specification of an experiment: what its file (or a dict) says, before anything is built or checked.

#include <filesystem>
#include <string>

#include <yaml-cpp/yaml.h>

namespace sylva {

// An experiment as its file (or a dict) gives it, before anything is built or checked: the YAML tree,
// each value with its source location, and the text it came from (pbrt-v4's parsed scene description).
// build() reads and checks it and assembles the world; a sweep varies it (experiment/run/sweep.hpp).
struct ExperimentSpec {
  YAML::Node root;
  std::string text;  // the file's text, kept in run.json
  std::string file;  // names it in messages and anchors relative paths ("exp.yaml", "<dict>")
  std::filesystem::path path;  // the file read, if any

  // InputError with the parser's line and column on a syntax error; IoError when the file cannot be read.
  static ExperimentSpec parse(const std::string& text, const std::string& file);
  static ExperimentSpec load(const std::filesystem::path& file);
  bool is_sweep() const;    // whether it has a `sweep:` section
  std::string name() const;  // the file's stem, or empty
};

}  // namespace sylva

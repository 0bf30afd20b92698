#pragma once
// Strict reading of YAML input files: every value is typed and range-checked where it is read, every
// error names file:line:column, the key path and the value, and a key nobody read is an error.
//
// Which keys are known is not typed beside the reads: every YamlMap of one document shares a record of
// the keys the code looked up (has(), get(), map(), ...) and of those it read. finish() then reports, at
// once, every key of the mapping (and of the mappings opened below it) that was never read, each with its
// own file:line:column and the keys that code looked up there (pbrt's looked-up flag; Mitsuba reports
// every unqueried property the same way). A key is known exactly when the code that runs reads it: a key
// that only another kind of entry reads (`back_transmittance` of an opaque material) is reported.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <sylva/core/error.hpp>

namespace sylva {

namespace input_detail {
struct Document;

// One step of a key path from a document's root: a mapping's key, or a list's index.
struct PathStep {
  std::string key;
  std::size_t index = 0;
  bool is_index = false;
};
}  // namespace input_detail

// What code read from a document while a ReadScope was open: every value it looked up (has, get, map,
// maps, mark_read, keys), at its key path from the root, present or absent. Code that reads its input only
// through YamlMap, and decides only from what it read, does the same work on any document that holds the
// same values at all those places (same_in): a sweep reuses a built scene on that ground (pbrt's looked-up
// flag turned into a dependency record).
class ReadLog {
 public:
  // Whether `root` holds, at every path this log read, the same value (the same absence for a key that
  // was absent); values compare as YAML trees, scalars by their text.
  bool same_in(const YAML::Node& root) const;
  std::size_t size() const { return m_entries.size(); }
  // Checks `root`'s numbers at the paths this log read through get_number() against the ranges they were
  // read with: the same InputError as reading them would give (a sweep checks every combination's values
  // so, before any work, after building its first scene). `file` names the document in messages.
  void check_ranges(const YAML::Node& root, const std::string& file) const;

 private:
  friend class YamlMap;
  struct Entry {
    std::vector<input_detail::PathStep> path;
    YAML::Node value;  // undefined: the key was absent
    std::optional<std::pair<double, double>> range;  // read by get_number(): its accepted [lo, hi]
  };
  std::vector<Entry> m_entries;
};

// A YAML mapping whose keys are recorded as they are looked up and read.
class YamlMap {
 public:
  // Parses a whole file; throws InputError with the parser's line and column on a syntax error.
  static YamlMap load_file(const std::filesystem::path& file);
  static YamlMap load_string(const std::string& text, const std::string& name);
  // A mapping of a tree the caller already holds (a document of its own for the key records). `file`
  // names it in messages and anchors relative paths; `path` is its key path ("" for a whole file).
  static YamlMap from_node(YAML::Node node, const std::string& file, const std::string& path = "");

  // Whether the key is present; either way the key becomes known here.
  bool has(const std::string& key) const;
  const YAML::Node& node() const { return m_node; }
  // Marks a key as read by code that takes its value from node() itself.
  void mark_read(const std::string& key);
  template <typename T> T get(const std::string& key);
  template <typename T> T get_or(const std::string& key, const T& fallback) {
    return has(key) ? get<T>(key) : fallback;
  }
  // A number that must lie in [lo, hi].
  double get_number(const std::string& key, double lo, double hi);
  double get_number_or(const std::string& key, double fallback, double lo, double hi) {
    return has(key) ? get_number(key, lo, hi) : fallback;
  }
  std::vector<double> get_numbers(const std::string& key, std::size_t count);  // count 0: any length
  YamlMap map(const std::string& key);
  // A list of mappings (`bands: [{name: red, nm: 671}, ...]`).
  std::vector<YamlMap> maps(const std::string& key);
  // The keys of this mapping, in file order (for mappings whose keys are names: materials, parameters).
  std::vector<std::string> keys() const;

  // Throws one InputError listing every key of this mapping, and of every mapping opened from it, that was
  // not read: one line each, "file:line:column: unknown key 'a.b' in a (known keys: ...)". The keys
  // reported once are not reported again by the finish() of an enclosing mapping.
  void finish() const;
  // finish() of several mappings at once: one InputError for all their unread keys, in file order.
  static void finish_all(const std::vector<YamlMap>& maps);

  SourceLocation where(const std::string& key) const;  // location of a key's value (or of the map)
  SourceLocation where() const;
  const std::string& file() const { return m_file; }
  const std::string& path() const { return m_path; }
  std::string key_path(const std::string& key) const { return m_path.empty() ? key : m_path + "." + key; }
  // Resolves a path given in the file relative to the file's folder.
  std::filesystem::path resolve_path(const std::string& value) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  friend class ReadScope;
  YamlMap(std::shared_ptr<input_detail::Document> doc, std::size_t parent, YAML::Node node, std::string file,
          std::string path, std::vector<input_detail::PathStep> steps);
  YAML::Node value(const std::string& key);
  // Adds what was read at `key` ("" for this mapping itself) to every open ReadLog of the document.
  void log_read(const std::string& key, const YAML::Node& value) const;
  void collect_unread(std::vector<std::pair<SourceLocation, std::string>>& out) const;

  std::shared_ptr<input_detail::Document> m_doc;
  std::size_t m_record = 0;  // this mapping's entry in the document's records
  YAML::Node m_node;
  std::string m_file, m_path;
  std::vector<input_detail::PathStep> m_steps;  // from the document's root
};

// While it lives, every read through a YamlMap of `map`'s document is added to `log` (scopes nest: an
// enclosing one records the reads too).
class ReadScope {
 public:
  ReadScope(const YamlMap& map, ReadLog& log);
  ~ReadScope();
  ReadScope(const ReadScope&) = delete;
  ReadScope& operator=(const ReadScope&) = delete;

 private:
  std::shared_ptr<input_detail::Document> m_doc;
  ReadLog* m_log;
};

}  // namespace sylva

#pragma once
// Tables of options: one row per user-settable member of an options struct (RadiosityOptions,
// PhotonOptions, BrfSensorOptions, ...), with its key, range, unit and a one-line doc. The default is the
// struct's own member initialiser, read from a default-constructed struct. From one table come the
// library's validate(), the reading of an experiment file or dict (input/options_input.hpp), run.json's
// record of every value used and the tables of docs/experiment.md (a test compares them), so that C++,
// Python and YAML users meet one rule.
//
// A row reads and writes its member as a double: whole numbers up to 2^53 are exact, a choice is its index
// in `choices`, a boolean 0 or 1.

#include <cmath>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <sylva/core/error.hpp>

namespace sylva {

enum class OptionKind { integer, real, boolean, choice };

// A name that stands for a special value of a number (element_size: auto = -1, off = 0).
struct OptionKeyword {
  std::string_view name;
  double value;
};

// What a row is, apart from its struct.
struct OptionInfo {
  std::string_view key;  // in its section of the file: radiosity.rays_per_side is "rays_per_side"
  OptionKind kind = OptionKind::real;
  double lo = 0, hi = 0;  // integer, real: the accepted range, both ends included
  std::string_view unit;  // "m", "degrees", "rays", ...; empty for a pure number
  std::string_view doc;   // one line
  std::span<const std::string_view> choices = {};   // choice: the names, by value
  std::span<const OptionKeyword> keywords = {};     // integer, real: names accepted beside numbers
  bool open_hi = false;                             // hi itself is outside: [0, 360) for an azimuth

  // Whether `value` is allowed: in range (or a keyword's value), whole for integers, a choice's index.
  bool accepts(double value) const;
  // The value as the file writes it: "auto", "perspective", "true", "64", "1e-06".
  std::string format(double value) const;
  // "[1, 65025]", "orthographic, perspective", "true, false"; keywords first ("auto, off or [1e-04, 10000]").
  std::string range_text() const;
};

template <class S> struct Option {
  OptionInfo info;
  double (*get)(const S&);
  void (*set)(S&, double);
};

namespace option_detail {
template <class T> double to_number(const T& v) {
  if constexpr (std::is_enum_v<T>) return double(static_cast<long long>(v));
  else return double(v);
}
template <class T> void from_number(T& member, double v) {
  if constexpr (std::is_floating_point_v<T>) member = T(v);
  else if constexpr (std::is_same_v<T, bool>) member = v != 0;
  else member = T(std::llround(v));
}
}  // namespace option_detail

// The get and set of a row, for a member (or a member of a member) of S.
#define SYLVA_OPTION_FIELD(S, member)                                              \
  [](const S& s) { return ::sylva::option_detail::to_number(s.member); },          \
      [](S& s, double v) { ::sylva::option_detail::from_number(s.member, v); }

// Throws InputError "radiosity.rays_per_side = 70000 is outside [1, 65025]" for the first value the table
// does not accept; `section` prefixes the key.
template <class S> void check_options(const S& s, std::span<const Option<S>> table, std::string_view section) {
  for (const Option<S>& o : table)
    if (const double v = o.get(s); !o.info.accepts(v))
      throw InputError(fmt::format("{}.{} = {} is outside {}", section, o.info.key, o.info.format(v), o.info.range_text()));
}

// A row as documents show it: key, default, range, unit, doc.
struct OptionRow {
  std::string key, default_value, range, unit, doc;
};

template <class S> std::vector<OptionRow> option_rows(std::span<const Option<S>> table, const S& defaults = S{}) {
  std::vector<OptionRow> out;
  for (const Option<S>& o : table)
    out.push_back({std::string(o.info.key), o.info.format(o.get(defaults)), o.info.range_text(), std::string(o.info.unit),
                   std::string(o.info.doc)});
  return out;
}

// One value of a struct with its row (run.json's record of what a run used).
struct OptionValue {
  const OptionInfo* info;
  double value;
};

template <class S> std::vector<OptionValue> option_values(const S& s, std::span<const Option<S>> table) {
  std::vector<OptionValue> out;
  for (const Option<S>& o : table) out.push_back({&o.info, o.get(s)});
  return out;
}

// A Markdown table of rows: | key | default | accepted | unit | meaning |, keys prefixed with `section.`.
std::string options_markdown(const std::vector<OptionRow>& rows, std::string_view section);

}  // namespace sylva

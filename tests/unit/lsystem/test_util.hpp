#pragma once
// Helpers shared by the L-system tests.

#include <string>
#include <vector>

#include <sylva/core/error.hpp>
#include <sylva/lsystem/lsystem.hpp>

#include "support/fixtures.hpp"

namespace sylva::lsystem::test {

using ::sylva::test::error_of;

inline Grammar grammar(const std::string& text, const ParseOptions& options = {}) {
  return parse_grammar(text, "t.lsys", options);
}

// The derived string as text.
inline std::string derived(const std::string& text, DeriveOptions options = {}) {
  const Grammar g = grammar(text);
  return to_string(g.symbols, derive(g, options));
}

// The string after each step, step 0 first.
inline std::vector<std::string> steps(const std::string& text, DeriveOptions options = {}) {
  const Grammar g = grammar(text);
  std::vector<std::string> out;
  options.on_step = [&](int, const ModuleString& s) { out.push_back(to_string(g.symbols, s)); };
  derive(g, options);
  return out;
}

}  // namespace sylva::lsystem::test

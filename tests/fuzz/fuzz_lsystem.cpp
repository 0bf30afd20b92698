// Fuzz target: grammar text through the L-system parser, then a bounded derivation and the turtle. The
// derivation is capped (steps, modules, patches, decomposition and homomorphism depth) so that a short
// input cannot ask for exponential work; those caps end in LimitError, which is an expected answer.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <sylva/core/error.hpp>
#include <sylva/lsystem/lsystem.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    sylva::lsystem::Grammar g = sylva::lsystem::parse_grammar(text, "fuzz.lsys");
    g.decomposition.max_depth = std::min(g.decomposition.max_depth, 8);
    g.homomorphism.max_depth = std::min(g.homomorphism.max_depth, 8);
    sylva::lsystem::GrowOptions o;
    o.steps = std::clamp(g.derivation_length, 0, 6);
    o.max_modules = 20'000;
    o.max_patches = 20'000;
    sylva::Scene scene;
    (void)sylva::lsystem::grow(g, o, scene);
  } catch (const sylva::InternalError&) {
    throw;
  } catch (const sylva::Error&) {
  }
  return 0;
}

// Fuzz target: an experiment file's text through the strict YAML reader and the whole experiment parser,
// scene included. Nothing is written. Bad input must end in a sylva::Error (InputError, LimitError,
// IoError); anything else (a crash, another exception, undefined behaviour, a hang) is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include <sylva/core/error.hpp>
#include <sylva/core/resources.hpp>
#include <sylva/experiment/experiment.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Scenes bigger than this are refused by the memory guards, as a real run would refuse them up front.
  sylva::set_memory_cap(64u << 20);
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // A name in a folder that does not exist: relative mesh and grammar paths resolve to nothing.
    (void)sylva::parse_experiment(text, "/nonexistent-fuzz-dir/experiment.yaml");
  } catch (const sylva::InternalError&) {
    throw;  // a failed SYLVA_CHECK: a bug
  } catch (const sylva::Error&) {
  }
  return 0;
}

// Fuzz target: the OBJ reader, from memory, with each way of naming components.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include <sylva/core/error.hpp>
#include <sylva/scene/mesh_io.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const auto source : {sylva::ObjComponentSource::automatic, sylva::ObjComponentSource::group}) {
    std::istringstream in(text);
    sylva::Scene scene;
    sylva::ObjImportOptions o;
    o.component_source = source;
    try {
      (void)sylva::read_obj(in, "fuzz.obj", scene, o);
    } catch (const sylva::InternalError&) {
      throw;
    } catch (const sylva::Error&) {
    }
  }
  return 0;
}

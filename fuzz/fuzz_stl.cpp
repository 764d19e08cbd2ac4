// STL meshes, binary and ASCII (the reader tells them apart): geometry::parse_stl, then the
// mesh checks a scenario's mesh wall runs on it.
#include "flail/core/error.hpp"
#include "flail/geometry/stl.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return flail::fuzz::refuse_only<flail::InputError>(data, size, [](const std::string& bytes) {
    const flail::geometry::TriangleMesh mesh = flail::geometry::parse_stl(bytes, "fuzz.stl", {.unit_scale = 0.001});
    (void)flail::geometry::validate(mesh, "fuzz.stl");
  });
}

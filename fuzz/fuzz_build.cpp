// libFuzzer target: SimplicialComplex::build (with and without welding) + validate +
// compute_topology on arbitrary raw MeshData, bypassing the readers, so that coincident
// vertices, repeated and non-manifold simplices, out-of-range indices and non-finite
// coordinates reach the mesh layer directly. See decode_mesh for the input layout.
#include "build_decoder.hpp"
#include "fuzz_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sw::MeshData m = sw::fuzz::decode_mesh(data, size);
  sw::SimplicialComplex c;
  if (sw::fuzz::check_build(m, "fuzz_build", &c)) sw::fuzz::check_swc_round_trip(c, "fuzz_build");
  return 0;
}

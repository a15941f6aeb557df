// libFuzzer target: the arguments of `spacewalk trace` — shape spec, start face and
// barycentrics, direction angle, length, mode and boundary flags — through
// shapes::make_shape and walk::trace_geodesic (input layout and checks: trace_oracle.hpp).
#include "trace_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sw::fuzz::check_trace_input({reinterpret_cast<const char*>(data), size});
  return 0;
}

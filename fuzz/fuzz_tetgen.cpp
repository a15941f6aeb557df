// libFuzzer target: TetGen / Triangle .node with .ele and .face.
// Input: the .node text, a NUL byte, the .ele text, a NUL byte, the .face text
// (check_tetgen_input in fuzz_oracle.hpp).
#include "fuzz_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sw::fuzz::check_tetgen_input(bytes);
  return 0;
}

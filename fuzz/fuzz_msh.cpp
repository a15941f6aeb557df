// libFuzzer target: gmsh MSH 2.2 and 4.1, ASCII and binary.
// Input: the bytes of one file, read as "fuzz.msh" (see fuzz_oracle.hpp for what is checked).
#include "fuzz_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sw::fuzz::check_reader_input(bytes, "fuzz.msh");
  return 0;
}

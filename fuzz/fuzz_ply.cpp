// libFuzzer target: PLY ascii, binary_little_endian and binary_big_endian.
// Input: the bytes of one file, read as "fuzz.ply" (see fuzz_oracle.hpp for what is checked).
#include "fuzz_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sw::fuzz::check_reader_input(bytes, "fuzz.ply");
  return 0;
}

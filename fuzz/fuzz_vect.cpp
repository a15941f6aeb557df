// libFuzzer target: Geomview VECT / 4VECT / nVECT.
// Input: the bytes of one file, read as "fuzz.vect" (see fuzz_oracle.hpp for what is checked).
#include "fuzz_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sw::fuzz::check_reader_input(bytes, "fuzz.vect");
  sw::io::ReadOptions homogeneous;  // 4OFF / 4MESH / 4SKEL / 4VECT: 4th coordinate divides
  homogeneous.homogeneous_4off = true;
  sw::fuzz::check_reader_input(bytes, "fuzz.vect", homogeneous);
  return 0;
}

// libFuzzer target: Geomview MESH family (MESH 4MESH u/v/uvMESH nMESH CMESH, Z variants).
// Input: the bytes of one file, read as "fuzz.mesh" (see fuzz_oracle.hpp for what is checked).
#include "fuzz_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sw::fuzz::check_reader_input(bytes, "fuzz.mesh");
  sw::io::ReadOptions homogeneous;  // 4OFF / 4MESH / 4SKEL / 4VECT: 4th coordinate divides
  homogeneous.homogeneous_4off = true;
  sw::fuzz::check_reader_input(bytes, "fuzz.mesh", homogeneous);
  return 0;
}

// libFuzzer target: scalar fields, NRRD (raw, ascii, gzip encodings).
// Input: the bytes of one file, read as "fuzz.nrrd" (check_field_input in fuzz_oracle.hpp).
#include "fuzz_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sw::fuzz::check_field_input(bytes, "fuzz.nrrd");
  return 0;
}

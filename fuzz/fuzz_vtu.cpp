// libFuzzer target: VTK XML meshes (.vtu / .vtp: ascii, base64, appended raw or base64, zlib).
// Input: the bytes of one file, read as "fuzz.vtu" (see fuzz_oracle.hpp for what is checked).
#include "fuzz_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sw::fuzz::check_reader_input(bytes, "fuzz.vtu");
  return 0;
}

// libFuzzer target: STL, ASCII and binary (the binary form is chosen by its size).
// Input: the bytes of one file, read as "fuzz.stl" (see fuzz_oracle.hpp for what is checked).
#include "fuzz_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sw::fuzz::check_reader_input(std::string_view(reinterpret_cast<const char*>(data), size),
                               "fuzz.stl");
  return 0;
}

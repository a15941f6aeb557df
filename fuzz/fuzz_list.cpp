// libFuzzer target: Geomview LIST objects, `{ }` nesting and `{ < file }` includes (loops,
// depth limits, relative paths). Input: one file read as "<fixture>/fuzz.list", where the
// fixture folder (include_fixture.hpp) holds files the includes can reach.
#include "fuzz_oracle.hpp"
#include "include_fixture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string name = sw::fuzz::include_fixture_dir() + "/fuzz.list";
  sw::fuzz::check_reader_input({reinterpret_cast<const char*>(data), size}, name);
  return 0;
}

// libFuzzer target: VTK legacy meshes (UNSTRUCTURED_GRID, POLYDATA; ASCII, BINARY; 4.2 and 5.1 cell
// layouts). Input: the bytes of one file, read as "fuzz.vtk" (see fuzz_oracle.hpp for what is
// checked).
#include "fuzz_oracle.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  sw::fuzz::check_reader_input(bytes, "fuzz.vtk");
  return 0;
}

#pragma once
/// \file read_file.hpp
/// The one way spacewalk reads a whole file: into memory in one piece, regular files only (a
/// folder, device or FIFO would report a bogus size or never end).
#include <string>

namespace sw {

/// Read a whole file into memory.
/// \param path  the file
/// \return its bytes
/// \throw ParseError(path, 0, ...) when it cannot be opened or read, or is not a regular file
std::string read_file(const std::string& path);

}  // namespace sw

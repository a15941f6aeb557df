#pragma once
/// \file atomic_file.hpp
/// The one way spacewalk writes a file: into a fresh temporary in the destination's folder,
/// then renamed over the destination, so a reader never sees a half-written file and an
/// interrupted or failed write leaves the destination as it was.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string_view>

namespace sw {

/// Where a producer hands its bytes, a piece at a time.
using ByteSink = std::function<void(std::string_view)>;

/// Write what `produce` hands to its sink into `path`, atomically.
///
/// The temporary is created with O_EXCL next to `path` (so it never follows a symlink); the
/// final rename replaces a symlink named `path` itself, never the file it points to. Without
/// `force` the destination must not exist (checked before writing and again, atomically where
/// the file system allows, when the temporary is moved into place). Whatever fails — the
/// producer throws, a write or the rename fails — the temporary is removed.
/// \param path     destination file
/// \param force    replace an existing file (or symlink)
/// \param produce  called once with the sink; may throw
/// \pre `path` is not empty
/// \throw FileExistsError when `path` exists and !force
/// \throw IoError when `path` is a folder, its folder is missing, or creating, writing or
///        renaming fails (with the system's reason); whatever `produce` throws
void write_file_atomic(const std::filesystem::path& path, bool force,
                       const std::function<void(const ByteSink&)>& produce);

/// write_file_atomic() of one buffer.
/// \throw as write_file_atomic()
/// \param path   destination file
/// \param force  replace an existing file (or symlink)
/// \param data   the bytes to write
/// \pre `path` is not empty
void write_file_atomic(const std::filesystem::path& path, bool force, std::string_view data);

/// Writes bytes again over part of what a sink has received: `bytes` at `offset` from the first
/// byte of the output (offset + bytes.size() at most what was written so far).
using ByteRewrite = std::function<void(std::uint64_t offset, std::string_view bytes)>;

/// write_file_atomic() for a producer that completes at the end what it wrote first (a size
/// or a checksum known only then): `produce` gets the sink and a rewrite of the bytes it has
/// already written, both into the temporary.
/// \param path     destination file
/// \param force    replace an existing file (or symlink)
/// \param produce  called once with the sink and the rewrite; may throw
/// \pre `path` is not empty
/// \throw as write_file_atomic(); IoError when a rewrite fails or reaches past the bytes
///        written
void write_file_atomic_rewritable(
    const std::filesystem::path& path, bool force,
    const std::function<void(const ByteSink&, const ByteRewrite&)>& produce);

}  // namespace sw

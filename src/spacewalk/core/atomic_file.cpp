#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/core/error.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace sw {

namespace fs = std::filesystem;

namespace {

std::string reason(int err) {
  return std::strerror(err);
}

/// Moves `from` to `to` without replacing an existing `to`; false with errno = EEXIST when it
/// exists. renameat2(RENAME_NOREPLACE) decides atomically; file systems without it fall back
/// to a hard link (also atomic), then to a check right before the rename.
bool rename_no_replace(const char* from, const char* to) {
#ifdef RENAME_NOREPLACE
  if (::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_NOREPLACE) == 0) return true;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) return false;
#endif
  if (::link(from, to) == 0) {
    ::unlink(from);
    return true;
  }
  if (errno == EEXIST) return false;
  struct stat st;
  if (::lstat(to, &st) == 0) {
    errno = EEXIST;
    return false;
  }
  return std::rename(from, to) == 0;
}

}  // namespace

void write_file_atomic_rewritable(
    const fs::path& path, bool force,
    const std::function<void(const ByteSink&, const ByteRewrite&)>& produce) {
  const std::string p = path.string();
  if (p.empty()) throw IoError("empty output file name");
  struct stat st;
  if (::lstat(p.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw IoError(p + ": is a folder, not a file");
    if (!force) throw FileExistsError(p);
  }
  const fs::path dir = path.parent_path();
  std::error_code ec;
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw IoError(p + ": folder " + dir.string() + " does not exist");

  std::string tmpl = (dir.empty() ? std::string(".") : dir.string()) + "/." +
                     path.filename().string() + ".tmp.XXXXXX";
  std::vector<char> tmp(tmpl.begin(), tmpl.end());
  tmp.push_back('\0');
  const int fd = ::mkstemp(tmp.data());  // O_CREAT | O_EXCL: never an existing file or link
  if (fd < 0) throw IoError(p + ": cannot create a temporary file: " + reason(errno));
  bool open = true;
  try {
    std::uint64_t written = 0;
    const ByteSink put = [&](std::string_view bytes) {
      while (!bytes.empty()) {
        const ssize_t w = ::write(fd, bytes.data(), bytes.size());
        if (w < 0) {
          if (errno == EINTR) continue;
          throw IoError(p + ": write failed: " + reason(errno));
        }
        bytes.remove_prefix(size_t(w));
        written += std::uint64_t(w);
      }
    };
    const ByteRewrite rewrite = [&](std::uint64_t offset, std::string_view bytes) {
      if (offset > written || bytes.size() > written - offset)
        throw IoError(p + ": a rewrite reaches past the " + std::to_string(written) +
                      " bytes written");
      while (!bytes.empty()) {
        const ssize_t w = ::pwrite(fd, bytes.data(), bytes.size(), off_t(offset));
        if (w < 0) {
          if (errno == EINTR) continue;
          throw IoError(p + ": write failed: " + reason(errno));
        }
        bytes.remove_prefix(size_t(w));
        offset += std::uint64_t(w);
      }
    };
    produce(put, rewrite);
    ::fchmod(fd, 0644);
    open = false;
    if (::close(fd) != 0) throw IoError(p + ": write failed: " + reason(errno));
    if (force) {
      if (std::rename(tmp.data(), p.c_str()) != 0)
        throw IoError(p + ": cannot move the written file into place: " + reason(errno));
    } else if (!rename_no_replace(tmp.data(), p.c_str())) {
      if (errno == EEXIST) throw FileExistsError(p);  // appeared while writing
      throw IoError(p + ": cannot move the written file into place: " + reason(errno));
    }
  } catch (...) {
    if (open) ::close(fd);
    ::unlink(tmp.data());
    throw;
  }
}

void write_file_atomic(const fs::path& path, bool force,
                       const std::function<void(const ByteSink&)>& produce) {
  write_file_atomic_rewritable(path, force,
                               [&](const ByteSink& put, const ByteRewrite&) { produce(put); });
}

void write_file_atomic(const fs::path& path, bool force, std::string_view data) {
  write_file_atomic(path, force, [data](const ByteSink& put) { put(data); });
}

}  // namespace sw

#include <spacewalk/core/read_file.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/core/memory.hpp>

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace sw {

std::string read_file(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw ParseError(path, 0, std::string("cannot open file: ") + std::strerror(errno));
  // Only regular files: a folder reports a size of LONG_MAX (reserve -> bad_alloc) and a
  // device or FIFO (`{ < /dev/zero }`) never ends (tests/hostile has both).
  struct stat st {};
  if (::fstat(::fileno(f.get()), &st) != 0 || !S_ISREG(st.st_mode))
    throw ParseError(path, 0, "not a regular file");
  std::string data;
  // Read straight into the buffer (one copy); fall back to chunks when the size is unknown.
  long size = -1;
  if (std::fseek(f.get(), 0, SEEK_END) == 0) {
    size = std::ftell(f.get());
    std::fseek(f.get(), 0, SEEK_SET);
  }
  if (size > 0) {
    // Huge pages before the first touch: fresh 4 KiB pages can cost more than the parse
    // (core/memory.hpp; docs/BENCHMARKS.md, "Load").
    data.reserve(static_cast<size_t>(size));
    advise_huge_pages(data.data(), data.capacity());
    data.resize(static_cast<size_t>(size));
    size_t got = std::fread(data.data(), 1, data.size(), f.get());
    data.resize(got);
  }
  char buf[1 << 16];
  size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, f.get())) > 0) data.append(buf, got);
  if (std::ferror(f.get())) throw ParseError(path, 0, "read error");
  return data;
}

}  // namespace sw

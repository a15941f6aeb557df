#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/io/output.hpp>

#include <iomanip>
#include <iostream>
#include <ostream>
#include <streambuf>
#include <string_view>
#include <vector>

namespace sw::io {

namespace {

/// Output is handed on in pieces of this size (a large text is never held whole).
constexpr size_t kPiece = size_t(1) << 20;

/// A stream buffer that hands its text on in pieces of kPiece (nlohmann's operator<<
/// serialises into an std::ostream, so a large document is never one string).
class PutBuf : public std::streambuf {
 public:
  explicit PutBuf(const TextPut& put) : put_(put), buf_(kPiece) {
    setp(buf_.data(), buf_.data() + buf_.size());
  }
  void drain() {
    if (pptr() > pbase()) put_(std::string_view(pbase(), size_t(pptr() - pbase())));
    setp(buf_.data(), buf_.data() + buf_.size());
  }

 protected:
  int_type overflow(int_type c) override {
    drain();
    if (!traits_type::eq_int_type(c, traits_type::eof())) sputc(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  int sync() override {
    drain();
    return 0;
  }

 private:
  const TextPut& put_;
  std::vector<char> buf_;
};

}  // namespace

void write_output(const std::string& path, bool force,
                  const std::function<void(const TextPut&)>& produce) {
  if (path.empty() || path == "-") {
    produce([](std::string_view t) { std::cout.write(t.data(), std::streamsize(t.size())); });
    std::cout.flush();
    if (!std::cout) throw IoError("writing to standard output failed");
    return;
  }
  write_file_atomic(path, force, produce);
}

void write_json_output(const std::string& path, const nlohmann::json& j, bool force) {
  write_output(path, force, [&](const TextPut& put) {
    PutBuf buf(put);
    std::ostream os(&buf);
    os.exceptions(std::ios::badbit);  // a failed put (IoError) reaches write_output
    os << std::setw(2) << j << '\n';  // the bytes of j.dump(2) + "\n"
    buf.drain();
  });
}

}  // namespace sw::io

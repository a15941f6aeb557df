#pragma once
/// \file error.hpp
/// Typed exceptions of spacewalk. Every error a user can cause carries enough context
/// to be printed as `file:line: what is wrong` (see ParseError::what()).
#include <stdexcept>
#include <string>

namespace sw {

/// Base of all spacewalk errors.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file (or text) that cannot be read: names the file and 1-based line (0 = unknown).
class ParseError : public Error {
 public:
  /// \param file     the file (or a name for the text) that could not be read
  /// \param line     1-based line of the problem, 0 when unknown
  /// \param message  what is wrong, without the file and line
  ParseError(std::string file, long line, std::string message)
      : Error(format(file, line, message)),
        file_(std::move(file)),
        line_(line),
        message_(std::move(message)) {}
  /// \return the file named at construction
  const std::string& file() const { return file_; }
  /// \return the 1-based line, 0 when unknown
  long line() const { return line_; }
  /// \return the problem alone, without file and line (what() has both)
  const std::string& message() const { return message_; }

 private:
  static std::string format(const std::string& f, long l, const std::string& m) {
    return l > 0 ? f + ":" + std::to_string(l) + ": " + m : f + ": " + m;
  }
  std::string file_;
  long line_;
  std::string message_;
};

/// A mesh that violates an invariant or cannot be used for the requested operation.
class MeshError : public Error {
 public:
  using Error::Error;
};

/// A bad argument (shape parameter, start point, option value).
class ArgumentError : public Error {
 public:
  using Error::Error;
};

/// Failure writing a file (exists without force, I/O error).
class IoError : public Error {
 public:
  using Error::Error;
};

/// An output file that exists and was not to be replaced; what() is "PATH: file exists"
/// (a command line adds how to allow the overwrite).
class FileExistsError : public IoError {
 public:
  /// \param path  the output file that exists
  explicit FileExistsError(std::string path)
      : IoError(path + ": file exists"), path_(std::move(path)) {}
  /// \return the output file that exists
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace sw

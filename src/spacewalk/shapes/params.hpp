#pragma once
/// \file params.hpp
/// Parsing and checking the `key=value` list of a shape spec. The defaults come from the
/// shape's ShapeInfo, so the documented default is the one used.
#include <spacewalk/shapes/shapes.hpp>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sw::shapes {

/// Split `NAME:args` into (NAME, args); args is empty when there is no ':'.
/// \param spec  a shape spec
/// \return the shape's name (blanks trimmed) and the text after the first ':'
std::pair<std::string, std::string> split_spec(const std::string& spec);

/// The parameters of one spec, checked against the shape's documented keys.
class Params {
 public:
  /// \param info  the shape (its params list gives the known keys and defaults)
  /// \param args  the text after ':' ("R=2,r=0.5"), possibly empty
  /// \throw ArgumentError on a malformed item, unknown or repeated key
  Params(const ShapeInfo& info, const std::string& args);

  /// Numeric value of `key` (given or default).
  /// \throw ArgumentError when not a finite number
  /// \param key  a documented key of the shape
  /// \return its value
  double num(const std::string& key) const;
  /// Integer value of `key` within [lo, hi].
  /// \throw ArgumentError when not an integer or out of range
  /// \param key  a documented key of the shape
  /// \param lo   smallest value allowed
  /// \param hi   largest value allowed
  /// \return its value
  long long integer(const std::string& key, long long lo, long long hi) const;
  /// Was `key` given explicitly?
  /// \param key  a key of the shape
  /// \return whether the spec set it
  bool given(const std::string& key) const { return given_.count(key) != 0; }
  /// The text of `key` as given or defaulted.
  /// \param key  a documented key of the shape
  /// \return its text
  /// \pre `key` is documented in the shape's params (otherwise std::logic_error: a bug of the
  /// shape)
  std::string text(const std::string& key) const;

  /// Resolution `res=AxBx..`: `dims` positive integers, each >= min_each[i].
  /// A single number sets the first axis and scales the others like `defaults`.
  /// \param defaults  used when res is not given (overrides the documented default when
  ///                  the default depends on other parameters); empty = documented default
  /// \throw ArgumentError when malformed, wrong count, below the minimum or absurdly large
  /// \param dims      number of resolution axes
  /// \param min_each  smallest value of each axis (dims entries)
  /// \return the dims resolutions
  std::vector<int> res(int dims, const std::vector<int>& min_each,
                       const std::vector<int>& defaults = {}) const;

  /// Throws ArgumentError "shape 'NAME': parameter KEY=VALUE: why" unless ok.
  /// \param ok   the condition the value must meet
  /// \param key  the parameter the condition is about
  /// \param why  what the value must be, for the message
  /// \throw ArgumentError when !ok
  void require(bool ok, const std::string& key, const std::string& why) const;
  /// Refuse a resolution that would produce more than kMaxSimplices simplices.
  /// \param simplices  the number of simplices the resolution would generate
  /// \throw ArgumentError when it exceeds kMaxSimplices (or is NaN), naming res=
  void check_budget(double simplices) const;
  /// Throws ArgumentError "shape 'NAME': msg".
  /// \param msg  what is wrong
  /// \throw ArgumentError always
  [[noreturn]] void fail(const std::string& msg) const;

  /// \return the shape these parameters belong to
  const ShapeInfo& info() const { return info_; }

 private:
  const ParamInfo* param(const std::string& key) const;
  const ShapeInfo& info_;
  std::map<std::string, std::string> given_;
};

}  // namespace sw::shapes

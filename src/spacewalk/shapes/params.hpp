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
  double num(const std::string& key) const;
  /// Integer value of `key` within [lo, hi].
  /// \throw ArgumentError when not an integer or out of range
  long long integer(const std::string& key, long long lo, long long hi) const;
  /// Was `key` given explicitly?
  bool given(const std::string& key) const { return given_.count(key) != 0; }
  /// The text of `key` as given or defaulted.
  std::string text(const std::string& key) const;

  /// Resolution `res=AxBx..`: `dims` positive integers, each >= min_each[i].
  /// A single number sets the first axis and scales the others like `defaults`.
  /// \param defaults  used when res is not given (overrides the documented default when
  ///                  the default depends on other parameters); empty = documented default
  /// \throw ArgumentError when malformed, wrong count, below the minimum or absurdly large
  std::vector<int> res(int dims, const std::vector<int>& min_each,
                       const std::vector<int>& defaults = {}) const;

  /// Throws ArgumentError "shape 'NAME': parameter KEY=VALUE: why" unless ok.
  void require(bool ok, const std::string& key, const std::string& why) const;
  /// Refuse a resolution that would produce more than kMaxSimplices simplices.
  void check_budget(double simplices) const;
  /// Throws ArgumentError "shape 'NAME': msg".
  [[noreturn]] void fail(const std::string& msg) const;

  const ShapeInfo& info() const { return info_; }

 private:
  const ParamInfo* param(const std::string& key) const;
  const ShapeInfo& info_;
  std::map<std::string, std::string> given_;
};

}  // namespace sw::shapes

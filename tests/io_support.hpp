#pragma once
/// \file io_support.hpp
/// A reader's refusal as the tests of the file formats check it.
#include <spacewalk/core/error.hpp>
#include <spacewalk/io/io.hpp>

#include <gtest/gtest.h>

#include <string>

namespace sw::test {

/// Reading `text` as the file `name` must fail with a ParseError at `line` (not checked when
/// negative) whose message contains `words`.
inline void expect_parse_error(const std::string& text, const std::string& name, long line,
                               const std::string& words) {
  try {
    io::read_mesh_from_memory(text, name);
    ADD_FAILURE() << "no error for " << name;
  } catch (const ParseError& e) {
    if (line >= 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

}  // namespace sw::test

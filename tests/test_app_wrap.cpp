// The panels' text broken at spaces only: no word (a number such as -0.333) split across
// lines, every line within the room where its words allow, and no line shorter than it could be.
#include <spacewalk/app/detail/ui_widgets.hpp>

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace {

using sw::app::ui::break_at_spaces;

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

// A monospaced font: one unit per character.
float chars(std::string_view t) {
  return static_cast<float>(t.size());
}

TEST(PanelText, BreaksOnlyAtSpacesWithinTheRoomAndGreedily) {
  const std::string status =
      "torus | surface in R^3 | triangle 3034 at (1.250, -0.333, 0.125) | walk facet";
  for (float width : {8.0f, 12.0f, 17.0f, 25.0f, 40.0f, 200.0f}) {
    const auto lines = break_at_spaces(status, width, chars);
    std::vector<std::string> rejoined;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const std::string& l = lines[k];
      ASSERT_FALSE(l.empty());
      EXPECT_NE(l.front(), ' ') << l;
      EXPECT_NE(l.back(), ' ') << l;
      // Within the room, unless the line is one word wider than the room.
      if (chars(l) > width) {
        EXPECT_EQ(words(l).size(), 1u) << width << ": " << l;
      }
      // Greedy: the next line's first word would not have fitted on this one.
      if (k + 1 < lines.size()) {
        EXPECT_GT(chars(l + " " + words(lines[k + 1]).front()), width) << width << ": " << l;
      }
      for (const auto& w : words(l)) rejoined.push_back(w);
    }
    // Every word whole and in order: "1.250," is never "1." and "250,".
    EXPECT_EQ(rejoined, words(status)) << width;
  }
  EXPECT_EQ(break_at_spaces(status, 1000.0f, chars), std::vector<std::string>{status});
}

TEST(PanelText, EmptyAndBlankTextIsOneEmptyLine) {
  EXPECT_EQ(break_at_spaces("", 10.0f, chars), std::vector<std::string>{""});
  EXPECT_EQ(break_at_spaces("   ", 10.0f, chars), std::vector<std::string>{""});
}

}  // namespace

// The session's undo history: it keeps the kMaxHistory newest states, drops the oldest first,
// and undo / redo return to the recorded points exactly (a restore, not a walk back).
#include <spacewalk/app/session.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace sw;

TEST(SessionHistory, KeepsTheNewestStatesAndDropsTheOldest) {
  app::Session s("torus");
  s.settings.anim_seconds = 0;
  constexpr int kExtra = 20;
  const int n = int(app::kMaxHistory) + kExtra;
  std::vector<Vec> at{s.walker()->point()};  // at[i]: the point after i steps
  for (int i = 0; i < n; ++i) {
    s.step(Vec2(0.01 * std::cos(0.3 * i), 0.01 * std::sin(0.3 * i)));
    at.push_back(s.walker()->point());
  }
  ASSERT_GT((at[n] - at[0]).norm(), 0.01);
  // Each undo goes back one step, as far as the oldest state kept: the one before step kExtra.
  for (int i = n - 1; i >= kExtra; --i) {
    s.undo();
    EXPECT_EQ((s.walker()->point() - at[i]).norm(), 0.0) << "undo to step " << i;
  }
  s.undo();  // nothing older is kept
  EXPECT_EQ((s.walker()->point() - at[kExtra]).norm(), 0.0);
  for (int i = kExtra + 1; i <= n; ++i) s.redo();
  EXPECT_EQ((s.walker()->point() - at[n]).norm(), 0.0);
}

}  // namespace

// The viewer's 3D-mouse mapping (§5: 3-DOF control of the 4D orientation) applied to a
// Session: translation walks by speed · radius · dt along the screen axis (a plane: exact
// distance and direction), rotation about y turns the x–w plane by rate · dt (the displayed
// frame changes by exactly that plane rotation), and R^3 objects leave the 4D frame alone.
#include <spacewalk/app/detail/spacemouse_input.hpp>
#include <spacewalk/app/session.hpp>
#include <spacewalk/render/view.hpp>

#include <gtest/gtest.h>

namespace {

using sw::haptics::SpaceMouseCommand;

SpaceMouseCommand motion(const sw::Vec3& t, const sw::Vec3& r) {
  SpaceMouseCommand c;
  c.kind = SpaceMouseCommand::Kind::kMotion;
  c.translation = t;
  c.rotation = r;
  return c;
}

TEST(AppSpaceMouse, TranslationWalksAlongTheScreenAxis) {
  sw::app::Session s("plane:size=4,res=40x40");
  s.settings.anim_seconds = 0;
  sw::Vec b(3);
  b << 1.0 / 3, 1.0 / 3, 1.0 / 3;
  s.place(1640, b);  // the middle of the plane
  const sw::ViewFrame f0 = s.walking_scene().frame;
  const double radius = 2.0, dt = 0.1;
  sw::app::apply_spacemouse(s, motion({0.5, 0, 0}, {0, 0, 0}), dt, radius);
  const sw::ViewFrame f1 = s.walking_scene().frame;
  const double expected = 0.5 * s.settings.speed * radius * dt;
  const sw::Vec moved = f1.origin - f0.origin;
  EXPECT_NEAR(moved.norm(), expected, 1e-12);
  EXPECT_NEAR(moved.normalized().dot(f0.rotation.row(0).transpose()), 1.0, 1e-12)
      << "along screen x";
}

TEST(AppSpaceMouse, RotationTurnsTheXWPlane) {
  sw::app::Session s("clifford-torus:res=24x24");
  s.settings.anim_seconds = 0;
  const sw::Mat r0 = s.walking_scene().frame.rotation;
  const double dt = 0.05;
  sw::app::apply_spacemouse(s, motion({0, 0, 0}, {0, 0.8, 0}), dt, 1.0);
  const sw::Mat r1 = s.walking_scene().frame.rotation;
  sw::Mat g = sw::Mat::Identity(4, 4);
  sw::render::rotate_rows(g, 0, 3, 0.8 * sw::app::kSpaceMouseTurnRate * dt);
  EXPECT_NEAR((r1 - g * r0).norm(), 0, 1e-12);
  EXPECT_GT((r1 - r0).norm(), 1e-3) << "it did turn";
}

TEST(AppSpaceMouse, ThreeDObjectsKeepTheirFrameUnderRotation) {
  sw::app::Session s("torus:res=24x12");
  s.settings.anim_seconds = 0;
  const sw::Mat r0 = s.walking_scene().frame.rotation;
  sw::app::apply_spacemouse(s, motion({0, 0, 0}, {0.5, 0.5, 0.5}), 0.1, 1.0);
  EXPECT_EQ((s.walking_scene().frame.rotation - r0).norm(), 0) << "R^3: the inset turns";
}

}  // namespace

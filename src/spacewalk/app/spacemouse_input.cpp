#include <spacewalk/app/detail/spacemouse_input.hpp>

namespace sw::app {

void apply_spacemouse(Session& s, const haptics::SpaceMouseCommand& c, double dt, double radius) {
  if (c.kind != haptics::SpaceMouseCommand::Kind::kMotion || !s.has_walker()) return;
  const bool volume = s.mesh().simplex_dimension() == 3;
  const double speed = s.settings.speed * radius * dt;
  Vec dx(volume ? 3 : 2);
  dx[0] = c.translation.x() * speed;
  dx[1] = c.translation.y() * speed;
  if (volume) dx[2] = c.translation.z() * speed;
  if (dx.norm() > 0) s.step(dx);
  const double turn = kSpaceMouseTurnRate * dt;
  if (s.mesh().ambient_dimension() >= 4) {
    // One hidden-axis plane per rotation axis: tilt about y turns x–w, about x turns y–w,
    // the twist about the gaze turns z–w.
    if (c.rotation.y() != 0) s.rotate4(0, c.rotation.y() * turn);
    if (c.rotation.x() != 0) s.rotate4(1, c.rotation.x() * turn);
    if (c.rotation.z() != 0) s.rotate4(2, c.rotation.z() * turn);
  } else if (c.rotation.head<2>().norm() > 0) {
    // R^3: the inset's rolling ball, a drag perpendicular to the tilt axis (200 px ball).
    constexpr double kBallPx = 200;
    s.turn_global(c.rotation.y() * turn * kBallPx, c.rotation.x() * turn * kBallPx, kBallPx);
  }
}

void SpaceMouseInput::open(const std::function<void(const std::string&)>& say) {
  if (tried_) return;
  tried_ = true;
  std::string why;
  mouse_ = haptics::SpaceMouse::open(&why);
  status_ = mouse_ ? "3D mouse: connected to spacenavd" : why;
  if (!mouse_ && say) say(why);
}

haptics::SpaceMouseCommand SpaceMouseInput::poll(Session& s) {
  if (!mouse_) return {};
  haptics::SpaceMouseCommand c;
  while (mouse_->poll(c)) {
    if (c.toggle_control) {
      s.settings.push = !s.settings.push;
      s.apply_settings();
    }
    if (c.reset) s.reset();
  }
  return mouse_->state();
}

}  // namespace sw::app

#include <spacewalk/haptics/spacemouse.hpp>

#include <spnav.h>

#include <algorithm>
#include <cmath>

namespace sw::haptics {

namespace {

double normalised(int raw, const SpaceMouseOptions& o) {
  const double v = std::clamp(double(raw) / o.full_scale, -1.0, 1.0);
  return std::abs(v) < o.dead_zone ? 0.0 : v;
}

}  // namespace

SpaceMouseCommand map_spnav_event(const union spnav_event& e, const SpaceMouseOptions& o) {
  SpaceMouseCommand c;
  if (e.type == SPNAV_EVENT_MOTION) {
    c.kind = SpaceMouseCommand::Kind::kMotion;
    c.translation =
        Vec3(normalised(e.motion.x, o), normalised(e.motion.y, o), normalised(e.motion.z, o));
    c.rotation =
        Vec3(normalised(e.motion.rx, o), normalised(e.motion.ry, o), normalised(e.motion.rz, o));
  } else if (e.type == SPNAV_EVENT_BUTTON && e.button.press) {
    c.kind = SpaceMouseCommand::Kind::kButton;
    c.toggle_control = e.button.bnum == 0;
    c.reset = e.button.bnum == 1;
  }
  return c;
}

std::unique_ptr<SpaceMouse> SpaceMouse::open(std::string* why, SpaceMouseOptions o) {
  if (spnav_open() == -1) {
    if (why) *why = "no 3D mouse: spacenavd is not running (libspnav could not connect)";
    return nullptr;
  }
  return std::unique_ptr<SpaceMouse>(new SpaceMouse(o));
}

SpaceMouse::~SpaceMouse() {
  spnav_close();
}

bool SpaceMouse::poll(SpaceMouseCommand& out) {
  spnav_event e;
  while (spnav_poll_event(&e) != 0) {
    out = map_spnav_event(e, opt_);
    if (out.kind == SpaceMouseCommand::Kind::kMotion) state_ = out;
    if (out.kind != SpaceMouseCommand::Kind::kNone) return true;
  }
  return false;
}

}  // namespace sw::haptics

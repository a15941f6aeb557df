#include <spacewalk/haptics/sdl_haptic.hpp>

#include <SDL2/SDL.h>

#include <algorithm>
#include <cmath>

namespace sw::haptics {

namespace {

/// SDL cartesian directions only need a direction; this scale keeps 4 digits of it.
constexpr double kDirScale = 10000.0;
/// Level changes smaller than this (of 32767) are not sent: evdev updates are syscalls.
constexpr int kLevelStep = 64;

double axis(SDL_Joystick* j, int a) {
  if (!j || a >= SDL_JoystickNumAxes(j)) return 0;
  return std::clamp(double(SDL_JoystickGetAxis(j, a)) / 32767.0, -1.0, 1.0);
}

}  // namespace

SdlConstantForce sdl_constant_force(const Vec3& force, double max_force) {
  SdlConstantForce c;
  const Vec2 f(force.x(), force.y());
  const double mag = f.norm();
  if (!std::isfinite(mag) || !std::isfinite(max_force) || max_force <= 0 || mag == 0) return c;
  // Stick coordinates: east = +x, south = −screen y; SDL wants where the force comes from.
  const Vec2 from = -Vec2(f.x(), -f.y()) / mag;
  c.dir_x = std::int32_t(std::lround(from.x() * kDirScale));
  c.dir_y = std::int32_t(std::lround(from.y() * kDirScale));
  c.level = std::int16_t(std::lround(std::min(1.0, mag / max_force) * 32767.0));
  return c;
}

std::unique_ptr<SdlHapticDevice> SdlHapticDevice::open(double workspace, double max_force,
                                                       std::string* why) {
  auto fail = [&](std::string s) -> std::unique_ptr<SdlHapticDevice> {
    if (why) *why = std::move(s);
    return nullptr;
  };
  if (SDL_InitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_HAPTIC) != 0)
    return fail(std::string("SDL haptic: ") + SDL_GetError());
  std::unique_ptr<SdlHapticDevice> d(new SdlHapticDevice());
  d->workspace_ = workspace;
  d->max_force_ = max_force;
  for (int j = 0; j < SDL_NumJoysticks(); ++j) {
    SDL_Joystick* js = SDL_JoystickOpen(j);
    if (!js) continue;
    if (SDL_JoystickIsHaptic(js) == SDL_TRUE) {
      SDL_Haptic* h = SDL_HapticOpenFromJoystick(js);
      if (h && (SDL_HapticQuery(h) & SDL_HAPTIC_CONSTANT)) {
        SDL_HapticEffect e{};
        e.type = SDL_HAPTIC_CONSTANT;
        e.constant.direction.type = SDL_HAPTIC_CARTESIAN;
        e.constant.length = SDL_HAPTIC_INFINITY;
        e.constant.level = 0;
        const int id = SDL_HapticNewEffect(h, &e);
        if (id >= 0 && SDL_HapticRunEffect(h, id, 1) == 0) {
          d->haptic_ = h;
          d->joystick_ = js;
          d->effect_ = id;
          const char* n = SDL_JoystickName(js);
          d->name_ = std::string("joystick: ") + (n ? n : "unnamed");
          return d;
        }
      }
      if (h) SDL_HapticClose(h);
    }
    SDL_JoystickClose(js);
  }
  d.reset();  // nothing opened: the destructor must not quit SDL twice
  SDL_QuitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_HAPTIC);
  return fail("no force-feedback device found");
}

SdlHapticDevice::~SdlHapticDevice() {
  if (!haptic_) return;
  auto* h = static_cast<SDL_Haptic*>(haptic_);
  SDL_HapticStopAll(h);
  SDL_HapticClose(h);
  SDL_JoystickClose(static_cast<SDL_Joystick*>(joystick_));
  SDL_QuitSubSystem(SDL_INIT_JOYSTICK | SDL_INIT_HAPTIC);
}

Vec3 SdlHapticDevice::position(double, double) {
  SDL_JoystickUpdate();
  auto* j = static_cast<SDL_Joystick*>(joystick_);
  // Stick forward reads negative on axis 1; forward is screen up.
  return workspace_ * Vec3(axis(j, 0), -axis(j, 1), axis(j, 2));
}

void SdlHapticDevice::apply(const Vec3& force) {
  const SdlConstantForce c = sdl_constant_force(force, max_force_);
  if (std::abs(c.level - last_.level) < kLevelStep && c.dir_x == last_.dir_x &&
      c.dir_y == last_.dir_y && !(c.level == 0 && last_.level != 0))
    return;
  SDL_HapticEffect e{};
  e.type = SDL_HAPTIC_CONSTANT;
  e.constant.direction.type = SDL_HAPTIC_CARTESIAN;
  e.constant.direction.dir[0] = c.dir_x;
  e.constant.direction.dir[1] = c.dir_y;
  e.constant.length = SDL_HAPTIC_INFINITY;
  e.constant.level = c.level;
  SDL_HapticUpdateEffect(static_cast<SDL_Haptic*>(haptic_), effect_, &e);
  last_ = c;
}

}  // namespace sw::haptics

#pragma once
/// \file sdl_haptic.hpp
/// Force-feedback joysticks and wheels through SDL2's haptic API (Linux evdev force
/// feedback). The stick is the probe's lateral position (x right, y = stick forward = screen
/// up), a third axis (throttle) its depth along the gaze; the force's lateral part is played
/// as one constant-force effect in the stick's x, y, updated every tick. The depth force has
/// no motor on a stick and is not played.
#include <spacewalk/haptics/device.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace sw::haptics {

/// One SDL constant-force command: direction in SDL_HAPTIC_CARTESIAN encoding (SDL: the
/// direction the force comes *from*; +x east, +y south = towards the user) and level.
struct SdlConstantForce {
  /// \var dir_x
  /// SDL's x: +east
  std::int32_t dir_x = 0, dir_y = 0;  ///< SDL's y: +south, towards the user
  std::int16_t level = 0;             ///< 0..32767
};

/// Map a view-coordinate force (x right, y up on screen) to an SDL constant force for a
/// stick whose forward push is screen up. Its level is |(f_x, f_y)| / max_force of full
/// scale, clamped; a non-finite force or max_force gives level 0.
/// \param force      the force in view coordinates (z ignored)
/// \param max_force  the force of full level
/// \return the SDL command
SdlConstantForce sdl_constant_force(const Vec3& force, double max_force);

/// A force-feedback joystick opened through SDL2.
class SdlHapticDevice : public Device {
 public:
  /// Open the first haptic device with a constant-force effect.
  /// \param workspace  probe coordinates at full stick deflection (view units)
  /// \param max_force  force of full effect level (view force units)
  /// \param[out] why   when nothing can be opened: one line ("no force-feedback device
  ///                   found", or SDL's reason)
  /// \return nullptr when there is no usable device
  static std::unique_ptr<SdlHapticDevice> open(double workspace, double max_force,
                                               std::string* why);
  /// Stops the effect and closes the device.
  ~SdlHapticDevice() override;
  std::string name() const override { return name_; }
  Vec3 position(double t, double dt) override;
  void apply(const Vec3& force) override;

 private:
  SdlHapticDevice() = default;
  void* haptic_ = nullptr;    // SDL_Haptic*
  void* joystick_ = nullptr;  // SDL_Joystick*
  int effect_ = -1;
  double workspace_ = 1, max_force_ = 1;
  SdlConstantForce last_;
  std::string name_;
};

}  // namespace sw::haptics

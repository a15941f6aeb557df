#pragma once
/// \file spacemouse.hpp
/// A 3D mouse (6-DOF: 3 translations, 3 rotations) through libspnav and the spacenavd daemon:
/// the paper's §5 "wand" and 3-DOF orientation control. Axes follow spacenavd's convention,
/// which matches view coordinates: x right, y up, z away from the user (the gaze).
///  - translation: walks (x, y on screen; x, y, z inside a 3-manifold) and is the probe
///    position of the haptic layer (SpaceMouseProbe);
///  - rotation: the 4D orientation, one plane per axis — tilting about y turns x–w, about x
///    turns y–w, twisting about z turns z–w — or the 3D inset's rotation;
///  - button 0 toggles walk / push (§5), button 1 resets the view.
#include <spacewalk/haptics/device.hpp>

#include <memory>
#include <string>

union spnav_event;  // <spnav.h> (pulls in Xlib) stays out of this header

namespace sw::haptics {

/// How raw 3D-mouse axes become deflections.
struct SpaceMouseOptions {
  double full_scale = 350;  ///< raw axis value of a full deflection (spacenavd's usual range)
  double dead_zone = 0.04;  ///< normalised deflection below which an axis reads 0
};

/// What one libspnav event asks for.
struct SpaceMouseCommand {
  /// What an event is.
  enum class Kind {
    kNone /**< nothing to do */,
    kMotion /**< the cap moved */,
    kButton                         /**< a button was pressed */
  } kind = Kind::kNone;             ///< what the event was
  Vec3 translation = Vec3::Zero();  ///< view axes, each in [−1, 1]
  /// Rotation rates about view x, y, z, each in [−1, 1]; as 4D plane rates: x–w = rotation.y(),
  /// y–w = rotation.x(), z–w = rotation.z().
  Vec3 rotation = Vec3::Zero();
  bool toggle_control = false;  ///< button 0 pressed: walk ↔ push
  bool reset = false;           ///< button 1 pressed
};

/// Map an event as libspnav fills it (spnav_poll_event). Axis values are divided by
/// full_scale, clamped to [−1, 1] and zeroed inside the dead zone; button releases and other
/// event types give Kind::kNone.
/// \param e  the event
/// \param o  full scale and dead zone
/// \return the command
SpaceMouseCommand map_spnav_event(const union spnav_event& e, const SpaceMouseOptions& o = {});

/// A connection to spacenavd (AF_UNIX socket; libspnav honours $SPNAV_SOCKET).
class SpaceMouse {
 public:
  /// \param[out] why  when there is no daemon: one line saying so
  /// \return nullptr when spnav_open fails (no daemon, no permission)
  /// Connect to spacenavd.
  /// \param o  full scale and dead zone of the axes
  static std::unique_ptr<SpaceMouse> open(std::string* why, SpaceMouseOptions o = {});
  /// Closes the connection.
  ~SpaceMouse();
  /// Not copyable: libspnav has one connection per process.
  SpaceMouse(const SpaceMouse&) = delete;
  /// Not assignable, as it is not copyable.
  SpaceMouse& operator=(const SpaceMouse&) = delete;
  /// Next pending event, mapped (non-blocking). Motion events also update state().
  /// \return false when none is pending
  /// \param out  receives the event's command
  bool poll(SpaceMouseCommand& out);
  /// The latest motion (what a held deflection means now).
  /// \return the last motion command (Kind::kNone before the first)
  const SpaceMouseCommand& state() const { return state_; }

 private:
  explicit SpaceMouse(SpaceMouseOptions o) : opt_(o) {}
  SpaceMouseOptions opt_;
  SpaceMouseCommand state_;
};

/// The 3D mouse as the haptic layer's 6-DOF position input: the probe is the translation
/// times the workspace (the cap is spring-centred, so it reads as a position). Events are
/// read by whoever owns the SpaceMouse and handed over with set().
class SpaceMouseProbe : public ManualProbe {
 public:
  /// \param workspace  probe coordinates at full deflection (view units)
  explicit SpaceMouseProbe(double workspace) : ManualProbe("3D mouse"), workspace_(workspace) {}
  /// Set the probe from a command: translation × workspace.
  /// \param c  a command from SpaceMouse::poll() or state()
  void set(const SpaceMouseCommand& c) { set_position(workspace_ * c.translation); }

 private:
  double workspace_;
};

}  // namespace sw::haptics

#pragma once
/// \file device.hpp
/// Haptic devices behind one small interface: the servo loop reads the probe position and
/// sends the force, once per tick, from its own thread. Implementations: a simulated probe
/// (mass–spring driven by a script, for tests and `spacewalk haptic`), a manual probe set by
/// another thread (the viewer's mouse and keyboard, the 3D mouse), and force-feedback
/// joysticks through SDL2 (sdl_haptic.hpp).
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/haptics/triple_buffer.hpp>

#include <string>
#include <vector>

namespace sw::haptics {

/// A haptic device as the servo loop drives it: read the probe, send the force.
class Device {
 public:
  /// Devices are owned by their callers and may be deleted through this base.
  virtual ~Device() = default;
  /// Short name for logs and the viewer panel.
  /// \return the name
  virtual std::string name() const = 0;
  /// Probe position in device coordinates at loop time t (seconds), one call per tick; the
  /// loop maps them to view coordinates (LoopOptions::device_to_view, identity by default).
  /// \param dt  the tick length (devices that integrate use it)
  /// \param t   loop time in seconds
  /// \return the probe position
  virtual Vec3 position(double t, double dt) = 0;
  /// The force (device coordinates) to render until the next call; zero releases the device.
  /// \param force  the force, device coordinates
  virtual void apply(const Vec3& force) = 0;
};

/// Waypoints `t x y z` (seconds, view coordinates), linear in between, held at the ends.
struct ProbeScript {
  /// One waypoint: where the target is at time t.
  struct Waypoint {
    double t;  ///< seconds, >= 0, increasing along the script
    Vec3 x;    ///< the target, view coordinates
  };
  std::vector<Waypoint> points;  ///< the waypoints, in increasing time

  /// Target position at time t.
  /// \param t  seconds (before the first or after the last waypoint: held there)
  /// \return the target (zero for a script without waypoints)
  Vec3 at(double t) const;
  /// Time of the last waypoint.
  /// \return seconds, 0 without waypoints
  double duration() const { return points.empty() ? 0 : points.back().t; }
};

/// Parse a probe script: one waypoint per line `t x y z`; blank lines and `#` comments are
/// skipped; times strictly increasing and >= 0; coordinates finite and within
/// kMaxProbeCoordinate.
/// \param text  file contents
/// \param name  file name for messages
/// \throw ParseError "name:line: problem" (also for a script without waypoints)
/// \return the script
ProbeScript parse_probe_script(const std::string& text, const std::string& name);
/// Read and parse a file.
/// \throw ParseError when unreadable (line 0) or as above
/// \param path  the file
/// \return the script
ProbeScript read_probe_script(const std::string& path);

/// Parameters of the simulated probe: a point mass pulled towards the script's target by a
/// critically damped spring (a hand holding a stylus), pushed by the rendered force.
struct SimulatedProbeOptions {
  double mass = 1.0;    ///< > 0
  double spring = 400;  ///< hand stiffness towards the target (> 0)
  double damping = -1;  ///< hand damping; < 0: critical, 2·sqrt(spring·mass)
};

/// The simulated probe: a mass on a spring towards the script's target, pushed by the force.
class SimulatedProbe : public Device {
 public:
  /// \throw ArgumentError on an empty script or bad options
  /// \param script  where the hand moves the probe over time
  /// \param opt     mass, spring and damping of the hand
  explicit SimulatedProbe(ProbeScript script, SimulatedProbeOptions opt = {});
  std::string name() const override { return "simulated"; }
  /// Semi-implicit Euler step of m·a = spring·(target(t) − x) − damping·v + force.
  /// \param t   loop time in seconds (the script's target time)
  /// \param dt  the tick length (the step of the integration)
  /// \return the new position
  Vec3 position(double t, double dt) override;
  void apply(const Vec3& force) override { force_ = force; }
  /// \return the force last applied
  const Vec3& last_force() const { return force_; }
  /// \return the script it follows
  const ProbeScript& script() const { return script_; }

 private:
  ProbeScript script_;
  SimulatedProbeOptions opt_;
  Vec3 x_, v_ = Vec3::Zero(), force_ = Vec3::Zero();
};

/// A probe whose position another thread sets (the viewer's 3D cursor); the force comes
/// back the same way. Both directions go through triple buffers (no locks).
class ManualProbe : public Device {
 public:
  /// \param name  the name it reports
  explicit ManualProbe(std::string name = "mouse") : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  Vec3 position(double, double) override {
    in_.update();
    return in_.front();
  }
  void apply(const Vec3& force) override {
    out_.back() = force;
    out_.publish();
  }
  /// Set the probe position (one producer thread).
  /// \param p  the probe position, device coordinates
  void set_position(const Vec3& p) {
    in_.back() = p;
    in_.publish();
  }
  /// The newest force sent by the loop (one consumer thread).
  /// \return the force, device coordinates (zero before the first)
  Vec3 force() {
    out_.update();
    return out_.front();
  }

 private:
  std::string name_;
  TripleBuffer<Vec3> in_{Vec3::Zero()}, out_{Vec3::Zero()};
};

}  // namespace sw::haptics

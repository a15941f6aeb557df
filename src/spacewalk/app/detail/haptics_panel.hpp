#pragma once
/// \file haptics_panel.hpp
/// Haptic walking in the viewer (§5): the servo loop (haptics/servo.hpp) on the session's
/// walkable surface or 3-manifold (haptics/model.hpp; kept while the loop runs), a device (the
/// mouse as a 3D cursor — screen position laterally, wheel for depth —, a force-feedback joystick,
/// the 3D mouse, or a simulated probe script), the probe, its proxy and the force arrow drawn over
/// the walking view, and a panel with the mode, constraint, stiffness, damping, radius, gain,
/// device and the loop's achieved rate. In treadmill orientation the device's axes go through the
/// drawing's orientation (render::device_to_view): the surface is a floor the probe presses down
/// on. Static mode follows the session's P (the loop restarts when P moves); dynamic mode walks its
/// own walker, whose frame the walking view then shows. On a 3-manifold the probe moves in 3D
/// inside the projection volume (cursor laterally, wheel along the gaze) and feels the manifold's
/// boundary (haptics/volume_force.hpp; barrier only).
#include <spacewalk/app/session.hpp>
#include <spacewalk/haptics/device.hpp>
#include <spacewalk/haptics/servo.hpp>
#include <spacewalk/haptics/volume_force.hpp>
#include <spacewalk/render/view.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace sw::app {

struct HapticsViewOptions {
  std::string mode;                    ///< "" = off at start; "static" or "dynamic"
  std::string constraint = "barrier";  ///< barrier or cage
  std::string probe;                   ///< simulated probe script (instead of the device)
  std::string device = "mouse";        ///< mouse, joystick or spacemouse
  double rate = 1000;                  ///< servo rate (Hz)
  /// CSV of what each drawn frame showed (the newest tick's probe, proxy and force, view
  /// coordinates of the walking frame: the vector the arrow is drawn from); "" = none.
  std::string log;
  bool force_log = false;  ///< the log may replace an existing file
};

class HapticsPanel {
 public:
  using Say = std::function<void(const std::string&)>;
  /// \throw ArgumentError for a bad mode / constraint / device, ParseError for a bad script
  explicit HapticsPanel(HapticsViewOptions o);
  ~HapticsPanel();

  bool active() const { return loop_ != nullptr; }
  /// Start at the session's P with its walking frame (surfaces and 3-manifolds; otherwise
  /// says why).
  void start(Session& s, const Say& say);
  /// Stop; dynamic mode leaves the session's walker where the haptic walker was.
  void stop(Session& s);

  /// Once per frame, before drawing: the cursor becomes the probe, static mode re-centres.
  /// \param upp  mesh units per window pixel at P (the walking view's scale)
  void frame(Session& s, GLFWwindow* w, double upp, const Say& say);
  /// 3D-mouse translation as the probe (device spacemouse), each axis in [−1, 1].
  void set_spacemouse(const Vec3& translation);
  /// Mouse wheel: probe depth along the gaze. \return true when used (haptics on)
  bool scroll(double dy);

  /// Dynamic mode: show the haptic walker's P and frame in the walking view.
  void adjust(render::SceneState& walking) const;
  /// The probe, proxy, neighbourhood circle and force arrow (ImGui foreground, 2D). The arrow
  /// lies in the screen plane at the proxy: the force's components along screen x and y, so
  /// its direction on screen is the force's (a perspective drawing of its ends would not be:
  /// a force towards the eye would splay outwards); the component along the line of sight is
  /// a ring at the proxy with a dot (towards the viewer) or a cross (away). Logged (options'
  /// `log`) as drawn.
  void overlay(const render::SceneState& walking, const render::ViewOptions& view, double radius);
  /// Write the log of options' `log` (nothing when it is empty).
  /// \throw FileExistsError, IoError as io::write_output
  void write_log() const;
  /// The controls, drawn into the current panel section.
  void panel(Session& s, const Say& say);
  /// What the haptic device is (for the panel's devices section).
  const std::string& device_status() const { return device_status_; }

 private:
  void restart(Session& s, const Say& say);
  HapticsViewOptions vo_;
  haptics::ForceOptions fo_;
  std::shared_ptr<const walk::Walkable> walkable_;  // the session may open another meanwhile
  std::unique_ptr<haptics::Model> model_;
  std::unique_ptr<haptics::Device> device_;
  haptics::ManualProbe* manual_ = nullptr;  // device_ when it is the mouse or 3D mouse
  std::unique_ptr<haptics::ServoLoop> loop_;
  haptics::Snapshot snap_;
  haptics::ProbeScript script_;
  bool have_script_ = false, sdl_reported_ = false, scaled_ = false;
  std::string device_status_;
  Index centre_face_ = -1;
  Vec centre_;
  unsigned long mesh_version_ = ~0ul;
  double depth_ = 0, upp_ = 0.001, object_radius_ = 1;
  render::Orientation orientation_ = render::Orientation::kScreen;  // of the running loop
  double pitch_deg_ = 0;                                            // treadmill camera pitch
  struct LogRow {                                                   // one drawn frame
    long long frame;
    double t;
    Vec3 probe, proxy, force;
    bool touching;
  };
  std::vector<LogRow> log_;
  long long drawn_ = 0;
};

}  // namespace sw::app

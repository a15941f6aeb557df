#include <spacewalk/app/detail/haptics_panel.hpp>
#include <spacewalk/app/detail/ui_widgets.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/haptics/model.hpp>
#include <spacewalk/haptics/sdl_haptic.hpp>
#include <spacewalk/haptics/spacemouse.hpp>
#include <spacewalk/io/output.hpp>
#include <spacewalk/mesh/bounds.hpp>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sw::app {
namespace {

/// Probe depth per wheel notch, in object radii.
constexpr double kDepthPerNotch = 0.01;
/// Length of a force arrow at the force clamp, in object radii.
constexpr double kArrowAtMax = 0.3;
/// Joystick / 3D-mouse workspace (probe coordinates at full deflection), in object radii.
constexpr double kWorkspace = 0.3;
/// Frames a viewer log keeps (about 4.6 hours at 60 frames per second; ~100 bytes each).
constexpr size_t kMaxLogRows = 1'000'000;
/// A force component shorter than this on screen (pixels) is not drawn.
constexpr float kMinArrowPixels = 2.0f;
/// Radius (pixels) the line-of-sight symbol adds at the force clamp.
constexpr double kLineOfSightPixels = 12.0;

const char* const kDevices[] = {"mouse", "joystick", "spacemouse"};

}  // namespace

HapticsPanel::HapticsPanel(HapticsViewOptions o) : vo_(std::move(o)) {
  if (!vo_.mode.empty()) fo_.mode = haptics::parse_mode(vo_.mode);
  fo_.constraint = haptics::parse_constraint(vo_.constraint);
  if (std::find(std::begin(kDevices), std::end(kDevices), vo_.device) == std::end(kDevices))
    throw ArgumentError(
        fmt::format("--haptic-device '{}': expected mouse, joystick or spacemouse", vo_.device));
  if (!vo_.probe.empty()) {
    script_ = haptics::read_probe_script(vo_.probe);
    have_script_ = true;
  }
  haptics::LoopOptions lo;
  lo.rate_hz = vo_.rate;
  haptics::validate(lo);
}

HapticsPanel::~HapticsPanel() {
  loop_.reset();
}

void HapticsPanel::start(Session& s, const Say& say) {
  loop_.reset();
  const int k = s.has_walker() ? s.mesh().simplex_dimension() : 0;
  if (k != 2 && k != 3) {
    say("haptics: needs a surface or a 3-manifold (this mesh is made of neither triangles nor "
        "tetrahedra)");
    return;
  }
  if (!walkable_ || mesh_version_ != s.mesh_version()) {
    model_.reset();
    walkable_ = s.shared_walkable();  // kept while the loop runs, whatever the session opens
    mesh_version_ = s.mesh_version();
    object_radius_ = bounding_sphere(walkable_->mesh()).radius;
  }
  if (!scaled_) {  // the first start: a neighbourhood of a quarter of the object
    fo_.radius = 0.25 * object_radius_;
    scaled_ = true;
  }
  const render::SceneState sc = s.walking_scene();
  if (sc.face < 0 || sc.face >= walkable_->mesh().num_simplices() || !s.walker()) return;
  centre_face_ = sc.face;
  centre_ = sc.frame.origin;
  fo_.max_force = std::max(fo_.max_force, 1e-9);
  if (k == 3 && fo_.constraint == haptics::Constraint::kCage) {
    say("haptics: a 3-manifold fills the projection volume; its boundary is felt as a barrier "
        "(cage is for surfaces)");
    fo_.constraint = haptics::Constraint::kBarrier;
  }
  walk::Origin at;
  at.at = s.walker()->where();
  model_ = haptics::make_force_model(*walkable_, at, fo_);
  model_->set_frame(sc.frame);

  device_.reset();
  manual_ = nullptr;
  if (have_script_) {
    device_ = std::make_unique<haptics::SimulatedProbe>(script_);
    device_status_ = "simulated probe (" + vo_.probe + ")";
  } else if (vo_.device == "joystick") {
    std::string why;
    auto j = haptics::SdlHapticDevice::open(kWorkspace * object_radius_, fo_.max_force, &why);
    if (j) {
      device_status_ = j->name();
      device_ = std::move(j);
    } else {
      device_status_ = why + "; using the mouse";
      // A device message: said once on stderr, shown in the panel's devices section.
      if (!sdl_reported_)
        std::fprintf(stderr, "spacewalk view: haptics: %s\n", device_status_.c_str());
      sdl_reported_ = true;
    }
  } else if (vo_.device == "spacemouse") {
    auto m = std::make_unique<haptics::SpaceMouseProbe>(kWorkspace * object_radius_);
    manual_ = m.get();
    device_ = std::move(m);
    device_status_ = "3D mouse (translation = probe)";
  }
  if (!device_) {
    auto m = std::make_unique<haptics::ManualProbe>("mouse");
    manual_ = m.get();
    device_ = std::move(m);
    if (vo_.device == "mouse") device_status_ = "mouse: cursor = probe, wheel = depth";
  }
  haptics::LoopOptions lo;
  lo.rate_hz = vo_.rate;
  const render::ViewOptions view = s.walking_view();
  orientation_ = view.orientation;
  pitch_deg_ = view.treadmill_pitch_deg;
  lo.device_to_view = render::device_to_view(orientation_);
  loop_ = std::make_unique<haptics::ServoLoop>(*model_, *device_, lo);
  snap_ = {};
  loop_->start();
}

void HapticsPanel::stop(Session& s) {
  if (!loop_) return;
  loop_.reset();  // joins the thread; the device was told zero force
  if (fo_.mode == haptics::Mode::kDynamic && model_ && mesh_version_ == s.mesh_version()) {
    const walk::SimplexPoint p = model_->walker().where();
    s.place(p.simplex, Vec(p.bary));
  }
}

void HapticsPanel::restart(Session& s, const Say& say) {
  if (!loop_) return;
  stop(s);
  start(s, say);
}

void HapticsPanel::frame(Session& s, GLFWwindow* w, double upp, const Say& say) {
  if (!loop_) return;
  upp_ = upp;
  if (mesh_version_ != s.mesh_version()) {  // a new mesh was opened: start over on it
    start(s, say);
    if (!loop_) return;
  }
  {
    // The session's P moved (keys, a pick, a script; never the haptic walker, which only
    // hands P over at stop()): static mode re-centres, dynamic mode drives on from there.
    const render::SceneState sc = s.walking_scene();
    if (sc.face != centre_face_ || (sc.frame.origin - centre_).norm() > 0 ||
        s.walking_view().orientation != orientation_)
      start(s, say);
    if (!loop_) return;
  }
  if (manual_ && w && vo_.device != "spacemouse") {
    double cx, cy;
    int ww, wh;
    glfwGetCursorPos(w, &cx, &cy);
    glfwGetWindowSize(w, &ww, &wh);
    // Window pixels → framebuffer scale → view units at P: the cursor moves over the
    // maximal-projection plane (screen: x right, y up; treadmill: the floor, whose forward
    // direction the pitched camera foreshortens by sin(pitch)), the wheel sets the depth.
    int fw, fh;
    glfwGetFramebufferSize(w, &fw, &fh);
    const double sx = double(fw) / std::max(ww, 1), sy = double(fh) / std::max(wh, 1);
    double fore = 1;
    if (orientation_ == render::Orientation::kTreadmill)
      fore = 1 / std::max(std::sin(pitch_deg_ * M_PI / 180.0), 0.1);
    const Vec3 view((cx - 0.5 * ww) * sx * upp, -(cy - 0.5 * wh) * sy * upp * fore,
                    depth_ * object_radius_);
    manual_->set_position(render::device_to_view(orientation_).transpose() * view);
  }
  if (loop_) snap_ = loop_->snapshot();
  if (loop_ && !loop_->running() && !loop_->error().empty()) {
    say("haptics stopped: " + loop_->error());
    loop_.reset();
  }
}

void HapticsPanel::set_spacemouse(const Vec3& t) {
  if (manual_ && vo_.device == "spacemouse") manual_->set_position(kWorkspace * object_radius_ * t);
}

bool HapticsPanel::scroll(double dy) {
  if (!loop_) return false;
  depth_ = std::clamp(depth_ - dy * kDepthPerNotch, -1.0, 1.0);  // wheel up: towards the viewer
  return true;
}

void HapticsPanel::adjust(render::SceneState& sc) const {
  if (!loop_ || fo_.mode != haptics::Mode::kDynamic || snap_.tick < 0) return;
  const int n = snap_.dimension;
  if (n > haptics::kSnapshotDim || n != sc.frame.dimension()) return;
  for (int i = 0; i < n; ++i) {
    sc.frame.origin[i] = snap_.origin[size_t(i)];
    for (int j = 0; j < n; ++j) sc.frame.rotation(i, j) = snap_.rotation[size_t(i * n + j)];
  }
  sc.face = snap_.where.simplex;
}

void HapticsPanel::overlay(const render::SceneState& sc, const render::ViewOptions& view,
                           double radius) {
  if (!loop_ || snap_.tick < 0) return;
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  if (size.x <= 0 || size.y <= 0) return;
  const render::Camera cam = render::make_camera(view, radius, double(size.x) / size.y);
  const Mat r3t = sc.frame.rotation.topRows(3).transpose();
  auto px = [&](const Vec3& q, ImVec2& out) {
    const Vec p = sc.frame.origin + r3t * q;
    Vec3 ndc;
    if (!render::project_to_ndc(sc.frame, cam, p, ndc)) return false;
    out = ImVec2(float((ndc.x() + 1) * 0.5 * size.x), float((1 - ndc.y()) * 0.5 * size.y));
    return true;
  };
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const haptics::Contact& c = snap_.contact;
  const ImU32 ring = IM_COL32(120, 200, 255, 160), hot = IM_COL32(255, 70, 50, 255);
  if (fo_.mode == haptics::Mode::kStatic) {  // the neighbourhood the probe can feel
    ImVec2 prev, cur;
    bool have = false;
    for (int k = 0; k <= 64; ++k) {
      const double a = 2 * M_PI * k / 64;
      const bool ok = px(Vec3(fo_.radius * std::cos(a), fo_.radius * std::sin(a), 0), cur);
      if (ok && have) dl->AddLine(prev, cur, ring, 1.5f);
      prev = cur, have = ok;
    }
  } else {
    ImVec2 o, p;  // the drive: from P towards the probe's offset (lateral on a surface)
    const Vec3 drive =
        walkable_->simplex_dimension() == 3 ? c.probe : Vec3(c.probe.x(), c.probe.y(), 0);
    if (px(Vec3::Zero(), o) && px(drive, p)) dl->AddLine(o, p, IM_COL32(120, 255, 160, 200), 2.0f);
  }
  ImVec2 probe, proxy, tip;
  const bool pv = px(c.probe, probe), xv = px(c.proxy, proxy);
  if (pv) dl->AddCircle(probe, 7.0f, c.touching ? hot : IM_COL32(230, 230, 230, 255), 20, 2.0f);
  if (xv) dl->AddCircleFilled(proxy, 5.0f, IM_COL32(255, 220, 40, 255), 20);
  if (xv && pv && c.touching) dl->AddLine(probe, proxy, IM_COL32(230, 230, 230, 160), 1.0f);
  if (xv && c.force.norm() > 0) {
    // The arrow in the screen plane through the proxy: the force in camera coordinates (the
    // orientation's rotation, no perspective divide between the arrow's ends), scaled by the
    // pixels per view unit at the proxy's depth (isotropic: the projection's x and y scales
    // differ by the aspect ratio the viewport undoes).
    const Vec p = sc.frame.origin + r3t * c.proxy;
    const Vec4 q = render::project_to_volume(sc.frame, cam, p);
    const double depth = -(cam.view * Vec4(q[0], q[1], q[2], 1.0))[2];
    if (depth > 0) {
      const Vec3 f =
          cam.view.topLeftCorner<3, 3>() * (c.force * (kArrowAtMax * radius / fo_.max_force));
      const double ppu = 0.5 * double(size.y) * cam.proj(1, 1) / depth;
      // Along the line of sight (+ towards the eye): ⊙ out of the screen, ⊗ into it, the
      // symbol growing with that component up to the clamp.
      const double los = std::abs(f.z()) / (kArrowAtMax * radius);  // 1 at the clamp
      if (los * kLineOfSightPixels >= kMinArrowPixels) {
        const float r = float(kMinArrowPixels + los * kLineOfSightPixels);
        const ImU32 pale = IM_COL32(255, 160, 150, 230);
        dl->AddCircle(proxy, r + 5.0f, pale, 32, 2.0f);
        if (f.z() > 0) {
          dl->AddCircleFilled(proxy, 0.4f * r + 1.0f, pale, 12);
        } else {
          const float a = 0.7f * (r + 5.0f);
          dl->AddLine(ImVec2(proxy.x - a, proxy.y - a), ImVec2(proxy.x + a, proxy.y + a), pale,
                      2.0f);
          dl->AddLine(ImVec2(proxy.x - a, proxy.y + a), ImVec2(proxy.x + a, proxy.y - a), pale,
                      2.0f);
        }
      }
      const ImVec2 d(float(ppu * f.x()), float(-ppu * f.y()));  // screen y grows downwards
      const float len = std::sqrt(d.x * d.x + d.y * d.y);
      if (len >= kMinArrowPixels) {
        tip = ImVec2(proxy.x + d.x, proxy.y + d.y);
        dl->AddLine(proxy, tip, hot, 3.0f);
        const ImVec2 u(d.x / len, d.y / len), nrm(-u.y, u.x);
        const float head = std::min(12.0f, 0.6f * len);
        dl->AddTriangleFilled(tip,
                              ImVec2(tip.x - head * u.x + 0.5f * head * nrm.x,
                                     tip.y - head * u.y + 0.5f * head * nrm.y),
                              ImVec2(tip.x - head * u.x - 0.5f * head * nrm.x,
                                     tip.y - head * u.y - 0.5f * head * nrm.y),
                              hot);
      }
    }
  }
  if (!vo_.log.empty() && log_.size() < kMaxLogRows)
    log_.push_back({drawn_, snap_.t, c.probe, c.proxy, c.force, c.touching});
  ++drawn_;
}

void HapticsPanel::write_log() const {
  if (vo_.log.empty()) return;
  io::write_output(vo_.log, vo_.force_log, [&](const io::TextPut& put) {
    put("frame,t,probe_x,probe_y,probe_z,proxy_x,proxy_y,proxy_z,force_x,force_y,force_z,"
        "touching\n");
    for (const LogRow& r : log_)
      put(fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", r.frame, r.t, r.probe.x(),
                      r.probe.y(), r.probe.z(), r.proxy.x(), r.proxy.y(), r.proxy.z(), r.force.x(),
                      r.force.y(), r.force.z(), int(r.touching)));
  });
}

void HapticsPanel::panel(Session& s, const Say& say) {
  bool on = active();
  bool changed = false;
  const bool volume = (walkable_ && walkable_->simplex_dimension() == 3) ||
                      (s.has_walker() && s.mesh().simplex_dimension() == 3);
  if (ui::checkbox(volume ? "feel the boundary" : "feel the surface", &on)) {
    if (on)
      start(s, say);
    else
      stop(s);
  }
  int mode = fo_.mode == haptics::Mode::kStatic ? 0 : 1;
  changed |= ui::radio("static", &mode, 0);
  ImGui::SameLine();
  changed |= ui::radio("dynamic", &mode, 1);
  int cons = fo_.constraint == haptics::Constraint::kBarrier ? 0 : 1;
  changed |= ui::radio("barrier", &cons, 0);
  if (!volume) {  // a 3-manifold fills the volume: only its boundary can be felt
    ImGui::SameLine();
    changed |= ui::radio("cage", &cons, 1);
  }
  float k = float(fo_.stiffness), b = float(fo_.damping), r = float(fo_.radius / object_radius_),
        g = float(fo_.gain);
  changed |= ui::slider("stiffness", &k, 10, 5000, "%.0f", true);
  changed |= ui::slider("damping", &b, 0, 20, "%.2f");
  changed |= ui::slider("radius", &r, 0.01f, 1.0f, "%.3f radii");
  changed |= ui::slider("gain", &g, 0, 5, "%.2f / s");
  int dev =
      int(std::find(std::begin(kDevices), std::end(kDevices), vo_.device) - std::begin(kDevices));
  if (ui::combo("device", &dev, kDevices, IM_ARRAYSIZE(kDevices))) {
    vo_.device = kDevices[dev];
    sdl_reported_ = false;
    changed = true;
  }
  if (changed) {
    fo_.mode = mode == 0 ? haptics::Mode::kStatic : haptics::Mode::kDynamic;
    fo_.constraint = cons == 0 ? haptics::Constraint::kBarrier : haptics::Constraint::kCage;
    fo_.stiffness = k, fo_.damping = b, fo_.radius = r * object_radius_, fo_.gain = g;
    restart(s, say);
  }
  if (active() && snap_.tick >= 0) {
    const auto& c = snap_.contact;
    ui::wrapped(fmt::format("loop {:.0f} Hz, tick work p99 {:.1f} us", snap_.achieved_hz,
                            snap_.work_p99_us));
    ui::wrapped(fmt::format("{}, depth {:+.4f}, |F| {:.3f}{}", c.touching ? "touching" : "free",
                            c.depth, c.force.norm(), c.clamped ? " (clamped)" : ""));
    if (fo_.mode == haptics::Mode::kDynamic)
      ui::wrapped(fmt::format("speed {:.3f} units/s", c.speed));
  }
}

}  // namespace sw::app

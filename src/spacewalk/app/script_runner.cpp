// The script runner (see session.hpp): one table row per command, each the call a key or
// panel control of the viewer makes. Names and argument counts are checked when the script
// is parsed (script.cpp); values in range here, when the command runs.
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/axes.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/math.hpp>
#include <spacewalk/render/words.hpp>
#include <spacewalk/walk/words.hpp>

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>

namespace sw::app {
namespace {

/// The table's value of argument i (the parser has checked the word).
template <class E, size_t M>
E pick(const NameTable<E, M>& t, const ScriptCommand& c, size_t i, const std::string& file) {
  if (auto e = value_of(t, c.args[i])) return *e;
  throw ParseError(file, c.line, fmt::format("{}: unexpected '{}'", c.name, c.args[i]));
}

}  // namespace

int Session::run(const ScriptCommand& c, const std::string& file,
                 const std::function<void(const std::string&)>& screenshot,
                 const std::function<void()>& frame_done) {
  // What one command sees: its arguments, its errors, the frame callback.
  struct Call {
    Session& s;
    const ScriptCommand& c;
    const std::string& file;
    const std::function<void(const std::string&)>& screenshot;
    const std::function<void()>& frame_done;
    double num(size_t i) const { return arg_number(c, i, file); }
    bool on(size_t i) const { return arg_on_off(c, i, file); }
    const std::string& word(size_t i) const { return c.args[i]; }
    ParseError fail(const std::string& m) const {
      return ParseError(file, c.line, fmt::format("{}: {}", c.name, m));
    }
    void frame() const {
      if (frame_done) frame_done();
    }
    /// A positioning choice the loaded mesh or the current settings do not take is refused.
    void need(Choice ch) const {
      if (const std::string why = s.inapplicable(ch); !why.empty()) throw fail(why);
    }
  };
  // A display toggle: set, then show a frame.
  auto toggle = [](bool Settings::*field) {
    return [field](const Call& k) {
      k.s.settings.*field = k.on(0);
      k.frame();
    };
  };
  static const std::map<std::string, std::function<void(const Call&)>> commands = {
      {"step",
       [](const Call& k) {
         Vec d(k.c.args.size());
         for (size_t i = 0; i < k.c.args.size(); ++i) d[Index(i)] = k.num(i);
         k.s.step(d);
         k.frame();
       }},
      {"walk",
       [](const Call& k) {
         const double a = k.num(0) * M_PI / 180.0, len = k.num(1);
         const int steps = k.c.args.size() > 2 ? int(k.num(2)) : 10;
         if (len < 0) throw k.fail("LENGTH must be >= 0");
         Vec whole(2);  // the line is held to the budget as one walk, before its first step
         whole << sw::math::cos(a) * len, sw::math::sin(a) * len;
         k.s.check_walk(whole);
         for (int i = 0; i < steps; ++i) {
           Vec d(2);
           d << sw::math::cos(a) * (len / steps), sw::math::sin(a) * (len / steps);
           k.s.step(d);
           k.frame();
         }
       }},
      {"frames",
       [](const Call& k) {
         for (int i = 0, n = int(k.num(0)); i < n; ++i) k.frame();
       }},
      {"start",
       [](const Call& k) {
         Vec b(k.c.args.size() - 1);
         for (size_t i = 1; i < k.c.args.size(); ++i) b[Index(i - 1)] = k.num(i);
         k.s.place(Index(k.num(0)), b);
         k.frame();
       }},
      {"heading",
       [](const Call& k) {
         k.s.heading(k.num(0));
         k.frame();
       }},
      {"mode",
       [](const Call& k) {
         k.need(Choice::kFrameMode);
         const walk::FrameMode m = pick(walk::kModeNames, k.c, 0, k.file);
         walk::WalkSettings ws;
         ws.mode = m;
         k.s.walkable().check_settings(ws);  // the library's rule: smooth is for surfaces
         k.s.settings.frame_mode = m;
         k.s.apply_settings();
       }},
      {"strategy",
       [](const Call& k) {
         k.need(Choice::kStrategy);
         k.s.settings.strategy = int(k.num(0));
         k.s.apply_settings();
       }},
      {"curve-mode",
       [](const Call& k) {
         k.need(Choice::kCurveMode);
         const walk::CurveMode m = pick(walk::kCurveModeNames, k.c, 0, k.file);
         if (m == walk::CurveMode::kTangent2D && k.s.settings.frenet)
           throw k.fail(
               "2d-tangent keeps its projection plane fixed, which the Frenet "
               "orientation turns (§2): frenet off first");
         k.s.settings.curve_mode = m;
         k.s.apply_settings();
       }},
      {"frenet",
       [](const Call& k) {
         k.need(Choice::kFrenet);
         const bool on = k.on(0);
         if (!on && k.s.settings.curve_mode == walk::CurveMode::kScreen2D)
           throw k.fail(
               "screen-2d always shows the osculating plane (§2): choose curve-mode "
               "3d-2d or 3d-3d first");
         k.s.settings.frenet = on;
         k.s.apply_settings();
       }},
      {"nd-choice",
       [](const Call& k) {
         k.need(Choice::kNdChoice);
         k.s.settings.nd_choice = int(k.num(0));
         k.s.apply_settings();
       }},
      {"orientation",
       [](const Call& k) {
         k.s.settings.orientation = pick(render::kOrientationNames, k.c, 0, k.file);
         k.frame();
       }},
      {"push",
       [](const Call& k) {
         k.s.settings.push = k.on(0);
         k.s.apply_settings();
       }},
      {"shading",
       [](const Call& k) {
         k.s.settings.shading = pick(render::kShadingNames, k.c, 0, k.file);
         k.frame();
       }},
      {"surface", toggle(&Settings::surface)},
      {"trail", toggle(&Settings::trail)},
      {"depth", toggle(&Settings::depth)},
      {"wireframe", toggle(&Settings::wireframe)},
      {"tubes", toggle(&Settings::tubes)},
      {"inset", toggle(&Settings::inset)},
      {"ui", toggle(&Settings::ui)},
      {"marker", toggle(&Settings::marker)},
      {"xray", toggle(&Settings::xray)},
      {"cut",
       [](const Call& k) {
         if (k.s.mesh().simplex_dimension() != 3) throw k.fail("only a 3-manifold can be cut open");
         Settings& st = k.s.settings;
         if (k.word(0) == "off") {
           if (st.volume_view == VolumeView::kCut) st.volume_view = VolumeView::kWhole;
         } else {
           render::parse_cut_shape(k.word(0), st.cut_shape);
           st.volume_view = VolumeView::kCut;
         }
         if (k.c.args.size() == 2) st.cut_radius = k.num(1);
         k.frame();
       }},
      {"slice",
       [](const Call& k) {
         if (k.s.mesh().simplex_dimension() != 3) throw k.fail("only a 3-manifold can be sliced");
         Settings& st = k.s.settings;
         if (k.on(0))
           st.volume_view = VolumeView::kSlice;
         else if (st.volume_view == VolumeView::kSlice)
           st.volume_view = VolumeView::kWhole;
         k.frame();
       }},
      {"projection",
       [](const Call& k) {
         k.s.settings.projection = pick(render::kProjectionNames, k.c, 0, k.file);
         k.frame();
       }},
      {"eye4",
       [](const Call& k) {
         const double v = k.num(0);
         if (!(v >= 0.01 && v <= 1e6)) throw k.fail("expected 0.01..1e6");
         k.s.settings.eye4 = v;
         k.frame();
       }},
      {"distance",
       [](const Call& k) {
         const double v = k.num(0);
         if (!(v >= 0.01 && v <= 1e6)) throw k.fail("expected 0.01..1e6");
         k.s.settings.distance = v;
         k.frame();
       }},
      {"rotate4",
       [](const Call& k) {
         // Any named pair of axes (x y z w v u ...) with at least one hidden (§5, N-D ball).
         const auto [a, b] = parse_axis_pair(k.word(0));
         const int n = k.s.mesh().ambient_dimension();
         if (std::max(a, b) >= n || std::max(a, b) < 3)
           throw k.fail("axes must lie below N = " + std::to_string(n) +
                        " and include a hidden one (w, v, u, ...)");
         k.s.rotate_axes(a, b, k.num(1) * M_PI / 180.0);
         k.frame();
       }},
      {"turn",
       [](const Call& k) {
         k.s.turn_global(k.num(0), k.num(1), 200.0);
         k.frame();
       }},
      {"family",
       [](const Call& k) {
         if (k.word(0) == "clear") {
           k.s.clear_family();
         } else {
           const double len = k.num(3);
           if (!(len >= 0 && len <= 1e6 * k.s.radius_)) throw k.fail("LENGTH out of range");
           k.s.set_family(k.word(0) == "fan", int(k.num(1)), k.num(2), len);
         }
         k.frame();
       }},
      {"max-crossings",
       [](const Call& k) {
         const double v = k.num(0);
         if (v != std::floor(v) || !(v >= 1 && v <= double(walk::kLargestMaxCrossings)))
           throw k.fail(fmt::format("expected a whole number 1..{}", walk::kLargestMaxCrossings));
         k.s.settings.max_crossings = static_cast<long long>(v);
         k.s.apply_settings();
       }},
      {"anim",
       [](const Call& k) {
         if (k.num(0) < 0 || k.num(0) > 60) throw k.fail("expected 0..60 seconds");
         k.s.settings.anim_seconds = k.num(0);
       }},
      {"speed",
       [](const Call& k) {
         if (k.num(0) < 0 || k.num(0) > 1e6) throw k.fail("expected 0..1e6");
         k.s.settings.speed = k.num(0);
       }},
      {"undo",
       [](const Call& k) {
         k.s.undo();
         k.frame();
       }},
      {"redo",
       [](const Call& k) {
         k.s.redo();
         k.frame();
       }},
      {"reset",
       [](const Call& k) {
         k.s.reset();
         k.frame();
       }},
      {"screenshot",
       [](const Call& k) {
         if (k.screenshot) k.screenshot(k.c.args.empty() ? std::string() : k.word(0));
       }},
  };
  const Call call{*this, c, file, screenshot, frame_done};
  const auto it = commands.find(c.name);
  if (it == commands.end()) {
    if (viewer_only(c.name))
      throw call.fail(
          "only the interactive viewer (spacewalk view) has a window and input devices");
    throw call.fail("not implemented");
  }
  try {
    it->second(call);
  } catch (const ArgumentError& e) {
    throw call.fail(e.what());
  } catch (const MeshError& e) {
    throw call.fail(e.what());
  }
  return 1;
}

}  // namespace sw::app

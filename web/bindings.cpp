// The page's module (docs/web.md): the viewer's session (app/session.hpp, on walk::Walkable)
// and the project's renderer in the canvas's WebGL2 context, bound to JavaScript with embind. Every
// call returns text, never throws into JavaScript: a failure is the CLI's one line prefixed "error:
// " (page.js turns it into a rejected promise).
#include <spacewalk/app/session.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/mesh/bounds.hpp>
#include <spacewalk/render/renderer.hpp>
#include <spacewalk/shapes/shapes_json.hpp>
#include <spacewalk/walk/result_json.hpp>
#include <spacewalk/walk/walkable.hpp>
#include <spacewalk/walk/words.hpp>

#include <emscripten/bind.h>
#include <emscripten/html5.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace {

using json = nlohmann::json;

/// The folder of the in-memory file system that opened files are written to, so a mesh
/// read from the page is named as the CLI names a file in its working folder.
constexpr const char* kFiles = "/files";

/// Runs f; its text on success, "error: <what>" for a library error (the CLI's line).
template <class F>
std::string guarded(F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    return std::string("error: ") + e.what();
  }
}

/// One page: the session it walks (null until the first mesh loads).
class Page {
 public:
  /// Open a built-in spec or a file written by put_file; the current mesh stays on failure.
  std::string load(const std::string& spec) {
    return guarded([&] {
      if (session_)
        session_->open(spec);
      else
        session_ = std::make_unique<sw::app::Session>(spec);
      radius_ = sw::bounding_sphere(session_->mesh()).radius;
      return std::string();
    });
  }

  /// Write a file's bytes where load() finds it by name (no folders: the base name is kept).
  std::string put_file(const std::string& name, const std::string& bytes) {
    return guarded([&] {
      const std::string base = std::filesystem::path(name).filename().string();
      if (base.empty() || base == "." || base == "..")
        throw sw::ArgumentError(fmt::format("'{}' is not a file name", name));
      std::filesystem::create_directories(kFiles);
      std::filesystem::current_path(kFiles);
      std::ofstream out(base, std::ios::binary | std::ios::trunc);
      out.write(bytes.data(), std::streamsize(bytes.size()));
      if (!out) throw sw::IoError(fmt::format("{}: cannot be stored in the page", base));
      return base;
    });
  }

  std::string place(double face, const std::vector<double>& bary) {
    return guarded([&] {
      need();
      if (!(face >= 0 && face == std::floor(face) &&
            face < double(session_->mesh().num_simplices())))
        throw sw::ArgumentError(fmt::format("place: face {} is not a simplex number 0..{}", face,
                                            session_->mesh().num_simplices() - 1));
      session_->place(sw::Index(face),
                      Eigen::Map<const sw::Vec>(bary.data(), sw::Index(bary.size())));
      return std::string();
    });
  }

  std::string heading(double degrees) {
    return guarded([&] {
      need();
      if (!std::isfinite(degrees)) throw sw::ArgumentError("heading: not a finite number");
      session_->heading(degrees);
      return std::string();
    });
  }

  /// A step of (dx, dy) screen units, y up (the script's `step DX DY`, a drag's step).
  std::string walk(double dx, double dy) {
    return guarded([&] {
      need();
      session_->step(sw::Vec2(dx, dy));
      return std::string();
    });
  }

  /// Run script lines (the `spacewalk walk --script` language; no screenshots).
  std::string script(const std::string& text) {
    return guarded([&] {
      need();
      const std::string name = "script";
      for (const sw::app::ScriptCommand& c : sw::app::parse_script(text, name))
        session_->run(c, name, nullptr, nullptr);
      return std::string();
    });
  }

  /// The view state (state.json of `spacewalk walk`).
  std::string state() const {
    return guarded([&] {
      need();
      return session_->state_string();
    });
  }

  std::string set_state(const std::string& text) {
    return guarded([&] {
      need();
      session_->apply_state_string(text);
      radius_ = sw::bounding_sphere(session_->mesh()).radius;
      return std::string();
    });
  }

  /// `spacewalk trace MESH --start F:B --angle A --length L [--mode M] [--strategy S]` as the
  /// bytes it writes (request: JSON {face, barycentric, angle | direction, length, ...}).
  std::string trace(const std::string& request) const {
    return guarded([&] {
      need();
      const json q = json::parse(request);
      sw::walk::TraceRequest t;
      if (q.contains("face")) t.start.simplex = q.at("face").get<sw::Index>();
      if (q.contains("barycentric"))
        t.start.barycentric = q.at("barycentric").get<std::vector<double>>();
      if (q.contains("point")) t.start.point = q.at("point").get<std::vector<double>>();
      if (q.contains("angle")) t.direction.angle_deg = q.at("angle").get<double>();
      if (q.contains("direction"))
        t.direction.direction = q.at("direction").get<std::vector<double>>();
      t.length = q.value("length", 1.0);
      if (q.contains("mode")) {
        const std::string m = q.at("mode").get<std::string>();
        const auto v = sw::value_of(sw::walk::kModeNames, m);
        if (!v) throw sw::ArgumentError(fmt::format("mode: unknown '{}'", m));
        t.settings.mode = *v;
      }
      if (q.contains("strategy"))
        t.settings.strategy = static_cast<sw::walk::NdStrategy>(q.at("strategy").get<int>());
      t.max_crossings = q.value("max_crossings", sw::walk::kDefaultMaxCrossings);
      const sw::walk::WalkResult r = session_->walkable().trace(t);
      return sw::walk::trace_to_json(r).dump(2) + "\n";  // io::write_json_output's bytes
    });
  }

  /// Mesh units per pixel at the interest point for a canvas `height_px` tall (a drag of
  /// one pixel walks this far, as in the viewer).
  double units_per_pixel(int height_px) const {
    if (!session_) return 0;
    const sw::render::ViewOptions v = session_->walking_view();
    return 2.0 * v.distance * radius_ * std::tan(v.fov_deg * M_PI / 360.0) / std::max(height_px, 1);
  }

  /// Make a WebGL2 context on the canvas (a CSS selector) and the renderer in it.
  std::string attach(const std::string& canvas) {
    return guarded([&] {
      EmscriptenWebGLContextAttributes a;
      emscripten_webgl_init_context_attributes(&a);
      a.majorVersion = 2;
      a.minorVersion = 0;
      a.alpha = false;
      a.antialias = true;
      a.preserveDrawingBuffer = true;  // the screenshot button reads the canvas after a frame
      const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx =
          emscripten_webgl_create_context(canvas.c_str(), &a);
      if (ctx <= 0 || emscripten_webgl_make_context_current(ctx) != EMSCRIPTEN_RESULT_SUCCESS)
        throw sw::Error("this browser gives the page no WebGL2 context: nothing can be drawn");
      renderer_ = std::make_unique<sw::render::Renderer>();
      mesh_v_ = trail_v_ = family_v_ = ~0ul;
      return std::string();
    });
  }

  /// Advance the transitions by dt seconds and draw a frame of width × height pixels, as
  /// `spacewalk walk` draws one: the walking view and, in a large enough canvas, the inset.
  /// \return "1" while a transition runs (another frame is wanted), "" when it has ended
  std::string frame(double dt, int width, int height) {
    return guarded([&] {
      if (!session_ || !renderer_) return std::string();
      const bool more = session_->update(std::max(dt, 0.0));
      sw::app::Session& s = *session_;
      if (mesh_v_ != s.mesh_version()) {
        renderer_->set_mesh(s.mesh());
        mesh_v_ = s.mesh_version();
        trail_v_ = family_v_ = ~0ul;
      }
      if (trail_v_ != s.trail_version())
        renderer_->set_trail(s.trail()), trail_v_ = s.trail_version();
      if (family_v_ != s.family_version())
        renderer_->set_paths(s.family_paths()), family_v_ = s.family_version();
      renderer_->draw(s.walking_scene(), s.walking_view(), s.walking_draw(), {0, 0, width, height});
      if (s.settings.inset && width > 300 && height > 200) {
        const int iw = width * 3 / 10, ih = height * 3 / 10;
        renderer_->draw(s.global_scene(), s.global_view(), s.global_draw(),
                        {width - iw - 8, 8, iw, ih});
      }
      return std::string(more ? "1" : "");
    });
  }

  /// {"dimension": N, "simplex_dimension": K} of the mesh walked.
  std::string kind() const {
    if (!session_) return "{}";
    return json{{"dimension", session_->mesh().ambient_dimension()},
                {"simplex_dimension", session_->mesh().simplex_dimension()}}
        .dump();
  }

  /// The one-line status (mesh, K, N, face, mode) of the viewer's panel.
  std::string status() const { return session_ ? session_->status() : std::string(); }

  /// The built-in catalogue (`spacewalk shapes --json`).
  static std::string shapes() {
    return guarded([] { return sw::shapes::shapes_to_json().dump(); });
  }

 private:
  void need() const {
    if (!session_) throw sw::ArgumentError("no mesh is loaded");
  }

  std::unique_ptr<sw::app::Session> session_;
  double radius_ = 1.0;
  std::unique_ptr<sw::render::Renderer> renderer_;
  unsigned long mesh_v_ = ~0ul, trail_v_ = ~0ul, family_v_ = ~0ul;  ///< what it has uploaded
};

}  // namespace

EMSCRIPTEN_BINDINGS(spacewalk) {
  emscripten::register_vector<double>("VectorDouble");
  emscripten::class_<Page>("Page")
      .constructor<>()
      .function("load", &Page::load)
      .function("putFile", &Page::put_file)
      .function("place", &Page::place)
      .function("heading", &Page::heading)
      .function("walk", &Page::walk)
      .function("script", &Page::script)
      .function("state", &Page::state)
      .function("setState", &Page::set_state)
      .function("trace", &Page::trace)
      .function("unitsPerPixel", &Page::units_per_pixel)
      .function("attach", &Page::attach)
      .function("frame", &Page::frame)
      .function("kind", &Page::kind)
      .function("status", &Page::status)
      .class_function("shapes", &Page::shapes);
}

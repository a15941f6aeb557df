// `spacewalk walk MESH --script FILE -o DIR`: a scripted controller session rendered headless
// (EGL) to numbered PNG frames and the final view state (state.json, what the viewer copies
// with Ctrl+C), plus an MP4 when ffmpeg is installed.
#include "../command.hpp"
#include "render_options.hpp"

#include <spacewalk/app/script.hpp>
#include <spacewalk/app/session.hpp>
#include <spacewalk/io/output.hpp>
#include <spacewalk/render/context.hpp>
#include <spacewalk/render/image.hpp>
#include <spacewalk/render/renderer.hpp>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace {

namespace fs = std::filesystem;

struct WalkArgs {
  std::string mesh, script, out;
  std::string size = "800x600";
  bool force = false, no_mp4 = false, quiet = false, no_depth_color = false;
  int fps = 30;
  sw::cli::WeldOption weld;
};

// The frames' folder, created if missing. \throw IoError naming it and why not
void make_folder(const std::string& out) {
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw sw::IoError(fmt::format("{}: is a file, not a folder", out));
  fs::create_directories(out, ec);
  if (!fs::is_directory(out))
    throw sw::IoError(fmt::format("{}: cannot create the folder: {}", out, ec.message()));
}

// Whether ffmpeg can make the MP4; says so on stderr when it cannot.
bool have_ffmpeg() {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) return true;
  std::fprintf(stderr,
               "spacewalk walk: ffmpeg is not installed: no MP4 (the PNG frames are complete; "
               "--no-mp4 skips this)\n");
  return false;
}

/// DIR/state.json; refused up front when it exists without --force (before any frame).
std::string state_file(const WalkArgs& o, bool check) {
  const fs::path p = fs::path(o.out) / "state.json";
  if (check && !o.force && fs::exists(p)) throw sw::FileExistsError(p.string());
  return p.string();
}

SW_COMMAND("walk", "Run a controller script headless and write numbered PNG frames (and an MP4)",
           62, ([](CLI::App& a) {
             auto o = std::make_shared<WalkArgs>();
             a.add_option("mesh", o->mesh, "mesh file or built-in shape spec")->required();
             a.add_option("--script", o->script, "controller script (format: docs/user-guide.md)")
                 ->required();
             a.add_option("-o,--output", o->out, "output folder (created if missing)")->required();
             a.add_option("--size", o->size, "frame size WxH")->capture_default_str();
             a.add_option("--fps", o->fps, "MP4 frame rate")
                 ->check(CLI::Range(1, 240))
                 ->capture_default_str();
             a.add_flag("--no-mp4", o->no_mp4, "do not run ffmpeg");
             a.add_flag("--no-depth-color", o->no_depth_color,
                        "start without 4D depth colour (default: on in R^4 and beyond)");
             sw::cli::add_force_flag(a, o->force, "frames in the folder");
             sw::cli::add_weld_option(a, o->weld);
             a.add_flag("-q,--quiet", o->quiet, "print nothing on success");
             return [o]() -> int {
               int w = 0, h = 0;
               sw::render::parse_size(o->size, w, h);
               auto script = sw::app::read_script(o->script);
               make_folder(o->out);
               if (!o->force && fs::exists(fs::path(o->out) / "frame-0000.png"))
                 throw sw::IoError(
                     fmt::format("{}: already holds frames (use --force to overwrite)", o->out));
               state_file(*o, true);
               sw::OpenOptions open;
               open.build = sw::cli::build_options(o->weld);
               sw::app::Session session(o->mesh, open);
               if (o->no_depth_color) session.settings.depth = false;
               auto ctx = sw::render::make_headless_context();
               sw::render::Renderer r;
               r.set_mesh(session.mesh());
               unsigned long tv = ~0ul, fv = ~0ul;
               sw::render::Framebuffer fb(w, h, 4);
               int frame_no = 0;
               auto draw = [&]() -> sw::render::Image {
                 if (tv != session.trail_version())
                   r.set_trail(session.trail()), tv = session.trail_version();
                 if (fv != session.family_version())
                   r.set_paths(session.family_paths()), fv = session.family_version();
                 fb.bind();
                 r.draw(session.walking_scene(), session.walking_view(), session.walking_draw(),
                        {0, 0, w, h});
                 if (session.settings.inset && w > 300 && h > 200) {
                   const int iw = w * 3 / 10, ih = h * 3 / 10;
                   r.draw(session.global_scene(), session.global_view(), session.global_draw(),
                          {w - iw - 8, 8, iw, ih});
                 }
                 return fb.read();
               };
               auto frame_done = [&] {
                 session.update(1.0 / o->fps);
                 auto img = draw();
                 sw::render::write_png(
                     fs::path(o->out) / fmt::format("frame-{:04d}.png", frame_no++), img, o->force);
               };
               auto shot = [&](const std::string& f) {
                 fs::path p =
                     f.empty() ? sw::render::next_numbered_path(o->out, "shot") : fs::path(f);
                 sw::render::write_image(p, draw(), o->force);
               };
               for (auto& c : script) session.run(c, o->script, shot, frame_done);
               // Let a running transition finish on screen.
               for (int i = 0; session.animating() && i < 10 * o->fps; ++i) frame_done();
               sw::io::write_json_output(state_file(*o, false), session.state_json(), o->force);
               if (!o->quiet)
                 std::printf("wrote %d frames to %s (%s)\n", frame_no, o->out.c_str(),
                             ctx->description().c_str());
               const bool quotable = o->out.find('\'') == std::string::npos;
               if (!quotable && !o->no_mp4)
                 std::fprintf(stderr, "spacewalk walk: folder name has a quote; no MP4\n");
               if (quotable && !o->no_mp4 && frame_no > 0 && have_ffmpeg()) {
                 fs::path mp4 = fs::path(o->out) / "walk.mp4";
                 if (fs::exists(mp4) && !o->force) {
                   std::fprintf(stderr,
                                "spacewalk walk: %s exists; not overwritten (use --force)\n",
                                mp4.c_str());
                 } else {
                   const std::string cmd = fmt::format(
                       "ffmpeg -loglevel error -y -framerate {} -i '{}/frame-%04d.png' -vf "
                       "'pad=ceil(iw/2)*2:ceil(ih/2)*2' "
                       "-pix_fmt yuv420p '{}' </dev/null",
                       o->fps, o->out, mp4.string());
                   if (std::system(cmd.c_str()) == 0) {
                     if (!o->quiet) std::printf("wrote %s\n", mp4.c_str());
                   } else {
                     std::fprintf(stderr,
                                  "spacewalk walk: ffmpeg failed; the PNG frames are complete\n");
                   }
                 }
               }
               return 0;
             };
           }));

}  // namespace

// `spacewalk view [MESH]`: the interactive viewer (app/viewer.hpp).
#include "../command.hpp"

#include <spacewalk/app/viewer.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/image.hpp>

#include <fmt/format.h>

#include <filesystem>
#include <memory>

namespace {

SW_COMMAND(
    "view", "Interactive viewer: walk a mesh with keyboard, mouse or gamepad (needs a display)", 5,
    ([](CLI::App& a) {
      auto o = std::make_shared<sw::app::ViewerOptions>();
      a.add_option("mesh", o->mesh, "mesh file or built-in shape spec")->capture_default_str();
      a.add_option("--script", o->script,
                   "controller script to run first (see docs/user-guide.md)");
      a.add_option("--screenshot", o->screenshot,
                   "write this image (.png or .jpg) after the last frame");
      a.add_option("--exit-after", o->exit_after, "quit N frames after the script ends (tests)");
      a.add_option("--shots", o->shot_dir, "folder for numbered screenshots and recordings")
          ->capture_default_str();
      a.add_option("--width", o->width, "window width")
          ->check(CLI::Range(64, 16384))
          ->capture_default_str();
      a.add_option("--height", o->height, "window height")
          ->check(CLI::Range(64, 16384))
          ->capture_default_str();
      a.add_option("--haptic", o->haptic, "start haptic walking (Sec. 5): static or dynamic")
          ->check(CLI::IsMember({"static", "dynamic"}));
      a.add_option("--constraint", o->haptic_constraint, "haptics: barrier or cage")
          ->check(CLI::IsMember({"barrier", "cage"}))
          ->capture_default_str();
      a.add_option("--probe", o->haptic_probe,
                   "haptics: a simulated probe script (lines 't x y z') instead of the device");
      a.add_option("--haptic-device", o->haptic_device, "haptics: mouse, joystick or spacemouse")
          ->check(CLI::IsMember({"mouse", "joystick", "spacemouse"}))
          ->capture_default_str();
      a.add_flag("--no-depth-color", o->no_depth_color,
                 "start without 4D depth colour (default: on in R^4 and beyond)");
      a.add_option("--haptic-log", o->haptic_log,
                   "haptics: CSV of the probe, proxy and force each drawn frame showed (view "
                   "coordinates), written at exit");
      sw::cli::add_force_flag(a, o->force, "--screenshot file and --haptic-log");
      auto weld = std::make_shared<sw::cli::WeldOption>();
      sw::cli::add_weld_option(a, *weld);
      return [o, weld]() -> int {
        o->open.build = sw::cli::build_options(*weld);
        // Refused before a window opens, with the reason, rather than after the session.
        if (!o->screenshot.empty()) sw::render::check_image_path(o->screenshot, o->force);
        if (!o->haptic_log.empty() && o->haptic.empty())
          throw sw::ArgumentError("--haptic-log records a haptic session: give --haptic too");
        if (!o->haptic_log.empty() && !o->force && std::filesystem::exists(o->haptic_log))
          throw sw::FileExistsError(o->haptic_log);
        std::error_code ec;
        if (!std::filesystem::is_directory(o->shot_dir, ec))
          throw sw::IoError(fmt::format("--shots {}: no such folder", o->shot_dir));
        return sw::app::run_viewer(*o);
      };
    }));

}  // namespace

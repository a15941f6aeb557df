#pragma once
// The library's picture options (render/picture.hpp) as command-line flags, for `render` and
// (the look options only) `figure`: the flags, their help and their checks come from the one
// table every front end uses.
#include "../command.hpp"

#include <spacewalk/core/error.hpp>
#include <spacewalk/render/picture.hpp>

#include <fmt/format.h>

#include <deque>
#include <string>

namespace sw::cli {

class PictureFlags {
 public:
  /// \param look_only offer only the options of how a picture is looked at (PictureOption::look)
  void add(CLI::App& a, bool look_only = false) {
    for (const render::PictureOption& opt : render::picture_options()) {
      if (look_only && !opt.look) continue;
      Slot& s = slots_.emplace_back();
      s.opt = &opt;
      if (opt.kind == render::OptionKind::kFlag) {
        if (opt.flag) s.on_opt = a.add_flag(opt.flag, s.on, opt.help);
        if (opt.off_flag) s.off_opt = a.add_flag(opt.off_flag, s.off, opt.off_help);
      } else if (opt.kind == render::OptionKind::kText) {
        s.on_opt = a.add_option(opt.flag, s.text, opt.help);
      } else if (opt.kind == render::OptionKind::kInteger) {
        s.on_opt = a.add_option(opt.flag, s.integer, opt.help);
      } else {
        s.on_opt = a.add_option(opt.flag, s.number, opt.help);
      }
    }
  }

  /// The options given, checked by the library (the same checks and words as Python's
  /// render()). \throw ArgumentError naming the flag
  render::PictureOptions options() const {
    render::PictureOptions o;
    for (const Slot& s : slots_) {
      const bool on = s.on_opt && s.on_opt->count() > 0, off = s.off_opt && s.off_opt->count() > 0;
      if (on && off)
        throw ArgumentError(
            fmt::format("{} and {} contradict each other: give one", s.opt->flag, s.opt->off_flag));
      if (!on && !off) continue;
      const std::string shown = on ? s.opt->flag : s.opt->off_flag;
      switch (s.opt->kind) {
        case render::OptionKind::kFlag:
          render::set_picture_option(o, s.opt->name, on, shown);
          break;
        case render::OptionKind::kText:
          render::set_picture_option(o, s.opt->name, s.text, shown);
          break;
        case render::OptionKind::kInteger:
          render::set_picture_option(o, s.opt->name, double(s.integer), shown);
          break;
        case render::OptionKind::kNumber:
          render::set_picture_option(o, s.opt->name, s.number, shown);
      }
    }
    return o;
  }

 private:
  struct Slot {
    const render::PictureOption* opt = nullptr;
    bool on = false, off = false;
    double number = 0;
    long long integer = 0;
    std::string text;
    CLI::Option* on_opt = nullptr;
    CLI::Option* off_opt = nullptr;
  };
  std::deque<Slot> slots_;  // CLI11 keeps pointers into the slots: a deque does not move them
};

}  // namespace sw::cli

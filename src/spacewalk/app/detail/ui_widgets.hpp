#pragma once
/// \file ui_widgets.hpp
/// The panels' widgets at any UI scale: Dear ImGui widgets whose width is a number of ems (the
/// font's size), so that the panels grow with the font, and each of which measures with
/// ImGui::CalcTextSize whether its label and its value fit the room they have. The
/// measurements of a frame are kept (fit_records) for the `ui-report` script command.
#include <imgui.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace sw::app::ui {

/// Width of sliders and combo boxes, in ems; their label sits at the right.
inline constexpr float kItemEms = 8.5f;
/// Width of the panels' wrapped text (status, notes), in ems.
inline constexpr float kWrapEms = 17.0f;

/// One measured piece of text: what it is, the width it needs and the width it has (pixels).
struct FitRecord {
  std::string what;
  float need = 0, room = 0;
  bool fits() const { return need <= room + 0.5f; }
};

/// Forget the measurements of the previous frame (call once per frame, before the panels).
void begin_frame();
/// This frame's measurements.
const std::vector<FitRecord>& fit_records();

/// The item width of sliders and combos, in pixels, at the current font.
float item_width();
/// Measure the last item: its right edge must stay inside the current window's padding.
void measure_item(const char* what);
/// Measure text drawn inside a frame of `frame_width` pixels (a slider's value, a combo's
/// choice), with ImGui's frame padding on both sides.
void measure_inside(const std::string& text, float frame_width);

bool checkbox(const char* label, bool* v);
bool radio(const char* label, int* v, int value);
bool button(const char* label);
/// A slider of item_width(); `format` is the value's printf format.
bool slider(const char* label, float* v, float lo, float hi, const char* format,
            bool logarithmic = false);
bool slider_int(const char* label, int* v, int lo, int hi, const char* format = "%d");
/// A combo of item_width() over `count` choices.
bool combo(const char* label, int* current, const char* const items[], int count);
/// Text wrapped at kWrapEms (not measured: it wraps instead of being cut), broken only at
/// spaces (break_at_spaces).
void wrapped(const std::string& text);

/// The lines of `text` broken at spaces only, each no wider than `width` where its words allow
/// (a word wider than `width` is a line of its own): ImGui's own wrap also breaks after '.'
/// and ',', which splits a number such as 1.250 across two lines.
/// \param text     the text (runs of spaces between words are kept inside a line)
/// \param width    the room, in the units of `measure`
/// \param measure  the width of a piece of text
/// \return the lines, without the spaces at which they were broken
std::vector<std::string> break_at_spaces(const std::string& text, float width,
                                         const std::function<float(std::string_view)>& measure);

}  // namespace sw::app::ui

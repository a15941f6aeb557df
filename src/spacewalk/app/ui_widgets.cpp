// Widgets measured for fit (detail/ui_widgets.hpp).
#include <spacewalk/app/detail/ui_widgets.hpp>

#include <cstdio>

namespace sw::app::ui {
namespace {

std::vector<FitRecord>& records() {
  static std::vector<FitRecord> r;
  return r;
}

// The visible label of an ImGui id ("speed##walk" shows "speed").
std::string shown(const char* label) {
  std::string s(label);
  if (const auto h = s.find("##"); h != std::string::npos) s.resize(h);
  return s;
}

}  // namespace

void begin_frame() {
  records().clear();
}

const std::vector<FitRecord>& fit_records() {
  return records();
}

float item_width() {
  return kItemEms * ImGui::GetFontSize();
}

void measure_item(const char* what) {
  const float right =
      ImGui::GetWindowPos().x + ImGui::GetWindowWidth() - ImGui::GetStyle().WindowPadding.x;
  const float left = ImGui::GetItemRectMin().x;
  records().push_back({shown(what), ImGui::GetItemRectMax().x - left, right - left});
}

void measure_inside(const std::string& text, float frame_width) {
  const float pad = ImGui::GetStyle().FramePadding.x;
  records().push_back(
      {text, ImGui::CalcTextSize(text.c_str(), nullptr, true).x, frame_width - 2 * pad});
}

bool checkbox(const char* label, bool* v) {
  const bool r = ImGui::Checkbox(label, v);
  measure_item(label);
  return r;
}

bool radio(const char* label, int* v, int value) {
  const bool r = ImGui::RadioButton(label, v, value);
  measure_item(label);
  return r;
}

bool button(const char* label) {
  const bool r = ImGui::Button(label);
  measure_item(label);
  return r;
}

bool slider(const char* label, float* v, float lo, float hi, const char* format, bool logarithmic) {
  ImGui::SetNextItemWidth(item_width());
  const bool r =
      ImGui::SliderFloat(label, v, lo, hi, format, logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  measure_item(label);
  char value[64];
  std::snprintf(value, sizeof value, format, double(*v));
  measure_inside(value, item_width());
  return r;
}

bool slider_int(const char* label, int* v, int lo, int hi, const char* format) {
  ImGui::SetNextItemWidth(item_width());
  const bool r = ImGui::SliderInt(label, v, lo, hi, format);
  measure_item(label);
  char value[64];
  std::snprintf(value, sizeof value, format, *v);
  measure_inside(value, item_width());
  return r;
}

bool combo(const char* label, int* current, const char* const items[], int count) {
  ImGui::SetNextItemWidth(item_width());
  const bool r = ImGui::Combo(label, current, items, count);
  measure_item(label);
  // The choice shows left of the arrow button, which is one frame height wide.
  if (*current >= 0 && *current < count)
    measure_inside(items[*current], item_width() - ImGui::GetFrameHeight());
  return r;
}

void wrapped(const std::string& text) {
  const auto measure = [](std::string_view t) {
    return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x;
  };
  for (const std::string& line : break_at_spaces(text, kWrapEms * ImGui::GetFontSize(), measure))
    ImGui::TextUnformatted(line.c_str());
}

std::vector<std::string> break_at_spaces(const std::string& text, float width,
                                         const std::function<float(std::string_view)>& measure) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t start = text.find_first_not_of(' ', i);
    if (start == std::string::npos) break;
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view word(text.data() + start, end - start);
    // The spaces before the word stay with it inside a line.
    std::string joined = line.empty() ? std::string(word) : line + text.substr(i, end - i);
    if (!line.empty() && measure(joined) > width) {
      lines.push_back(std::move(line));
      joined = std::string(word);
    }
    line = std::move(joined);
    i = end;
  }
  if (!line.empty() || lines.empty()) lines.push_back(std::move(line));
  return lines;
}

}  // namespace sw::app::ui

// Screenshots and recordings (viewer_app.hpp): read back from the frame just drawn, with or
// without the panels, never over an existing file unless asked.
#include <spacewalk/app/detail/viewer_app.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/render/image.hpp>

#include <cstring>

namespace sw::app {

void Viewer::screenshot(const std::string& file, bool with_ui) {
  std::filesystem::path p = file.empty() ? render::next_numbered_path(opts.shot_dir, "spacewalk")
                                         : std::filesystem::path(file);
  shots.push_back({p, with_ui, !file.empty() && opts.force});
}

void Viewer::capture(bool with_ui) {
  for (auto it = shots.begin(); it != shots.end();) {
    if (it->with_ui != with_ui) {
      ++it;
      continue;
    }
    int fw, fh;
    win->framebuffer_size(fw, fh);
    render::Image img(fw, fh);
    std::vector<std::uint8_t> tmp(img.rgba.size());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, tmp.data());
    for (int y = 0; y < fh; ++y)
      std::memcpy(&img.rgba[size_t(y) * fw * 4], &tmp[size_t(fh - 1 - y) * fw * 4], size_t(fw) * 4);
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    try {
      render::write_image(it->path, img, it->force);
      if (!recording) say("wrote " + it->path.string());
    } catch (const Error& e) {
      say(e.what());
      ++failed_shots;  // the exit status says so (a requested image is missing)
    }
    it = shots.erase(it);
  }
}

void Viewer::toggle_recording() {
  recording = !recording;
  say(recording ? "recording frames to " + opts.shot_dir : "recording stopped");
}

}  // namespace sw::app

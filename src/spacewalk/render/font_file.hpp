#pragma once
/// \file font_file.hpp
/// The one TrueType font of every label spacewalk draws: the renderer's titles and colour-bar
/// labels and the viewer's panels.
#include <string>

namespace sw::render {

/// DejaVu Sans as Debian's fonts-dejavu-core installs it.
inline constexpr const char* kDejaVuSansPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// The font file to use: $SPACEWALK_FONT when set and not empty, else kDejaVuSansPath. The file
/// is not opened here; a caller that cannot read it falls back to a built-in bitmap font.
/// \return the font file's path
std::string font_file();

}  // namespace sw::render

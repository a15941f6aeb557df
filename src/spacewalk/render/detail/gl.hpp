#pragma once
/// \file gl.hpp
/// The one OpenGL include of render/: libepoxy on the desktop (GL 3.3 core through GLX, EGL or
/// WGL), the GLES 3.0 headers of the browser's WebGL2 under emscripten.
#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <epoxy/gl.h>
#endif

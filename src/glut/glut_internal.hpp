// Internals shared by the headless GLUT sources (src/glut). Written against the OSMesa + GL C API
// only, so the same sources build against libfixpipe and against Mesa's libOSMesa.
#pragma once

#include <GL/glut.h>

namespace fpglut {

// Frame step of the deterministic clock: glutGet(GLUT_ELAPSED_TIME) is frame * step during frame
// `frame` (0-based). FIXPIPE_GLUT_FRAME_MS overrides it.
constexpr int kDefaultFrameMs = 40;

// Prints "fixpipe-glut: <message>" to stderr and exits with status 1.
[[noreturn]] void fatal(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

// Called by glutBitmapCharacter's fallback (glut_fonts.cpp) when a frame starts.
void reset_font_raster_tracking();

} // namespace fpglut

// Headless GLUT: initialization, windows (OSMesa contexts on private colour buffers), callbacks,
// menus, state queries and the main loop, which renders FIXPIPE_GLUT_FRAMES frames and writes the
// last one to a PNG file. Behaviour is described in docs/glut.md.
#include "glut_internal.hpp"

#include <GL/osmesa.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace fpglut {

void fatal(const char *fmt, ...) {
  std::fputs("fixpipe-glut: ", stderr);
  va_list ap;
  va_start(ap, fmt);
  std::vfprintf(stderr, fmt, ap);
  va_end(ap);
  std::fputc('\n', stderr);
  std::exit(1);
}

} // namespace fpglut

namespace {

using fpglut::fatal;

struct Callbacks {
  void (*display)(void) = nullptr;
  void (*reshape)(int, int) = nullptr;
  void (*keyboard)(unsigned char, int, int) = nullptr;
  void (*keyboard_up)(unsigned char, int, int) = nullptr;
  void (*mouse)(int, int, int, int) = nullptr;
  void (*motion)(int, int) = nullptr;
  void (*passive_motion)(int, int) = nullptr;
  void (*entry)(int) = nullptr;
  void (*visibility)(int) = nullptr;
  void (*window_status)(int) = nullptr;
  void (*special)(int, int, int) = nullptr;
  void (*special_up)(int, int, int) = nullptr;
  void (*spaceball_motion)(int, int, int) = nullptr;
  void (*spaceball_rotate)(int, int, int) = nullptr;
  void (*spaceball_button)(int, int) = nullptr;
  void (*button_box)(int, int) = nullptr;
  void (*dials)(int, int) = nullptr;
  void (*tablet_motion)(int, int) = nullptr;
  void (*tablet_button)(int, int, int, int) = nullptr;
  void (*overlay_display)(void) = nullptr;
  void (*joystick)(unsigned int, int, int, int) = nullptr;
  int joystick_poll = 0;
};

struct Window {
  int id = 0;
  int parent = 0; // 0: top-level
  std::string title, icon_title;
  int x = 0, y = 0, width = 0, height = 0;
  unsigned int mode = 0;
  int depth_bits = 0, stencil_bits = 0, accum_bits = 0;
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> pixels; // RGBA, row 0 = bottom (OSMesa's Y_UP default)
  Callbacks cb;
  bool alive = false;
  bool needs_reshape = true;
  bool status_reported = false;
  bool redisplay = true;
  int cursor = GLUT_CURSOR_INHERIT;
  int menu_for_button[3] = {0, 0, 0};
};

struct MenuItem {
  std::string label;
  int value = 0;
  bool submenu = false;
};

struct Menu {
  void (*callback)(int) = nullptr;
  std::vector<MenuItem> items;
  bool alive = false;
};

struct Timer {
  long deadline;
  long order; // registration order breaks ties
  void (*func)(int);
  int value;
};

struct State {
  bool initialized = false;
  std::string program_name;
  bool gldebug = false;
  int init_x = -1, init_y = -1, init_w = 300, init_h = 300;
  unsigned int init_mode = GLUT_RGBA | GLUT_SINGLE;
  std::vector<Window> windows; // index = id - 1
  int current = 0;             // current window id (0: none)
  std::vector<Menu> menus;     // index = id - 1
  int current_menu = 0;
  void (*idle)(void) = nullptr;
  void (*menu_state)(int) = nullptr;
  void (*menu_status)(int, int, int) = nullptr;
  std::vector<Timer> timers;
  long timer_order = 0;
  long elapsed_ms = 0;
  long frame_ms = fpglut::kDefaultFrameMs;
  // Main loop state.
  bool in_main_loop = false;
  int frame = 0, last_frame = 0;
  int displaying = 0;   // id of the window whose display callback runs (0: none)
  int capture_id = 0;   // the window whose image is written: the first top-level window
  int key_repeat = GLUT_KEY_REPEAT_DEFAULT;
  bool ignore_key_repeat = false;
};

State &g() {
  static State s;
  return s;
}

Window *window(int id) {
  State &s = g();
  if (id < 1 || id > static_cast<int>(s.windows.size())) return nullptr;
  Window &w = s.windows[static_cast<std::size_t>(id - 1)];
  return w.alive ? &w : nullptr;
}

Window *current_window(const char *fn) {
  Window *w = window(g().current);
  if (!w) fatal("%s called with no current window", fn);
  return w;
}

Menu *current_menu(const char *fn) {
  State &s = g();
  if (s.current_menu < 1 || s.current_menu > static_cast<int>(s.menus.size()) ||
      !s.menus[static_cast<std::size_t>(s.current_menu - 1)].alive)
    fatal("%s called with no current menu", fn);
  return &s.menus[static_cast<std::size_t>(s.current_menu - 1)];
}

void make_current(Window &w) {
  if (!OSMesaMakeCurrent(w.ctx, w.pixels.data(), GL_UNSIGNED_BYTE, w.width, w.height))
    fatal("OSMesaMakeCurrent failed for window %d (%dx%d)", w.id, w.width, w.height);
  g().current = w.id;
}

// Parses an integer environment variable that must be >= minimum.
long env_long(const char *name, long fallback, long minimum) {
  const char *v = std::getenv(name);
  if (!v || !*v) return fallback;
  char *end = nullptr;
  errno = 0;
  long n = std::strtol(v, &end, 10);
  if (errno != 0 || *end != '\0' || n < minimum)
    fatal("%s='%s': expected an integer >= %ld", name, v, minimum);
  return n;
}

std::string output_path() {
  const char *v = std::getenv("FIXPIPE_GLUT_OUTPUT");
  if (v && *v) return v;
  std::string name = g().program_name;
  if (name.empty()) name = program_invocation_short_name;
  if (name.empty()) name = "glut";
  return name + ".png";
}

// Writes the window's colour buffer to the output PNG (top row first) through a temporary file
// in the same directory, then exits 0. Any failure exits 1 and leaves no output file.
[[noreturn]] void capture_and_exit(Window &w) {
  glFinish();
  const std::string path = output_path();
  const std::size_t row = static_cast<std::size_t>(w.width) * 4;
  std::vector<unsigned char> flipped(w.pixels.size());
  for (int y = 0; y < w.height; ++y)
    std::memcpy(&flipped[static_cast<std::size_t>(y) * row],
                &w.pixels[static_cast<std::size_t>(w.height - 1 - y) * row], row);
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, ".tmp-%ld", static_cast<long>(getpid()));
  const std::string tmp = path + suffix;
  if (!stbi_write_png(tmp.c_str(), w.width, w.height, 4, flipped.data(), static_cast<int>(row))) {
    std::remove(tmp.c_str());
    fatal("cannot write %s", tmp.c_str());
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    fatal("cannot rename %s to %s: %s", tmp.c_str(), path.c_str(), std::strerror(e));
  }
  // Release every window's context (sub-windows included) before the process ends.
  for (Window &win : g().windows)
    if (win.ctx) {
      OSMesaDestroyContext(win.ctx);
      win.ctx = nullptr;
    }
  std::exit(0);
}

void report_gl_errors(const char *where) {
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    const GLubyte *text = gluErrorString(e);
    std::fprintf(stderr, "fixpipe-glut: GL error in %s: %s (0x%04x)\n", where,
                 text ? reinterpret_cast<const char *>(text) : "unknown", static_cast<unsigned>(e));
  }
}

// "WxH+X+Y", "WxH", "+X+Y" (X11 geometry syntax; X and Y may be negative).
bool parse_geometry(const char *text, State &s) {
  const char *p = text;
  if (*p == '=') ++p;
  int w = -1, h = -1, x = 0, y = 0;
  bool have_size = false, have_pos = false;
  auto number = [&p](int &out) {
    if (*p < '0' || *p > '9') return false;
    long n = 0;
    while (*p >= '0' && *p <= '9') {
      n = n * 10 + (*p++ - '0');
      if (n > 100000) return false;
    }
    out = static_cast<int>(n);
    return true;
  };
  if (*p != '+' && *p != '-') {
    if (!number(w) || (*p != 'x' && *p != 'X')) return false;
    ++p;
    if (!number(h)) return false;
    have_size = true;
  }
  if (*p == '+' || *p == '-') {
    const bool negx = *p++ == '-';
    if (!number(x)) return false;
    if (*p != '+' && *p != '-') return false;
    const bool negy = *p++ == '-';
    if (!number(y)) return false;
    x = negx ? -x : x;
    y = negy ? -y : y;
    have_pos = true;
  }
  if (*p != '\0' || (!have_size && !have_pos)) return false;
  if (have_size && (w <= 0 || h <= 0)) return false;
  if (have_size) { s.init_w = w; s.init_h = h; }
  if (have_pos) { s.init_x = x; s.init_y = y; }
  return true;
}

// OSMesa buffer bits for a GLUT display mode (see docs/glut.md).
void buffer_bits(unsigned int mode, int &depth, int &stencil, int &accum) {
  depth = (mode & GLUT_DEPTH) ? 24 : 0;
  stencil = (mode & GLUT_STENCIL) ? 8 : 0;
  accum = (mode & GLUT_ACCUM) ? 16 : 0;
}

bool mode_possible(unsigned int mode) {
  return (mode & (GLUT_INDEX | GLUT_STEREO | GLUT_LUMINANCE)) == 0;
}

int create_window(const char *title, int parent, int x, int y, int width, int height) {
  State &s = g();
  if (!mode_possible(s.init_mode))
    fatal("display mode 0x%x is not available (colour index, luminance and stereo windows are not supported)",
          s.init_mode);
  if (width <= 0 || height <= 0) fatal("window size %dx%d is not positive", width, height);
  Window w;
  w.id = static_cast<int>(s.windows.size()) + 1;
  w.parent = parent;
  w.title = title ? title : "";
  w.icon_title = w.title;
  w.x = x < 0 ? 0 : x;
  w.y = y < 0 ? 0 : y;
  w.width = width;
  w.height = height;
  w.mode = s.init_mode;
  buffer_bits(w.mode, w.depth_bits, w.stencil_bits, w.accum_bits);
  w.ctx = OSMesaCreateContextExt(OSMESA_RGBA, w.depth_bits, w.stencil_bits, w.accum_bits, nullptr);
  if (!w.ctx)
    fatal("OSMesaCreateContextExt(OSMESA_RGBA, %d, %d, %d) failed", w.depth_bits, w.stencil_bits, w.accum_bits);
  w.pixels.assign(static_cast<std::size_t>(width) * height * 4, 0);
  w.alive = true;
  s.windows.push_back(std::move(w));
  Window &made = s.windows.back();
  make_current(made);
  if (parent == 0 && s.capture_id == 0) s.capture_id = made.id;
  return made.id;
}

void resize_buffer(Window &w, int width, int height) {
  if (width <= 0 || height <= 0) return;
  if (width == w.width && height == w.height) return;
  w.width = width;
  w.height = height;
  w.pixels.assign(static_cast<std::size_t>(width) * height * 4, 0);
  w.needs_reshape = true;
  const int keep = g().current;
  make_current(w);
  if (Window *k = window(keep)) make_current(*k);
}

// Calls the timers due at the current time, in deadline then registration order. Timers that a
// callback registers wait for the next frame boundary.
void run_due_timers() {
  State &s = g();
  std::vector<Timer> due, later;
  for (const Timer &t : s.timers) (t.deadline <= s.elapsed_ms ? due : later).push_back(t);
  s.timers = std::move(later);
  for (std::size_t i = 1; i < due.size(); ++i)
    for (std::size_t j = i; j > 0 && (due[j].deadline < due[j - 1].deadline ||
                                      (due[j].deadline == due[j - 1].deadline && due[j].order < due[j - 1].order));
         --j)
      std::swap(due[j], due[j - 1]);
  for (const Timer &t : due) t.func(t.value);
}

// Reshape (when needed), the one-time status report, then display. Callbacks may create windows,
// which moves the window table: after each callback the window is looked up again by id.
void render_window(int id) {
  State &s = g();
  Window *w = window(id);
  if (!w) return;
  make_current(*w);
  if (w->needs_reshape) {
    w->needs_reshape = false;
    if (w->cb.reshape) w->cb.reshape(w->width, w->height);
    else glViewport(0, 0, w->width, w->height);
    if (!(w = window(id))) return;
  }
  if (!w->status_reported) {
    w->status_reported = true;
    if (w->cb.window_status) w->cb.window_status(GLUT_FULLY_RETAINED);
    else if (w->cb.visibility) w->cb.visibility(GLUT_VISIBLE);
    if (!(w = window(id))) return; // destroyed by its own callback
    make_current(*w);
  }
  if (!w->cb.display) fatal("no display callback registered for window %d", id);
  fpglut::reset_font_raster_tracking();
  w->redisplay = false;
  s.displaying = id;
  w->cb.display();
  s.displaying = 0;
  if (s.gldebug) report_gl_errors("the display callback");
  Window *still = window(id);
  if (still && id == s.capture_id && s.frame == s.last_frame) capture_and_exit(*still);
}

MenuItem &menu_item(const char *fn, int item) {
  Menu *m = current_menu(fn);
  if (item < 1 || item > static_cast<int>(m->items.size())) fatal("%s: no item %d in the current menu", fn, item);
  return m->items[static_cast<std::size_t>(item - 1)];
}

} // namespace

// ---- Initialization ------------------------------------------------------------------------------

extern "C" {

GLUTAPI void APIENTRY glutInit(int *argcp, char **argv) {
  State &s = g();
  if (s.initialized) fatal("glutInit called twice");
  s.initialized = true;
  s.frame_ms = env_long("FIXPIPE_GLUT_FRAME_MS", fpglut::kDefaultFrameMs, 0);
  if (!argcp || !argv || *argcp < 1) return;
  if (argv[0]) {
    const char *slash = std::strrchr(argv[0], '/');
    s.program_name = slash ? slash + 1 : argv[0];
  }
  int out = 1;
  const int argc = *argcp;
  for (int i = 1; i < argc; ++i) {
    const char *a = argv[i];
    if (std::strcmp(a, "-display") == 0) {
      if (i + 1 >= argc) fatal("follow -display with a display name");
      ++i; // there is no display: the name is accepted and ignored
    } else if (std::strcmp(a, "-geometry") == 0) {
      if (i + 1 >= argc) fatal("follow -geometry with a geometry (WxH+X+Y)");
      if (!parse_geometry(argv[i + 1], s))
        fatal("-geometry '%s': expected WxH, +X+Y or WxH+X+Y", argv[i + 1]);
      ++i;
    } else if (std::strcmp(a, "-gldebug") == 0) {
      s.gldebug = true;
    } else if (std::strcmp(a, "-iconic") == 0 || std::strcmp(a, "-direct") == 0 ||
               std::strcmp(a, "-indirect") == 0 || std::strcmp(a, "-sync") == 0) {
      // accepted; nothing to do without a window system
    } else {
      argv[out++] = argv[i];
    }
  }
  for (int i = out; i < argc; ++i) argv[i] = nullptr;
  *argcp = out;
}

GLUTAPI void APIENTRY glutInitDisplayMode(unsigned int mode) { g().init_mode = mode; }

// A subset of the display-string grammar: the words rgb, rgba, alpha, double, single, depth,
// stencil, acc, accum, samples, index, stereo, luminance (each may carry a comparator and a
// number, which is ignored).
GLUTAPI void APIENTRY glutInitDisplayString(const char *string) {
  unsigned int mode = 0;
  std::string word;
  auto flush = [&]() {
    std::size_t cut = word.find_first_of("=<>!~0123456789");
    std::string key = word.substr(0, cut);
    if (key == "alpha") mode |= GLUT_ALPHA;
    else if (key == "double") mode |= GLUT_DOUBLE;
    else if (key == "depth") mode |= GLUT_DEPTH;
    else if (key == "stencil") mode |= GLUT_STENCIL;
    else if (key == "acc" || key == "acca") mode |= GLUT_ACCUM;
    else if (key == "samples") mode |= GLUT_MULTISAMPLE;
    else if (key == "index") mode |= GLUT_INDEX;
    else if (key == "stereo") mode |= GLUT_STEREO;
    else if (key == "luminance") mode |= GLUT_LUMINANCE;
    else if (key == "rgba") mode |= GLUT_ALPHA;
    word.clear();
  };
  for (const char *p = string ? string : ""; ; ++p) {
    if (*p == '\0' || *p == ' ' || *p == '\t') {
      if (!word.empty()) flush();
      if (*p == '\0') break;
    } else {
      word += *p;
    }
  }
  g().init_mode = mode;
}

GLUTAPI void APIENTRY glutInitWindowPosition(int x, int y) {
  g().init_x = x;
  g().init_y = y;
}

GLUTAPI void APIENTRY glutInitWindowSize(int width, int height) {
  if (width > 0) g().init_w = width;
  if (height > 0) g().init_h = height;
}

GLUTAPI void APIENTRY glutMainLoop(void) {
  State &s = g();
  if (s.in_main_loop) fatal("glutMainLoop called recursively");
  if (!window(s.capture_id)) fatal("glutMainLoop called before glutCreateWindow");
  s.in_main_loop = true;
  const long frames = env_long("FIXPIPE_GLUT_FRAMES", 1, 1);
  s.last_frame = static_cast<int>(frames - 1);
  for (s.frame = 0; s.frame <= s.last_frame; ++s.frame) {
    s.elapsed_ms = s.frame * s.frame_ms;
    if (s.frame > 0) {
      run_due_timers();
      if (s.idle) s.idle();
    }
    if (!window(s.capture_id)) fatal("window %d was destroyed: no image to write", s.capture_id);
    for (std::size_t i = 0; i < s.windows.size(); ++i)
      if (s.windows[i].alive) render_window(static_cast<int>(i) + 1);
  }
  // Not reached: the capture window's display in the last frame exits.
  fatal("internal error: the main loop ended without writing an image");
}

// ---- Windows ----------------------------------------------------------------------------------------

GLUTAPI int APIENTRY glutCreateWindow(const char *title) {
  State &s = g();
  return create_window(title, 0, s.init_x, s.init_y, s.init_w, s.init_h);
}

GLUTAPI int APIENTRY glutCreateSubWindow(int win, int x, int y, int width, int height) {
  if (!window(win)) fatal("glutCreateSubWindow: no window %d", win);
  return create_window("", win, x, y, width, height);
}

GLUTAPI void APIENTRY glutDestroyWindow(int win) {
  State &s = g();
  Window *w = window(win);
  if (!w) fatal("glutDestroyWindow: no window %d", win);
  for (Window &child : s.windows)
    if (child.alive && child.parent == win) glutDestroyWindow(child.id);
  if (s.current == win) {
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    s.current = 0;
  }
  OSMesaDestroyContext(w->ctx);
  w->ctx = nullptr;
  w->alive = false;
  w->pixels.clear();
  w->pixels.shrink_to_fit();
}

GLUTAPI void APIENTRY glutPostRedisplay(void) { current_window("glutPostRedisplay")->redisplay = true; }

GLUTAPI void APIENTRY glutPostWindowRedisplay(int win) {
  if (Window *w = window(win)) w->redisplay = true;
}

GLUTAPI void APIENTRY glutSwapBuffers(void) {
  State &s = g();
  Window *w = current_window("glutSwapBuffers");
  glFinish();
  if ((w->mode & GLUT_DOUBLE) && s.in_main_loop && s.displaying == w->id && w->id == s.capture_id &&
      s.frame == s.last_frame)
    capture_and_exit(*w);
}

GLUTAPI int APIENTRY glutGetWindow(void) { return window(g().current) ? g().current : 0; }

GLUTAPI void APIENTRY glutSetWindow(int win) {
  Window *w = window(win);
  if (!w) fatal("glutSetWindow: no window %d", win);
  make_current(*w);
}

GLUTAPI void APIENTRY glutSetWindowTitle(const char *title) { current_window("glutSetWindowTitle")->title = title ? title : ""; }

GLUTAPI void APIENTRY glutSetIconTitle(const char *title) {
  current_window("glutSetIconTitle")->icon_title = title ? title : "";
}

GLUTAPI void APIENTRY glutPositionWindow(int x, int y) {
  Window *w = current_window("glutPositionWindow");
  w->x = x;
  w->y = y;
}

GLUTAPI void APIENTRY glutReshapeWindow(int width, int height) {
  if (width <= 0 || height <= 0) fatal("glutReshapeWindow: size %dx%d is not positive", width, height);
  resize_buffer(*current_window("glutReshapeWindow"), width, height);
}

GLUTAPI void APIENTRY glutPopWindow(void) { current_window("glutPopWindow"); }
GLUTAPI void APIENTRY glutPushWindow(void) { current_window("glutPushWindow"); }
GLUTAPI void APIENTRY glutIconifyWindow(void) { current_window("glutIconifyWindow"); }
GLUTAPI void APIENTRY glutShowWindow(void) { current_window("glutShowWindow"); }
GLUTAPI void APIENTRY glutHideWindow(void) { current_window("glutHideWindow"); }
// There is no screen to fill: the window keeps its size.
GLUTAPI void APIENTRY glutFullScreen(void) { current_window("glutFullScreen"); }
GLUTAPI void APIENTRY glutSetCursor(int cursor) { current_window("glutSetCursor")->cursor = cursor; }
GLUTAPI void APIENTRY glutWarpPointer(int, int) {}

// ---- Overlays (never possible) -----------------------------------------------------------------------

GLUTAPI void APIENTRY glutEstablishOverlay(void) { fatal("glutEstablishOverlay: overlays are not supported"); }
GLUTAPI void APIENTRY glutRemoveOverlay(void) {}
GLUTAPI void APIENTRY glutUseLayer(GLenum layer) {
  if (layer != GLUT_NORMAL) fatal("glutUseLayer: the window has no overlay");
}
GLUTAPI void APIENTRY glutPostOverlayRedisplay(void) {}
GLUTAPI void APIENTRY glutPostWindowOverlayRedisplay(int) {}
GLUTAPI void APIENTRY glutShowOverlay(void) {}
GLUTAPI void APIENTRY glutHideOverlay(void) {}

// ---- Menus (stored, never shown) ---------------------------------------------------------------------

GLUTAPI int APIENTRY glutCreateMenu(void (*func)(int)) {
  State &s = g();
  Menu m;
  m.callback = func;
  m.alive = true;
  s.menus.push_back(std::move(m));
  s.current_menu = static_cast<int>(s.menus.size());
  return s.current_menu;
}

GLUTAPI void APIENTRY glutDestroyMenu(int menu) {
  State &s = g();
  if (menu < 1 || menu > static_cast<int>(s.menus.size()) || !s.menus[static_cast<std::size_t>(menu - 1)].alive)
    fatal("glutDestroyMenu: no menu %d", menu);
  s.menus[static_cast<std::size_t>(menu - 1)] = Menu{};
  if (s.current_menu == menu) s.current_menu = 0;
}

GLUTAPI int APIENTRY glutGetMenu(void) { return g().current_menu; }

GLUTAPI void APIENTRY glutSetMenu(int menu) {
  State &s = g();
  if (menu < 1 || menu > static_cast<int>(s.menus.size()) || !s.menus[static_cast<std::size_t>(menu - 1)].alive)
    fatal("glutSetMenu: no menu %d", menu);
  s.current_menu = menu;
}

GLUTAPI void APIENTRY glutAddMenuEntry(const char *label, int value) {
  current_menu("glutAddMenuEntry")->items.push_back(MenuItem{label ? label : "", value, false});
}

GLUTAPI void APIENTRY glutAddSubMenu(const char *label, int submenu) {
  current_menu("glutAddSubMenu")->items.push_back(MenuItem{label ? label : "", submenu, true});
}

GLUTAPI void APIENTRY glutChangeToMenuEntry(int item, const char *label, int value) {
  menu_item("glutChangeToMenuEntry", item) = MenuItem{label ? label : "", value, false};
}

GLUTAPI void APIENTRY glutChangeToSubMenu(int item, const char *label, int submenu) {
  menu_item("glutChangeToSubMenu", item) = MenuItem{label ? label : "", submenu, true};
}

GLUTAPI void APIENTRY glutRemoveMenuItem(int item) {
  menu_item("glutRemoveMenuItem", item);
  Menu *m = current_menu("glutRemoveMenuItem");
  m->items.erase(m->items.begin() + (item - 1));
}

GLUTAPI void APIENTRY glutAttachMenu(int button) {
  Window *w = current_window("glutAttachMenu");
  current_menu("glutAttachMenu");
  if (button >= 0 && button < 3) w->menu_for_button[button] = g().current_menu;
}

GLUTAPI void APIENTRY glutDetachMenu(int button) {
  Window *w = current_window("glutDetachMenu");
  if (button >= 0 && button < 3) w->menu_for_button[button] = 0;
}

// ---- Callbacks --------------------------------------------------------------------------------------------

#define FPGLUT_WINDOW_CALLBACK(setter, field, signature)                                  \
  GLUTAPI void APIENTRY setter(void (*func) signature) { current_window(#setter)->cb.field = func; }

GLUTAPI void APIENTRY glutDisplayFunc(void (*func)(void)) {
  if (!func) fatal("glutDisplayFunc: NULL display callback");
  current_window("glutDisplayFunc")->cb.display = func;
}
FPGLUT_WINDOW_CALLBACK(glutReshapeFunc, reshape, (int, int))
FPGLUT_WINDOW_CALLBACK(glutKeyboardFunc, keyboard, (unsigned char, int, int))
FPGLUT_WINDOW_CALLBACK(glutKeyboardUpFunc, keyboard_up, (unsigned char, int, int))
FPGLUT_WINDOW_CALLBACK(glutMouseFunc, mouse, (int, int, int, int))
FPGLUT_WINDOW_CALLBACK(glutMotionFunc, motion, (int, int))
FPGLUT_WINDOW_CALLBACK(glutPassiveMotionFunc, passive_motion, (int, int))
FPGLUT_WINDOW_CALLBACK(glutEntryFunc, entry, (int))
FPGLUT_WINDOW_CALLBACK(glutVisibilityFunc, visibility, (int))
FPGLUT_WINDOW_CALLBACK(glutWindowStatusFunc, window_status, (int))
FPGLUT_WINDOW_CALLBACK(glutSpecialFunc, special, (int, int, int))
FPGLUT_WINDOW_CALLBACK(glutSpecialUpFunc, special_up, (int, int, int))
FPGLUT_WINDOW_CALLBACK(glutSpaceballMotionFunc, spaceball_motion, (int, int, int))
FPGLUT_WINDOW_CALLBACK(glutSpaceballRotateFunc, spaceball_rotate, (int, int, int))
FPGLUT_WINDOW_CALLBACK(glutSpaceballButtonFunc, spaceball_button, (int, int))
FPGLUT_WINDOW_CALLBACK(glutButtonBoxFunc, button_box, (int, int))
FPGLUT_WINDOW_CALLBACK(glutDialsFunc, dials, (int, int))
FPGLUT_WINDOW_CALLBACK(glutTabletMotionFunc, tablet_motion, (int, int))
FPGLUT_WINDOW_CALLBACK(glutTabletButtonFunc, tablet_button, (int, int, int, int))
FPGLUT_WINDOW_CALLBACK(glutOverlayDisplayFunc, overlay_display, (void))
#undef FPGLUT_WINDOW_CALLBACK

GLUTAPI void APIENTRY glutJoystickFunc(void (*func)(unsigned int, int, int, int), int pollInterval) {
  Window *w = current_window("glutJoystickFunc");
  w->cb.joystick = func;
  w->cb.joystick_poll = pollInterval;
}

GLUTAPI void APIENTRY glutIdleFunc(void (*func)(void)) { g().idle = func; }
GLUTAPI void APIENTRY glutMenuStateFunc(void (*func)(int)) { g().menu_state = func; }
GLUTAPI void APIENTRY glutMenuStatusFunc(void (*func)(int, int, int)) { g().menu_status = func; }

GLUTAPI void APIENTRY glutTimerFunc(unsigned int millis, void (*func)(int), int value) {
  if (!func) return;
  State &s = g();
  s.timers.push_back(Timer{s.elapsed_ms + static_cast<long>(millis), s.timer_order++, func, value});
}

// ---- Colour maps -------------------------------------------------------------------------------------------

GLUTAPI void APIENTRY glutSetColor(int, GLfloat, GLfloat, GLfloat) {
  std::fputs("fixpipe-glut: warning: glutSetColor: the window is RGBA, not colour index\n", stderr);
}
GLUTAPI GLfloat APIENTRY glutGetColor(int, int) { return -1.0f; }
GLUTAPI void APIENTRY glutCopyColormap(int) {}

// ---- State queries ------------------------------------------------------------------------------------------

GLUTAPI int APIENTRY glutGet(GLenum type) {
  State &s = g();
  switch (type) {
  case GLUT_INIT_WINDOW_X: return s.init_x;
  case GLUT_INIT_WINDOW_Y: return s.init_y;
  case GLUT_INIT_WINDOW_WIDTH: return s.init_w;
  case GLUT_INIT_WINDOW_HEIGHT: return s.init_h;
  case GLUT_INIT_DISPLAY_MODE: return static_cast<int>(s.init_mode);
  case GLUT_ELAPSED_TIME: return static_cast<int>(s.elapsed_ms);
  case GLUT_SCREEN_WIDTH: return 1920;
  case GLUT_SCREEN_HEIGHT: return 1080;
  case GLUT_SCREEN_WIDTH_MM: return 508; // 96 dots per inch
  case GLUT_SCREEN_HEIGHT_MM: return 286;
  case GLUT_DISPLAY_MODE_POSSIBLE: return mode_possible(s.init_mode) ? 1 : 0;
  case GLUT_MENU_NUM_ITEMS: {
    if (s.current_menu < 1 || s.current_menu > static_cast<int>(s.menus.size())) return 0;
    return static_cast<int>(s.menus[static_cast<std::size_t>(s.current_menu - 1)].items.size());
  }
  default: break;
  }
  Window *w = window(s.current);
  if (!w) return type == GLUT_WINDOW_PARENT || type == GLUT_WINDOW_NUM_CHILDREN ? 0 : -1;
  switch (type) {
  case GLUT_WINDOW_X: return w->x;
  case GLUT_WINDOW_Y: return w->y;
  case GLUT_WINDOW_WIDTH: return w->width;
  case GLUT_WINDOW_HEIGHT: return w->height;
  case GLUT_WINDOW_BUFFER_SIZE: return 32;
  case GLUT_WINDOW_STENCIL_SIZE: return w->stencil_bits;
  case GLUT_WINDOW_DEPTH_SIZE: return w->depth_bits;
  case GLUT_WINDOW_RED_SIZE:
  case GLUT_WINDOW_GREEN_SIZE:
  case GLUT_WINDOW_BLUE_SIZE:
  case GLUT_WINDOW_ALPHA_SIZE: return 8;
  case GLUT_WINDOW_ACCUM_RED_SIZE:
  case GLUT_WINDOW_ACCUM_GREEN_SIZE:
  case GLUT_WINDOW_ACCUM_BLUE_SIZE:
  case GLUT_WINDOW_ACCUM_ALPHA_SIZE: return w->accum_bits;
  case GLUT_WINDOW_DOUBLEBUFFER: return (w->mode & GLUT_DOUBLE) ? 1 : 0;
  case GLUT_WINDOW_RGBA: return 1;
  case GLUT_WINDOW_PARENT: return w->parent;
  case GLUT_WINDOW_NUM_CHILDREN: {
    int n = 0;
    for (const Window &c : s.windows) n += (c.alive && c.parent == w->id) ? 1 : 0;
    return n;
  }
  case GLUT_WINDOW_COLORMAP_SIZE: return 0;
  case GLUT_WINDOW_NUM_SAMPLES: return 0;
  case GLUT_WINDOW_STEREO: return 0;
  case GLUT_WINDOW_CURSOR: return w->cursor;
  case GLUT_WINDOW_FORMAT_ID: return 0;
  default: return -1;
  }
}

// There are no input devices.
GLUTAPI int APIENTRY glutDeviceGet(GLenum type) {
  switch (type) {
  case GLUT_DEVICE_IGNORE_KEY_REPEAT: return g().ignore_key_repeat ? 1 : 0;
  case GLUT_DEVICE_KEY_REPEAT: return g().key_repeat;
  default: return 0;
  }
}

GLUTAPI int APIENTRY glutExtensionSupported(const char *name) {
  if (!name || !*name || std::strchr(name, ' ')) return 0;
  const char *list = reinterpret_cast<const char *>(glGetString(GL_EXTENSIONS));
  if (!list) return 0;
  const std::size_t n = std::strlen(name);
  for (const char *p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
  return 0;
}

GLUTAPI int APIENTRY glutGetModifiers(void) { return 0; }

GLUTAPI int APIENTRY glutLayerGet(GLenum type) {
  switch (type) {
  case GLUT_OVERLAY_POSSIBLE: return 0;
  case GLUT_LAYER_IN_USE: return GLUT_NORMAL;
  case GLUT_HAS_OVERLAY: return 0;
  case GLUT_TRANSPARENT_INDEX: return -1;
  case GLUT_NORMAL_DAMAGED: return 0;
  case GLUT_OVERLAY_DAMAGED: return -1;
  default: return -1;
  }
}

// ---- Video resizing, debugging, key repeat, joystick, game mode ------------------------------------------

GLUTAPI int APIENTRY glutVideoResizeGet(GLenum) { return 0; }
GLUTAPI void APIENTRY glutSetupVideoResizing(void) {}
GLUTAPI void APIENTRY glutStopVideoResizing(void) {}
GLUTAPI void APIENTRY glutVideoResize(int, int, int, int) {}
GLUTAPI void APIENTRY glutVideoPan(int, int, int, int) {}

GLUTAPI void APIENTRY glutReportErrors(void) { report_gl_errors("glutReportErrors"); }
GLUTAPI void APIENTRY glutIgnoreKeyRepeat(int ignore) { g().ignore_key_repeat = ignore != 0; }
GLUTAPI void APIENTRY glutSetKeyRepeat(int repeatMode) { g().key_repeat = repeatMode; }
GLUTAPI void APIENTRY glutForceJoystickFunc(void) {}

GLUTAPI void APIENTRY glutGameModeString(const char *) {}
GLUTAPI int APIENTRY glutEnterGameMode(void) { return 0; }
GLUTAPI void APIENTRY glutLeaveGameMode(void) {}
GLUTAPI int APIENTRY glutGameModeGet(GLenum mode) { return mode == GLUT_GAME_MODE_WIDTH || mode == GLUT_GAME_MODE_HEIGHT ? -1 : 0; }

} // extern "C"

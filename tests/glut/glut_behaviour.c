/*
 * Unit tests of the headless GLUT library's own behaviour (not of GL): glutInit's option
 * stripping, FIXPIPE_GLUT_OUTPUT / FIXPIPE_GLUT_FRAMES, the deterministic clock, the order of the
 * callbacks, the exit after the image is written, and the error exits. One mode per run:
 *
 *   glut_behaviour args                  glutInit strips the X options, keeps the others in order
 *   glut_behaviour frames [single]       counts callbacks; the PNG's top row is the image's top
 *   glut_behaviour nodisplay             glutMainLoop without a display callback: exit 1
 *   glut_behaviour check-png FILE W H R G B A R G B A   top-left and bottom-left pixels of a PNG
 *
 * run_behaviour.cmake checks exit codes, output and files (tests/glut/CMakeLists.txt).
 */
#include <GL/glut.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

static int fails;
#define EXPECT(cond, ...)                          \
  do {                                             \
    if (!(cond)) {                                 \
      printf("FAIL line %d: ", __LINE__);          \
      printf(__VA_ARGS__);                         \
      printf("\n");                                \
      ++fails;                                     \
    }                                              \
  } while (0)

static int test_args(void) {
  char *argv[] = {"/some/dir/prog", "-display", ":0.0", "keep1", "-geometry", "120x80+5+6", "-iconic", "-direct",
                  "-indirect", "-gldebug", "-sync", "-x", "keep2", "--", NULL};
  int argc = 14;
  glutInit(&argc, argv);
  EXPECT(argc == 5, "argc %d, expected 5", argc);
  EXPECT(argc >= 1 && strcmp(argv[0], "/some/dir/prog") == 0, "argv[0] %s", argv[0]);
  EXPECT(argc >= 2 && strcmp(argv[1], "keep1") == 0, "argv[1] %s", argv[1]);
  EXPECT(argc >= 3 && strcmp(argv[2], "-x") == 0, "argv[2] %s", argv[2]);
  EXPECT(argc >= 4 && strcmp(argv[3], "keep2") == 0, "argv[3] %s", argv[3]);
  EXPECT(argc >= 5 && strcmp(argv[4], "--") == 0, "argv[4] %s", argv[4]);
  EXPECT(argv[5] == NULL, "argv[argc] is not NULL");
  EXPECT(glutGet(GLUT_INIT_WINDOW_WIDTH) == 120, "init width %d", glutGet(GLUT_INIT_WINDOW_WIDTH));
  EXPECT(glutGet(GLUT_INIT_WINDOW_HEIGHT) == 80, "init height %d", glutGet(GLUT_INIT_WINDOW_HEIGHT));
  EXPECT(glutGet(GLUT_INIT_WINDOW_X) == 5, "init x %d", glutGet(GLUT_INIT_WINDOW_X));
  EXPECT(glutGet(GLUT_INIT_WINDOW_Y) == 6, "init y %d", glutGet(GLUT_INIT_WINDOW_Y));
  EXPECT(glutGet(GLUT_ELAPSED_TIME) == 0, "elapsed %d before the main loop", glutGet(GLUT_ELAPSED_TIME));
  /* A program's own glutInitWindowSize after glutInit wins, as in GLUT. */
  glutInitWindowSize(33, 17);
  glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL);
  int win = glutCreateWindow("args");
  EXPECT(win == 1, "first window id %d", win);
  EXPECT(glutGetWindow() == 1, "current window %d", glutGetWindow());
  EXPECT(glutGet(GLUT_WINDOW_WIDTH) == 33 && glutGet(GLUT_WINDOW_HEIGHT) == 17, "window %dx%d",
         glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
  EXPECT(glutGet(GLUT_WINDOW_DOUBLEBUFFER) == 1, "doublebuffer %d", glutGet(GLUT_WINDOW_DOUBLEBUFFER));
  EXPECT(glutGet(GLUT_WINDOW_DEPTH_SIZE) == 24, "depth %d", glutGet(GLUT_WINDOW_DEPTH_SIZE));
  EXPECT(glutGet(GLUT_WINDOW_STENCIL_SIZE) == 8, "stencil %d", glutGet(GLUT_WINDOW_STENCIL_SIZE));
  EXPECT(glutGet(GLUT_WINDOW_ACCUM_RED_SIZE) == 0, "accum %d", glutGet(GLUT_WINDOW_ACCUM_RED_SIZE));
  EXPECT(glutDeviceGet(GLUT_HAS_MOUSE) == 0, "a headless window has no mouse");
  EXPECT(glutLayerGet(GLUT_OVERLAY_POSSIBLE) == 0, "overlay possible");
  int menu = glutCreateMenu(NULL);
  glutAddMenuEntry("one", 1);
  glutAddMenuEntry("two", 2);
  glutAttachMenu(GLUT_RIGHT_BUTTON);
  EXPECT(menu == 1 && glutGetMenu() == 1, "menu %d current %d", menu, glutGetMenu());
  EXPECT(glutGet(GLUT_MENU_NUM_ITEMS) == 2, "menu items %d", glutGet(GLUT_MENU_NUM_ITEMS));
  glutRemoveMenuItem(1);
  EXPECT(glutGet(GLUT_MENU_NUM_ITEMS) == 1, "menu items after remove %d", glutGet(GLUT_MENU_NUM_ITEMS));
  EXPECT(glutBitmapWidth(GLUT_BITMAP_8_BY_13, 'A') == 8, "8x13 width %d", glutBitmapWidth(GLUT_BITMAP_8_BY_13, 'A'));
  EXPECT(glutBitmapLength(GLUT_BITMAP_9_BY_15, (const unsigned char *)"abc") == 27, "9x15 length");
  EXPECT(glutStrokeWidth(GLUT_STROKE_ROMAN, 'W') == 105, "stroke width %d", glutStrokeWidth(GLUT_STROKE_ROMAN, 'W'));
  printf("%s: %d failures\n", fails ? "FAILED" : "PASSED", fails);
  return fails ? 1 : 0;
}

/* ---- frames ---------------------------------------------------------------------------------- */
static int displays, idles, timers, reshapes, visibles, last_elapsed = -1, timer_elapsed[8], single;
static char order[256];

static void note(char c) {
  size_t n = strlen(order);
  if (n + 1 < sizeof order) { order[n] = c; order[n + 1] = 0; }
}

static void report(void) {
  printf("reshape=%d visible=%d display=%d idle=%d timer=%d elapsed=%d order=%s timers_at=%d,%d,%d\n", reshapes,
         visibles, displays, idles, timers, last_elapsed, order, timer_elapsed[0], timer_elapsed[1], timer_elapsed[2]);
}

static void reshape(int w, int h) {
  ++reshapes;
  note('R');
  glViewport(0, 0, w, h);
}
static void visible(int state) {
  if (state == GLUT_VISIBLE) ++visibles;
  note('V');
}
static void idle(void) {
  ++idles;
  note('I');
}
static void timer(int value) {
  if (timers < 8) timer_elapsed[timers] = glutGet(GLUT_ELAPSED_TIME);
  ++timers;
  note('T');
  if (value < 2) glutTimerFunc(50, timer, value + 1);
}
static void display(void) {
  ++displays;
  note('D');
  last_elapsed = glutGet(GLUT_ELAPSED_TIME);
  /* Bottom half red, top half green: the PNG's first row must be green. */
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, glutGet(GLUT_WINDOW_HEIGHT) / 2, glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT));
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  if (single) glFlush();
  else glutSwapBuffers();
  note('s'); /* reached unless this swap wrote the image and exited */
}

static int test_frames(int argc, char **argv) {
  single = argc > 2 && strcmp(argv[2], "single") == 0;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | (single ? GLUT_SINGLE : GLUT_DOUBLE));
  glutInitWindowSize(24, 10);
  glutCreateWindow("frames");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutVisibilityFunc(visible);
  glutIdleFunc(idle);
  glutTimerFunc(30, timer, 0);
  atexit(report);
  glutMainLoop();
  printf("MAIN LOOP RETURNED\n");
  return 3;
}

static int test_nodisplay(int argc, char **argv) {
  glutInit(&argc, argv);
  glutCreateWindow("nodisplay");
  glutMainLoop();
  printf("MAIN LOOP RETURNED\n");
  return 3;
}

static int test_check_png(int argc, char **argv) {
  if (argc != 13) { printf("usage: check-png FILE W H R G B A R G B A\n"); return 2; }
  int w, h, n;
  unsigned char *p = stbi_load(argv[2], &w, &h, &n, 4);
  if (!p) { printf("cannot read %s\n", argv[2]); return 1; }
  EXPECT(w == atoi(argv[3]) && h == atoi(argv[4]), "size %dx%d", w, h);
  for (int c = 0; c < 4 && w > 0 && h > 0; ++c) {
    EXPECT(p[c] == atoi(argv[5 + c]), "top-left channel %d is %d", c, p[c]);
    EXPECT(p[((size_t)(h - 1) * w) * 4 + c] == atoi(argv[9 + c]), "bottom-left channel %d is %d", c,
           p[((size_t)(h - 1) * w) * 4 + c]);
  }
  stbi_image_free(p);
  return fails ? 1 : 0;
}

int main(int argc, char **argv) {
  if (argc < 2) { printf("usage: glut_behaviour args|frames|nodisplay|check-png ...\n"); return 2; }
  if (strcmp(argv[1], "args") == 0) return test_args();
  if (strcmp(argv[1], "frames") == 0) return test_frames(argc, argv);
  if (strcmp(argv[1], "nodisplay") == 0) return test_nodisplay(argc, argv);
  if (strcmp(argv[1], "check-png") == 0) return test_check_png(argc, argv);
  printf("unknown mode %s\n", argv[1]);
  return 2;
}

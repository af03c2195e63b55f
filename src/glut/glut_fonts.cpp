// GLUT fonts. fixpipe has one glyph design of its own: 5x7 dots for ASCII 32..126, drawn by
// every bitmap font (scaled by 2 for the 18 and 24 point names) with a fixed advance per font, and
// turned into line strokes for the two stroke fonts. Bitmap glyphs are drawn with glBitmap when the
// GL library provides it, otherwise one GL_QUADS square per dot at the tracked raster position
// (docs/glut.md). Characters outside 32..126 draw nothing and have width 0.
#include "glut_internal.hpp"

#include <cstring>

// glBitmap is looked up weakly: a GL library without it still links, and the fallback is used.
#pragma weak glBitmap

// The fonts are the addresses of these objects (GLUT_BITMAP_8_BY_13 is &glutBitmap8By13).
extern "C" {
void *glutStrokeRoman = nullptr;
void *glutStrokeMonoRoman = nullptr;
void *glutBitmap9By15 = nullptr;
void *glutBitmap8By13 = nullptr;
void *glutBitmapTimesRoman10 = nullptr;
void *glutBitmapTimesRoman24 = nullptr;
void *glutBitmapHelvetica10 = nullptr;
void *glutBitmapHelvetica12 = nullptr;
void *glutBitmapHelvetica18 = nullptr;
}

namespace {

constexpr int kFirst = 32, kLast = 126, kRows = 7, kCols = 5;

// Row 0 is the top row; bit 4 is the leftmost dot.
constexpr unsigned char kGlyphs[kLast - kFirst + 1][kRows] = {
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}, // ' '
    {0x04, 0x04, 0x04, 0x04, 0x04, 0x00, 0x04}, // '!'
    {0x0A, 0x0A, 0x0A, 0x00, 0x00, 0x00, 0x00}, // '"'
    {0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A}, // '#'
    {0x04, 0x0F, 0x14, 0x0E, 0x05, 0x1E, 0x04}, // '$'
    {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}, // '%'
    {0x0C, 0x12, 0x14, 0x08, 0x15, 0x12, 0x0D}, // '&'
    {0x0C, 0x04, 0x08, 0x00, 0x00, 0x00, 0x00}, // "'"
    {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}, // '('
    {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}, // ')'
    {0x00, 0x04, 0x15, 0x0E, 0x15, 0x04, 0x00}, // '*'
    {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}, // '+'
    {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}, // ','
    {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}, // '-'
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}, // '.'
    {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}, // '/'
    {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}, // '0'
    {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}, // '1'
    {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}, // '2'
    {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}, // '3'
    {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}, // '4'
    {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}, // '5'
    {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}, // '6'
    {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}, // '7'
    {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}, // '8'
    {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}, // '9'
    {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}, // ':'
    {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x04, 0x08}, // ';'
    {0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}, // '<'
    {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}, // '='
    {0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08}, // '>'
    {0x0E, 0x11, 0x01, 0x02, 0x04, 0x00, 0x04}, // '?'
    {0x0E, 0x11, 0x01, 0x0D, 0x15, 0x15, 0x0E}, // '@'
    {0x0E, 0x11, 0x11, 0x11, 0x1F, 0x11, 0x11}, // 'A'
    {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}, // 'B'
    {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}, // 'C'
    {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}, // 'D'
    {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}, // 'E'
    {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}, // 'F'
    {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}, // 'G'
    {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}, // 'H'
    {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}, // 'I'
    {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}, // 'J'
    {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}, // 'K'
    {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}, // 'L'
    {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}, // 'M'
    {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}, // 'N'
    {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}, // 'O'
    {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}, // 'P'
    {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}, // 'Q'
    {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}, // 'R'
    {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}, // 'S'
    {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}, // 'T'
    {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}, // 'U'
    {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}, // 'V'
    {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}, // 'W'
    {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}, // 'X'
    {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}, // 'Y'
    {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}, // 'Z'
    {0x0E, 0x08, 0x08, 0x08, 0x08, 0x08, 0x0E}, // '['
    {0x00, 0x10, 0x08, 0x04, 0x02, 0x01, 0x00}, // '\\'
    {0x0E, 0x02, 0x02, 0x02, 0x02, 0x02, 0x0E}, // ']'
    {0x04, 0x0A, 0x11, 0x00, 0x00, 0x00, 0x00}, // '^'
    {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}, // '_'
    {0x08, 0x04, 0x02, 0x00, 0x00, 0x00, 0x00}, // '`'
    {0x00, 0x00, 0x0E, 0x01, 0x0F, 0x11, 0x0F}, // 'a'
    {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x1E}, // 'b'
    {0x00, 0x00, 0x0E, 0x10, 0x10, 0x11, 0x0E}, // 'c'
    {0x01, 0x01, 0x0D, 0x13, 0x11, 0x11, 0x0F}, // 'd'
    {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}, // 'e'
    {0x06, 0x09, 0x08, 0x1C, 0x08, 0x08, 0x08}, // 'f'
    {0x00, 0x0F, 0x11, 0x11, 0x0F, 0x01, 0x0E}, // 'g'
    {0x10, 0x10, 0x16, 0x19, 0x11, 0x11, 0x11}, // 'h'
    {0x04, 0x00, 0x0C, 0x04, 0x04, 0x04, 0x0E}, // 'i'
    {0x02, 0x00, 0x06, 0x02, 0x02, 0x12, 0x0C}, // 'j'
    {0x10, 0x10, 0x12, 0x14, 0x18, 0x14, 0x12}, // 'k'
    {0x0C, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}, // 'l'
    {0x00, 0x00, 0x1A, 0x15, 0x15, 0x11, 0x11}, // 'm'
    {0x00, 0x00, 0x16, 0x19, 0x11, 0x11, 0x11}, // 'n'
    {0x00, 0x00, 0x0E, 0x11, 0x11, 0x11, 0x0E}, // 'o'
    {0x00, 0x00, 0x1E, 0x11, 0x1E, 0x10, 0x10}, // 'p'
    {0x00, 0x00, 0x0D, 0x13, 0x0F, 0x01, 0x01}, // 'q'
    {0x00, 0x00, 0x16, 0x19, 0x10, 0x10, 0x10}, // 'r'
    {0x00, 0x00, 0x0E, 0x10, 0x0E, 0x01, 0x1E}, // 's'
    {0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06}, // 't'
    {0x00, 0x00, 0x11, 0x11, 0x11, 0x13, 0x0D}, // 'u'
    {0x00, 0x00, 0x11, 0x11, 0x11, 0x0A, 0x04}, // 'v'
    {0x00, 0x00, 0x11, 0x11, 0x15, 0x15, 0x0A}, // 'w'
    {0x00, 0x00, 0x11, 0x0A, 0x04, 0x0A, 0x11}, // 'x'
    {0x00, 0x00, 0x11, 0x11, 0x0F, 0x01, 0x0E}, // 'y'
    {0x00, 0x00, 0x1F, 0x02, 0x04, 0x08, 0x1F}, // 'z'
    {0x02, 0x04, 0x04, 0x08, 0x04, 0x04, 0x02}, // '{'
    {0x04, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}, // '|'
    {0x08, 0x04, 0x04, 0x02, 0x04, 0x04, 0x08}, // '}'
    {0x00, 0x00, 0x08, 0x15, 0x02, 0x00, 0x00}, // '~'
};

bool dot(int ch, int row, int col) {
  if (row < 0 || row >= kRows || col < 0 || col >= kCols) return false;
  return (kGlyphs[ch - kFirst][row] >> (kCols - 1 - col)) & 1;
}

struct BitmapFont {
  int scale;   // dot size in pixels
  int left;    // blank pixels left of the glyph
  int advance; // pixels the raster position moves per character
};

const BitmapFont *bitmap_font(void *font) {
  static const BitmapFont k8x13{1, 1, 8}, k9x15{1, 2, 9}, kSmall{1, 0, 6}, kHelv12{1, 1, 7}, kLarge{2, 1, 12};
  if (font == GLUT_BITMAP_8_BY_13) return &k8x13;
  if (font == GLUT_BITMAP_9_BY_15) return &k9x15;
  if (font == GLUT_BITMAP_TIMES_ROMAN_10 || font == GLUT_BITMAP_HELVETICA_10) return &kSmall;
  if (font == GLUT_BITMAP_HELVETICA_12) return &kHelv12;
  if (font == GLUT_BITMAP_TIMES_ROMAN_24 || font == GLUT_BITMAP_HELVETICA_18) return &kLarge;
  return nullptr;
}

bool is_stroke_font(void *font) { return font == GLUT_STROKE_ROMAN || font == GLUT_STROKE_MONO_ROMAN; }

// Fallback raster tracking (no glBitmap): the raster position the program set last (if the GL
// library can report it) plus the advances drawn since.
struct Tracking {
  bool have_query = false;
  float query[2] = {0, 0};
  float advance = 0;
} tracking;

void draw_with_quads(const BitmapFont &f, int ch) {
  float pos[4] = {0, 0, 0, 1};
  float color[4] = {1, 1, 1, 1};
  while (glGetError() != GL_NO_ERROR) {
  }
  glGetFloatv(GL_CURRENT_RASTER_POSITION, pos);
  const bool queried = glGetError() == GL_NO_ERROR;
  if (!queried) pos[0] = pos[1] = pos[2] = 0;
  if (!tracking.have_query || tracking.query[0] != pos[0] || tracking.query[1] != pos[1]) {
    tracking.have_query = true;
    tracking.query[0] = pos[0];
    tracking.query[1] = pos[1];
    tracking.advance = 0;
  }
  glGetFloatv(GL_CURRENT_RASTER_COLOR, color);
  if (glGetError() != GL_NO_ERROR) glGetFloatv(GL_CURRENT_COLOR, color);
  while (glGetError() != GL_NO_ERROR) {
  }
  float saved_color[4];
  glGetFloatv(GL_CURRENT_COLOR, saved_color);
  GLint vp[4];
  glGetIntegerv(GL_VIEWPORT, vp);
  const GLboolean lighting = glIsEnabled(GL_LIGHTING), texture = glIsEnabled(GL_TEXTURE_2D),
                  cull = glIsEnabled(GL_CULL_FACE);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_CULL_FACE);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(vp[0], vp[0] + vp[2], vp[1], vp[1] + vp[3], -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  glColor4fv(color);
  const float x0 = static_cast<float>(static_cast<int>(pos[0] + tracking.advance)) + f.left;
  const float y0 = static_cast<float>(static_cast<int>(pos[1]));
  const float z = -(2.0f * pos[2] - 1.0f);
  const float s = static_cast<float>(f.scale);
  glBegin(GL_QUADS);
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c)
      if (dot(ch, r, c)) {
        const float x = x0 + c * s, y = y0 + (kRows - 1 - r) * s;
        glVertex3f(x, y, z);
        glVertex3f(x + s, y, z);
        glVertex3f(x + s, y + s, z);
        glVertex3f(x, y + s, z);
      }
  glEnd();
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glColor4fv(saved_color);
  if (lighting) glEnable(GL_LIGHTING);
  if (texture) glEnable(GL_TEXTURE_2D);
  if (cull) glEnable(GL_CULL_FACE);
  tracking.advance += static_cast<float>(f.advance);
}

void draw_with_bitmap(const BitmapFont &f, int ch) {
  // One row of up to 16 dots (2 bytes), rows bottom first, most significant bit leftmost.
  const int w = kCols * f.scale, h = kRows * f.scale;
  unsigned char bits[kRows * 2 * 2] = {};
  for (int y = 0; y < h; ++y) {
    const int r = kRows - 1 - y / f.scale;
    for (int x = 0; x < w; ++x)
      if (dot(ch, r, x / f.scale)) bits[y * 2 + x / 8] |= static_cast<unsigned char>(0x80 >> (x % 8));
  }
  GLint swap, lsb, length, rows, pixels, align;
  glGetIntegerv(GL_UNPACK_SWAP_BYTES, &swap);
  glGetIntegerv(GL_UNPACK_LSB_FIRST, &lsb);
  glGetIntegerv(GL_UNPACK_ROW_LENGTH, &length);
  glGetIntegerv(GL_UNPACK_SKIP_ROWS, &rows);
  glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &pixels);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glBitmap(w, h, static_cast<float>(-f.left), 0.0f, static_cast<float>(f.advance), 0.0f, bits);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, swap);
  glPixelStorei(GL_UNPACK_LSB_FIRST, lsb);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, length);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, rows);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, pixels);
  glPixelStorei(GL_UNPACK_ALIGNMENT, align);
}

// Stroke fonts: a dot is a grid point; neighbouring dots are joined by line segments (a diagonal
// only where no horizontal/vertical pair already connects the two). Units follow GLUT: glyphs are
// 100 units high above the baseline, every character advances 104.76 units.
constexpr float kStrokeAdvance = 104.76f;
constexpr float kStrokeStep = 100.0f / 6.0f;
constexpr float kStrokeLeft = 19.05f;

void stroke_point(int r, int c) {
  glVertex2f(kStrokeLeft + c * kStrokeStep, (kRows - 1 - r) * kStrokeStep);
}

} // namespace

void fpglut::reset_font_raster_tracking() { tracking = Tracking{}; }

extern "C" {

GLUTAPI void APIENTRY glutBitmapCharacter(void *font, int character) {
  const BitmapFont *f = bitmap_font(font);
  if (!f) fpglut::fatal("glutBitmapCharacter: %p is not a bitmap font", font);
  if (character < kFirst || character > kLast) return;
  if (glBitmap) draw_with_bitmap(*f, character);
  else draw_with_quads(*f, character);
}

GLUTAPI int APIENTRY glutBitmapWidth(void *font, int character) {
  const BitmapFont *f = bitmap_font(font);
  if (!f) fpglut::fatal("glutBitmapWidth: %p is not a bitmap font", font);
  return character < kFirst || character > kLast ? 0 : f->advance;
}

GLUTAPI int APIENTRY glutBitmapLength(void *font, const unsigned char *string) {
  int n = 0;
  for (const unsigned char *p = string; p && *p; ++p) n += glutBitmapWidth(font, *p);
  return n;
}

GLUTAPI void APIENTRY glutStrokeCharacter(void *font, int ch) {
  if (!is_stroke_font(font)) fpglut::fatal("glutStrokeCharacter: %p is not a stroke font", font);
  if (ch < kFirst || ch > kLast) return;
  glBegin(GL_LINES);
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      if (!dot(ch, r, c)) continue;
      bool joined = false;
      auto join = [&](int r2, int c2) { stroke_point(r, c); stroke_point(r2, c2); joined = true; };
      if (dot(ch, r, c + 1)) join(r, c + 1);
      if (dot(ch, r + 1, c)) join(r + 1, c);
      if (dot(ch, r + 1, c + 1) && !dot(ch, r, c + 1) && !dot(ch, r + 1, c)) join(r + 1, c + 1);
      if (dot(ch, r + 1, c - 1) && !dot(ch, r, c - 1) && !dot(ch, r + 1, c)) join(r + 1, c - 1);
      const bool linked_from_above = dot(ch, r - 1, c) || dot(ch, r, c - 1) ||
                                     (dot(ch, r - 1, c - 1) && !dot(ch, r - 1, c) && !dot(ch, r, c - 1)) ||
                                     (dot(ch, r - 1, c + 1) && !dot(ch, r - 1, c) && !dot(ch, r, c + 1));
      if (!joined && !linked_from_above) {
        // A lone dot: a short horizontal dash.
        const float x = kStrokeLeft + c * kStrokeStep, y = (kRows - 1 - r) * kStrokeStep;
        glVertex2f(x - kStrokeStep * 0.25f, y);
        glVertex2f(x + kStrokeStep * 0.25f, y);
      }
    }
  glEnd();
  glTranslatef(kStrokeAdvance, 0.0f, 0.0f);
}

GLUTAPI int APIENTRY glutStrokeWidth(void *font, int character) {
  if (!is_stroke_font(font)) fpglut::fatal("glutStrokeWidth: %p is not a stroke font", font);
  return character < kFirst || character > kLast ? 0 : static_cast<int>(kStrokeAdvance + 0.5f);
}

GLUTAPI int APIENTRY glutStrokeLength(void *font, const unsigned char *string) {
  if (!is_stroke_font(font)) fpglut::fatal("glutStrokeLength: %p is not a stroke font", font);
  float n = 0;
  for (const unsigned char *p = string; p && *p; ++p)
    if (*p >= kFirst && *p <= kLast) n += kStrokeAdvance;
  return static_cast<int>(n + 0.5f);
}

} // extern "C"

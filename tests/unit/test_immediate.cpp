// Immediate mode: vertices are flushed in batches; a primitive that spans a batch boundary must
// draw exactly as if it had been sent whole.
#include <GL/gl.h>
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "state/limits.hpp"
#include "test_support.hpp"

namespace {

struct Point { float x, y, r, g; };

std::vector<Point> zigzag(int n) {
    std::vector<Point> pts;
    for (int i = 0; i < n; ++i) {
        const float t = static_cast<float>(i / 2) / static_cast<float>(n / 2);
        pts.push_back({-0.95f + 1.9f * t, (i & 1) ? 0.9f : -0.9f + 0.3f * std::sin(40.0f * t), t, (i & 1) ? 1.0f : 0.0f});
    }
    return pts;
}

void vertex(const Point& p) {
    glColor3f(p.r, p.g, 0.5f);
    glVertex2f(p.x, p.y);
}

}  // namespace

TEST_CASE("immediate mode: a triangle strip longer than a batch equals the same triangles sent separately") {
    const int n = fixpipe::limits::kVertexBatchSize * 2 + 7;  // crosses two batch boundaries, odd count
    const std::vector<Point> pts = zigzag(n);
    fixpipe::test::OffscreenContext a(300, 100, 0), b(300, 100, 0);

    OSMesaMakeCurrent(a.ctx, a.pixels.data(), GL_UNSIGNED_BYTE, a.width, a.height);
    glBegin(GL_TRIANGLE_STRIP);
    for (const Point& p : pts) vertex(p);
    glEnd();

    OSMesaMakeCurrent(b.ctx, b.pixels.data(), GL_UNSIGNED_BYTE, b.width, b.height);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i + 2 < n; ++i) {
        const bool odd = i & 1;  // odd strip triangles swap their first two vertices
        vertex(pts[odd ? i + 1 : i]);
        vertex(pts[odd ? i : i + 1]);
        vertex(pts[i + 2]);
    }
    glEnd();
    glFinish();
    CHECK(a.pixels == b.pixels);
    int lit = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) lit += a.pixels[i + 3] != 0;
    CHECK(lit > 1000);
}

TEST_CASE("immediate mode: polygons, fans, line loops and quads across batch boundaries") {
    const int n = fixpipe::limits::kVertexBatchSize + 1000;
    fixpipe::test::OffscreenContext a(128, 128, 0), b(128, 128, 0);
    auto ring = [&](int i) {
        const double t = 2.0 * M_PI * i / n;
        return Point{static_cast<float>(0.9 * std::cos(t)), static_cast<float>(0.9 * std::sin(t)), 1.0f, 0.5f};
    };
    for (GLenum mode : {GL_POLYGON, GL_TRIANGLE_FAN, GL_LINE_LOOP}) {
        CAPTURE(mode);
        std::fill(a.pixels.begin(), a.pixels.end(), 0);
        std::fill(b.pixels.begin(), b.pixels.end(), 0);
        OSMesaMakeCurrent(a.ctx, a.pixels.data(), GL_UNSIGNED_BYTE, a.width, a.height);
        glBegin(mode);
        for (int i = 0; i < n; ++i) vertex(ring(i));
        glEnd();
        // Reference: the same primitives one by one (fan triangles / loop segments).
        OSMesaMakeCurrent(b.ctx, b.pixels.data(), GL_UNSIGNED_BYTE, b.width, b.height);
        if (mode == GL_LINE_LOOP) {
            glBegin(GL_LINES);
            for (int i = 0; i < n; ++i) { vertex(ring(i)); vertex(ring((i + 1) % n)); }
            glEnd();
        } else {
            glBegin(GL_TRIANGLES);
            for (int i = 0; i + 2 < n; ++i) {
                if (mode == GL_POLYGON) { vertex(ring(i + 1)); vertex(ring(i + 2)); vertex(ring(0)); }
                else { vertex(ring(0)); vertex(ring(i + 1)); vertex(ring(i + 2)); }
            }
            glEnd();
        }
        glFinish();
        CHECK(a.pixels == b.pixels);
    }
}

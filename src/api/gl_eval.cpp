// Evaluators (GL 1.5 section 5.1): Bezier maps evaluated on the CPU into the immediate-mode
// commands they stand for (colour, normal, texture coordinates, then the vertex), without
// changing the current values.
#include <cmath>
#include <memory>
#include <type_traits>
#include <vector>

#include "api/api_support.hpp"

using namespace fixpipe;
using fixpipe::api::context;
using fixpipe::api::context_outside_begin_end;
using fixpipe::api::error;
using fixpipe::api::saturating_cast;

namespace {

bool decode_map(GLenum target, GLenum first, MapTarget& out) {
    if (target < first || target > first + 8) return false;
    out = static_cast<MapTarget>(target - first);
    return true;
}

// Bezier curve of `order` control points (each k floats, `stride` apart) at t in [0, 1], by de
// Casteljau's construction.
void bezier(const float* p, int order, int stride, int k, float t, float* out) {
    float tmp[limits::kMaxEvalOrder][4];
    for (int i = 0; i < order; ++i)
        for (int c = 0; c < k; ++c) tmp[i][c] = p[i * stride + c];
    for (int r = 1; r < order; ++r)
        for (int i = 0; i < order - r; ++i)
            for (int c = 0; c < k; ++c) tmp[i][c] = (1.0f - t) * tmp[i][c] + t * tmp[i + 1][c];
    for (int c = 0; c < k; ++c) out[c] = tmp[0][c];
}

// Derivative of the curve with respect to t.
void bezier_derivative(const float* p, int order, int stride, int k, float t, float* out) {
    if (order < 2) {
        for (int c = 0; c < k; ++c) out[c] = 0.0f;
        return;
    }
    float diff[limits::kMaxEvalOrder * 4];
    for (int i = 0; i + 1 < order; ++i)
        for (int c = 0; c < k; ++c) diff[i * 4 + c] = static_cast<float>(order - 1) * (p[(i + 1) * stride + c] - p[i * stride + c]);
    bezier(diff, order - 1, 4, k, t, out);
}

// Bezier curve in Horner form with running binomial coefficients (the evaluation Mesa uses,
// so that evaluated colours and positions round the same way).
void horner_curve(const float* cp, int order, int stride, int k, float t, float* out) {
    if (order < 2) {
        for (int c = 0; c < k; ++c) out[c] = cp[c];
        return;
    }
    float bincoeff = static_cast<float>(order - 1);
    const float s = 1.0f - t;
    for (int c = 0; c < k; ++c) out[c] = s * cp[c] + bincoeff * t * cp[stride + c];
    float powert = t * t;
    for (int i = 2; i < order; ++i, powert *= t) {
        bincoeff *= static_cast<float>(order - i);
        bincoeff *= 1.0f / static_cast<float>(i);
        for (int c = 0; c < k; ++c) out[c] = s * out[c] + bincoeff * powert * cp[i * stride + c];
    }
}

// Parameter in [0, 1]: (u - u1) * (1 / (u2 - u1)).
float unit_param(float u, float u1, float u2) { return (u - u1) * (1.0f / (u2 - u1)); }

void eval1(const Map1& m, MapTarget t, float u, float* out) {
    const int k = map_components(t);
    horner_curve(m.points.data(), m.order, k, k, unit_param(u, m.u1, m.u2), out);
}

// Surface: curves along the shorter order first, then along the other (as Mesa does).
void horner_surface(const Map2& m, int k, float u, float v, float* out) {
    const float* cn = m.points.data();
    const int uinc = m.vorder * k;
    float cp[limits::kMaxEvalOrder * 4];
    if (m.vorder > m.uorder) {
        if (m.uorder < 2) return horner_curve(cn, m.vorder, k, k, v, out);
        for (int j = 0; j < m.vorder; ++j) horner_curve(cn + j * k, m.uorder, uinc, k, u, cp + j * k);
        horner_curve(cp, m.vorder, k, k, v, out);
    } else {
        if (m.vorder < 2) return horner_curve(cn, m.uorder, uinc, k, u, out);
        for (int i = 0; i < m.uorder; ++i) horner_curve(cn + i * uinc, m.vorder, k, k, v, cp + i * k);
        horner_curve(cp, m.uorder, k, k, u, out);
    }
}

// Two-dimensional map: evaluate along v for each u row, then along u. With `du`/`dv`, also the
// partial derivatives (for GL_AUTO_NORMAL).
void eval2(const Map2& m, MapTarget t, float u, float v, float* out, float* du = nullptr, float* dv = nullptr) {
    const int k = map_components(t);
    const float s = unit_param(u, m.u1, m.u2), r = unit_param(v, m.v1, m.v2);
    if (!du && !dv) return horner_surface(m, k, s, r, out);
    float rows[limits::kMaxEvalOrder * 4];
    for (int i = 0; i < m.uorder; ++i) bezier(m.points.data() + i * m.vorder * k, m.vorder, k, k, r, rows + i * 4);
    bezier(rows, m.uorder, 4, k, s, out);
    if (du) bezier_derivative(rows, m.uorder, 4, k, s, du);
    if (dv) {
        float cols[limits::kMaxEvalOrder * 4];
        for (int j = 0; j < m.vorder; ++j) bezier(m.points.data() + j * k, m.uorder, m.vorder * k, k, s, cols + j * 4);
        bezier_derivative(cols, m.vorder, 4, k, r, dv);
    }
}

// Issue the commands the enabled maps produce, keeping the current values unchanged.
template <class Eval>
void emit(Context& ctx, const std::array<bool, 9>& enabled, Eval&& eval, bool two_d) {
    const CurrentAttributes saved = ctx.current;
    float v[4];
    auto on = [&](MapTarget t) { return enabled[static_cast<int>(t)]; };
    if (on(MapTarget::Color4)) { eval(MapTarget::Color4, v); glColor4fv(v); }
    if (on(MapTarget::Tex4)) { eval(MapTarget::Tex4, v); glTexCoord4fv(v); }
    else if (on(MapTarget::Tex3)) { eval(MapTarget::Tex3, v); glTexCoord3fv(v); }
    else if (on(MapTarget::Tex2)) { eval(MapTarget::Tex2, v); glTexCoord2fv(v); }
    else if (on(MapTarget::Tex1)) { eval(MapTarget::Tex1, v); glTexCoord1fv(v); }
    bool normal_done = false;
    if (two_d && ctx.eval.auto_normal && (on(MapTarget::Vertex3) || on(MapTarget::Vertex4))) normal_done = true;
    if (!normal_done && on(MapTarget::Normal)) { eval(MapTarget::Normal, v); glNormal3fv(v); }
    if (on(MapTarget::Vertex4)) { eval(MapTarget::Vertex4, v); glVertex4fv(v); }
    else if (on(MapTarget::Vertex3)) { eval(MapTarget::Vertex3, v); glVertex3fv(v); }
    ctx.current = saved;
}

void eval_coord1(float u) {
    Context* ctx = context();
    if (!ctx) return;
    const EvaluatorState& e = ctx->eval;
    emit(*ctx, e.map1_enabled, [&](MapTarget t, float* out) { eval1(e.map1[static_cast<int>(t)], t, u, out); }, false);
}

void eval_coord2(float u, float v) {
    Context* ctx = context();
    if (!ctx) return;
    const EvaluatorState& e = ctx->eval;
    const bool auto_normal = e.auto_normal &&
                             (e.map2_enabled[static_cast<int>(MapTarget::Vertex3)] || e.map2_enabled[static_cast<int>(MapTarget::Vertex4)]);
    if (auto_normal) {
        // GL 1.5 section 5.1: n = dp/du x dp/dv, from the vertex map in use (w divided out for
        // VERTEX_4 is not required by the spec for the normal; the 3-component form is used).
        const MapTarget vt = e.map2_enabled[static_cast<int>(MapTarget::Vertex4)] ? MapTarget::Vertex4 : MapTarget::Vertex3;
        float p[4], du[4], dv[4];
        eval2(e.map2[static_cast<int>(vt)], vt, u, v, p, du, dv);
        float n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
        const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len > 0.0f)  // automatic normals are unit length (Mesa normalizes them)
            for (float& c : n) c /= len;
        const std::array<float, 3> saved = ctx->current.normal;
        glNormal3fv(n);
        emit(*ctx, e.map2_enabled, [&](MapTarget t, float* out) { eval2(e.map2[static_cast<int>(t)], t, u, v, out); }, true);
        ctx->current.normal = saved;
        return;
    }
    emit(*ctx, e.map2_enabled, [&](MapTarget t, float* out) { eval2(e.map2[static_cast<int>(t)], t, u, v, out); }, true);
}

template <class T>
void map1(GLenum target, T u1, T u2, GLint stride, GLint order, const T* points) {
    if (Context* lc = current_context(); lc && lc->lists.building && lc->lists.replay_depth == 0) {
        // Compiled with a copy of the control points, repacked tightly (GL 1.5 section 5.4).
        MapTarget t;
        const int k = decode_map(target, GL_MAP1_COLOR_4, t) ? map_components(t) : 0;
        auto copy = std::make_shared<std::vector<T>>();
        if (points && k && order >= 1 && order <= limits::kMaxEvalOrder && stride >= k)
            for (int i = 0; i < order; ++i) copy->insert(copy->end(), points + i * stride, points + i * stride + k);
        // Invalid arguments are recorded as given, so that executing the list reports the error.
        const GLint st = copy->empty() ? stride : k;
        FIXPIPE_COMPILE_INTO_LIST(map1(target, u1, u2, st, order, copy->empty() ? nullptr : copy->data()));
    }
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    MapTarget t;
    if (!decode_map(target, GL_MAP1_COLOR_4, t)) return error(ctx, GL_INVALID_ENUM);
    const int k = map_components(t);
    if (u1 == u2 || stride < k || order < 1 || order > limits::kMaxEvalOrder) return error(ctx, GL_INVALID_VALUE);
    if (!points) return;
    Map1& m = ctx->eval.map1[static_cast<int>(t)];
    m.u1 = static_cast<float>(u1);
    m.u2 = static_cast<float>(u2);
    m.order = order;
    m.points.resize(static_cast<std::size_t>(order) * k);
    for (int i = 0; i < order; ++i)
        for (int c = 0; c < k; ++c) m.points[i * k + c] = static_cast<float>(points[i * stride + c]);
}

template <class T>
void map2(GLenum target, T u1, T u2, GLint ustride, GLint uorder, T v1, T v2, GLint vstride, GLint vorder,
          const T* points) {
    if (Context* lc = current_context(); lc && lc->lists.building && lc->lists.replay_depth == 0) {
        MapTarget t;
        const int k = decode_map(target, GL_MAP2_COLOR_4, t) ? map_components(t) : 0;
        auto copy = std::make_shared<std::vector<T>>();
        const bool sane = points && k && uorder >= 1 && vorder >= 1 && uorder <= limits::kMaxEvalOrder &&
                          vorder <= limits::kMaxEvalOrder && ustride >= k && vstride >= k;
        if (sane)
            for (int i = 0; i < uorder; ++i)
                for (int j = 0; j < vorder; ++j)
                    copy->insert(copy->end(), points + i * ustride + j * vstride, points + i * ustride + j * vstride + k);
        const GLint vs = copy->empty() ? vstride : k, us = copy->empty() ? ustride : k * vorder;
        FIXPIPE_COMPILE_INTO_LIST(map2(target, u1, u2, us, uorder, v1, v2, vs, vorder, copy->empty() ? nullptr : copy->data()));
    }
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    MapTarget t;
    if (!decode_map(target, GL_MAP2_COLOR_4, t)) return error(ctx, GL_INVALID_ENUM);
    const int k = map_components(t);
    if (u1 == u2 || v1 == v2 || ustride < k || vstride < k || uorder < 1 || vorder < 1 ||
        uorder > limits::kMaxEvalOrder || vorder > limits::kMaxEvalOrder)
        return error(ctx, GL_INVALID_VALUE);
    if (!points) return;
    Map2& m = ctx->eval.map2[static_cast<int>(t)];
    m.u1 = static_cast<float>(u1); m.u2 = static_cast<float>(u2);
    m.v1 = static_cast<float>(v1); m.v2 = static_cast<float>(v2);
    m.uorder = uorder;
    m.vorder = vorder;
    m.points.resize(static_cast<std::size_t>(uorder) * vorder * k);
    for (int i = 0; i < uorder; ++i)
        for (int j = 0; j < vorder; ++j)
            for (int c = 0; c < k; ++c)
                m.points[(i * vorder + j) * k + c] = static_cast<float>(points[i * ustride + j * vstride + c]);
}

float grid_du(const EvaluatorState& e) { return (e.grid_u2 - e.grid_u1) / static_cast<float>(e.grid_un); }
float grid_dv(const EvaluatorState& e) { return (e.grid_v2 - e.grid_v1) / static_cast<float>(e.grid_vn); }
float grid_u(const EvaluatorState& e, int i) { return e.grid_u1 + static_cast<float>(i) * grid_du(e); }
float grid_v(const EvaluatorState& e, int j) { return e.grid_v1 + static_cast<float>(j) * grid_dv(e); }
float grid1_du(const EvaluatorState& e) { return (e.grid1_u2 - e.grid1_u1) / static_cast<float>(e.grid1_un); }
float grid1_u(const EvaluatorState& e, int i) { return e.grid1_u1 + static_cast<float>(i) * grid1_du(e); }

template <class T>
void get_map(GLenum target, GLenum query, T* v) {
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    MapTarget t;
    const bool one = decode_map(target, GL_MAP1_COLOR_4, t);
    if (!one && !decode_map(target, GL_MAP2_COLOR_4, t)) return error(ctx, GL_INVALID_ENUM);
    if (!v) return;
    const int ti = static_cast<int>(t);
    // Float state as T; for glGetMapiv a NaN or huge value saturates instead of being undefined
    // behaviour (found by the gl_stream fuzzer, tests/fuzz/regressions/gl_stream/get_mapiv_nan).
    const auto out = [](float f) -> T {
        if constexpr (std::is_integral_v<T>) return saturating_cast<T>(f);
        else return static_cast<T>(f);
    };
    switch (query) {
        case GL_COEFF: {
            const std::vector<float>& p = one ? ctx->eval.map1[ti].points : ctx->eval.map2[ti].points;
            for (std::size_t i = 0; i < p.size(); ++i) v[i] = out(p[i]);
            return;
        }
        case GL_ORDER:
            if (one) v[0] = static_cast<T>(ctx->eval.map1[ti].order);
            else { v[0] = static_cast<T>(ctx->eval.map2[ti].uorder); v[1] = static_cast<T>(ctx->eval.map2[ti].vorder); }
            return;
        case GL_DOMAIN:
            if (one) { v[0] = out(ctx->eval.map1[ti].u1); v[1] = out(ctx->eval.map1[ti].u2); }
            else {
                const Map2& m = ctx->eval.map2[ti];
                v[0] = out(m.u1); v[1] = out(m.u2); v[2] = out(m.v1); v[3] = out(m.v2);
            }
            return;
        default: return error(ctx, GL_INVALID_ENUM);
    }
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
    map1(target, u1, u2, stride, order, points);
}
GLAPI void GLAPIENTRY glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble* points) {
    map1(target, u1, u2, stride, order, points);
}
GLAPI void GLAPIENTRY glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
                              GLint vstride, GLint vorder, const GLfloat* points) {
    map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
GLAPI void GLAPIENTRY glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
                              GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points) {
    map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

GLAPI void GLAPIENTRY glEvalCoord1f(GLfloat u) { FIXPIPE_COMPILE_INTO_LIST(glEvalCoord1f(u)); eval_coord1(u); }
GLAPI void GLAPIENTRY glEvalCoord1d(GLdouble u) { glEvalCoord1f(static_cast<GLfloat>(u)); }
GLAPI void GLAPIENTRY glEvalCoord1fv(const GLfloat* u) { if (u) glEvalCoord1f(u[0]); }
GLAPI void GLAPIENTRY glEvalCoord1dv(const GLdouble* u) { if (u) glEvalCoord1f(static_cast<GLfloat>(u[0])); }
GLAPI void GLAPIENTRY glEvalCoord2f(GLfloat u, GLfloat v) { FIXPIPE_COMPILE_INTO_LIST(glEvalCoord2f(u, v)); eval_coord2(u, v); }
GLAPI void GLAPIENTRY glEvalCoord2d(GLdouble u, GLdouble v) { glEvalCoord2f(static_cast<GLfloat>(u), static_cast<GLfloat>(v)); }
GLAPI void GLAPIENTRY glEvalCoord2fv(const GLfloat* u) { if (u) glEvalCoord2f(u[0], u[1]); }
GLAPI void GLAPIENTRY glEvalCoord2dv(const GLdouble* u) { if (u) glEvalCoord2f(static_cast<GLfloat>(u[0]), static_cast<GLfloat>(u[1])); }

GLAPI void GLAPIENTRY glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) {
    FIXPIPE_COMPILE_INTO_LIST(glMapGrid1f(un, u1, u2));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (un < 1) return error(ctx, GL_INVALID_VALUE);
    ctx->eval.grid1_un = un;
    ctx->eval.grid1_u1 = u1;
    ctx->eval.grid1_u2 = u2;
}
GLAPI void GLAPIENTRY glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) { glMapGrid1f(un, static_cast<GLfloat>(u1), static_cast<GLfloat>(u2)); }
GLAPI void GLAPIENTRY glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
    FIXPIPE_COMPILE_INTO_LIST(glMapGrid2f(un, u1, u2, vn, v1, v2));
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (un < 1 || vn < 1) return error(ctx, GL_INVALID_VALUE);
    EvaluatorState& e = ctx->eval;
    e.grid_un = un; e.grid_u1 = u1; e.grid_u2 = u2;
    e.grid_vn = vn; e.grid_v1 = v1; e.grid_v2 = v2;
}
GLAPI void GLAPIENTRY glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
    glMapGrid2f(un, static_cast<GLfloat>(u1), static_cast<GLfloat>(u2), vn, static_cast<GLfloat>(v1), static_cast<GLfloat>(v2));
}

GLAPI void GLAPIENTRY glEvalPoint1(GLint i) {
    FIXPIPE_COMPILE_INTO_LIST(glEvalPoint1(i));
    const fixpipe::api::ListRecordingPause inner_commands_not_recorded;
    Context* ctx = context();
    if (ctx) glEvalCoord1f(grid1_u(ctx->eval, i));
}
GLAPI void GLAPIENTRY glEvalPoint2(GLint i, GLint j) {
    FIXPIPE_COMPILE_INTO_LIST(glEvalPoint2(i, j));
    const fixpipe::api::ListRecordingPause inner_commands_not_recorded;
    Context* ctx = context();
    if (ctx) glEvalCoord2f(grid_u(ctx->eval, i), grid_v(ctx->eval, j));
}

// glEvalMesh walks the grid as Mesa does: the parameter starts at u1 + i1*du and is advanced by
// adding du (so it rounds like Mesa's), and filled meshes are triangle strips.
GLAPI void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
    FIXPIPE_COMPILE_INTO_LIST(glEvalMesh1(mode, i1, i2));
    const fixpipe::api::ListRecordingPause inner_commands_not_recorded;
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (mode != GL_POINT && mode != GL_LINE) return error(ctx, GL_INVALID_ENUM);
    const float du = grid1_du(ctx->eval);
    glBegin(mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
    float u = grid1_u(ctx->eval, i1);
    for (GLint i = i1; i <= i2; ++i, u += du) glEvalCoord1f(u);
    glEnd();
}

GLAPI void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
    FIXPIPE_COMPILE_INTO_LIST(glEvalMesh2(mode, i1, i2, j1, j2));
    const fixpipe::api::ListRecordingPause inner_commands_not_recorded;
    Context* ctx = context_outside_begin_end();
    if (!ctx) return;
    if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return error(ctx, GL_INVALID_ENUM);
    const EvaluatorState& e = ctx->eval;
    const float du = grid_du(e), dv = grid_dv(e);
    const float u1 = grid_u(e, i1), v1 = grid_v(e, j1);
    float u, v;
    GLint i, j;
    switch (mode) {
        case GL_POINT:
            glBegin(GL_POINTS);
            for (v = v1, j = j1; j <= j2; ++j, v += dv)
                for (u = u1, i = i1; i <= i2; ++i, u += du) glEvalCoord2f(u, v);
            glEnd();
            break;
        case GL_LINE:
            for (v = v1, j = j1; j <= j2; ++j, v += dv) {
                glBegin(GL_LINE_STRIP);
                for (u = u1, i = i1; i <= i2; ++i, u += du) glEvalCoord2f(u, v);
                glEnd();
            }
            for (u = u1, i = i1; i <= i2; ++i, u += du) {
                glBegin(GL_LINE_STRIP);
                for (v = v1, j = j1; j <= j2; ++j, v += dv) glEvalCoord2f(u, v);
                glEnd();
            }
            break;
        default:
            for (v = v1, j = j1; j < j2; ++j, v += dv) {
                glBegin(GL_TRIANGLE_STRIP);
                for (u = u1, i = i1; i <= i2; ++i, u += du) {
                    glEvalCoord2f(u, v);
                    glEvalCoord2f(u, v + dv);
                }
                glEnd();
            }
            break;
    }
}

GLAPI void GLAPIENTRY glGetMapfv(GLenum target, GLenum query, GLfloat* v) { get_map(target, query, v); }
GLAPI void GLAPIENTRY glGetMapdv(GLenum target, GLenum query, GLdouble* v) { get_map(target, query, v); }
GLAPI void GLAPIENTRY glGetMapiv(GLenum target, GLenum query, GLint* v) { get_map(target, query, v); }

}  // extern "C"

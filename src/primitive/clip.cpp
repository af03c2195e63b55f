#include "primitive/clip.hpp"

#include <algorithm>
#include <bit>

namespace fixpipe {

namespace {

// Plane i as (a, b, c, d): inside when a*x + b*y + c*z + d*w >= 0. Same order as ClipBits.
constexpr float kPlanes[6][4] = {
    {-1, 0, 0, 1}, {1, 0, 0, 1}, {0, -1, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {0, 0, -1, 1},
};

float clip_distance(const PipelineVertex& v, int plane) {
    const float* p = kPlanes[plane];
    return v.clip[0] * p[0] + v.clip[1] * p[1] + v.clip[2] * p[2] + v.clip[3] * p[3];
}

bool different_signs(float a, float b) { return a * b <= 0.0f && a - b != 0.0f; }

// dst = out + t * (in - out) for the position and every varying, then project.
void lerp(float* dst, const float* out, const float* in, int n, float t) {
    for (int i = 0; i < n; ++i) dst[i] = out[i] + t * (in[i] - out[i]);
}

void interpolate(PipelineVertex& dst, float t, const PipelineVertex& out, const PipelineVertex& in,
                 const ViewportTransform& vp) {
    lerp(dst.clip, out.clip, in.clip, 4, t);
    lerp(dst.varying, out.varying, in.varying, kMaxVaryings, t);
    lerp(dst.back_color, out.back_color, in.back_color, 8, t);
    lerp(dst.eye, out.eye, in.eye, 4, t);
    dst.clip_mask = 0;
    vp.project(dst);
}

}  // namespace

// ---- User clip planes (issue 6): the same algorithms over frustum planes then user planes ----

namespace {

// Distance to frustum plane p (0-5) or user plane p - kUserClipShift.
float plane_distance(const PipelineVertex& v, int p, const UserClipConfig& user) {
    if (p < kUserClipShift) return clip_distance(v, p);
    const float* e = user.plane[p - kUserClipShift];
    return ((v.eye[0] * e[0] + v.eye[1] * e[1]) + v.eye[2] * e[2]) + v.eye[3] * e[3];
}

}  // namespace

std::uint32_t user_clip_mask(const PipelineVertex& v, const UserClipConfig& user) {
    std::uint32_t m = 0;
    for (int i = 0; i < user.count; ++i)
        if (plane_distance(v, kUserClipShift + i, user) < 0.0f) m |= 1u << (kUserClipShift + i);
    return m;
}

void clip_triangle_user(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c, std::uint32_t mask,
                        const UserClipConfig& user, const ViewportTransform& vp, ClippedPolygon& result) {
    PipelineVertex lists[2][kMaxClippedVertices + 1];
    int n = 3;
    lists[0][0] = c;
    lists[0][1] = a;
    lists[0][2] = b;
    int in = 0;
    while (mask && n >= 3) {
        const int plane = std::countr_zero(mask);
        mask &= ~(1u << plane);
        PipelineVertex* src = lists[in];
        PipelineVertex* dst = lists[in ^ 1];
        int out_count = 0;
        src[n] = src[0];
        const PipelineVertex* prev = &src[0];
        float dp_prev = plane_distance(*prev, plane, user);
        if (dp_prev != dp_prev) {
            result.count = 0;
            return;
        }
        for (int i = 1; i <= n; ++i) {
            const PipelineVertex& cur = src[i];
            const float dp = plane_distance(cur, plane, user);
            // A convex polygon gains at most one vertex per plane. A NaN distance (from positions
            // near FLT_MAX) breaks that: such a primitive is dropped, and the count stays within
            // the lists whatever the inputs (found by the gl_stream fuzzer).
            const bool keep = !(dp_prev < 0.0f), cross = different_signs(dp, dp_prev);
            if (dp != dp || out_count + keep + cross > kMaxClippedVertices) {
                result.count = 0;
                return;
            }
            if (keep) dst[out_count++] = *prev;
            if (cross) {
                PipelineVertex& nv_out = dst[out_count++];
                if (dp < 0.0f) {
                    const float t = dp / (dp - dp_prev);
                    interpolate(nv_out, t, cur, *prev, vp);
                    nv_out.edge_flag = false;
                } else {
                    const float t = dp_prev / (dp_prev - dp);
                    interpolate(nv_out, t, *prev, cur, vp);
                    nv_out.edge_flag = prev->edge_flag;
                }
            }
            prev = &cur;
            dp_prev = dp;
        }
        n = out_count;
        in ^= 1;
    }
    result.count = n >= 3 ? n : 0;
    for (int i = 0; i < result.count; ++i) result.v[i] = lists[in][i];
}

bool clip_line_user(const PipelineVertex& a, const PipelineVertex& b, std::uint32_t mask, const UserClipConfig& user,
                    const ViewportTransform& vp, PipelineVertex& out_a, PipelineVertex& out_b) {
    float t0 = 0.0f, t1 = 0.0f;
    for (std::uint32_t m = mask; m; m &= m - 1) {
        const int plane = std::countr_zero(m);
        const float dp0 = plane_distance(a, plane, user), dp1 = plane_distance(b, plane, user);
        if (dp0 < 0.0f && dp1 < 0.0f) return false;
        if (dp1 < 0.0f) t1 = std::max(t1, dp1 / (dp1 - dp0));
        if (dp0 < 0.0f) t0 = std::max(t0, dp0 / (dp0 - dp1));
        if (t0 + t1 >= 1.0f) return false;
    }
    out_a = a;
    out_b = b;
    // An endpoint inside every plane keeps its projected window position.
    if (t0 > 0.0f || a.clip_mask) interpolate(out_a, t0, a, b, vp);
    if (t1 > 0.0f || b.clip_mask) interpolate(out_b, t1, b, a, vp);
    return true;
}

// The frustum-only entry points: the same clipper with no user planes.
void clip_triangle(const PipelineVertex& a, const PipelineVertex& b, const PipelineVertex& c, std::uint8_t mask,
                   const ViewportTransform& vp, ClippedPolygon& result) {
    static const UserClipConfig kNoUserPlanes{};
    clip_triangle_user(a, b, c, mask, kNoUserPlanes, vp, result);
}

bool clip_line(const PipelineVertex& a, const PipelineVertex& b, const ViewportTransform& vp, PipelineVertex& out_a,
               PipelineVertex& out_b) {
    static const UserClipConfig kNoUserPlanes{};
    return clip_line_user(a, b, a.clip_mask | b.clip_mask, kNoUserPlanes, vp, out_a, out_b);
}

}  // namespace fixpipe

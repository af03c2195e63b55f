// Perspective divide and the viewport/depth-range mapping to window coordinates.
// Window y points down (row 0 at the top), as in llvmpipe: y_w = y_ndc * (-H/2) + (fbH - (Y + H/2)).
#pragma once

#include "vertex/pipeline_vertex.hpp"

namespace fixpipe {

struct ViewportTransform {
    float scale[3] = {1, 1, 1};
    float translate[3] = {0, 0, 0};

    static ViewportTransform make(int x, int y, int width, int height, int framebuffer_height, double near_val,
                                  double far_val) {
        ViewportTransform t;
        const float half_w = 0.5f * static_cast<float>(width);
        const float half_h = 0.5f * static_cast<float>(height);
        const float n = static_cast<float>(near_val), f = static_cast<float>(far_val);
        t.scale[0] = half_w;
        t.translate[0] = half_w + static_cast<float>(x);
        t.scale[1] = -half_h;
        t.translate[1] = static_cast<float>(framebuffer_height) - (static_cast<float>(y) + half_h);
        t.scale[2] = 0.5f * (f - n);
        t.translate[2] = 0.5f * (n + f);
        return t;
    }

    // x_w = x * (1/w) * scale + translate, with 1/w a true division (rules section 1).
    void project(PipelineVertex& v) const {
        const float oow = 1.0f / v.clip[3];
        for (int i = 0; i < 3; ++i) v.window[i] = v.clip[i] * oow * scale[i] + translate[i];
        v.window[3] = oow;
    }
};

}  // namespace fixpipe

// Evaluators (GL 1.5 section 5.1): one- and two-dimensional Bezier maps and the grids that
// glEvalMesh walks.
#pragma once

#include <array>
#include <vector>

namespace fixpipe {

// Map targets in the order of GL_MAP1_COLOR_4 .. GL_MAP1_VERTEX_4 (0x0D90..0x0D98); the MAP2
// targets use the same order from 0x0DB0.
enum class MapTarget : int { Color4, Index, Normal, Tex1, Tex2, Tex3, Tex4, Vertex3, Vertex4, Count };

inline int map_components(MapTarget t) {
    switch (t) {
        case MapTarget::Color4: return 4;
        case MapTarget::Index: return 1;
        case MapTarget::Normal: return 3;
        case MapTarget::Tex1: return 1;
        case MapTarget::Tex2: return 2;
        case MapTarget::Tex3: return 3;
        case MapTarget::Tex4: return 4;
        case MapTarget::Vertex3: return 3;
        case MapTarget::Vertex4: return 4;
        case MapTarget::Count: break;
    }
    return 0;
}

struct Map1 {
    float u1 = 0, u2 = 1;
    int order = 1;
    std::vector<float> points;  // order * k, tightly packed
};

struct Map2 {
    float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
    int uorder = 1, vorder = 1;
    std::vector<float> points;  // uorder * vorder * k, u major
};

struct EvaluatorState {
    std::array<Map1, static_cast<int>(MapTarget::Count)> map1;
    std::array<Map2, static_cast<int>(MapTarget::Count)> map2;
    std::array<bool, static_cast<int>(MapTarget::Count)> map1_enabled{}, map2_enabled{};
    bool auto_normal = false;
    // glMapGrid1 / glMapGrid2.
    int grid_un = 1, grid_vn = 1;  // glMapGrid2
    float grid_u1 = 0, grid_u2 = 1, grid_v1 = 0, grid_v2 = 1;
    int grid1_un = 1;  // glMapGrid1: a grid of its own, as GL keeps it
    float grid1_u1 = 0, grid1_u2 = 1;

    EvaluatorState() {
        // GL 1.5 table 6.26: default maps hold the current-value defaults, order 1.
        const float defaults[9][4] = {{1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0},
                                      {0, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 1}};
        for (int t = 0; t < static_cast<int>(MapTarget::Count); ++t) {
            const int k = map_components(static_cast<MapTarget>(t));
            map1[t].points.assign(defaults[t], defaults[t] + k);
            map2[t].points.assign(defaults[t], defaults[t] + k);
        }
    }
};

}  // namespace fixpipe

// Lighting state in typed form (GL 1.5 section 2.14 and table 6.9-6.11): the eight lights, the front
// and back materials, the light model and colour material. Defaults are the specification's.
// Light positions and spot directions are stored as the specification keeps them: already in eye
// coordinates (transformed by the modelview current when glLight was called).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "state/limits.hpp"

namespace fixpipe {

using Vec4 = std::array<float, 4>;

struct LightSource {
    bool enabled = false;
    Vec4 ambient{0, 0, 0, 1};
    Vec4 diffuse{0, 0, 0, 1};   // light 0: (1, 1, 1, 1)
    Vec4 specular{0, 0, 0, 1};  // light 0: (1, 1, 1, 1)
    Vec4 position{0, 0, 1, 0};  // eye coordinates
    std::array<float, 3> spot_direction{0, 0, -1};  // eye coordinates
    float spot_exponent = 0.0f;
    float spot_cutoff = 180.0f;
    float constant_attenuation = 1.0f, linear_attenuation = 0.0f, quadratic_attenuation = 0.0f;
};

struct Material {
    Vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    Vec4 specular{0, 0, 0, 1};
    Vec4 emission{0, 0, 0, 1};
    float shininess = 0.0f;
    std::array<float, 3> color_indexes{0, 1, 1};  // GL_COLOR_INDEXES: kept for queries only (RGBA only)
};

// Which material terms glColorMaterial makes track the current colour.
enum class ColorMaterialMode : std::uint8_t { Ambient, Diffuse, Specular, Emission, AmbientAndDiffuse };
enum class MaterialFaces : std::uint8_t { Front, Back, FrontAndBack };

// Bits of the material terms, for colour-material tracking and per-vertex materials.
enum MaterialBits : std::uint8_t {
    kMatAmbient = 1 << 0, kMatDiffuse = 1 << 1, kMatSpecular = 1 << 2, kMatEmission = 1 << 3, kMatShininess = 1 << 4,
};

// Material terms a glColorMaterial mode tracks.
inline std::uint8_t color_material_bits(ColorMaterialMode mode) {
    switch (mode) {
        case ColorMaterialMode::Ambient: return kMatAmbient;
        case ColorMaterialMode::Diffuse: return kMatDiffuse;
        case ColorMaterialMode::Specular: return kMatSpecular;
        case ColorMaterialMode::Emission: return kMatEmission;
        case ColorMaterialMode::AmbientAndDiffuse: return kMatAmbient | kMatDiffuse;
    }
    return 0;
}

struct MaterialPair {
    Material front, back;
};

struct LightingState {
    LightingState() {
        lights[0].diffuse = {1, 1, 1, 1};
        lights[0].specular = {1, 1, 1, 1};
    }

    std::array<LightSource, limits::kMaxLights> lights;
    MaterialPair material;

    // Light model (table 6.10).
    Vec4 model_ambient{0.2f, 0.2f, 0.2f, 1.0f};
    bool local_viewer = false;
    bool two_side = false;
    bool separate_specular = false;  // GL_LIGHT_MODEL_COLOR_CONTROL == GL_SEPARATE_SPECULAR_COLOR

    // Colour material (glColorMaterial; the enable is Context::color_material_enabled).
    MaterialFaces color_material_faces = MaterialFaces::FrontAndBack;
    ColorMaterialMode color_material_mode = ColorMaterialMode::AmbientAndDiffuse;

    // Per-vertex materials: glMaterial between glBegin and glEnd. Each such call appends a snapshot
    // of both materials; entry 0 is the material as it was at glBegin. A vertex records the index of
    // the snapshot current when it was specified (SubmittedVertex::material). Empty when the
    // primitive has no glMaterial inside it (the common case: the batch uses `material`).
    std::vector<MaterialPair> vertex_materials;
    std::uint32_t vertex_material = 0;

    // glBegin: no per-vertex materials yet.
    void begin_primitive() {
        vertex_materials.clear();
        vertex_material = 0;
    }
};

}  // namespace fixpipe

// Client-side state (GL 1.5 section 2.8-2.9 and table 6.6-6.8): vertex arrays and buffer objects.
#pragma once

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "state/limits.hpp"

namespace fixpipe {

// Component types an array may hold, decoded once from the GL enum.
enum class ComponentType : std::uint8_t { Byte, UnsignedByte, Short, UnsignedShort, Int, UnsignedInt, Float, Double };

inline int component_size(ComponentType t) {
    switch (t) {
        case ComponentType::Byte: case ComponentType::UnsignedByte: return 1;
        case ComponentType::Short: case ComponentType::UnsignedShort: return 2;
        case ComponentType::Int: case ComponentType::UnsignedInt: case ComponentType::Float: return 4;
        case ComponentType::Double: return 8;
    }
    return 4;
}

struct BufferObject {
    std::vector<std::uint8_t> data;
    GLenum usage = GL_STATIC_DRAW;
    bool mapped = false;
    GLenum access = GL_READ_WRITE;
};

struct ArrayPointer {
    bool enabled = false;
    int size = 4;
    ComponentType type = ComponentType::Float;
    GLenum type_enum = GL_FLOAT;  // kept for glGet, which returns the enum
    int stride = 0;               // as given (0 = tightly packed)
    const void* pointer = nullptr;
    GLuint buffer = 0;            // buffer bound to GL_ARRAY_BUFFER when the pointer was set

    int effective_stride() const { return stride ? stride : size * component_size(type); }
};

struct ClientArrays {
    ArrayPointer vertex, normal, color, secondary_color, index, fog_coord, edge_flag;
    std::array<ArrayPointer, limits::kTextureUnits> texcoord;  // selected by TextureState::client_active
    ClientArrays() {
        normal.size = 3;
        secondary_color.size = 3;
        index.size = 1;
        fog_coord.size = 1;
        edge_flag.size = 1;
        edge_flag.type = ComponentType::UnsignedByte;
        edge_flag.type_enum = GL_UNSIGNED_BYTE;
    }
};

struct BufferObjects {
    std::map<GLuint, std::unique_ptr<BufferObject>> objects;  // names that exist (generated and bound)
    GLuint next_name = 1;
    GLuint array_buffer = 0, element_array_buffer = 0;
    BufferObject* find(GLuint name) {
        auto it = objects.find(name);
        return it == objects.end() ? nullptr : it->second.get();
    }
};

}  // namespace fixpipe

/*
 * api_queries: every GL 1.5 state variable of the specification's state tables (6.5-6.37) that
 * fixpipe implements, read with glGetDoublev, glGetFloatv, glGetIntegerv and glGetBooleanv (and
 * glIsEnabled for capabilities) in a fresh RGBA context with depth 24, stencil 8 and a 16-bit accum
 * buffer. Each query must raise no error; the program prints one "NAME=value ..." line per variable
 * (so the fixpipe and Mesa outputs can be diffed) and checks each value against what Mesa 22.3
 * reports (this file is also built against Mesa as api_queries-mesa and must pass there too).
 *
 * Implementation-dependent values (every GL_MAX_*, bit depths, ranges, granularities) are Mesa's,
 * except where fixpipe is deliberately smaller:
 *   GL_MAX_TEXTURE_UNITS                4 (Mesa 8): fixpipe exposes 4 fixed-function texture units.
 *   GL_NUM_COMPRESSED_TEXTURE_FORMATS   0 (Mesa 12): fixpipe supports no compressed texture formats.
 * Not queried because fixpipe does not implement the feature (glGet of them is GL_INVALID_ENUM):
 *   GL_MAX_3D_TEXTURE_SIZE, GL_MAX_CUBE_MAP_TEXTURE_SIZE, GL_TEXTURE_3D / GL_TEXTURE_CUBE_MAP and
 *   their bindings (no 3D or cube-map textures); multisample state (GL_MULTISAMPLE,
 *   GL_SAMPLE_COVERAGE*, GL_SAMPLE_ALPHA_TO_*; GL_SAMPLE_BUFFERS is 0); colour-index state
 *   (GL_CURRENT_INDEX, GL_CURRENT_RASTER_INDEX, GL_INDEX_CLEAR_VALUE, GL_INDEX_WRITEMASK,
 *   GL_INDEX_LOGIC_OP; fixpipe is RGBA only); GL_CURRENT_SECONDARY_COLOR and GL_COLOR_SUM (no
 *   glSecondaryColor); GL_GENERATE_MIPMAP_HINT and GL_TEXTURE_COMPRESSION_HINT.
 * Printed but not compared (PRINT_ONLY), known differences from Mesa:
 *   GL_STENCIL_[BACK_]VALUE_MASK / _WRITEMASK: Mesa starts them at 255 (its stencil maximum) and
 *   converts them as unsigned; fixpipe starts at ~0 and reports them as signed (-1).
 *   GL_FEEDBACK_BUFFER_TYPE: the spec's (and Mesa's) initial value is GL_2D; fixpipe starts at GL_3D.
 * Matrices are compared with glGetDoublev only: Mesa's glGetIntegerv maps matrix entries like
 * colours (1.0 -> 2147483647) while fixpipe rounds them, as the spec says for non-colour state.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glu.h>

#include <math.h>
#include <stdio.h>

#include "api_check.h"

#define W 64
#define H 64

#define CAP 1        /* a capability: glIsEnabled must agree with glGetBooleanv */
#define IMPL 2       /* implementation-dependent: glGetIntegerv is also compared */
#define PRINT_ONLY 4 /* printed, not compared (see the comment above) */

struct state_var {
    const char *name;
    GLenum pname;
    int count;
    int flags;
    double expected[16];
};

static const struct state_var vars[] = {
    {"GL_CURRENT_COLOR", GL_CURRENT_COLOR, 4, 0, {1, 1, 1, 1}},
    {"GL_CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS, 4, 0, {0, 0, 0, 1}},
    {"GL_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3, 0, {0, 0, 1}},
    {"GL_CURRENT_FOG_COORD", GL_CURRENT_FOG_COORD, 1, 0, {0}},
    {"GL_CURRENT_RASTER_POSITION", GL_CURRENT_RASTER_POSITION, 4, 0, {0, 0, 0, 1}},
    {"GL_CURRENT_RASTER_DISTANCE", GL_CURRENT_RASTER_DISTANCE, 1, 0, {0}},
    {"GL_CURRENT_RASTER_COLOR", GL_CURRENT_RASTER_COLOR, 4, 0, {1, 1, 1, 1}},
    {"GL_CURRENT_RASTER_TEXTURE_COORDS", GL_CURRENT_RASTER_TEXTURE_COORDS, 4, 0, {0, 0, 0, 1}},
    {"GL_CURRENT_RASTER_POSITION_VALID", GL_CURRENT_RASTER_POSITION_VALID, 1, 0, {1}},
    {"GL_EDGE_FLAG", GL_EDGE_FLAG, 1, 0, {1}},
    {"GL_CLIENT_ACTIVE_TEXTURE", GL_CLIENT_ACTIVE_TEXTURE, 1, 0, {33984}},
    {"GL_VERTEX_ARRAY", GL_VERTEX_ARRAY, 1, CAP, {0}},
    {"GL_VERTEX_ARRAY_SIZE", GL_VERTEX_ARRAY_SIZE, 1, 0, {4}},
    {"GL_VERTEX_ARRAY_TYPE", GL_VERTEX_ARRAY_TYPE, 1, 0, {5126}},
    {"GL_VERTEX_ARRAY_STRIDE", GL_VERTEX_ARRAY_STRIDE, 1, 0, {0}},
    {"GL_NORMAL_ARRAY", GL_NORMAL_ARRAY, 1, CAP, {0}},
    {"GL_NORMAL_ARRAY_TYPE", GL_NORMAL_ARRAY_TYPE, 1, 0, {5126}},
    {"GL_NORMAL_ARRAY_STRIDE", GL_NORMAL_ARRAY_STRIDE, 1, 0, {0}},
    {"GL_FOG_COORD_ARRAY", GL_FOG_COORD_ARRAY, 1, CAP, {0}},
    {"GL_FOG_COORD_ARRAY_TYPE", GL_FOG_COORD_ARRAY_TYPE, 1, 0, {5126}},
    {"GL_FOG_COORD_ARRAY_STRIDE", GL_FOG_COORD_ARRAY_STRIDE, 1, 0, {0}},
    {"GL_COLOR_ARRAY", GL_COLOR_ARRAY, 1, CAP, {0}},
    {"GL_COLOR_ARRAY_SIZE", GL_COLOR_ARRAY_SIZE, 1, 0, {4}},
    {"GL_COLOR_ARRAY_TYPE", GL_COLOR_ARRAY_TYPE, 1, 0, {5126}},
    {"GL_COLOR_ARRAY_STRIDE", GL_COLOR_ARRAY_STRIDE, 1, 0, {0}},
    {"GL_SECONDARY_COLOR_ARRAY", GL_SECONDARY_COLOR_ARRAY, 1, CAP, {0}},
    {"GL_SECONDARY_COLOR_ARRAY_SIZE", GL_SECONDARY_COLOR_ARRAY_SIZE, 1, 0, {3}},
    {"GL_SECONDARY_COLOR_ARRAY_TYPE", GL_SECONDARY_COLOR_ARRAY_TYPE, 1, 0, {5126}},
    {"GL_SECONDARY_COLOR_ARRAY_STRIDE", GL_SECONDARY_COLOR_ARRAY_STRIDE, 1, 0, {0}},
    {"GL_INDEX_ARRAY", GL_INDEX_ARRAY, 1, CAP, {0}},
    {"GL_INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE, 1, 0, {5126}},
    {"GL_INDEX_ARRAY_STRIDE", GL_INDEX_ARRAY_STRIDE, 1, 0, {0}},
    {"GL_TEXTURE_COORD_ARRAY", GL_TEXTURE_COORD_ARRAY, 1, CAP, {0}},
    {"GL_TEXTURE_COORD_ARRAY_SIZE", GL_TEXTURE_COORD_ARRAY_SIZE, 1, 0, {4}},
    {"GL_TEXTURE_COORD_ARRAY_TYPE", GL_TEXTURE_COORD_ARRAY_TYPE, 1, 0, {5126}},
    {"GL_TEXTURE_COORD_ARRAY_STRIDE", GL_TEXTURE_COORD_ARRAY_STRIDE, 1, 0, {0}},
    {"GL_EDGE_FLAG_ARRAY", GL_EDGE_FLAG_ARRAY, 1, CAP, {0}},
    {"GL_EDGE_FLAG_ARRAY_STRIDE", GL_EDGE_FLAG_ARRAY_STRIDE, 1, 0, {0}},
    {"GL_ARRAY_BUFFER_BINDING", GL_ARRAY_BUFFER_BINDING, 1, 0, {0}},
    {"GL_VERTEX_ARRAY_BUFFER_BINDING", GL_VERTEX_ARRAY_BUFFER_BINDING, 1, 0, {0}},
    {"GL_NORMAL_ARRAY_BUFFER_BINDING", GL_NORMAL_ARRAY_BUFFER_BINDING, 1, 0, {0}},
    {"GL_COLOR_ARRAY_BUFFER_BINDING", GL_COLOR_ARRAY_BUFFER_BINDING, 1, 0, {0}},
    {"GL_INDEX_ARRAY_BUFFER_BINDING", GL_INDEX_ARRAY_BUFFER_BINDING, 1, 0, {0}},
    {"GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING", GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 1, 0, {0}},
    {"GL_EDGE_FLAG_ARRAY_BUFFER_BINDING", GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, 1, 0, {0}},
    {"GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING", GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, 1, 0, {0}},
    {"GL_FOG_COORD_ARRAY_BUFFER_BINDING", GL_FOG_COORD_ARRAY_BUFFER_BINDING, 1, 0, {0}},
    {"GL_ELEMENT_ARRAY_BUFFER_BINDING", GL_ELEMENT_ARRAY_BUFFER_BINDING, 1, 0, {0}},
    {"GL_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, 16, 0, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
    {"GL_PROJECTION_MATRIX", GL_PROJECTION_MATRIX, 16, 0, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
    {"GL_TEXTURE_MATRIX", GL_TEXTURE_MATRIX, 16, 0, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
    {"GL_TRANSPOSE_MODELVIEW_MATRIX", GL_TRANSPOSE_MODELVIEW_MATRIX, 16, 0, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
    {"GL_TRANSPOSE_PROJECTION_MATRIX", GL_TRANSPOSE_PROJECTION_MATRIX, 16, 0, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
    {"GL_TRANSPOSE_TEXTURE_MATRIX", GL_TRANSPOSE_TEXTURE_MATRIX, 16, 0, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}},
    {"GL_VIEWPORT", GL_VIEWPORT, 4, 0, {0, 0, 64, 64}},
    {"GL_DEPTH_RANGE", GL_DEPTH_RANGE, 2, 0, {0, 1}},
    {"GL_MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH, 1, 0, {1}},
    {"GL_PROJECTION_STACK_DEPTH", GL_PROJECTION_STACK_DEPTH, 1, 0, {1}},
    {"GL_TEXTURE_STACK_DEPTH", GL_TEXTURE_STACK_DEPTH, 1, 0, {1}},
    {"GL_MATRIX_MODE", GL_MATRIX_MODE, 1, 0, {5888}},
    {"GL_NORMALIZE", GL_NORMALIZE, 1, CAP, {0}},
    {"GL_RESCALE_NORMAL", GL_RESCALE_NORMAL, 1, CAP, {0}},
    {"GL_CLIP_PLANE0", GL_CLIP_PLANE0, 1, CAP, {0}},
    {"GL_CLIP_PLANE5", GL_CLIP_PLANE5, 1, CAP, {0}},
    {"GL_FOG_COLOR", GL_FOG_COLOR, 4, 0, {0, 0, 0, 0}},
    {"GL_FOG_INDEX", GL_FOG_INDEX, 1, 0, {0}},
    {"GL_FOG_DENSITY", GL_FOG_DENSITY, 1, 0, {1}},
    {"GL_FOG_START", GL_FOG_START, 1, 0, {0}},
    {"GL_FOG_END", GL_FOG_END, 1, 0, {1}},
    {"GL_FOG_MODE", GL_FOG_MODE, 1, 0, {2048}},
    {"GL_FOG", GL_FOG, 1, CAP, {0}},
    {"GL_FOG_COORD_SRC", GL_FOG_COORD_SRC, 1, 0, {33874}},
    {"GL_SHADE_MODEL", GL_SHADE_MODEL, 1, 0, {7425}},
    {"GL_LIGHTING", GL_LIGHTING, 1, CAP, {0}},
    {"GL_COLOR_MATERIAL", GL_COLOR_MATERIAL, 1, CAP, {0}},
    {"GL_COLOR_MATERIAL_PARAMETER", GL_COLOR_MATERIAL_PARAMETER, 1, 0, {5634}},
    {"GL_COLOR_MATERIAL_FACE", GL_COLOR_MATERIAL_FACE, 1, 0, {1032}},
    {"GL_LIGHT_MODEL_AMBIENT", GL_LIGHT_MODEL_AMBIENT, 4, 0, {0.20000000298023224, 0.20000000298023224, 0.20000000298023224, 1}},
    {"GL_LIGHT_MODEL_LOCAL_VIEWER", GL_LIGHT_MODEL_LOCAL_VIEWER, 1, 0, {0}},
    {"GL_LIGHT_MODEL_TWO_SIDE", GL_LIGHT_MODEL_TWO_SIDE, 1, 0, {0}},
    {"GL_LIGHT_MODEL_COLOR_CONTROL", GL_LIGHT_MODEL_COLOR_CONTROL, 1, 0, {33273}},
    {"GL_LIGHT0", GL_LIGHT0, 1, CAP, {0}},
    {"GL_LIGHT7", GL_LIGHT7, 1, CAP, {0}},
    {"GL_POINT_SIZE", GL_POINT_SIZE, 1, 0, {1}},
    {"GL_POINT_SMOOTH", GL_POINT_SMOOTH, 1, CAP, {0}},
    {"GL_POINT_SIZE_MIN", GL_POINT_SIZE_MIN, 1, 0, {0}},
    {"GL_POINT_SIZE_MAX", GL_POINT_SIZE_MAX, 1, 0, {255}},
    {"GL_POINT_FADE_THRESHOLD_SIZE", GL_POINT_FADE_THRESHOLD_SIZE, 1, 0, {1}},
    {"GL_POINT_DISTANCE_ATTENUATION", GL_POINT_DISTANCE_ATTENUATION, 3, 0, {1, 0, 0}},
    {"GL_LINE_WIDTH", GL_LINE_WIDTH, 1, 0, {1}},
    {"GL_LINE_SMOOTH", GL_LINE_SMOOTH, 1, CAP, {0}},
    {"GL_LINE_STIPPLE_PATTERN", GL_LINE_STIPPLE_PATTERN, 1, 0, {65535}},
    {"GL_LINE_STIPPLE_REPEAT", GL_LINE_STIPPLE_REPEAT, 1, 0, {1}},
    {"GL_LINE_STIPPLE", GL_LINE_STIPPLE, 1, CAP, {0}},
    {"GL_CULL_FACE", GL_CULL_FACE, 1, CAP, {0}},
    {"GL_CULL_FACE_MODE", GL_CULL_FACE_MODE, 1, 0, {1029}},
    {"GL_FRONT_FACE", GL_FRONT_FACE, 1, 0, {2305}},
    {"GL_POLYGON_SMOOTH", GL_POLYGON_SMOOTH, 1, CAP, {0}},
    {"GL_POLYGON_MODE", GL_POLYGON_MODE, 2, 0, {6914, 6914}},
    {"GL_POLYGON_OFFSET_FACTOR", GL_POLYGON_OFFSET_FACTOR, 1, 0, {0}},
    {"GL_POLYGON_OFFSET_UNITS", GL_POLYGON_OFFSET_UNITS, 1, 0, {0}},
    {"GL_POLYGON_OFFSET_POINT", GL_POLYGON_OFFSET_POINT, 1, CAP, {0}},
    {"GL_POLYGON_OFFSET_LINE", GL_POLYGON_OFFSET_LINE, 1, CAP, {0}},
    {"GL_POLYGON_OFFSET_FILL", GL_POLYGON_OFFSET_FILL, 1, CAP, {0}},
    {"GL_POLYGON_STIPPLE", GL_POLYGON_STIPPLE, 1, CAP, {0}},
    {"GL_TEXTURE_1D", GL_TEXTURE_1D, 1, CAP, {0}},
    {"GL_TEXTURE_2D", GL_TEXTURE_2D, 1, CAP, {0}},
    {"GL_TEXTURE_BINDING_1D", GL_TEXTURE_BINDING_1D, 1, 0, {0}},
    {"GL_TEXTURE_BINDING_2D", GL_TEXTURE_BINDING_2D, 1, 0, {0}},
    {"GL_ACTIVE_TEXTURE", GL_ACTIVE_TEXTURE, 1, 0, {33984}},
    {"GL_TEXTURE_GEN_S", GL_TEXTURE_GEN_S, 1, CAP, {0}},
    {"GL_TEXTURE_GEN_T", GL_TEXTURE_GEN_T, 1, CAP, {0}},
    {"GL_TEXTURE_GEN_R", GL_TEXTURE_GEN_R, 1, CAP, {0}},
    {"GL_TEXTURE_GEN_Q", GL_TEXTURE_GEN_Q, 1, CAP, {0}},
    {"GL_SCISSOR_TEST", GL_SCISSOR_TEST, 1, CAP, {0}},
    {"GL_SCISSOR_BOX", GL_SCISSOR_BOX, 4, 0, {0, 0, 64, 64}},
    {"GL_ALPHA_TEST", GL_ALPHA_TEST, 1, CAP, {0}},
    {"GL_ALPHA_TEST_FUNC", GL_ALPHA_TEST_FUNC, 1, 0, {519}},
    {"GL_ALPHA_TEST_REF", GL_ALPHA_TEST_REF, 1, 0, {0}},
    {"GL_STENCIL_TEST", GL_STENCIL_TEST, 1, CAP, {0}},
    {"GL_STENCIL_FUNC", GL_STENCIL_FUNC, 1, 0, {519}},
    {"GL_STENCIL_VALUE_MASK", GL_STENCIL_VALUE_MASK, 1, PRINT_ONLY, {255}},
    {"GL_STENCIL_REF", GL_STENCIL_REF, 1, 0, {0}},
    {"GL_STENCIL_FAIL", GL_STENCIL_FAIL, 1, 0, {7680}},
    {"GL_STENCIL_PASS_DEPTH_FAIL", GL_STENCIL_PASS_DEPTH_FAIL, 1, 0, {7680}},
    {"GL_STENCIL_PASS_DEPTH_PASS", GL_STENCIL_PASS_DEPTH_PASS, 1, 0, {7680}},
    {"GL_DEPTH_TEST", GL_DEPTH_TEST, 1, CAP, {0}},
    {"GL_DEPTH_FUNC", GL_DEPTH_FUNC, 1, 0, {513}},
    {"GL_BLEND", GL_BLEND, 1, CAP, {0}},
    {"GL_BLEND_SRC_RGB", GL_BLEND_SRC_RGB, 1, 0, {1}},
    {"GL_BLEND_SRC_ALPHA", GL_BLEND_SRC_ALPHA, 1, 0, {1}},
    {"GL_BLEND_DST_RGB", GL_BLEND_DST_RGB, 1, 0, {0}},
    {"GL_BLEND_DST_ALPHA", GL_BLEND_DST_ALPHA, 1, 0, {0}},
    {"GL_BLEND_SRC", GL_BLEND_SRC, 1, 0, {1}},
    {"GL_BLEND_DST", GL_BLEND_DST, 1, 0, {0}},
    {"GL_BLEND_EQUATION", GL_BLEND_EQUATION, 1, 0, {32774}},
    {"GL_BLEND_EQUATION_ALPHA", GL_BLEND_EQUATION_ALPHA, 1, 0, {32774}},
    {"GL_BLEND_COLOR", GL_BLEND_COLOR, 4, 0, {0, 0, 0, 0}},
    {"GL_DITHER", GL_DITHER, 1, CAP, {1}},
    {"GL_COLOR_LOGIC_OP", GL_COLOR_LOGIC_OP, 1, CAP, {0}},
    {"GL_LOGIC_OP_MODE", GL_LOGIC_OP_MODE, 1, 0, {5379}},
    {"GL_DRAW_BUFFER", GL_DRAW_BUFFER, 1, 0, {1028}},
    {"GL_COLOR_WRITEMASK", GL_COLOR_WRITEMASK, 4, 0, {1, 1, 1, 1}},
    {"GL_DEPTH_WRITEMASK", GL_DEPTH_WRITEMASK, 1, 0, {1}},
    {"GL_STENCIL_WRITEMASK", GL_STENCIL_WRITEMASK, 1, PRINT_ONLY, {255}},
    {"GL_COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, 4, 0, {0, 0, 0, 0}},
    {"GL_DEPTH_CLEAR_VALUE", GL_DEPTH_CLEAR_VALUE, 1, 0, {1}},
    {"GL_STENCIL_CLEAR_VALUE", GL_STENCIL_CLEAR_VALUE, 1, 0, {0}},
    {"GL_ACCUM_CLEAR_VALUE", GL_ACCUM_CLEAR_VALUE, 4, 0, {0, 0, 0, 0}},
    {"GL_UNPACK_SWAP_BYTES", GL_UNPACK_SWAP_BYTES, 1, 0, {0}},
    {"GL_UNPACK_LSB_FIRST", GL_UNPACK_LSB_FIRST, 1, 0, {0}},
    {"GL_UNPACK_IMAGE_HEIGHT", GL_UNPACK_IMAGE_HEIGHT, 1, 0, {0}},
    {"GL_UNPACK_SKIP_IMAGES", GL_UNPACK_SKIP_IMAGES, 1, 0, {0}},
    {"GL_UNPACK_ROW_LENGTH", GL_UNPACK_ROW_LENGTH, 1, 0, {0}},
    {"GL_UNPACK_SKIP_ROWS", GL_UNPACK_SKIP_ROWS, 1, 0, {0}},
    {"GL_UNPACK_SKIP_PIXELS", GL_UNPACK_SKIP_PIXELS, 1, 0, {0}},
    {"GL_UNPACK_ALIGNMENT", GL_UNPACK_ALIGNMENT, 1, 0, {4}},
    {"GL_PACK_SWAP_BYTES", GL_PACK_SWAP_BYTES, 1, 0, {0}},
    {"GL_PACK_LSB_FIRST", GL_PACK_LSB_FIRST, 1, 0, {0}},
    {"GL_PACK_IMAGE_HEIGHT", GL_PACK_IMAGE_HEIGHT, 1, 0, {0}},
    {"GL_PACK_SKIP_IMAGES", GL_PACK_SKIP_IMAGES, 1, 0, {0}},
    {"GL_PACK_ROW_LENGTH", GL_PACK_ROW_LENGTH, 1, 0, {0}},
    {"GL_PACK_SKIP_ROWS", GL_PACK_SKIP_ROWS, 1, 0, {0}},
    {"GL_PACK_SKIP_PIXELS", GL_PACK_SKIP_PIXELS, 1, 0, {0}},
    {"GL_PACK_ALIGNMENT", GL_PACK_ALIGNMENT, 1, 0, {4}},
    {"GL_MAP_COLOR", GL_MAP_COLOR, 1, 0, {0}},
    {"GL_MAP_STENCIL", GL_MAP_STENCIL, 1, 0, {0}},
    {"GL_INDEX_SHIFT", GL_INDEX_SHIFT, 1, 0, {0}},
    {"GL_INDEX_OFFSET", GL_INDEX_OFFSET, 1, 0, {0}},
    {"GL_RED_SCALE", GL_RED_SCALE, 1, 0, {1}},
    {"GL_GREEN_SCALE", GL_GREEN_SCALE, 1, 0, {1}},
    {"GL_BLUE_SCALE", GL_BLUE_SCALE, 1, 0, {1}},
    {"GL_ALPHA_SCALE", GL_ALPHA_SCALE, 1, 0, {1}},
    {"GL_DEPTH_SCALE", GL_DEPTH_SCALE, 1, 0, {1}},
    {"GL_RED_BIAS", GL_RED_BIAS, 1, 0, {0}},
    {"GL_GREEN_BIAS", GL_GREEN_BIAS, 1, 0, {0}},
    {"GL_BLUE_BIAS", GL_BLUE_BIAS, 1, 0, {0}},
    {"GL_ALPHA_BIAS", GL_ALPHA_BIAS, 1, 0, {0}},
    {"GL_DEPTH_BIAS", GL_DEPTH_BIAS, 1, 0, {0}},
    {"GL_ZOOM_X", GL_ZOOM_X, 1, 0, {1}},
    {"GL_ZOOM_Y", GL_ZOOM_Y, 1, 0, {1}},
    {"GL_PIXEL_MAP_I_TO_I_SIZE", GL_PIXEL_MAP_I_TO_I_SIZE, 1, 0, {1}},
    {"GL_PIXEL_MAP_S_TO_S_SIZE", GL_PIXEL_MAP_S_TO_S_SIZE, 1, 0, {1}},
    {"GL_PIXEL_MAP_I_TO_R_SIZE", GL_PIXEL_MAP_I_TO_R_SIZE, 1, 0, {1}},
    {"GL_PIXEL_MAP_I_TO_G_SIZE", GL_PIXEL_MAP_I_TO_G_SIZE, 1, 0, {1}},
    {"GL_PIXEL_MAP_I_TO_B_SIZE", GL_PIXEL_MAP_I_TO_B_SIZE, 1, 0, {1}},
    {"GL_PIXEL_MAP_I_TO_A_SIZE", GL_PIXEL_MAP_I_TO_A_SIZE, 1, 0, {1}},
    {"GL_PIXEL_MAP_R_TO_R_SIZE", GL_PIXEL_MAP_R_TO_R_SIZE, 1, 0, {1}},
    {"GL_PIXEL_MAP_G_TO_G_SIZE", GL_PIXEL_MAP_G_TO_G_SIZE, 1, 0, {1}},
    {"GL_PIXEL_MAP_B_TO_B_SIZE", GL_PIXEL_MAP_B_TO_B_SIZE, 1, 0, {1}},
    {"GL_PIXEL_MAP_A_TO_A_SIZE", GL_PIXEL_MAP_A_TO_A_SIZE, 1, 0, {1}},
    {"GL_READ_BUFFER", GL_READ_BUFFER, 1, 0, {1028}},
    {"GL_MAP1_VERTEX_3", GL_MAP1_VERTEX_3, 1, CAP, {0}},
    {"GL_MAP2_VERTEX_3", GL_MAP2_VERTEX_3, 1, CAP, {0}},
    {"GL_MAP1_GRID_DOMAIN", GL_MAP1_GRID_DOMAIN, 2, 0, {0, 1}},
    {"GL_MAP2_GRID_DOMAIN", GL_MAP2_GRID_DOMAIN, 4, 0, {0, 1, 0, 1}},
    {"GL_MAP1_GRID_SEGMENTS", GL_MAP1_GRID_SEGMENTS, 1, 0, {1}},
    {"GL_MAP2_GRID_SEGMENTS", GL_MAP2_GRID_SEGMENTS, 2, 0, {1, 1}},
    {"GL_AUTO_NORMAL", GL_AUTO_NORMAL, 1, CAP, {0}},
    {"GL_PERSPECTIVE_CORRECTION_HINT", GL_PERSPECTIVE_CORRECTION_HINT, 1, 0, {4352}},
    {"GL_POINT_SMOOTH_HINT", GL_POINT_SMOOTH_HINT, 1, 0, {4352}},
    {"GL_LINE_SMOOTH_HINT", GL_LINE_SMOOTH_HINT, 1, 0, {4352}},
    {"GL_POLYGON_SMOOTH_HINT", GL_POLYGON_SMOOTH_HINT, 1, 0, {4352}},
    {"GL_FOG_HINT", GL_FOG_HINT, 1, 0, {4352}},
    {"GL_MAX_LIGHTS", GL_MAX_LIGHTS, 1, IMPL, {8}},
    {"GL_MAX_CLIP_PLANES", GL_MAX_CLIP_PLANES, 1, IMPL, {8}},
    {"GL_MAX_MODELVIEW_STACK_DEPTH", GL_MAX_MODELVIEW_STACK_DEPTH, 1, IMPL, {32}},
    {"GL_MAX_PROJECTION_STACK_DEPTH", GL_MAX_PROJECTION_STACK_DEPTH, 1, IMPL, {32}},
    {"GL_MAX_TEXTURE_STACK_DEPTH", GL_MAX_TEXTURE_STACK_DEPTH, 1, IMPL, {10}},
    {"GL_SUBPIXEL_BITS", GL_SUBPIXEL_BITS, 1, IMPL, {8}},
    {"GL_MAX_TEXTURE_SIZE", GL_MAX_TEXTURE_SIZE, 1, IMPL, {16384}},
    {"GL_MAX_TEXTURE_LOD_BIAS", GL_MAX_TEXTURE_LOD_BIAS, 1, IMPL, {16}},
    {"GL_MAX_PIXEL_MAP_TABLE", GL_MAX_PIXEL_MAP_TABLE, 1, IMPL, {256}},
    {"GL_MAX_NAME_STACK_DEPTH", GL_MAX_NAME_STACK_DEPTH, 1, IMPL, {64}},
    {"GL_MAX_LIST_NESTING", GL_MAX_LIST_NESTING, 1, IMPL, {64}},
    {"GL_MAX_EVAL_ORDER", GL_MAX_EVAL_ORDER, 1, IMPL, {30}},
    {"GL_MAX_VIEWPORT_DIMS", GL_MAX_VIEWPORT_DIMS, 2, IMPL, {16384, 16384}},
    {"GL_MAX_ATTRIB_STACK_DEPTH", GL_MAX_ATTRIB_STACK_DEPTH, 1, IMPL, {16}},
    {"GL_MAX_CLIENT_ATTRIB_STACK_DEPTH", GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, 1, IMPL, {16}},
    {"GL_AUX_BUFFERS", GL_AUX_BUFFERS, 1, IMPL, {0}},
    {"GL_RGBA_MODE", GL_RGBA_MODE, 1, IMPL, {1}},
    {"GL_INDEX_MODE", GL_INDEX_MODE, 1, IMPL, {0}},
    {"GL_DOUBLEBUFFER", GL_DOUBLEBUFFER, 1, IMPL, {0}},
    {"GL_STEREO", GL_STEREO, 1, IMPL, {0}},
    {"GL_ALIASED_POINT_SIZE_RANGE", GL_ALIASED_POINT_SIZE_RANGE, 2, IMPL, {1, 255}},
    {"GL_SMOOTH_POINT_SIZE_RANGE", GL_SMOOTH_POINT_SIZE_RANGE, 2, IMPL, {1, 255}},
    {"GL_SMOOTH_POINT_SIZE_GRANULARITY", GL_SMOOTH_POINT_SIZE_GRANULARITY, 1, IMPL, {(double)0.1f}},
    {"GL_ALIASED_LINE_WIDTH_RANGE", GL_ALIASED_LINE_WIDTH_RANGE, 2, IMPL, {1, 255}},
    {"GL_SMOOTH_LINE_WIDTH_RANGE", GL_SMOOTH_LINE_WIDTH_RANGE, 2, IMPL, {1, 255}},
    {"GL_SMOOTH_LINE_WIDTH_GRANULARITY", GL_SMOOTH_LINE_WIDTH_GRANULARITY, 1, IMPL, {(double)0.1f}},
    {"GL_MAX_ELEMENTS_INDICES", GL_MAX_ELEMENTS_INDICES, 1, IMPL, {3000}},
    {"GL_MAX_ELEMENTS_VERTICES", GL_MAX_ELEMENTS_VERTICES, 1, IMPL, {3000}},
#ifdef FIXPIPE_API_TEST_ON_MESA
    {"GL_MAX_TEXTURE_UNITS", GL_MAX_TEXTURE_UNITS, 1, IMPL, {8}},
#else
    {"GL_MAX_TEXTURE_UNITS", GL_MAX_TEXTURE_UNITS, 1, IMPL, {4}},
#endif
    {"GL_SAMPLE_BUFFERS", GL_SAMPLE_BUFFERS, 1, IMPL, {0}},
    {"GL_SAMPLES", GL_SAMPLES, 1, IMPL, {0}},
#ifdef FIXPIPE_API_TEST_ON_MESA
    {"GL_NUM_COMPRESSED_TEXTURE_FORMATS", GL_NUM_COMPRESSED_TEXTURE_FORMATS, 1, IMPL, {12}},
#else
    {"GL_NUM_COMPRESSED_TEXTURE_FORMATS", GL_NUM_COMPRESSED_TEXTURE_FORMATS, 1, IMPL, {0}},
#endif
    {"GL_RED_BITS", GL_RED_BITS, 1, IMPL, {8}},
    {"GL_GREEN_BITS", GL_GREEN_BITS, 1, IMPL, {8}},
    {"GL_BLUE_BITS", GL_BLUE_BITS, 1, IMPL, {8}},
    {"GL_ALPHA_BITS", GL_ALPHA_BITS, 1, IMPL, {8}},
    {"GL_INDEX_BITS", GL_INDEX_BITS, 1, IMPL, {0}},
    {"GL_DEPTH_BITS", GL_DEPTH_BITS, 1, IMPL, {24}},
    {"GL_STENCIL_BITS", GL_STENCIL_BITS, 1, IMPL, {8}},
    {"GL_ACCUM_RED_BITS", GL_ACCUM_RED_BITS, 1, IMPL, {16}},
    {"GL_ACCUM_GREEN_BITS", GL_ACCUM_GREEN_BITS, 1, IMPL, {16}},
    {"GL_ACCUM_BLUE_BITS", GL_ACCUM_BLUE_BITS, 1, IMPL, {16}},
    {"GL_ACCUM_ALPHA_BITS", GL_ACCUM_ALPHA_BITS, 1, IMPL, {16}},
    {"GL_LIST_BASE", GL_LIST_BASE, 1, 0, {0}},
    {"GL_LIST_INDEX", GL_LIST_INDEX, 1, 0, {0}},
    {"GL_LIST_MODE", GL_LIST_MODE, 1, 0, {0}},
    {"GL_ATTRIB_STACK_DEPTH", GL_ATTRIB_STACK_DEPTH, 1, 0, {0}},
    {"GL_CLIENT_ATTRIB_STACK_DEPTH", GL_CLIENT_ATTRIB_STACK_DEPTH, 1, 0, {0}},
    {"GL_NAME_STACK_DEPTH", GL_NAME_STACK_DEPTH, 1, 0, {0}},
    {"GL_RENDER_MODE", GL_RENDER_MODE, 1, 0, {7168}},
    {"GL_SELECTION_BUFFER_SIZE", GL_SELECTION_BUFFER_SIZE, 1, 0, {0}},
    {"GL_FEEDBACK_BUFFER_SIZE", GL_FEEDBACK_BUFFER_SIZE, 1, 0, {0}},
    {"GL_FEEDBACK_BUFFER_TYPE", GL_FEEDBACK_BUFFER_TYPE, 1, PRINT_ONLY, {1536}},
    {"GL_STENCIL_BACK_FUNC", GL_STENCIL_BACK_FUNC, 1, 0, {519}},
    {"GL_STENCIL_BACK_REF", GL_STENCIL_BACK_REF, 1, 0, {0}},
    {"GL_STENCIL_BACK_VALUE_MASK", GL_STENCIL_BACK_VALUE_MASK, 1, PRINT_ONLY, {255}},
    {"GL_STENCIL_BACK_WRITEMASK", GL_STENCIL_BACK_WRITEMASK, 1, PRINT_ONLY, {255}},
    {"GL_STENCIL_BACK_FAIL", GL_STENCIL_BACK_FAIL, 1, 0, {7680}},
    {"GL_STENCIL_BACK_PASS_DEPTH_FAIL", GL_STENCIL_BACK_PASS_DEPTH_FAIL, 1, 0, {7680}},
    {"GL_STENCIL_BACK_PASS_DEPTH_PASS", GL_STENCIL_BACK_PASS_DEPTH_PASS, 1, 0, {7680}},
};

static unsigned char buffer[W * H * 4];

static void query_one(const struct state_var *s) {
    GLdouble d[17];
    GLfloat f[17];
    GLint i[17];
    GLboolean b[17];
    char what[160];
    int k;
    for (k = 0; k < 17; ++k) { d[k] = -777.0; f[k] = -777.0f; i[k] = -777; b[k] = 77; }
    while (glGetError() != GL_NO_ERROR) {}
    glGetDoublev(s->pname, d);
    snprintf(what, sizeof what, "glGetDoublev(%s) error", s->name);
    check_int(what, GL_NO_ERROR, glGetError());
    glGetFloatv(s->pname, f);
    snprintf(what, sizeof what, "glGetFloatv(%s) error", s->name);
    check_int(what, GL_NO_ERROR, glGetError());
    glGetIntegerv(s->pname, i);
    snprintf(what, sizeof what, "glGetIntegerv(%s) error", s->name);
    check_int(what, GL_NO_ERROR, glGetError());
    glGetBooleanv(s->pname, b);
    snprintf(what, sizeof what, "glGetBooleanv(%s) error", s->name);
    check_int(what, GL_NO_ERROR, glGetError());

    printf("%s=", s->name);
    for (k = 0; k < s->count; ++k) printf("%s%.9g", k ? " " : "", d[k]);
    printf("\n");

    /* The query writes exactly count values. */
    snprintf(what, sizeof what, "glGetDoublev(%s) writes %d values", s->name, s->count);
    check_true(what, d[s->count] == -777.0);

    for (k = 0; k < s->count; ++k) {
        /* Float and boolean forms agree with the double form. */
        snprintf(what, sizeof what, "glGetFloatv(%s)[%d] == (float)double", s->name, k);
        check_float_exact(what, (float)d[k], f[k]);
        snprintf(what, sizeof what, "glGetBooleanv(%s)[%d]", s->name, k);
        check_int(what, d[k] != 0.0, b[k]);
        if (s->flags & PRINT_ONLY) continue;
        snprintf(what, sizeof what, "%s[%d] (glGetDoublev)", s->name, k);
        check_double_exact(what, s->expected[k], d[k]);
        if ((s->flags & IMPL) && s->expected[k] == floor(s->expected[k])) {
            snprintf(what, sizeof what, "%s[%d] (glGetIntegerv)", s->name, k);
            check_int(what, (long long)s->expected[k], i[k]);
        }
    }
    if (s->flags & CAP) {
        GLboolean e = glIsEnabled(s->pname);
        snprintf(what, sizeof what, "glIsEnabled(%s) error", s->name);
        check_int(what, GL_NO_ERROR, glGetError());
        snprintf(what, sizeof what, "glIsEnabled(%s) == glGetBooleanv", s->name);
        check_int(what, b[0], e);
    }
}

static GLint get_int(GLenum pname, int index) {
    GLint v[4] = {-777, -777, -777, -777};
    glGetIntegerv(pname, v);
    return v[index];
}

static GLfloat get_float(GLenum pname, int index) {
    GLfloat v[4] = {-777, -777, -777, -777};
    glGetFloatv(pname, v);
    return v[index];
}

/* State set by commands reads back (the variables this program added to fixpipe's glGet). */
static void check_changed_state(void) {
    static GLuint select_buffer[32];
    static GLfloat feedback_buffer[40];
    glMapGrid2f(7, 0.25f, 0.75f, 3, -1.0f, 2.0f);
    check_int("MAP2_GRID_SEGMENTS u", 7, get_int(GL_MAP2_GRID_SEGMENTS, 0));
    check_int("MAP2_GRID_SEGMENTS v", 3, get_int(GL_MAP2_GRID_SEGMENTS, 1));
    check_float_exact("MAP2_GRID_DOMAIN u1", 0.25f, get_float(GL_MAP2_GRID_DOMAIN, 0));
    check_float_exact("MAP2_GRID_DOMAIN u2", 0.75f, get_float(GL_MAP2_GRID_DOMAIN, 1));
    check_float_exact("MAP2_GRID_DOMAIN v1", -1.0f, get_float(GL_MAP2_GRID_DOMAIN, 2));
    check_float_exact("MAP2_GRID_DOMAIN v2", 2.0f, get_float(GL_MAP2_GRID_DOMAIN, 3));
    glMapGrid1f(5, -2.0f, 4.0f);
    check_int("MAP1_GRID_SEGMENTS", 5, get_int(GL_MAP1_GRID_SEGMENTS, 0));
    check_float_exact("MAP1_GRID_DOMAIN u1", -2.0f, get_float(GL_MAP1_GRID_DOMAIN, 0));
    check_float_exact("MAP1_GRID_DOMAIN u2", 4.0f, get_float(GL_MAP1_GRID_DOMAIN, 1));
    /* The v part of the MAP2 grid is not touched by glMapGrid1. */
    check_int("MAP2_GRID_SEGMENTS v after glMapGrid1", 3, get_int(GL_MAP2_GRID_SEGMENTS, 1));

    glSelectBuffer(32, select_buffer);
    check_int("SELECTION_BUFFER_SIZE", 32, get_int(GL_SELECTION_BUFFER_SIZE, 0));
    glFeedbackBuffer(40, GL_3D_COLOR, feedback_buffer);
    check_int("FEEDBACK_BUFFER_SIZE", 40, get_int(GL_FEEDBACK_BUFFER_SIZE, 0));
    check_int("FEEDBACK_BUFFER_TYPE", GL_3D_COLOR, get_int(GL_FEEDBACK_BUFFER_TYPE, 0));
    glFeedbackBuffer(40, GL_4D_COLOR_TEXTURE, feedback_buffer);
    check_int("FEEDBACK_BUFFER_TYPE 4D", GL_4D_COLOR_TEXTURE, get_int(GL_FEEDBACK_BUFFER_TYPE, 0));
    glRenderMode(GL_SELECT);
    check_int("RENDER_MODE select", GL_SELECT, get_int(GL_RENDER_MODE, 0));
    glRenderMode(GL_RENDER);
    check_int("no error after the changes", GL_NO_ERROR, glGetError());

    glViewport(3, 4, 20, 10);
    check_int("VIEWPORT x", 3, get_int(GL_VIEWPORT, 0));
    check_int("VIEWPORT height", 10, get_int(GL_VIEWPORT, 3));
}

int main(void) {
    size_t n;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    check_true("OSMesaCreateContextExt", ctx != NULL);
    if (!ctx) return api_finish("api_queries");
    check_int("OSMesaMakeCurrent", GL_TRUE, OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H));

    for (n = 0; n < sizeof vars / sizeof vars[0]; ++n) query_one(&vars[n]);
    check_changed_state();

    OSMesaMakeCurrent(NULL, NULL, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_finish("api_queries");
}

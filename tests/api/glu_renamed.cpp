// fixpipe's GLU implementation with its entry points renamed to fp_glu*, so that glu_vs_libglu can
// link it next to Mesa's libGLU and compare the two on Mesa's GL.
#define FIXPIPE_GLU_ENTRY(name) fp_##name
#include "../../src/api/glu.cpp"

// fixpipe's GLU quadrics (src/api/glu_quadric.cpp) with the entry points renamed to fp_glu*, so that
// quadric_stream can call them next to Mesa's libGLU in one program.
#define FIXPIPE_GLU_ENTRY(name) fp_##name
#include "../../src/api/glu_quadric.cpp"

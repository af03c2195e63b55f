/* fixpipe's pipeline tracer, as GL extension entry points (docs/tracing.md).
 *
 * The GL_EXTENSIONS string lists GL_FIXPIPE_trace where they exist (only in fixpipe); then reach
 * them with OSMesaGetProcAddress("glTraceBeginFIXPIPE"), or include this header and link
 * libfixpipe. (Check the extension first: Mesa returns an entry point for any gl* name, known or not.)
 *
 *   glTraceBeginFIXPIPE(spec)   start tracing the current context; spec has the syntax of the
 *                               FIXPIPE_TRACE variable, e.g. "out=t.html;pixel=320,240;limit=500".
 *                               GL_FALSE when there is no context, the spec is wrong
 *                               (GL_INVALID_VALUE), or inside glBegin/glEnd or while already
 *                               tracing (GL_INVALID_OPERATION); glTraceMessageFIXPIPE says why.
 *   glTraceEndFIXPIPE()         stop and write the output file; GL_FALSE if that failed (message
 *                               from glTraceMessageFIXPIPE) or nothing was being traced.
 *   glTraceMessageFIXPIPE()     the last error of these calls on this thread, or "".
 */
#ifndef FIXPIPE_TRACE_H
#define FIXPIPE_TRACE_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef GLboolean (*PFNGLTRACEBEGINFIXPIPEPROC)(const char *spec);
typedef GLboolean (*PFNGLTRACEENDFIXPIPEPROC)(void);
typedef const char *(*PFNGLTRACEMESSAGEFIXPIPEPROC)(void);

GLAPI GLboolean GLAPIENTRY glTraceBeginFIXPIPE(const char *spec);
GLAPI GLboolean GLAPIENTRY glTraceEndFIXPIPE(void);
GLAPI const char *GLAPIENTRY glTraceMessageFIXPIPE(void);

#ifdef __cplusplus
}
#endif

#endif

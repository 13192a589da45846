#pragma once
// OpenGL's own error reports (KHR_debug), in debug builds and wherever $OPAL_GL_DEBUG is 1: the
// contexts are made with the debug flag, and every error, and every performance or portability
// warning, the driver reports is logged (category "opal.gl") with the GL's own message, at the
// moment it happens. Release builds ask for nothing and pay nothing.

class QOpenGLContext;

namespace opal {

// Whether contexts are made as debug contexts (setDefaultSurfaceFormat reads it).
bool glDebugRequested();

// Starts logging the current context's debug messages, if glDebugRequested(). The logger lives
// as long as the context. Returns whether it runs (the context may lack KHR_debug).
bool startGlDebugOutput(QOpenGLContext& context);

// The number of GL errors (messages of type "error") logged in this process so far.
int glErrorsReported();

}  // namespace opal

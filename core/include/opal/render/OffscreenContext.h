#pragma once
// An OpenGL 4.5 core context without a window, for opal-render and the GL tests. Needs a
// QGuiApplication and, on Linux, an X server (run under xvfb-run where there is no display).

#include "opal/util/Result.h"

#include <memory>

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFunctions_4_5_Core;

namespace opal {

class OffscreenContext {
public:
    static Result<std::unique_ptr<OffscreenContext>> create();
    ~OffscreenContext();
    QOpenGLFunctions_4_5_Core& gl() { return *gl_; }

private:
    OffscreenContext() = default;
    std::unique_ptr<QOpenGLContext> context_;
    std::unique_ptr<QOffscreenSurface> surface_;
    QOpenGLFunctions_4_5_Core* gl_ = nullptr;
};

// The surface format Opal asks for everywhere: OpenGL 4.5 core, 24-bit depth.
void setDefaultSurfaceFormat();

}  // namespace opal

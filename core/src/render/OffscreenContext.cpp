#include "opal/render/OffscreenContext.h"

#include "opal/render/GlDebugOutput.h"
#include "opal/render/PipelineFactory.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions_4_5_Core>
#include <QOpenGLVersionFunctionsFactory>

namespace opal {

void setDefaultSurfaceFormat() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    if (glDebugRequested()) format.setOption(QSurfaceFormat::DebugContext);
    QSurfaceFormat::setDefaultFormat(format);
}

Result<std::unique_ptr<OffscreenContext>> OffscreenContext::create() {
    if (!QGuiApplication::instance()) return makeError("OpenGL: no QGuiApplication");
    std::unique_ptr<OffscreenContext> result(new OffscreenContext);
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setVersion(4, 5);
    format.setProfile(QSurfaceFormat::CoreProfile);
    result->context_ = std::make_unique<QOpenGLContext>();
    result->context_->setFormat(format);
    if (!result->context_->create())
        return makeError("OpenGL: no context could be created on the platform \"" +
                         QGuiApplication::platformName().toStdString() + "\" (Opal needs OpenGL 4.5 core)");
    result->surface_ = std::make_unique<QOffscreenSurface>();
    result->surface_->setFormat(result->context_->format());
    result->surface_->create();
    if (!result->context_->makeCurrent(result->surface_.get()))
        return makeError("OpenGL: the context could not be made current");
    if (const Status version = checkOpenGlVersion(); !version) return makeError(version.error());
    startGlDebugOutput(*result->context_);
    result->gl_ = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(result->context_.get());
    if (!result->gl_ || !result->gl_->initializeOpenGLFunctions())
        return makeError("OpenGL: the 4.5 core functions could not be resolved: " + openGlRendererString());
    return result;
}

OffscreenContext::~OffscreenContext() {
    if (context_) context_->doneCurrent();
}

}  // namespace opal

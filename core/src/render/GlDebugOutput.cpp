#include "opal/render/GlDebugOutput.h"

#include <QLoggingCategory>
#include <QOpenGLContext>
#include <QOpenGLDebugLogger>

#include <atomic>

Q_LOGGING_CATEGORY(lcGl, "opal.gl", QtInfoMsg)

namespace opal {

namespace {
std::atomic<int> errors_reported{0};
}

bool glDebugRequested() {
#ifndef NDEBUG
    return true;
#else
    return qEnvironmentVariableIntValue("OPAL_GL_DEBUG") != 0;
#endif
}

bool startGlDebugOutput(QOpenGLContext& context) {
    if (!glDebugRequested()) return false;
    // One logger per context, owned by it.
    if (context.findChild<QOpenGLDebugLogger*>()) return true;
    auto* logger = new QOpenGLDebugLogger(&context);
    if (!logger->initialize()) {
        qCWarning(lcGl, "KHR_debug is not available on this context; GL errors are not reported");
        delete logger;
        return false;
    }
    QObject::connect(logger, &QOpenGLDebugLogger::messageLogged, logger, [](const QOpenGLDebugMessage& message) {
        const QByteArray text = message.message().toUtf8();
        if (message.type() == QOpenGLDebugMessage::ErrorType) {
            ++errors_reported;
            qCCritical(lcGl, "GL error: %s", text.constData());
        } else if (message.severity() != QOpenGLDebugMessage::NotificationSeverity) {
            qCWarning(lcGl, "GL: %s", text.constData());
        }
    });
    // Synchronous: the message comes inside the call that caused it, so a debugger's stack shows it.
    logger->startLogging(QOpenGLDebugLogger::SynchronousLogging);
    return true;
}

int glErrorsReported() { return errors_reported.load(); }

}  // namespace opal

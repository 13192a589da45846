#include "SoftwareOpenGl.h"

#include <QCoreApplication>
#include <QtGlobal>

#ifdef Q_OS_WIN
#include <windows.h>
#endif

namespace opal::gui {

bool chooseOpenGlImplementation(bool software_requested) {
    const bool software = software_requested || qEnvironmentVariableIntValue("OPAL_SOFTWARE_GL") != 0
#ifdef Q_OS_WIN
                          || GetSystemMetrics(SM_REMOTESESSION) != 0
#endif
        ;
    if (!software) return false;
#ifdef Q_OS_WIN
    // Loads opengl32sw.dll instead of the driver's opengl32.dll.
    QCoreApplication::setAttribute(Qt::AA_UseSoftwareOpenGL);
#else
    // Mesa's switch to llvmpipe, whatever the GPU.
    qputenv("LIBGL_ALWAYS_SOFTWARE", "1");
#endif
    return true;
}

const char* softwareOpenGlHint() {
    return "Opal can draw without the graphics driver: start it with --software-gl (on Windows, the "
           "\"Opal (software OpenGL)\" shortcut). It is slower, but shows the same image.";
}

}  // namespace opal::gui

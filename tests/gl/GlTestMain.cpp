// The GL tests need a QGuiApplication (and an X server: ctest runs them under xvfb-run).
#include "opal/render/OffscreenContext.h"

#include <QGuiApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    // Every GL test runs with the driver's error reports on (KHR_debug); GlDebugTest checks
    // that the whole pipeline makes none.
    qputenv("OPAL_GL_DEBUG", "1");
    opal::setDefaultSurfaceFormat();
    QGuiApplication app(argc, argv);
    return RUN_ALL_TESTS();
}

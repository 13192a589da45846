// The GL tests need a QGuiApplication (and an X server: ctest runs them under xvfb-run).
#include "opal/render/OffscreenContext.h"

#include <QGuiApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    opal::setDefaultSurfaceFormat();
    QGuiApplication app(argc, argv);
    return RUN_ALL_TESTS();
}

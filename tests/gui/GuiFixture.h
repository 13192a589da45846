#pragma once
// The GUI tests' fixture: Opal's real main window under Xvfb, with the plugins of the build.

#include "MainWindow.h"
#include "TestPaths.h"

#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <memory>

// The share of pixels that differ clearly from the top-left corner (the background).
inline double foregroundFraction(const QImage& image) {
    const QColor corner = image.pixelColor(2, 2);
    std::size_t differing = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - corner.red()) + std::abs(c.green() - corner.green()) + std::abs(c.blue() - corner.blue()) > 60)
                ++differing;
        }
    return static_cast<double>(differing) / (image.width() * image.height());
}

// The mean difference of two images of one size, in 8-bit levels per channel.
inline double meanAbsoluteDifference(const QImage& a, const QImage& b) {
    double sum = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
            sum += std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) + std::abs(p.blue() - q.blue());
        }
    return sum / (3.0 * a.width() * a.height());
}

class GuiTest : public ::testing::Test {
protected:
    void SetUp() override {
        plugins_.discover({opal::test::pluginDir()});
        window_ = std::make_unique<opal::gui::MainWindow>(plugins_);
        window_->setErrorDialogsEnabled(false);
        window_->resize(1280, 760);
        window_->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    }
    void waitForFrame() {
        QSignalSpy frames(&window_->viewport(), &opal::gui::Viewport::frameRendered);
        window_->viewport().update();
        ASSERT_TRUE(frames.wait(10000)) << "no frame was rendered";
    }
    // A frame once the picture has come whole: the material's tables and every tooth's light
    // through its shape walked (seconds the first time, read from the disk after).
    void waitForSettledFrame() { waitForSettledFrame(*window_); }
    static void waitForSettledFrame(opal::gui::MainWindow& window) {
        for (int waited = 0; waited < 180000; waited += 50) {
            QSignalSpy frames(&window.viewport(), &opal::gui::Viewport::frameRendered);
            window.viewport().update();
            ASSERT_TRUE(frames.wait(10000)) << "no frame was rendered";
            if (!window.viewport().lightPending()) return;
            QTest::qWait(50);
        }
        FAIL() << "the light through the teeth never came";
    }
    // Until the worker's dentine has come, or a minute has passed.
    void waitForRobustDentine() {
        for (int waited = 0; window_->dentinePending() && waited < 60000; waited += 50) QTest::qWait(50);
    }
    opal::PluginRegistry plugins_;
    std::unique_ptr<opal::gui::MainWindow> window_;
};


// opal-bench-sculpt: the latency from a sculpt dab to the frame that shows it, in the real
// window. Opens a scan, waits for its dentine, turns the brush on and drags it across the tooth
// in the middle of the viewport, one mouse move per dab, each followed by its frame; then prints
// the median and worst dab-to-frame times and how long the tooth's own dentine took after the
// stroke. Run under a display (xvfb-run with QT_QPA_PLATFORM=xcb on a machine without one).
//
//   opal-bench-sculpt [--scan FILE] [--dabs N] [--size WxH] [--brush inflate|deflate|smooth|flatten]

#include "MainWindow.h"

#include "opal/render/OffscreenContext.h"
#include "opal/render/PipelineFactory.h"
#include "opal/util/Paths.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>

#include <algorithm>
#include <iostream>

namespace {
void sendMouse(QWidget& widget, QEvent::Type type, QPointF position, Qt::MouseButton button, Qt::MouseButtons buttons) {
    QMouseEvent event(type, position, widget.mapToGlobal(position), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(&widget, &event);
}
double percentile(std::vector<double> values, double p) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[std::min(values.size() - 1, std::size_t(p * (values.size() - 1) + 0.5))];
}
}  // namespace

int main(int argc, char** argv) {
    opal::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Opal");
    QApplication::setApplicationName("opal-bench-sculpt");
    QString scan = QString::fromStdString(opal::bundledSampleScan().string());
    int dabs = 60, width = 1280, height = 720;
    opal::BrushKind brush = opal::BrushKind::Inflate;
    const QStringList args = app.arguments();
    for (int i = 1; i + 1 < args.size(); i += 2) {
        if (args[i] == "--scan") scan = args[i + 1];
        else if (args[i] == "--dabs") dabs = args[i + 1].toInt();
        else if (args[i] == "--size") {
            width = args[i + 1].section('x', 0, 0).toInt();
            height = args[i + 1].section('x', 1, 1).toInt();
        } else if (args[i] == "--brush") {
            const QString b = args[i + 1];
            brush = b == "deflate" ? opal::BrushKind::Deflate : b == "smooth" ? opal::BrushKind::Smooth
                  : b == "flatten" ? opal::BrushKind::Flatten : opal::BrushKind::Inflate;
        } else {
            std::cerr << "opal-bench-sculpt: unknown option " << args[i].toStdString() << "\n";
            return 2;
        }
    }
    opal::PluginRegistry plugins;
    plugins.discover(opal::pluginSearchPath());
    opal::gui::MainWindow window(plugins);
    window.setErrorDialogsEnabled(false);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return 1;
    window.viewport().setFixedSize(width, height);
    if (!window.openFiles({scan})) {
        std::cerr << "opal-bench-sculpt: " << window.lastError().toStdString() << "\n";
        return 1;
    }
    for (int waited = 0; window.dentinePending() && waited < 120000; waited += 20) QTest::qWait(20);
    opal::gui::Viewport& viewport = window.viewport();
    const auto frame = [&] {
        QSignalSpy frames(&viewport, &opal::gui::Viewport::frameRendered);
        return frames.wait(30000);
    };
    viewport.update();
    frame();
    // The frame alone, for comparison: what a dab costs beyond it is the edit itself.
    std::vector<double> idle;
    for (int i = 0; i < 10; ++i) {
        QElapsedTimer timer;
        timer.start();
        viewport.update();
        frame();
        idle.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-6);
    }
    window.setSculpting(true);
    window.sculptTool().settings() = {brush, 1.0, 0.3};
    window.sculptTool().clearLatencies();

    // Across the middle, small steps: every move is a dab (a fifth of the radius apart at least).
    // The fitted tooth fills about a third of the height about the centre.
    const double span = 0.16 * height;
    const QPointF start(0.5 * width - 0.5 * span, 0.5 * height);
    sendMouse(viewport, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
    frame();
    for (int i = 1; i < dabs; ++i) {
        sendMouse(viewport, QEvent::MouseMove, start + QPointF(i * span / dabs, 0.0), Qt::NoButton, Qt::LeftButton);
        if (!frame()) {
            std::cerr << "opal-bench-sculpt: no frame after dab " << i << "\n";
            return 1;
        }
    }
    QElapsedTimer rebuild;
    rebuild.start();
    sendMouse(viewport, QEvent::MouseButtonRelease, start + QPointF(span, 0.0), Qt::LeftButton, Qt::NoButton);
    for (int waited = 0; window.dentinePending() && waited < 120000; waited += 2) QTest::qWait(2);
    const double dentine_ms = static_cast<double>(rebuild.nsecsElapsed()) * 1e-6;

    const std::vector<double>& latencies = window.sculptTool().dabLatenciesMs();
    std::cout << "scan: " << scan.toStdString() << " (" << window.scene().triangleCount() << " triangles)\n"
              << "viewport: " << width << "x" << height << ", " << opal::openGlRendererString() << "\n"
              << "dabs: " << latencies.size() << " (" << toString(brush) << ", radius 1 mm)\n"
              << "dab to frame: median " << percentile(latencies, 0.5) << " ms, 95th " << percentile(latencies, 0.95)
              << " ms, worst " << percentile(latencies, 1.0) << " ms\n"
              << "the edit alone (brush, normals, stand-in dentine): median " << percentile(window.sculptTool().dabEditMs(), 0.5)
              << " ms, worst " << percentile(window.sculptTool().dabEditMs(), 1.0) << " ms\n"
              << "a frame without an edit (update to frame): median " << percentile(idle, 0.5) << " ms\n"
              << "stroke end to the tooth's own dentine: " << dentine_ms << " ms\n";
    return latencies.size() >= std::size_t(dabs) / 2 ? 0 : 1;
}

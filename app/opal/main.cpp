// opal: the desktop application.

#include "MainWindow.h"
#include "SoftwareOpenGl.h"

#include "opal/app/SceneLoading.h"
#include "opal/mesh/LabelRegions.h"
#include "opal/render/OffscreenContext.h"
#include "opal/util/Paths.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTimer>

#include <cstdlib>
#include <optional>
#include <iostream>

int main(int argc, char** argv) {
    // The viewport needs OpenGL 4.5 core; the format is set before the application exists.
    opal::setDefaultSurfaceFormat();
    QApplication::setApplicationName("Opal");
    QApplication::setOrganizationName("Opal");
    QApplication::setApplicationVersion(OPAL_VERSION);
    // --version and --help work without a display.
    for (int i = 1; i < argc; ++i) {
        const std::string argument = argv[i];
        if (argument == "--version" || argument == "-v") {
            std::cout << "opal " << OPAL_VERSION << "\n";
            return 0;
        }
        if (argument == "--help" || argument == "-h") {
            std::cout << "Usage: opal [SCAN...]\n"
                         "Opens the scans (STL, PLY, OBJ, OFF), or the bundled sample when none is given.\n"
                         "  --list-plugins  list the plugins found, loaded and failed, and exit\n"
                         "  --layer NAME    start with a layer view: thickness, wall, plain, colours (the scan's colours or\n"
                         "                  labels), or a term (enamel_single,\n"
                         "                  dentine_multiple, ...; see View > Layers); --split puts it beside\n"
                         "                  the realistic image\n"
                         "  --view NAME     start from a standard view: front, occlusal, buccal, lingual, mesial, distal\n"
                         "  --split-labels  split segmented scans (label colours on the faces) into gingiva and teeth\n"
                         "  --screenshot FILE  save the viewport after its first frame as FILE, and exit\n"
                         "  --screenshot-window FILE  save the whole window once the dentine is built, and exit\n"
                         "  --software-gl   draw with a software OpenGL (Mesa llvmpipe; on Windows opengl32sw.dll),\n"
                         "                  for machines whose driver lacks OpenGL 4.5, such as Remote Desktop\n"
                         "  --version       print the version and exit\n"
                         "Environment: OPAL_PLUGIN_PATH, OPAL_SHADER_PATH, OPAL_DATA_DIR (see opal-render --help).\n";
            return 0;
        }
        if (argument == "--list-plugins") {
            opal::PluginRegistry plugins;
            plugins.discover(opal::pluginSearchPath());
            std::cout << plugins.report();
            return 0;
        }
    }
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") && !std::getenv("QT_QPA_PLATFORM")) {
        std::cerr << "opal: no display. Run it on a desktop, or render headless with opal-render.\n";
        return 1;
    }
    bool software_gl = false;
    for (int i = 1; i < argc; ++i) software_gl = software_gl || std::string(argv[i]) == "--software-gl";
    if (opal::gui::chooseOpenGlImplementation(software_gl)) std::cerr << "opal: drawing with software OpenGL\n";
    QApplication app(argc, argv);
    app.setWindowIcon(QIcon(":/opal/icons/org.opal.Opal.png"));
    QApplication::setDesktopFileName("org.opal.Opal");
    opal::PluginRegistry plugins;
    plugins.discover(opal::pluginSearchPath());

    opal::gui::MainWindow window(plugins);
    QStringList files = app.arguments().mid(1);
    files.removeAll("--software-gl");
    opal::LayerViewChoice layer_view;
    if (const auto at = files.indexOf("--layer"); at >= 0) {
        const QString name = at + 1 < files.size() ? files.at(at + 1) : QString();
        if (name == "thickness") layer_view.view = opal::LayerView::EnamelThickness;
        else if (name == "wall") layer_view.view = opal::LayerView::WallThickness;
        else if (name == "plain") layer_view.view = opal::LayerView::PlainShading;
        else if (name == "colours") layer_view.view = opal::LayerView::SurfaceColour;
        else if (name != "realistic") {
            bool known = false;
            for (const auto& term : opal::shadingTermNames()) known = known || term.name == name.toStdString();
            if (!known) {
                std::cerr << "opal: --layer " << name.toStdString() << ": not a layer view (thickness, wall, plain, colours, realistic or a term)\n";
                return 2;
            }
            layer_view.view = opal::LayerView::Term;
            layer_view.term = name.toStdString();
        }
        files.remove(at, std::min<qsizetype>(2, files.size() - at));
    }
    if (files.removeAll("--split") > 0) layer_view.split = true;
    const bool split_labels = files.removeAll("--split-labels") > 0;
    std::optional<opal::StandardView> start_view;
    if (const auto at = files.indexOf("--view"); at >= 0) {
        start_view = at + 1 < files.size() ? opal::standardViewFromString(files.at(at + 1).toStdString()) : std::nullopt;
        if (!start_view) {
            std::cerr << "opal: --view needs front, occlusal, buccal, lingual, mesial or distal\n";
            return 2;
        }
        files.remove(at, 2);
        QObject::connect(&window, &opal::gui::MainWindow::importFinished, &app, [&window, start_view](bool opened) {
            if (opened) window.viewport().showStandardView(*start_view);
        });
    }
    // Every surface that carries labels, split (Tooth > Split by label colours), last first so
    // that the indices of those before stay.
    const auto splitLabelled = [&window] {
        for (int i = int(window.scene().teeth.size()) - 1; i >= 0; --i)
            if (opal::distinctFaceColours(window.scene().teeth[std::size_t(i)].enamel(), 64) >= 2) window.splitByLabelColours(i);
    };
    window.setLayerView(layer_view);
    QString window_screenshot;
    if (const auto at = files.indexOf("--screenshot-window"); at >= 0) {
        if (at + 1 >= files.size()) {
            std::cerr << "opal: --screenshot-window needs a file name\n";
            return 2;
        }
        window_screenshot = files.at(at + 1);
        files.remove(at, 2);
        window.setErrorDialogsEnabled(false);
        // Once the dentine is the tooth's own, a frame later: what a user sees after a moment.
        const auto save = [&] {
            QTimer::singleShot(500, &app, [&] {
                const bool saved = window.grab().save(window_screenshot);
                if (saved) std::cout << window_screenshot.toStdString() << "\n";
                else std::cerr << "opal: " << window_screenshot.toStdString() << ": cannot write the screenshot\n";
                app.exit(saved && window.lastError().isEmpty() ? 0 : 1);
            });
        };
        QObject::connect(&window, &opal::gui::MainWindow::dentineAdopted, &app, save);
        QTimer::singleShot(0, &app, [&, save] {
            if (!window.dentinePending()) save();
        });
    }
    QString screenshot;
    if (const auto at = files.indexOf("--screenshot"); at >= 0) {
        if (at + 1 >= files.size()) {
            std::cerr << "opal: --screenshot needs a file name\n";
            return 2;
        }
        screenshot = files.at(at + 1);
        files.remove(at, 2);
        // For scripted checks: the first frame is saved and the application quits, with a
        // non-zero status when something failed.
        window.setErrorDialogsEnabled(false);
        QObject::connect(&window.viewport(), &opal::gui::Viewport::frameRendered, &app, [&] {
            const bool saved = window.viewport().grabFramebuffer().save(screenshot);
            if (saved) std::cout << screenshot.toStdString() << "\n";
            else std::cerr << "opal: " << screenshot.toStdString() << ": cannot write the screenshot\n";
            app.exit(saved && window.lastError().isEmpty() ? 0 : 1);
        }, Qt::QueuedConnection);
        QObject::connect(&window.viewport(), &opal::gui::Viewport::renderError, &app, [&](const QString& message) {
            std::cerr << "opal: " << message.toStdString() << "\n";
            app.exit(1);
        }, Qt::QueuedConnection);
    }
    // Work a crashed Opal left is offered back first; then the sample is not opened over it.
    window.show();
    if (screenshot.isEmpty() && window_screenshot.isEmpty() && !window.recoverableAutosaves().empty()) window.offerRecovery();
    if (files.isEmpty() && window.scene().teeth.empty()) files << QString::fromStdString(opal::bundledSampleScan().string());
    if (files.isEmpty()) return app.exec();
    // The window is up at once and reads the scans on a worker; the screenshot modes, which
    // save the first frames, open them first.
    if (screenshot.isEmpty() && window_screenshot.isEmpty()) {
        if (split_labels)
            QObject::connect(&window, &opal::gui::MainWindow::importFinished, &app, [splitLabelled](bool opened) {
                if (opened) splitLabelled();
            });
        window.openFilesInBackground(files);
        return app.exec();
    }
    const bool opened = window.openFiles(files);
    if (opened && split_labels) splitLabelled();
    if (opened && start_view) window.viewport().showStandardView(*start_view);
    if (!opened) {
        std::cerr << "opal: " << window.lastError().toStdString() << "\n";
        return 1;
    }
    if (plugins.failureCount() > 0)
        std::cerr << "opal: some plugins failed to load:\n" << plugins.report();
    return app.exec();
}

// opal: the desktop application.

#include "MainWindow.h"

#include "opal/app/SceneLoading.h"
#include "opal/render/OffscreenContext.h"
#include "opal/util/Paths.h"

#include <QApplication>
#include <QCommandLineParser>

#include <cstdlib>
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
    QApplication app(argc, argv);
    opal::PluginRegistry plugins;
    plugins.discover(opal::pluginSearchPath());

    opal::gui::MainWindow window(plugins);
    QStringList files = app.arguments().mid(1);
    if (files.isEmpty()) files << QString::fromStdString(opal::bundledSampleScan().string());
    window.show();
    window.openFiles(files);
    if (plugins.failureCount() > 0)
        std::cerr << "opal: some plugins failed to load:\n" << plugins.report();
    return app.exec();
}

#include "opal/render/ShaderWatcher.h"

namespace opal {

namespace {
// Long enough for an editor to finish writing, short enough to feel immediate.
constexpr int settle_ms = 150;

bool isShaderFile(const std::filesystem::path& file) {
    const auto extension = file.extension();
    return extension == ".glsl" || extension == ".vert" || extension == ".frag";
}
}  // namespace

ShaderWatcher::ShaderWatcher(std::vector<std::filesystem::path> directories, QObject* parent)
    : QObject(parent), directories_(std::move(directories)) {
    settle_.setSingleShot(true);
    settle_.setInterval(settle_ms);
    connect(&settle_, &QTimer::timeout, this, [this] {
        watchEverything();
        emit shadersChanged();
    });
    connect(&watcher_, &QFileSystemWatcher::fileChanged, this, &ShaderWatcher::somethingChanged);
    connect(&watcher_, &QFileSystemWatcher::directoryChanged, this, &ShaderWatcher::somethingChanged);
    watchEverything();
}

void ShaderWatcher::somethingChanged() { settle_.start(); }

void ShaderWatcher::watchEverything() {
    QStringList paths;
    for (const auto& directory : directories_) {
        std::error_code error;
        if (!std::filesystem::is_directory(directory, error)) continue;
        paths << QString::fromStdString(directory.string());
        for (auto it = std::filesystem::recursive_directory_iterator(directory, error);
             !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
            if (it->is_directory(error)) paths << QString::fromStdString(it->path().string());
            else if (isShaderFile(it->path())) paths << QString::fromStdString(it->path().string());
        }
    }
    // A file replaced by a rename is a new file: drop the old watches and add them all again.
    const QStringList watched = watcher_.files() + watcher_.directories();
    if (!watched.isEmpty()) watcher_.removePaths(watched);
    if (!paths.isEmpty()) watcher_.addPaths(paths);
}

}  // namespace opal

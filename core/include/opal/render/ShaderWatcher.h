#pragma once
// Watches the shader override directories ($OPAL_SHADER_PATH) and says when a GLSL file in them
// changed, so that a running Opal can rebuild its pipeline: shader development, for Opal's own
// passes and for plugins', without a restart. Editors save in different ways (in place, or to a
// new file renamed over the old), so both the files and their directories are watched, and the
// list of files is renewed after every change. Changes are gathered for a moment and reported
// once.

#include <QFileSystemWatcher>
#include <QObject>
#include <QTimer>

#include <filesystem>
#include <vector>

namespace opal {

class ShaderWatcher : public QObject {
    Q_OBJECT
public:
    explicit ShaderWatcher(std::vector<std::filesystem::path> directories, QObject* parent = nullptr);
    const std::vector<std::filesystem::path>& directories() const { return directories_; }

signals:
    void shadersChanged();

private:
    void watchEverything();
    void somethingChanged();

    std::vector<std::filesystem::path> directories_;
    QFileSystemWatcher watcher_;
    QTimer settle_;
};

}  // namespace opal

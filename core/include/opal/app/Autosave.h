#pragma once
// Autosave and recovery: while Opal runs, the scene is saved as a session every so often (only
// when something changed) into the autosave folder, beside a lock file that names the running
// process. A clean exit removes both. An autosave whose process is gone is what a crash left:
// the next Opal offers to recover it.
//
// The timer's saves run on a worker thread, from a copy of the scene (its meshes are shared and
// immutable, so the copy costs pointers): a large arch being written never stalls the window.
//
// The folder is $OPAL_AUTOSAVE_DIR, or Opal's local application data folder + "/autosave"; the
// interval $OPAL_AUTOSAVE_INTERVAL_MS or 60 s.

#include "opal/scene/Scene.h"
#include "opal/util/Result.h"

#include <QFutureWatcher>
#include <QObject>
#include <QTimer>

#include <filesystem>
#include <functional>
#include <vector>

namespace opal {

class Autosave : public QObject {
    Q_OBJECT
public:
    explicit Autosave(std::function<const Scene&()> scene, QObject* parent = nullptr);
    ~Autosave() override;  // a clean exit: waits for a save under way; this process's autosave and lock go

    static std::filesystem::path defaultDirectory();
    // The autosaves of Opal processes that are no longer running, newest first.
    static std::vector<std::filesystem::path> orphans(const std::filesystem::path& directory = defaultDirectory());
    // Removes an autosave session and its meshes (after recovering it, or when the user declines).
    static void discard(const std::filesystem::path& session);

    const std::filesystem::path& file() const { return file_; }
    const std::filesystem::path& directory() const { return directory_; }
    void markChanged() { changed_ = true; }
    void markSaved() { changed_ = false; }
    bool changed() const { return changed_; }
    // Saves now, on this thread, if something changed. A scene without teeth is not saved.
    Status saveNow();
    // The same on a worker thread (what the timer does); autosaved or failed tells how it went.
    void saveInBackground();
    bool saving() const { return saving_; }

signals:
    void autosaved(const QString& file);
    void failed(const QString& message);

private:
    std::function<const Scene&()> scene_;
    std::filesystem::path directory_, file_, lock_;
    QTimer timer_;
    bool changed_ = false;
    bool saving_ = false;
    QFutureWatcher<Status>* watcher_ = nullptr;
};

}  // namespace opal

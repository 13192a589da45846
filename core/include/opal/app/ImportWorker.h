#pragma once
// Opens scans off the UI thread: the files are read and cleaned, each tooth gets the paper's
// scaled dentine (a stand-in until its own is built), and the teeth are delivered whole, so the
// window swaps them in at once or not at all. Progress is reported per file. A cancelled
// request, or one overtaken by a newer request, is dropped when it finishes: the scene never
// sees it. (A file being parsed cannot be interrupted; cancelling returns the window at once and
// the worker finishes that file in the background.)

#include "opal/app/SceneLoading.h"
#include "opal/plugin/PluginRegistry.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <filesystem>
#include <list>
#include <memory>
#include <vector>

template <class T>
class QFutureWatcher;

namespace opal {

class ImportWorker : public QObject {
    Q_OBJECT
public:
    explicit ImportWorker(const PluginRegistry& plugins, QObject* parent = nullptr);
    ~ImportWorker() override;  // waits for the imports still running

    // Starts reading the files; returns the request's number.
    int request(std::vector<std::filesystem::path> files);
    // Drops the request: it will not be delivered.
    void cancel(int request);
    bool busy() const { return !running_.empty(); }

    struct Outcome {
        std::vector<Tooth> teeth;  // each with the scaled stand-in dentine
        std::vector<ImportSummary> summaries;
        std::string error;         // empty on success
        double milliseconds = 0.0;
    };

signals:
    // On the UI thread: `done` of `total` files are read.
    void progress(int request, int done, int total);
    // For the newest request only, unless it was cancelled.
    void finished(int request, const opal::ImportWorker::Outcome& outcome);

private:
    struct Running;
    const PluginRegistry& plugins_;
    int newest_ = 0;
    int cancelled_ = 0;  // the newest cancelled request
    std::list<std::shared_ptr<Running>> running_;
};

}  // namespace opal

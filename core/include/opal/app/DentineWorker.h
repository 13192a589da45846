#pragma once
// Builds dentines off the UI thread. Each request gets a number; when builds finish, only the
// newest request's result is delivered, and an older one that finishes later is dropped: the
// newest edit wins. A result is whole teeth, each enamel with the dentine built from it, so a
// scene that swaps them in never draws an enamel with another enamel's dentine.

#include "opal/plugin/PluginRegistry.h"
#include "opal/scene/Tooth.h"

#include <QObject>
#include <QString>

#include <list>
#include <string>
#include <vector>

template <class T>
class QFutureWatcher;

namespace opal {

class DentineWorker : public QObject {
    Q_OBJECT
public:
    explicit DentineWorker(const PluginRegistry& plugins, QObject* parent = nullptr);
    ~DentineWorker() override;  // waits for the builds still running

    // Starts building the teeth's dentines by `method` on a worker thread; returns the
    // request's number.
    int request(std::vector<Tooth> teeth, const std::string& method);
    // The same, each tooth by its own method (Tooth::dentineMethod()).
    int request(std::vector<Tooth> teeth);

    int newestRequest() const { return newest_; }
    bool busy() const { return !running_.empty(); }

    struct Outcome {
        std::vector<Tooth> teeth;  // with their new dentines
        std::string error;         // empty on success (then `teeth` is complete)
        double milliseconds = 0.0;
    };

signals:
    // On the worker's (the UI) thread, for the newest request only.
    void built(int request, const opal::DentineWorker::Outcome& outcome);

private:
    const PluginRegistry& plugins_;
    int newest_ = 0;
    std::list<QFutureWatcher<Outcome>*> running_;
};

}  // namespace opal

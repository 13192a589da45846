#include "opal/app/ImportWorker.h"

#include <QFutureWatcher>
#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

#include <chrono>

namespace opal {

struct ImportWorker::Running {
    QFutureWatcher<Outcome> watcher;
};

ImportWorker::ImportWorker(const PluginRegistry& plugins, QObject* parent) : QObject(parent), plugins_(plugins) {}

ImportWorker::~ImportWorker() {
    for (const auto& running : running_) {
        running->watcher.disconnect(this);
        running->watcher.waitForFinished();
    }
}

int ImportWorker::request(std::vector<std::filesystem::path> files) {
    const int number = ++newest_;
    auto running = std::make_shared<Running>();
    running_.push_back(running);
    connect(&running->watcher, &QFutureWatcher<Outcome>::finished, this, [this, number, raw = running.get()] {
        const Outcome outcome = raw->watcher.result();
        running_.remove_if([raw](const auto& r) { return r.get() == raw; });  // destroys the watcher after this returns
        if (number == newest_ && number != cancelled_) emit finished(number, outcome);
    }, Qt::QueuedConnection);
    const PluginRegistry* plugins = &plugins_;
    ImportWorker* worker = this;  // alive while this runs: the destructor waits for it
    running->watcher.setFuture(QtConcurrent::run([plugins, files = std::move(files), number, worker]() {
        Outcome outcome;
        const auto start = std::chrono::steady_clock::now();
        const int total = static_cast<int>(files.size());
        for (int i = 0; i < total && outcome.error.empty(); ++i) {
            std::vector<Tooth> teeth;
            auto summaries = importScans(*plugins, {files[std::size_t(i)]}, teeth);
            if (!summaries) {
                outcome.error = summaries.error();
                break;
            }
            if (const Status dentine = buildDentine(*plugins, teeth, "scaling"); !dentine) {
                outcome.error = dentine.error();
                break;
            }
            for (Tooth& tooth : teeth) outcome.teeth.push_back(std::move(tooth));
            for (auto& summary : *summaries) outcome.summaries.push_back(std::move(summary));
            // Queued to the worker's thread; dropped by Qt if the worker is gone by then.
            QMetaObject::invokeMethod(worker, [worker, number, done = i + 1, total] { emit worker->progress(number, done, total); },
                                      Qt::QueuedConnection);
        }
        if (!outcome.error.empty()) outcome.teeth.clear();
        outcome.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        return outcome;
    }));
    return number;
}

void ImportWorker::cancel(int request) { cancelled_ = std::max(cancelled_, request); }

}  // namespace opal

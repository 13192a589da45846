#include "opal/app/DentineWorker.h"

#include "opal/app/SceneLoading.h"

#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>

#include <chrono>

namespace opal {

DentineWorker::DentineWorker(const PluginRegistry& plugins, QObject* parent) : QObject(parent), plugins_(plugins) {}

DentineWorker::~DentineWorker() {
    for (auto* watcher : running_) {
        watcher->disconnect(this);
        watcher->waitForFinished();
        delete watcher;
    }
}

int DentineWorker::request(std::vector<Tooth> teeth) { return request(std::move(teeth), std::string()); }

int DentineWorker::request(std::vector<Tooth> teeth, const std::string& method) {
    const int number = ++newest_;
    auto* watcher = new QFutureWatcher<Outcome>();
    running_.push_back(watcher);
    connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher, number] {
        running_.remove(watcher);
        const Outcome outcome = watcher->result();
        watcher->deleteLater();
        if (number == newest_) emit built(number, outcome);
    });
    const PluginRegistry* plugins = &plugins_;
    watcher->setFuture(QtConcurrent::run([plugins, teeth = std::move(teeth), method]() mutable {
        Outcome outcome;
        const auto start = std::chrono::steady_clock::now();
        const Status status = method.empty() ? buildEachToothsDentine(*plugins, teeth) : buildDentine(*plugins, teeth, method);
        if (!status) outcome.error = status.error();
        outcome.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        outcome.teeth = std::move(teeth);
        return outcome;
    }));
    return number;
}

}  // namespace opal

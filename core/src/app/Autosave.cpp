#include "opal/app/Autosave.h"

#include "opal/app/Session.h"

#include <QStandardPaths>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <csignal>
#include <fstream>
#include <string>

#ifdef _WIN32
#include <process.h>
#include <windows.h>
#else
#include <unistd.h>
#endif

namespace opal {

namespace {

long currentProcess() {
#ifdef _WIN32
    return static_cast<long>(_getpid());
#else
    return static_cast<long>(::getpid());
#endif
}

bool processRuns(long pid) {
#ifdef _WIN32
    HANDLE process = OpenProcess(SYNCHRONIZE, FALSE, static_cast<DWORD>(pid));
    if (!process) return false;
    const bool running = WaitForSingleObject(process, 0) == WAIT_TIMEOUT;
    CloseHandle(process);
    return running;
#else
    return ::kill(static_cast<pid_t>(pid), 0) == 0;
#endif
}

// "opal-1234.opal" -> 1234, or -1.
long processOf(const std::filesystem::path& session) {
    const std::string stem = session.stem().string();
    if (stem.rfind("opal-", 0) != 0 || session.extension() != ".opal") return -1;
    try {
        return std::stol(stem.substr(5));
    } catch (...) {
        return -1;
    }
}

}  // namespace

std::filesystem::path Autosave::defaultDirectory() {
    if (const QByteArray dir = qgetenv("OPAL_AUTOSAVE_DIR"); !dir.isEmpty()) return dir.toStdString();
    return (QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/autosave").toStdString();
}

Autosave::Autosave(std::function<const Scene&()> scene, QObject* parent)
    : QObject(parent), scene_(std::move(scene)), directory_(defaultDirectory()) {
    const std::string name = "opal-" + std::to_string(currentProcess());
    file_ = directory_ / (name + ".opal");
    lock_ = directory_ / (name + ".lock");
    std::error_code error;
    std::filesystem::create_directories(directory_, error);
    std::ofstream(lock_) << currentProcess() << "\n";
    bool ok = false;
    const int interval = qEnvironmentVariableIntValue("OPAL_AUTOSAVE_INTERVAL_MS", &ok);
    timer_.setInterval(ok && interval > 0 ? interval : 60000);
    connect(&timer_, &QTimer::timeout, this, &Autosave::saveInBackground);
    timer_.start();
    watcher_ = new QFutureWatcher<Status>(this);
    connect(watcher_, &QFutureWatcher<Status>::finished, this, [this] {
        saving_ = false;
        const Status saved = watcher_->result();
        if (!saved) {
            changed_ = true;  // try again at the next tick
            emit failed(QString::fromStdString(saved.error()));
        } else {
            emit autosaved(QString::fromStdString(file_.string()));
        }
    });
}

void Autosave::saveInBackground() {
    if (!changed_ || saving_) return;
    Scene snapshot = scene_();
    if (snapshot.teeth.empty()) return;
    // A change made while this runs marks the scene changed again, for the next tick.
    changed_ = false;
    saving_ = true;
    watcher_->setFuture(QtConcurrent::run([file = file_, snapshot = std::move(snapshot)] { return saveSession(file, snapshot); }));
}

Autosave::~Autosave() {
    if (saving_) watcher_->waitForFinished();
    discard(file_);
    std::error_code error;
    std::filesystem::remove(lock_, error);
}

Status Autosave::saveNow() {
    if (!changed_) return Status::success();
    const Scene& scene = scene_();
    if (scene.teeth.empty()) return Status::success();
    if (const Status saved = saveSession(file_, scene); !saved) return saved;
    changed_ = false;
    emit autosaved(QString::fromStdString(file_.string()));
    return Status::success();
}

std::vector<std::filesystem::path> Autosave::orphans(const std::filesystem::path& directory) {
    std::vector<std::filesystem::path> found;
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
        const long pid = processOf(entry.path());
        if (pid < 0 || pid == currentProcess() || processRuns(pid)) continue;
        found.push_back(entry.path());
    }
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
        std::error_code ignored;
        return std::filesystem::last_write_time(a, ignored) > std::filesystem::last_write_time(b, ignored);
    });
    return found;
}

void Autosave::discard(const std::filesystem::path& session) {
    std::error_code error;
    std::filesystem::remove(session, error);
    std::filesystem::remove_all(sessionMeshFolder(session), error);
    if (const long pid = processOf(session); pid >= 0)
        std::filesystem::remove(session.parent_path() / ("opal-" + std::to_string(pid) + ".lock"), error);
}

}  // namespace opal

#pragma once
// Opal's main window: the viewport in the middle, the list of teeth beside it, the triangle
// count and frame time in the status bar. Scans open from the File menu, by drag and drop, or
// from the command line; a scan that fails to open leaves the scene as it was and says why.

#include "Viewport.h"

#include "opal/app/Autosave.h"
#include "opal/app/DentineWorker.h"
#include "opal/plugin/PluginRegistry.h"
#include "opal/render/ShaderWatcher.h"
#include "opal/scene/Scene.h"

#include <QMainWindow>
#include <QStringList>

class QLabel;
class QListWidget;

namespace opal::gui {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(const PluginRegistry& plugins, QWidget* parent = nullptr);

    // Replaces the teeth with those of the files. Returns false (and shows the error) if any
    // file fails; the scene is then unchanged.
    bool openFiles(const QStringList& files);
    bool loadEnvironmentFile(const QString& file);
    // Gives the (single) tooth a dentine read from a file, for instance segmented from a CT scan.
    bool openDentineSurface(const QString& file);
    // Turns tooth `index` over: its height axis points the other way, and its dentine (which
    // follows eq. 5 along the axis) is built again.
    bool flipHeightAxis(int index);

    // Sessions (.opal, opal/app/Session.h): opening one replaces the scene, dentines included;
    // a failure shows its error and leaves the scene as it was.
    bool openSessionFile(const QString& file);
    bool saveSessionFile(const QString& file);
    const QString& sessionFile() const { return session_file_; }
    Autosave& autosave() { return *autosave_; }
    // What a crashed Opal left (opal/app/Autosave.h), and taking it back.
    std::vector<std::filesystem::path> recoverableAutosaves() const;
    bool recoverAutosave(const std::filesystem::path& autosave);
    // Asks whether to recover, if there is something to recover (at start-up).
    void offerRecovery();

    const Scene& scene() const { return scene_; }
    Viewport& viewport() { return *viewport_; }
    QListWidget& toothList() { return *tooth_list_; }
    QString statusText() const;
    QString lastError() const { return last_error_; }
    // Whether the robust dentine of the scan shown is still being built (the scaled one is shown).
    bool dentinePending() const { return dentine_pending_; }
    // Tests turn the modal error dialog off and read lastError() instead.
    void setErrorDialogsEnabled(bool enabled) { error_dialogs_ = enabled; }

signals:
    // The robust dentine has replaced the scaled one.
    void dentineAdopted();

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildMenus();
    void requestRobustDentine();
    void adoptSession(Scene scene);
    void saveSessionWithDialog();
    void adoptDentine(int request, const DentineWorker::Outcome& outcome);
    void openWithDialog();
    void showError(const QString& message);
    void refreshTeeth();
    void showAbout();
    void showMouseHelp();

    const PluginRegistry& plugins_;
    Scene scene_;
    Viewport* viewport_ = nullptr;
    QListWidget* tooth_list_ = nullptr;
    QLabel* triangles_label_ = nullptr;
    QLabel* frame_label_ = nullptr;
    QString last_error_;
    bool error_dialogs_ = true;
    DentineWorker* dentine_worker_ = nullptr;
    ShaderWatcher* shader_watcher_ = nullptr;
    Autosave* autosave_ = nullptr;
    QString session_file_;
    bool dentine_pending_ = false;
    std::vector<std::shared_ptr<const ToothMesh>> replaced_dentines_;  // what the robust ones replace
};

}  // namespace opal::gui

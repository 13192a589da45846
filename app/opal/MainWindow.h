#pragma once
// Opal's main window: the viewport in the middle; the teeth, the material and the tools in
// panels beside it; the triangle count and frame time in the status bar. Scans open from the File
// menu, by drag and drop, or from the command line; a scan that fails to open leaves the scene as
// it was and says why. Every change to the scene goes through the SceneEditor's undo stack.

#include "ImageExport.h"
#include "LightingPanel.h"
#include "MaterialPanel.h"
#include "SceneEditor.h"
#include "LabelTool.h"
#include "SculptTool.h"
#include "ToothPanel.h"
#include "TransformTool.h"
#include "Viewport.h"

#include "opal/app/Autosave.h"
#include "opal/app/DentineWorker.h"
#include "opal/app/ImportWorker.h"
#include "opal/plugin/PluginRegistry.h"
#include "opal/render/ShaderWatcher.h"
#include "opal/scene/Scene.h"

#include <QMainWindow>
#include <QStringList>

class QLabel;
class QProgressDialog;
class QListWidget;

namespace opal::gui {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // The status bar's frame time, and how far the light through the teeth has been walked.
    QString frameStatus() const;
    explicit MainWindow(const PluginRegistry& plugins, QWidget* parent = nullptr);

    // Replaces the teeth with those of the files. Returns false (and shows the error) if any
    // file fails; the scene is then unchanged.
    bool openFiles(const QStringList& files);
    // The same on a worker thread, with a progress dialog that can cancel it: the window stays
    // responsive while a large scan is read. importFinished tells how it ended.
    void openFilesInBackground(const QStringList& files);
    bool importing() const { return import_request_ != 0; }
    // Drops the import under way; the scene stays as it was.
    void cancelImport();
    bool loadEnvironmentFile(const QString& file);
    // Gives the (single) tooth a dentine read from a file, for instance segmented from a CT scan.
    bool openDentineSurface(const QString& file);
    // Turns tooth `index` over: its height axis points the other way, and its dentine (which
    // follows eq. 5 along the axis) is built again.
    bool flipHeightAxis(int index);
    // Splits surface `index`, a merged scan with label colours on its faces, into its gingiva and
    // one surface per tooth (opal/app/SceneLoading.h: splitByLabels), as one undoable step.
    bool splitByLabelColours(int index);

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
    QListWidget& toothList() { return tooth_panel_->list(); }
    ToothPanel& toothPanel() { return *tooth_panel_; }
    MaterialPanel& materialPanel() { return *material_panel_; }
    SceneEditor& editor() { return *editor_; }
    SculptTool& sculptTool() { return *sculpt_tool_; }
    // Turns the sculpt brush on (the left button sculpts) or off (it turns the camera).
    void setSculpting(bool on);
    // Turns the gizmo on the selected tooth on or off (one tool at a time).
    void setTransforming(bool on);
    TransformTool& transformTool() { return *transform_tool_; }
    // Turns region painting on (the left button paints the chosen label; the view shows labels)
    // or off.
    void setPaintingRegions(bool on);
    LabelTool& labelTool() { return *label_tool_; }
    // Applies preset `index` of materialPresets() as one undoable step.
    void applyMaterialPreset(int index);
    // The tooth a click at the ray selects (or none).
    void selectToothAt(const Camera::Ray& ray);

    // An image (or a turntable sequence) of the realistic render, with the viewport's display,
    // view and background (not its layer view); a failure shows its error.
    bool exportImageFile(const QString& file, const ImageExportSettings& settings);
    // Tooth `index`'s enamel surface as it now is (edits included), as STL, PLY or OBJ.
    bool exportToothMesh(int index, const QString& file);
    // What the viewport shows (also from the View menu).
    void setLayerView(const LayerViewChoice& choice);
    // The display and view of the display transform, and whether the paper's tone mapping
    // applies (for the Standard view; a filmic view maps tones itself).
    bool setDisplay(const QString& display, const QString& view);
    LightingPanel& lightingPanel() { return *lighting_panel_; }

    // Recently opened scans and sessions, newest first (kept with QSettings).
    QStringList recentFiles() const;

    QString statusText() const;
    QString lastError() const { return last_error_; }
    // Whether the robust dentine of the scan shown is still being built (the scaled one is shown).
    bool dentinePending() const { return dentine_pending_; }
    // Stops waiting for the dentine being built (the status bar's Stop): the scaled one stays,
    // and the build's result is dropped when it comes. A later edit asks for a new one.
    void stopDentine();
    // Every surface multiplied by `factor` about the origin, as one undoable edit (a scan in
    // another unit than millimetres); false when there is nothing to scale.
    bool scaleTeeth(double factor);
    // The status bar's note while a dentine is built (elapsed seconds, Stop), for tests.
    QWidget* dentineProgress() const { return dentine_progress_; }
    // Tests turn the modal error dialog off and read lastError() instead.
    void setErrorDialogsEnabled(bool enabled) { error_dialogs_ = enabled; }

signals:
    // The robust dentine has replaced the scaled one.
    void dentineAdopted();
    // A background import has ended: opened, failed (the error is shown) or cancelled.
    void importFinished(bool opened);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    // Makes imported teeth the scene (shared by both ways of opening).
    void adoptImported(std::vector<Tooth> teeth, const std::vector<ImportSummary>& summaries, const QStringList& files);
    void buildMenus();
    void buildPanels();
    void buildSculptPanel(QWidget* panel);
    void buildRegionsPanel(QWidget* panel);
    void addPanel(const QString& title, const char* name, QWidget* widget, Qt::DockWidgetArea area);
    // Makes `tool` the viewport's (on) or none (off, if it was this one), with `action` checked to match.
    void useTool(QAction* action, ViewportTool* tool, bool on);
    // Builds, on the worker, the dentine of every tooth whose dentine was not made by its own
    // method (the scaled stand-in shown meanwhile); at once when there is none.
    void requestDentines();
    bool hasFinalDentine(const Tooth& tooth) const;
    void markFinal(const Tooth& tooth);
    // The scaled dentine (the paper's, a millisecond) where a tooth's own is built on the worker;
    // for a tooth whose own method is the scaling, it is final. False (and the error shown) on
    // failure.
    bool buildStandInDentines(std::vector<Tooth>& teeth);
    void markFinalWhereScalingIsOwn(const std::vector<Tooth>& teeth);
    void closeImportProgress();
    void sceneChanged(SceneChange change);
    // A tooth edited in the panel: its stand-in dentine now, its own from the worker.
    void editTooth(int index, Tooth edited, const QString& text);
    void adoptSession(Scene scene);
    void saveSessionWithDialog();
    void adoptDentine(int request, const DentineWorker::Outcome& outcome);
    void openWithDialog();
    void showError(const QString& message);
    void refreshTeeth();
    void showAbout();
    void showMouseHelp();
    void buildLayerMenu(QMenu* view);
    void rememberRecentFile(const QString& file);
    void refreshRecentMenu();
    void exportImageWithDialog();
    void exportMeshWithDialog();

    const PluginRegistry& plugins_;
    Scene scene_;
    Viewport* viewport_ = nullptr;
    SceneEditor* editor_ = nullptr;
    ToothPanel* tooth_panel_ = nullptr;
    MaterialPanel* material_panel_ = nullptr;
    SculptTool* sculpt_tool_ = nullptr;
    LightingPanel* lighting_panel_ = nullptr;
    QMenu* recent_menu_ = nullptr;
    QAction* sculpt_action_ = nullptr;
    TransformTool* transform_tool_ = nullptr;
    QAction* transform_action_ = nullptr;
    LabelTool* label_tool_ = nullptr;
    QAction* paint_action_ = nullptr;
    QAction* colours_view_action_ = nullptr;
    QLabel* triangles_label_ = nullptr;
    QLabel* frame_label_ = nullptr;
    QWidget* dentine_progress_ = nullptr;  // "Building the dentine… 12 s [Stop]", while one is
    QLabel* dentine_progress_label_ = nullptr;
    QTimer* dentine_clock_ = nullptr;
    qint64 dentine_started_ms_ = 0;
    void setDentinePending(bool pending);
    QString last_error_;
    bool error_dialogs_ = true;
    DentineWorker* dentine_worker_ = nullptr;
    ImportWorker* import_worker_ = nullptr;
    int import_request_ = 0;  // the one under way, 0 when none
    QStringList import_files_;
    QProgressDialog* import_progress_ = nullptr;
    ShaderWatcher* shader_watcher_ = nullptr;
    Autosave* autosave_ = nullptr;
    QString session_file_;
    bool dentine_pending_ = false;
    // The request on the worker: which teeth, on which enamel, replacing which stand-in.
    struct PendingDentine {
        std::size_t index;
        std::shared_ptr<const ToothMesh> enamel, stand_in;
    };
    std::vector<PendingDentine> pending_;
    // Dentines made by their tooth's own method (or given by the user): no rebuild is needed.
    std::vector<std::weak_ptr<const ToothMesh>> final_dentines_;
};

}  // namespace opal::gui

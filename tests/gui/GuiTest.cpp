// Starts Opal's main window with a scan under Xvfb, as a user would, and looks at the viewport.

#include "GuiFixture.h"

#include "opal/app/SceneLoading.h"
#include "opal/mesh/MeshGeometry.h"
#include "opal/render/OffscreenContext.h"
#include "opal/util/Paths.h"

#include <glm/geometric.hpp>

#include <QAction>
#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QToolButton>
#include <QTest>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace opal;
using namespace opal::test;

TEST_F(GuiTest, ShowsAScanInTheViewportWithItsTeethAndTriangles) {
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleMolar().string())})) << window_->lastError().toStdString();
    // What the tooth was taken for, and why.
    EXPECT_TRUE(window_->statusBar()->currentMessage().contains("molar, lower jaw: from its shape"))
        << window_->statusBar()->currentMessage().toStdString();
    waitForFrame();
    ASSERT_TRUE(window_->viewport().pipelineReady()) << window_->lastError().toStdString();
    const QImage frame = window_->viewport().grabFramebuffer();
    frame.save(QString::fromStdString((buildDir() / "tests" / "gui_viewport.png").string()));
    const double fraction = foregroundFraction(frame);
    EXPECT_GT(fraction, 0.05) << "the tooth should fill part of the viewport";
    EXPECT_LT(fraction, 0.7);
    EXPECT_EQ(window_->toothList().count(), 1);
    EXPECT_TRUE(window_->toothList().item(0)->text().contains("molar, lower jaw, 14,296 triangles"))
        << window_->toothList().item(0)->text().toStdString();
    EXPECT_TRUE(window_->statusText().startsWith("14,296 triangles | frame ")) << window_->statusText().toStdString();
}

TEST_F(GuiTest, AFailedOpenLeavesTheSceneAsItWas) {
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleMolar().string())}));
    const auto before = window_->scene().teeth.front().enamelShared();
    const auto missing = scratchDir("gui") / "missing.stl";
    EXPECT_FALSE(window_->openFiles({QString::fromStdString(sampleIncisor().string()), QString::fromStdString(missing.string())}));
    EXPECT_EQ(window_->lastError().toStdString(), missing.string() + ": no such file");
    ASSERT_EQ(window_->scene().teeth.size(), 1u);
    EXPECT_EQ(window_->scene().teeth.front().enamelShared(), before) << "the first file must not be half-applied";
    EXPECT_EQ(window_->toothList().count(), 1);
}

TEST_F(GuiTest, ADentineSurfaceFromAFileReplacesTheBuiltOne) {
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleMolar().string())}));
    const auto built = window_->scene().teeth.front().dentineShared();
    ASSERT_NE(built, nullptr);
    const auto missing = scratchDir("gui-dentine") / "dentine.ply";
    EXPECT_FALSE(window_->openDentineSurface(QString::fromStdString(missing.string())));
    EXPECT_EQ(window_->scene().teeth.front().dentineShared(), built) << "a failed load leaves the dentine as it was";
    ASSERT_TRUE(window_->openDentineSurface(QString::fromStdString(sampleIncisor().string())));
    const auto from_file = window_->scene().teeth.front().dentineShared();
    EXPECT_NE(from_file, built);
    EXPECT_FALSE(window_->scene().teeth.front().dentineMatchesEnamel());
    // The robust dentine requested when the scan was opened, arriving now, leaves the user's be.
    waitForRobustDentine();
    ASSERT_FALSE(window_->dentinePending());
    EXPECT_EQ(window_->scene().teeth.front().dentineShared(), from_file);
    waitForFrame();
}

TEST_F(GuiTest, StandardViewsAndFitMoveTheCamera) {
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleMolar().string())}));
    const glm::dvec3 front = window_->scene().camera.eye();
    // Xvfb has no window manager to make the window active, which key shortcuts need: trigger
    // the action that key 2 is bound to.
    QAction* occlusal_action = nullptr;
    for (QAction* action : window_->findChildren<QAction*>())
        if (action->shortcut() == QKeySequence(Qt::Key_2)) occlusal_action = action;
    ASSERT_NE(occlusal_action, nullptr);
    EXPECT_EQ(occlusal_action->text(), "&Occlusal");
    occlusal_action->trigger();
    const glm::dvec3 occlusal = window_->scene().camera.eye();
    EXPECT_GT(glm::length(front - occlusal), 1.0);
    const glm::dvec3 crown = window_->scene().teeth.front().heightAxis();
    const glm::dvec3 view = glm::normalize(occlusal - window_->scene().camera.target());
    EXPECT_GT(glm::dot(view, crown), 0.999);
}

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    // Autosaves go to a folder of the tests' own, not the user's.
    const auto autosaves = opal::test::scratchDir("autosave");
    qputenv("OPAL_AUTOSAVE_DIR", QByteArray::fromStdString(autosaves.string()));
    // Settings (recent files, window layout) too, for this process and the opal it starts.
    const auto settings = opal::test::scratchDir("settings");
    qputenv("XDG_CONFIG_HOME", QByteArray::fromStdString(settings.string()));
    opal::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Opal");
    QApplication::setApplicationName("Opal");
    return RUN_ALL_TESTS();
}

TEST_F(GuiTest, ShowsAScanAtOnceAndSwapsInTheRobustDentineWhenItIsBuilt) {
    QSignalSpy adopted(window_.get(), &gui::MainWindow::dentineAdopted);
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleMolar().string())})) << window_->lastError().toStdString();
    // At once: the enamel with the paper's scaled dentine, while the robust one is built.
    ASSERT_EQ(window_->scene().teeth.size(), 1u);
    const auto enamel = window_->scene().teeth.front().enamelShared();
    const auto scaled = window_->scene().teeth.front().dentineShared();
    ASSERT_TRUE(scaled);
    EXPECT_TRUE(window_->dentinePending());
    waitForFrame();

    // It may have come while the frame was drawn (the builder remembers a molar it built in a
    // test before): wait() would only see a later one.
    ASSERT_TRUE(adopted.count() > 0 || adopted.wait(60000)) << "the robust dentine never arrived";
    const Tooth& tooth = window_->scene().teeth.front();
    EXPECT_FALSE(window_->dentinePending());
    EXPECT_EQ(tooth.enamelShared(), enamel) << "the enamel must stay the one that was opened";
    ASSERT_NE(tooth.dentineShared(), scaled);
    // It is the robust builder's dentine of this enamel, vertex for vertex.
    std::vector<Tooth> direct = {window_->scene().teeth.front()};
    ASSERT_TRUE(buildDentine(plugins_, direct, "robust"));
    const ToothMesh& got = *tooth.dentineShared();
    const ToothMesh& expected = *direct.front().dentineShared();
    ASSERT_EQ(got.n_vertices(), expected.n_vertices());
    for (const auto v : got.vertices()) ASSERT_EQ(got.point(v), expected.point(v)) << "vertex " << v.idx();
    waitForFrame();
}

TEST_F(GuiTest, ADentineBuildShowsHowLongItHasRunAndStopKeepsTheScaledDentine) {
    QSignalSpy adopted(window_.get(), &gui::MainWindow::dentineAdopted);
    auto* worker = window_->findChild<DentineWorker*>();
    ASSERT_NE(worker, nullptr);
    QSignalSpy built(worker, &DentineWorker::built);
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleMolar().string())}));
    const auto scaled = window_->scene().teeth.front().dentineShared();
    // The build's result comes through the event loop, so it cannot have come yet.
    ASSERT_TRUE(window_->dentinePending());
    ASSERT_FALSE(window_->dentineProgress()->isHidden());
    auto* label = window_->dentineProgress()->findChild<QLabel*>();
    ASSERT_NE(label, nullptr);
    EXPECT_TRUE(label->text().startsWith("Building the dentine")) << label->text().toStdString();
    auto* stop = window_->dentineProgress()->findChild<QToolButton*>();
    ASSERT_NE(stop, nullptr);
    QTest::mouseClick(stop, Qt::LeftButton);
    EXPECT_FALSE(window_->dentinePending());
    EXPECT_TRUE(window_->dentineProgress()->isHidden());
    // The build finishes in the background; what it delivers is dropped.
    ASSERT_TRUE(built.count() > 0 || built.wait(60000));
    QCoreApplication::processEvents();
    EXPECT_EQ(adopted.count(), 0);
    EXPECT_EQ(window_->scene().teeth.front().dentineShared(), scaled);
}

TEST_F(GuiTest, TheNewestScanWinsWhenScansAreOpenedFasterThanTheirDentinesAreBuilt) {
    QSignalSpy adopted(window_.get(), &gui::MainWindow::dentineAdopted);
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleMolar().string())}));
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleIncisor().string())}));
    const auto incisor = window_->scene().teeth.front().enamelShared();
    ASSERT_TRUE(adopted.wait(60000));
    // The molar's build, finishing later or earlier, is dropped: give it time to finish.
    QTest::qWait(1500);
    EXPECT_EQ(adopted.count(), 1);
    ASSERT_EQ(window_->scene().teeth.size(), 1u);
    const Tooth& tooth = window_->scene().teeth.front();
    EXPECT_EQ(tooth.enamelShared(), incisor);
    ASSERT_TRUE(tooth.hasDentine());
    EXPECT_EQ(tooth.dentineShared()->n_vertices(), incisor->n_vertices()) << "an enamel with another scan's dentine";
    EXPECT_TRUE(tooth.dentineMatchesEnamel());
}

TEST_F(GuiTest, FlippingAToothsHeightAxisRebuildsItsDentineForTheOtherEnd) {
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleMolar().string())}));
    waitForRobustDentine();
    const glm::dvec3 axis = window_->scene().teeth.front().heightAxis();
    const auto robust_before = window_->scene().teeth.front().dentineShared();

    QAction* flip = nullptr;
    for (QAction* action : window_->findChildren<QAction*>())
        if (action->text() == "&Flip height axis") flip = action;
    ASSERT_NE(flip, nullptr);
    flip->trigger();
    const Tooth& tooth = window_->scene().teeth.front();
    EXPECT_TRUE(tooth.heightAxisOverridden());
    EXPECT_NEAR(glm::dot(tooth.heightAxis(), axis), -1.0, 1e-12);
    EXPECT_NE(tooth.dentineShared(), robust_before);
    EXPECT_TRUE(window_->dentinePending());
    waitForRobustDentine();
    ASSERT_FALSE(window_->dentinePending());
    // Eq. 5 now grows towards the other end: the dentine near the old occlusal end (thick
    // enamel before, thin now) lies nearer the enamel than it did.
    const ToothMesh& enamel = tooth.enamel();
    const ToothMesh& after = *window_->scene().teeth.front().dentineShared();
    ToothMesh::VertexHandle top(0);
    for (const auto v : enamel.vertices())
        if (glm::dot(toGlm(enamel.point(v)), axis) > glm::dot(toGlm(enamel.point(top)), axis)) top = v;
    EXPECT_LT((after.point(top) - enamel.point(top)).norm(), (robust_before->point(top) - enamel.point(top)).norm());
    waitForFrame();
}

// Shader development: saving a GLSL file in $OPAL_SHADER_PATH changes the running viewport; a
// file that does not compile is reported by file and line, and the last good shaders keep running.
TEST_F(GuiTest, ASavedShaderReloadsWhileOpalRunsAndABrokenOneKeepsTheLastGoodPipeline) {
    const auto shader_dir = scratchDir("hot-reload");
    ASSERT_EQ(::setenv("OPAL_SHADER_PATH", shader_dir.c_str(), 1), 0);
    struct UnsetAtTheEnd {
        ~UnsetAtTheEnd() { ::unsetenv("OPAL_SHADER_PATH"); }
    } unset_at_the_end;
    window_ = std::make_unique<gui::MainWindow>(plugins_);
    window_->setErrorDialogsEnabled(false);
    window_->resize(640, 480);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleIncisor().string())}));
    waitForFrame();
    auto centre = [this] {
        const QImage frame = window_->viewport().grabFramebuffer();
        return frame.pixelColor(frame.width() / 2, frame.height() / 2);
    };
    ASSERT_NE(centre(), QColor(255, 0, 0));

    auto save = [&](const std::string& text) {
        std::ofstream(shader_dir / "display.frag") << text;
    };
    QSignalSpy reloads(&window_->viewport(), &gui::Viewport::shadersReloaded);
    save("// every pixel red\nout vec4 display;\nvoid main() { display = vec4(1.0, 0.0, 0.0, 1.0); }\n");
    ASSERT_TRUE(reloads.wait(10000)) << "saving a shader did not reload the pipeline";
    EXPECT_EQ(reloads.takeFirst().at(0).toString().toStdString(), "");
    waitForFrame();
    EXPECT_EQ(centre(), QColor(255, 0, 0));

    save("out vec4 display;\nvoid main() {\n    display = vec3(1.0, 0.0, 0.0);  // a vec3 where a vec4 goes\n}\n");
    ASSERT_TRUE(reloads.wait(10000));
    const std::string error = reloads.takeFirst().at(0).toString().toStdString();
    EXPECT_NE(error.find("display.frag:3"), std::string::npos) << error;
    waitForFrame();
    EXPECT_EQ(centre(), QColor(255, 0, 0)) << "the last shaders that compiled should keep running";
}

// A session saved and opened again, in another window: the same teeth and the same picture.
TEST_F(GuiTest, ASessionSavedAndOpenedAgainShowsTheSameImage) {
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleMolar().string())}));
    waitForRobustDentine();
    ASSERT_TRUE(window_->flipHeightAxis(0));
    waitForRobustDentine();
    // The same viewport size in both windows (the panels beside it size themselves to what they show).
    window_->viewport().setFixedSize(480, 360);
    window_->viewport().showStandardView(StandardView::Buccal);
    waitForFrame();
    // While the light through the tooth is walked, the status bar says how far it has come.
    if (window_->viewport().lightPending() && window_->viewport().lightProgress().second > 0) {
        EXPECT_TRUE(window_->frameStatus().contains("refining the light")) << window_->frameStatus().toStdString();
    }
    waitForSettledFrame();
    EXPECT_FALSE(window_->frameStatus().contains("refining")) << window_->frameStatus().toStdString();
    const QImage before = window_->viewport().grabFramebuffer();
    const auto file = scratchDir("gui-session") / "crown for Mrs. Ødegård.opal";
    ASSERT_TRUE(window_->saveSessionFile(QString::fromStdString(file.string()))) << window_->lastError().toStdString();
    EXPECT_FALSE(window_->autosave().changed()) << "a saved session leaves nothing to autosave";

    auto reopened = std::make_unique<gui::MainWindow>(plugins_);
    reopened->setErrorDialogsEnabled(false);
    reopened->resize(window_->size());
    reopened->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(reopened.get()));
    reopened->viewport().setFixedSize(480, 360);
    ASSERT_TRUE(reopened->openFiles({QString::fromStdString(file.string())})) << reopened->lastError().toStdString();
    EXPECT_FALSE(reopened->dentinePending()) << "the dentine comes with the session";
    EXPECT_TRUE(reopened->scene().teeth.front().heightAxisOverridden());
    waitForSettledFrame(*reopened);
    const QImage after = reopened->viewport().grabFramebuffer();
    ASSERT_EQ(before.size(), after.size());
    EXPECT_TRUE(before == after) << "the reopened session should show the identical image";
    EXPECT_EQ(reopened->sessionFile().toStdString(), file.string());
}

TEST_F(GuiTest, ASessionThatFailsToOpenLeavesTheSceneAsItWas) {
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleIncisor().string())}));
    const auto enamel = window_->scene().teeth.front().enamelShared();
    const auto file = scratchDir("gui-bad-session") / "broken.opal";
    std::ofstream(file) << "{\"opal_session\": 99, \"teeth\": []}";
    EXPECT_FALSE(window_->openFiles({QString::fromStdString(file.string())}));
    EXPECT_NE(window_->lastError().toStdString().find("saved by a newer Opal"), std::string::npos) << window_->lastError().toStdString();
    ASSERT_EQ(window_->scene().teeth.size(), 1u);
    EXPECT_EQ(window_->scene().teeth.front().enamelShared(), enamel);
}

namespace {
// The real opal, with its autosaves in `autosave_dir` (every `interval_ms` when given).
void startOpal(QProcess& opal, const std::filesystem::path& autosave_dir, const QStringList& arguments,
               const QString& interval_ms = {}) {
    auto environment = QProcessEnvironment::systemEnvironment();
    environment.insert("OPAL_AUTOSAVE_DIR", QString::fromStdString(autosave_dir.string()));
    if (!interval_ms.isEmpty()) environment.insert("OPAL_AUTOSAVE_INTERVAL_MS", interval_ms);
    environment.insert("QT_QPA_PLATFORM", "xcb");
    opal.setProcessEnvironment(environment);
    opal.start(QString::fromStdString((buildDir() / "bin" / "opal").string()), arguments);
}
}  // namespace

// The real thing: opal is started on a scan, autosaves, and is killed (kill -9); the next
// window finds what it left and takes it back.
TEST_F(GuiTest, WorkAutosavedBeforeACrashIsRecovered) {
    const auto dir = scratchDir("crash-autosave");
    QProcess opal;
    startOpal(opal, dir, {QString::fromStdString(sampleIncisor().string())}, "200");
    ASSERT_TRUE(opal.waitForStarted(10000));
    const auto autosave = dir / ("opal-" + std::to_string(opal.processId()) + ".opal");
    for (int waited = 0; !std::filesystem::exists(autosave) && waited < 30000; waited += 100) QTest::qWait(100);
    ASSERT_TRUE(std::filesystem::exists(autosave)) << "opal did not autosave into " << dir;
    QTest::qWait(300);  // let a save in progress finish or not: either way the last one is whole
    opal.kill();        // SIGKILL: no clean-up runs
    ASSERT_TRUE(opal.waitForFinished(10000));

    ASSERT_EQ(::setenv("OPAL_AUTOSAVE_DIR", dir.c_str(), 1), 0);
    auto next = std::make_unique<gui::MainWindow>(plugins_);
    ::setenv("OPAL_AUTOSAVE_DIR", (scratchDir("autosave")).c_str(), 1);
    next->setErrorDialogsEnabled(false);
    const auto found = next->recoverableAutosaves();
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found.front(), autosave);
    ASSERT_TRUE(next->recoverAutosave(found.front())) << next->lastError().toStdString();
    ASSERT_EQ(next->scene().teeth.size(), 1u);
    EXPECT_EQ(next->scene().teeth.front().triangleCount(), 3512u);
    EXPECT_TRUE(next->autosave().changed()) << "recovered work is unsaved work";
    EXPECT_FALSE(std::filesystem::exists(autosave)) << "taken back, the autosave goes";
}

TEST_F(GuiTest, AClosedOpalLeavesNoAutosaveBehind) {
    const auto dir = scratchDir("clean-exit");
    QProcess opal;
    const auto shot = dir / "window.png";
    startOpal(opal, dir, {QString::fromStdString(sampleIncisor().string()), "--screenshot", QString::fromStdString(shot.string())});
    ASSERT_TRUE(opal.waitForFinished(60000));
    EXPECT_EQ(opal.exitCode(), 0) << opal.readAllStandardError().toStdString();
    std::vector<std::string> left;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.path() != shot) left.push_back(entry.path().filename().string());
    EXPECT_TRUE(left.empty()) << left.front();
}

// A scan in another unit: the incisor sample written ten times too large. The teeth panel says
// so, offers 0.1, and scales every surface as one undoable edit.
TEST_F(GuiTest, AScanOfASizeNoToothHasIsReportedAndScaledFromTheTeethPanel) {
    const auto dir = scratchDir("wrong-unit");
    const auto large = dir / "incisor_in_tenths.obj";
    {
        std::ifstream in(sampleIncisor());
        std::ofstream out(large);
        std::string line;
        while (std::getline(in, line)) {
            if (line.rfind("v ", 0) == 0) {
                std::istringstream words(line.substr(2));
                double x, y, z;
                words >> x >> y >> z;
                out << "v " << 10 * x << " " << 10 * y << " " << 10 * z << "\n";
            } else {
                out << line << "\n";
            }
        }
    }
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(large.string())})) << window_->lastError().toStdString();
    const double before = window_->scene().teeth.front().bounds().diagonal();
    gui::ToothPanel& panel = window_->toothPanel();
    EXPECT_TRUE(panel.sizeNote().text().contains("larger than any tooth")) << panel.sizeNote().text().toStdString();
    EXPECT_DOUBLE_EQ(panel.scaleFactor().value(), 0.1);
    EXPECT_TRUE(window_->statusBar()->currentMessage().contains("is it in another unit")) << window_->statusBar()->currentMessage().toStdString();
    QTest::mouseClick(&panel.applyScale(), Qt::LeftButton);
    EXPECT_NEAR(window_->scene().teeth.front().bounds().diagonal(), before / 10, before * 1e-6);
    EXPECT_TRUE(window_->dentinePending()) << "a scaled tooth needs its dentine built again";
    EXPECT_FALSE(panel.sizeNote().text().contains("larger than any tooth")) << panel.sizeNote().text().toStdString();
    EXPECT_DOUBLE_EQ(panel.scaleFactor().value(), 1.0);
    window_->editor().undoStack().undo();
    EXPECT_NEAR(window_->scene().teeth.front().bounds().diagonal(), before, before * 1e-6);
    waitForRobustDentine();
}

// What leaves Opal for the patient and the lab, through the real window: images at a chosen size
// (transparent if asked), turntables, the edited mesh; and how the viewport shows the scene:
// layer views, display transforms, lighting, recent files.

#include "GuiFixture.h"

#include "opal/app/SceneLoading.h"
#include "opal/io/Image.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QMenu>
#include <QUndoStack>

#include <fstream>

#include <glm/geometric.hpp>

using namespace opal;
using namespace opal::test;

class OutputTest : public GuiTest {
protected:
    void SetUp() override {
        GuiTest::SetUp();
        ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleMolar().string())})) << window_->lastError().toStdString();
        waitForRobustDentine();
        waitForFrame();
    }
    QImage frame() {
        waitForSettledFrame();
        return window_->viewport().grabFramebuffer();
    }
};

TEST_F(OutputTest, AnImageIsWrittenAtTheChosenSizeAndTransparentWhereThereIsNoTooth) {
    const auto folder = scratchDir("gui-export");
    const auto png = folder / "for the patient.png";
    ASSERT_TRUE(window_->exportImageFile(QString::fromStdString(png.string()), {400, 300, true, 0}))
        << window_->lastError().toStdString();
    auto image = readImage(png);
    ASSERT_TRUE(image) << image.error();
    EXPECT_EQ(image->width, 400);
    EXPECT_EQ(image->height, 300);
    ASSERT_EQ(image->channels, 4);
    EXPECT_EQ(image->at(0, 0, 3), 0.0f) << "the background is transparent";
    EXPECT_EQ(image->at(200, 150, 3), 1.0f) << "the tooth, fitted in the middle, is opaque";

    const auto exr = folder / "linear.exr";
    ASSERT_TRUE(window_->exportImageFile(QString::fromStdString(exr.string()), {200, 150, false, 0}));
    auto linear = readImage(exr);
    ASSERT_TRUE(linear) << linear.error();
    EXPECT_EQ(linear->channels, 3);
    EXPECT_GT(linear->at(100, 75, 0) + linear->at(100, 75, 1) + linear->at(100, 75, 2), 0.0f);

    // A JPEG cannot be transparent: said, and nothing written.
    const auto jpeg = folder / "clear.jpg";
    EXPECT_FALSE(window_->exportImageFile(QString::fromStdString(jpeg.string()), {200, 150, true, 0}));
    EXPECT_TRUE(window_->lastError().contains("JPEG has no transparency")) << window_->lastError().toStdString();
    EXPECT_FALSE(std::filesystem::exists(jpeg));
    EXPECT_TRUE(window_->exportImageFile(QString::fromStdString(jpeg.string()), {200, 150, false, 0}));
    EXPECT_TRUE(std::filesystem::exists(jpeg));
}

TEST_F(OutputTest, ATurntableGoesRoundAndLeavesTheCameraWhereItWas) {
    const auto folder = scratchDir("gui-turntable");
    const Camera before = window_->scene().camera;
    ASSERT_TRUE(window_->exportImageFile(QString::fromStdString((folder / "turn.png").string()), {160, 120, false, 4}));
    std::vector<FloatImage> frames;
    for (int i = 1; i <= 4; ++i) {
        auto image = readImage(folder / ("turn_000" + std::to_string(i) + ".png"));
        ASSERT_TRUE(image) << image.error();
        frames.push_back(std::move(image).value());
    }
    EXPECT_FALSE(std::filesystem::exists(folder / "turn_0005.png"));
    EXPECT_NE(frames[0].pixels, frames[1].pixels) << "the second frame is a quarter turn on";
    EXPECT_EQ(window_->scene().camera.eye(), before.eye());
    EXPECT_EQ(window_->scene().camera.target(), before.target());
}

TEST_F(OutputTest, TheEditedCrownIsSavedAsAMeshThatReadsBackTheSame) {
    window_->setSculpting(true);
    window_->sculptTool().settings() = {BrushKind::Inflate, 2.0, 1.0};
    gui::Viewport& viewport = window_->viewport();
    const QPointF centre(viewport.width() / 2.0, viewport.height() / 2.0);
    const Camera::Ray ray = viewport.rayAt(centre);
    ASSERT_TRUE(window_->sculptTool().press(ray, centre));
    window_->sculptTool().release();
    const ToothMesh& edited = window_->scene().teeth.front().enamel();
    for (const char* extension : {".ply", ".stl", ".obj"}) {
        const auto file = scratchDir(std::string("gui-mesh") + extension) / (std::string("crown") + extension);
        ASSERT_TRUE(window_->exportToothMesh(0, QString::fromStdString(file.string()))) << window_->lastError().toStdString();
        std::vector<Tooth> teeth;
        ASSERT_TRUE(importScans(plugins_, {file}, teeth));
        ASSERT_EQ(teeth.size(), 1u);
        EXPECT_EQ(teeth.front().triangleCount(), edited.n_faces()) << extension;
        // The same surface: its bounds to the micrometre (OBJ writes decimals).
        const Aabb a = teeth.front().bounds(), b = boundingBox(edited);
        EXPECT_LT(glm::length(a.min - b.min) + glm::length(a.max - b.max), 1e-3) << extension;
    }
    EXPECT_FALSE(window_->exportToothMesh(3, "/tmp/none.stl"));
}

TEST_F(OutputTest, TheLayerViewsShowTheThicknessMapAndSplitWithTheRealisticImage) {
    const QImage realistic = frame();
    window_->setLayerView({LayerView::EnamelThickness, {}, 3.0, false});
    const QImage thickness = frame();
    EXPECT_GT(meanAbsoluteDifference(realistic, thickness), 2.0);
    // Viridis: the tooth's pixels are coloured, green above red (no grey pixel of a tooth).
    const QColor middle = thickness.pixelColor(thickness.width() / 2, thickness.height() / 2);
    EXPECT_GT(middle.green(), middle.red() + 20) << middle.name().toStdString();
    window_->setLayerView({LayerView::EnamelThickness, {}, 3.0, true});
    const QImage split = frame();
    int left_same = 0, right_same = 0;
    for (int y = 0; y < split.height(); y += 4)
        for (int x = 0; x < split.width(); x += 4) {
            const bool same_as_realistic = split.pixel(x, y) == realistic.pixel(x, y);
            (x < split.width() / 2 ? left_same : right_same) += same_as_realistic;
        }
    EXPECT_GT(left_same, 10 * std::max(right_same, 1)) << "the left half is the realistic image";
    window_->setLayerView({});
    EXPECT_TRUE(frame() == realistic);
}

TEST_F(OutputTest, TheDisplayViewAndTheLightingChangeTheImageLive) {
    const QImage standard = frame();
    gui::LightingPanel& lighting = window_->lightingPanel();
    ASSERT_GE(lighting.views().count(), 2) << "the OpenColorIO config offers a standard and a filmic view";
    const int filmic = lighting.views().findText("Filmic");
    ASSERT_GE(filmic, 0);
    ASSERT_TRUE(window_->setDisplay("sRGB", "Filmic")) << window_->lastError().toStdString();
    EXPECT_FALSE(window_->viewport().frameSettings().tone_mapping);
    const QImage film = frame();
    EXPECT_GT(meanAbsoluteDifference(standard, film), 0.5);
    ASSERT_TRUE(window_->setDisplay("sRGB", "Standard"));
    EXPECT_TRUE(frame() == standard);

    // Rotating the environment half a turn lights the tooth from the other side.
    QDoubleSpinBox* rotation = nullptr;
    for (QDoubleSpinBox* box : lighting.findChildren<QDoubleSpinBox*>())
        if (box->suffix() == "°") rotation = box;
    ASSERT_NE(rotation, nullptr);
    rotation->setValue(180.0);
    EXPECT_EQ(window_->scene().environment.rotation_degrees, 180.0);
    EXPECT_GT(meanAbsoluteDifference(standard, frame()), 0.3);
}

TEST_F(OutputTest, OpenedFilesAreRememberedForTheNextStart) {
    const QString molar = QFileInfo(QString::fromStdString(sampleMolar().string())).absoluteFilePath();
    ASSERT_FALSE(window_->recentFiles().isEmpty());
    EXPECT_EQ(window_->recentFiles().front(), molar);
    ASSERT_TRUE(window_->openFiles({QString::fromStdString(sampleIncisor().string())}));
    EXPECT_EQ(window_->recentFiles().size() >= 2 ? window_->recentFiles()[1] : QString(), molar);
    // A window started afterwards offers them in File > Open recent.
    gui::MainWindow next(plugins_);
    QMenu* recent = nullptr;
    for (QMenu* menu : next.findChildren<QMenu*>())
        if (menu->title() == "Open &recent") recent = menu;
    ASSERT_NE(recent, nullptr);
    ASSERT_GE(recent->actions().size(), 2);
    EXPECT_EQ(recent->actions()[0]->text(), "incisor_upper_central_lowpoly.obj");
    EXPECT_EQ(recent->actions()[1]->toolTip(), molar);
}

TEST_F(OutputTest, AScanOpensOnAWorkerWhileTheWindowStaysResponsive) {
    const auto molar = window_->scene().teeth.front().enamelShared();
    QSignalSpy finished(window_.get(), &gui::MainWindow::importFinished);
    window_->openFilesInBackground({QString::fromStdString(sampleIncisor().string())});
    EXPECT_TRUE(window_->importing());
    EXPECT_EQ(window_->scene().teeth.front().enamelShared(), molar) << "nothing changes until the import is done";
    ASSERT_TRUE(finished.wait(30000));
    EXPECT_TRUE(finished.front().front().toBool());
    EXPECT_FALSE(window_->importing());
    ASSERT_EQ(window_->scene().teeth.size(), 1u);
    EXPECT_EQ(window_->scene().teeth.front().name(), "incisor_upper_central_lowpoly");
    EXPECT_TRUE(window_->scene().teeth.front().dentineMatchesEnamel()) << "it comes with its stand-in dentine";
    EXPECT_EQ(window_->editor().undoStack().count(), 0);
}

TEST_F(OutputTest, ACancelledOrFailedImportLeavesTheSceneAsItWas) {
    const auto molar = window_->scene().teeth.front().enamelShared();
    QSignalSpy finished(window_.get(), &gui::MainWindow::importFinished);
    window_->openFilesInBackground({QString::fromStdString(sampleIncisor().string())});
    window_->cancelImport();
    ASSERT_EQ(finished.count(), 1);
    EXPECT_FALSE(finished.front().front().toBool());
    QTest::qWait(1500);  // the worker finishes the file it was reading; its teeth are dropped
    EXPECT_EQ(finished.count(), 1);
    EXPECT_EQ(window_->scene().teeth.front().enamelShared(), molar);

    const auto garbage = scratchDir("gui-import") / "not a scan.stl";
    std::ofstream(garbage) << "this is not an STL file";
    window_->openFilesInBackground({QString::fromStdString(garbage.string())});
    ASSERT_TRUE(finished.wait(30000));
    EXPECT_FALSE(finished.back().front().toBool());
    EXPECT_TRUE(window_->lastError().startsWith(QString::fromStdString(garbage.string()))) << window_->lastError().toStdString();
    EXPECT_EQ(window_->scene().teeth.front().enamelShared(), molar);
}

#pragma once
// The OpenGL viewport: renders the scene with the plugin pipeline and turns the camera with the
// mouse. Left drag orbits, middle drag (or Shift + left drag) pans, the wheel zooms towards the
// target, a double click fits the teeth into view. With a tool active (a brush, the gizmo), a
// left press on what the tool acts on goes to the tool, and right drag orbits.

#include "ViewportTool.h"

#include "opal/plugin/PluginRegistry.h"
#include "opal/render/LayerView.h"
#include "opal/render/PipelineFactory.h"
#include "opal/render/Renderer.h"
#include "opal/scene/Scene.h"

#include <QOpenGLWidget>
#include <QPoint>

#include <memory>
#include <optional>

class QOpenGLFunctions_4_5_Core;

namespace opal::gui {

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    Viewport(const PluginRegistry& plugins, Scene& scene, QWidget* parent = nullptr);
    ~Viewport() override;

    void fitView();
    void showStandardView(StandardView view);
    bool pipelineReady() const { return renderer_ != nullptr; }
    // Whether the picture is still on its way: the material's tables or a tooth's light through
    // its shape being walked (each frame meanwhile draws what there is, and another follows).
    bool lightPending() const;
    // Of the light being walked through the teeth: the passes shown so far and wanted in all
    // (0 of 0 when none is being walked).
    std::pair<int, int> lightProgress() const;
    // Builds the pipeline again, its shaders read anew from the override directories. If that
    // fails (a GLSL error, say), the pipeline that was running stays, and the error is returned.
    Status reloadShaders();

    // What the viewport shows: the realistic image, a layer view, or both side by side.
    void setLayerView(const LayerViewChoice& choice);
    const LayerViewChoice& layerView() const { return layer_view_; }
    // The thinnest wall of the teeth drawn last (the wall thickness view's report).
    std::optional<GpuScene::ThinnestWall> thinnestWall() const {
        return renderer_ ? renderer_->thinnestWall() : std::nullopt;
    }
    // The display and view of the display transform (a new pipeline), and the frame's settings
    // (background, tone mapping).
    Status setPipelineChoice(const PipelineChoice& choice);
    const PipelineChoice& pipelineChoice() const { return pipeline_choice_; }
    void setFrameSettings(const FrameSettings& settings);
    const FrameSettings& frameSettings() const { return frame_settings_; }

    // Renders the scene once more at any size, off screen, and reads it back: display code
    // values, or the scene-linear radiance (for EXR). The camera keeps its aspect by widening
    // or narrowing the view.
    Result<FloatImage> renderImage(int width, int height, const FrameSettings& settings, bool scene_linear);

    // The tool the left button drives (nullptr: the camera only). Not owned.
    void setTool(ViewportTool* tool);
    ViewportTool* tool() const { return tool_; }
    // The camera ray through a point of the widget (pixels, from the top left).
    Camera::Ray rayAt(QPointF position) const;
    double aspect() const;

signals:
    void frameRendered(double gpu_ms, double wall_ms);
    void renderError(const QString& message);
    // After reloadShaders: an empty message when the new shaders run, else why they do not.
    void shadersReloaded(const QString& error);
    // A left click that did not drag (selecting a tooth), with the ray through it.
    void clicked(const opal::Camera::Ray& ray);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void releaseGl();

    const PluginRegistry& plugins_;
    Scene& scene_;
    QOpenGLFunctions_4_5_Core* gl_ = nullptr;
    Status buildPipeline();

    std::unique_ptr<Renderer> renderer_;
    LayerViewPresenter presenter_;
    LayerViewChoice layer_view_;
    PipelineChoice pipeline_choice_;
    FrameSettings frame_settings_;
    QPoint last_mouse_;
    QPoint press_position_;
    ViewportTool* tool_ = nullptr;
    QWidget* overlay_ = nullptr;
    bool tool_dragging_ = false;
    bool dragged_ = false;
    bool reported_error_ = false;
};

}  // namespace opal::gui

#pragma once
// The OpenGL viewport: renders the scene with the plugin pipeline and turns the camera with the
// mouse. Left drag orbits, middle drag (or Shift + left drag) pans, the wheel zooms towards the
// target, a double click fits the teeth into view.

#include "opal/plugin/PluginRegistry.h"
#include "opal/render/Renderer.h"
#include "opal/scene/Scene.h"

#include <QOpenGLWidget>
#include <QPoint>

#include <memory>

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
    // Builds the pipeline again, its shaders read anew from the override directories. If that
    // fails (a GLSL error, say), the pipeline that was running stays, and the error is returned.
    Status reloadShaders();

signals:
    void frameRendered(double gpu_ms, double wall_ms);
    void renderError(const QString& message);
    // After reloadShaders: an empty message when the new shaders run, else why they do not.
    void shadersReloaded(const QString& error);

protected:
    void initializeGL() override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
    double aspect() const;
    void releaseGl();

    const PluginRegistry& plugins_;
    Scene& scene_;
    QOpenGLFunctions_4_5_Core* gl_ = nullptr;
    std::unique_ptr<Renderer> renderer_;
    QPoint last_mouse_;
    bool reported_error_ = false;
};

}  // namespace opal::gui

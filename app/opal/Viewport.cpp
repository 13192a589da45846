#include "Viewport.h"

#include "SoftwareOpenGl.h"

#include "opal/render/GlDebugOutput.h"
#include "opal/render/PipelineFactory.h"

#include <QElapsedTimer>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QOpenGLFunctions_4_5_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QPainter>
#include <QTimer>
#include <QWheelEvent>

#include <cmath>

namespace opal::gui {

namespace {
// Handles and the brush outline, drawn by QPainter in a transparent child: moving the pointer
// repaints it alone, without rendering a frame.
class ToolOverlay : public QWidget {
public:
    explicit ToolOverlay(Viewport& viewport) : QWidget(&viewport), viewport_(viewport) {
        setAttribute(Qt::WA_TransparentForMouseEvents);
        setAttribute(Qt::WA_NoSystemBackground);
        setAttribute(Qt::WA_TranslucentBackground);
    }

protected:
    void paintEvent(QPaintEvent*) override {
        if (!viewport_.tool()) return;
        QPainter painter(this);
        painter.setRenderHint(QPainter::Antialiasing);
        viewport_.tool()->paintOverlay(painter);
    }

private:
    Viewport& viewport_;
};
}  // namespace

Viewport::Viewport(const PluginRegistry& plugins, Scene& scene, QWidget* parent)
    : QOpenGLWidget(parent), plugins_(plugins), scene_(scene) {
    setMinimumSize(320, 240);
    setFocusPolicy(Qt::StrongFocus);
    overlay_ = new ToolOverlay(*this);
}

void Viewport::resizeEvent(QResizeEvent* event) {
    QOpenGLWidget::resizeEvent(event);
    overlay_->setGeometry(rect());
}

Viewport::~Viewport() {
    // QOpenGLWidget's own destructor, which runs after this one, destroys the context, whose
    // aboutToBeDestroyed would then call releaseGl on what is no longer a Viewport: disconnect
    // it and free our objects now.
    if (context()) disconnect(context(), nullptr, this, nullptr);
    releaseGl();
}

void Viewport::releaseGl() {
    if (!renderer_) return;
    makeCurrent();
    renderer_->release();
    renderer_.reset();
    doneCurrent();
}

double Viewport::aspect() const { return static_cast<double>(std::max(width(), 1)) / std::max(height(), 1); }

void Viewport::initializeGL() {
    // The GL context dies with the widget's window (re-parenting makes a new one): free our
    // objects while it is still current.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGl, Qt::UniqueConnection);
    auto fail = [this](const std::string& message) {
        // Report after initialisation has returned, so that the dialog does not run inside it.
        QTimer::singleShot(0, this, [this, message] { emit renderError(QString::fromStdString(message)); });
    };
    if (const Status version = checkOpenGlVersion(); !version)
        return fail(version.error() + "\n\n" + softwareOpenGlHint());
    startGlDebugOutput(*context());
    gl_ = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(context());
    if (!gl_) return fail("OpenGL 4.5 core functions are not available: " + openGlRendererString());
    auto renderer = createRenderer(*gl_, plugins_);
    if (!renderer) return fail(renderer.error());
    renderer_ = std::move(renderer).value();
}

Status Viewport::reloadShaders() {
    if (!gl_) return makeError("there is no OpenGL 4.5 pipeline to reload");
    makeCurrent();
    auto renderer = createRenderer(*gl_, plugins_);
    if (renderer) {
        if (renderer_) renderer_->release();
        renderer_ = std::move(renderer).value();
        reported_error_ = false;
    }
    doneCurrent();
    const Status status = renderer ? Status::success() : makeError(renderer.error());
    emit shadersReloaded(status ? QString() : QString::fromStdString(status.error()));
    update();
    return status;
}

void Viewport::paintGL() {
    const int w = static_cast<int>(std::lround(width() * devicePixelRatioF()));
    const int h = static_cast<int>(std::lround(height() * devicePixelRatioF()));
    if (!renderer_) {
        QOpenGLFunctions* f = context()->functions();
        f->glClearColor(0.2f, 0.2f, 0.22f, 1.f);
        f->glClear(GL_COLOR_BUFFER_BIT);
        return;
    }
    QElapsedTimer timer;
    timer.start();
    scene_.camera.setClipRangeFor(scene_.bounds());
    auto timing = renderer_->render(scene_, w, h, FrameSettings{});
    if (!timing) {
        if (!reported_error_) emit renderError(QString::fromStdString(timing.error()));
        reported_error_ = true;
        return;
    }
    renderer_->blitOutput(display_output, defaultFramebufferObject(), w, h);
    overlay_->update();
    emit frameRendered(timing->gpu_ms, static_cast<double>(timer.nsecsElapsed()) * 1e-6);
}

void Viewport::fitView() {
    scene_.camera.fit(scene_.bounds(), aspect());
    update();
}

void Viewport::showStandardView(StandardView view) {
    applyStandardView(scene_, view, aspect(), scene_.camera);
    update();
}

void Viewport::setTool(ViewportTool* tool) {
    if (tool_dragging_ && tool_) tool_->release();
    tool_dragging_ = false;
    tool_ = tool;
    setMouseTracking(tool != nullptr);  // the brush's ring follows the pointer
    update();
}

Camera::Ray Viewport::rayAt(QPointF position) const {
    if (tool_) tool_->setFocalPixels(0.5 * height() / std::tan(0.5 * scene_.camera.fovYDegrees() * M_PI / 180.0));
    const double x = 2.0 * position.x() / std::max(width(), 1) - 1.0;
    const double y = 1.0 - 2.0 * position.y() / std::max(height(), 1);
    return scene_.camera.rayThrough(x, y, aspect());
}

void Viewport::mousePressEvent(QMouseEvent* event) {
    last_mouse_ = press_position_ = event->position().toPoint();
    dragged_ = false;
    const bool plain_left = event->button() == Qt::LeftButton && !(event->modifiers() & Qt::ShiftModifier);
    if (tool_ && plain_left) {
        scene_.camera.setClipRangeFor(scene_.bounds());
        tool_dragging_ = tool_->press(rayAt(event->position()), event->position());
        if (tool_dragging_) update();
    }
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    if (tool_dragging_) {
        tool_dragging_ = false;
        tool_->release();
        update();
        return;
    }
    if (!dragged_) emit clicked(rayAt(event->position()));
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
    const QPoint position = event->position().toPoint();
    const QPoint delta = position - last_mouse_;
    last_mouse_ = position;
    if ((position - press_position_).manhattanLength() > 3) dragged_ = true;
    if (tool_dragging_) {
        tool_->drag(rayAt(event->position()), event->position());
        update();
        overlay_->update();
        return;
    }
    if (tool_ && event->buttons() == Qt::NoButton) {
        tool_->hover(rayAt(event->position()), event->position());
        overlay_->update();  // the overlay follows the pointer without a new frame
        return;
    }
    const bool pan = (event->buttons() & Qt::MiddleButton) ||
                     ((event->buttons() & Qt::LeftButton) && (event->modifiers() & Qt::ShiftModifier));
    if (pan) {
        scene_.camera.pan(static_cast<double>(delta.x()) / std::max(height(), 1),
                          static_cast<double>(delta.y()) / std::max(height(), 1));
    } else if (event->buttons() & (Qt::LeftButton | Qt::RightButton)) {
        // A drag across the whole height turns the teeth by half a turn.
        const double radians_per_pixel = M_PI / std::max(height(), 1);
        scene_.camera.orbit(-delta.x() * radians_per_pixel, -delta.y() * radians_per_pixel);
    } else {
        return;
    }
    update();
}

void Viewport::wheelEvent(QWheelEvent* event) {
    const double notches = event->angleDelta().y() / 120.0;
    scene_.camera.zoom(std::pow(0.85, notches));
    update();
}

void Viewport::mouseDoubleClickEvent(QMouseEvent*) { fitView(); }

}  // namespace opal::gui

#include "Viewport.h"

#include "SoftwareOpenGl.h"

#include "opal/optics/LayeredTransportTable.h"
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
        QPainter painter(this);
        painter.setRenderHint(QPainter::Antialiasing);
        paintLayerLabels(painter);
        if (viewport_.tool()) viewport_.tool()->paintOverlay(painter);
    }

private:
    // The thickness map's legend, and in a split view the line between the halves.
    void paintLayerLabels(QPainter& painter) {
        const LayerViewChoice& choice = viewport_.layerView();
        if (choice.view == LayerView::Realistic) return;
        const int left = choice.split ? width() / 2 : 0;
        painter.setPen(QColor(255, 255, 255, 200));
        if (choice.split) painter.drawLine(left, 0, left, height());
        if (choice.view != LayerView::EnamelThickness && choice.view != LayerView::WallThickness) return;
        const bool wall = choice.view == LayerView::WallThickness;
        const QRect bar(width() - 34, 40, 14, std::max(height() - 80, 40));
        QLinearGradient gradient(bar.bottomLeft(), bar.topLeft());
        for (int i = 0; i <= 16; ++i) {
            const glm::vec3 c = viridis(i / 16.0);
            gradient.setColorAt(i / 16.0, QColor::fromRgbF(c.r, c.g, c.b));
        }
        painter.fillRect(bar, gradient);
        painter.drawRect(bar);
        const QFontMetrics metrics(painter.font());
        for (int i = 0; i <= 4; ++i) {
            const double mm = choice.thickness_range_mm * i / 4.0;
            const QString label = QString("%1 mm").arg(mm, 0, 'f', mm < 10 ? 2 : 1);
            const int y = bar.bottom() - int(std::lround(bar.height() * i / 4.0));
            painter.drawText(bar.left() - 6 - metrics.horizontalAdvance(label), y + metrics.ascent() / 2, label);
        }
        if (!wall) {
            painter.drawText(QRect(width() - 160, 8, 150, 24), Qt::AlignRight, "Enamel along the view");
            return;
        }
        // The wall's report: the legend's title, what is red, and the thinnest wall.
        QString report = QString("Wall behind the surface\nred: under %1 mm").arg(choice.wall_minimum_mm, 0, 'f', 2);
        if (const auto thinnest = viewport_.thinnestWall())
            report += QString("\nthinnest: %1 mm").arg(thinnest->mm, 0, 'f', 2);
        painter.drawText(QRect(width() - 260, 8, 250, 60), Qt::AlignRight | Qt::AlignTop, report);
    }

public:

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
    presenter_.release(*gl_);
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
    if (const Status built = buildPipeline(); !built) return fail(built.error());
}

Status Viewport::buildPipeline() {
    auto renderer = createRenderer(*gl_, plugins_, pipeline_choice_);
    if (!renderer) return makeError(renderer.error());
    LayerViewPresenter presenter;
    if (const Status ready = presenter.initialise(*gl_, ShaderLibrary()); !ready) {
        (*renderer)->release();
        return ready;
    }
    if (renderer_) renderer_->release();
    presenter_.release(*gl_);
    renderer_ = std::move(renderer).value();
    presenter_ = presenter;
    return Status::success();
}

void Viewport::setLayerView(const LayerViewChoice& choice) {
    layer_view_ = choice;
    update();
    overlay_->update();
}

void Viewport::setFrameSettings(const FrameSettings& settings) {
    frame_settings_ = settings;
    update();
}

Status Viewport::setPipelineChoice(const PipelineChoice& choice) {
    const PipelineChoice previous = pipeline_choice_;
    pipeline_choice_ = choice;
    if (!gl_) return Status::success();  // used when the GL is initialised
    makeCurrent();
    const Status built = buildPipeline();
    doneCurrent();
    if (!built) pipeline_choice_ = previous;  // the running pipeline stays
    update();
    return built;
}

Result<FloatImage> Viewport::renderImage(int width, int height, const FrameSettings& settings, bool scene_linear) {
    if (!renderer_) return makeError("there is no OpenGL pipeline to render with");
    makeCurrent();
    scene_.camera.setClipRangeFor(scene_.bounds());
    auto timing = renderer_->render(scene_, width, height, settings);
    Result<FloatImage> image = timing ? renderer_->read(scene_linear ? radiance_output : display_output)
                                      : Result<FloatImage>(makeError(timing.error()));
    doneCurrent();
    update();  // the next frame renders at the viewport's size again
    return image;
}

Status Viewport::reloadShaders() {
    if (!gl_) return makeError("there is no OpenGL 4.5 pipeline to reload");
    makeCurrent();
    const Status status = buildPipeline();
    if (status) reported_error_ = false;
    doneCurrent();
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
    FrameSettings interactive = frame_settings_;
    interactive.wait_for_material_tables = false;
    auto timing = renderer_->render(scene_, w, h, interactive);
    // A material whose transport tables are still being walked was drawn with the last ones, a
    // tooth whose light through its shape is being walked with its tables or the walk's passes
    // so far: look again shortly.
    if (lightPending())
        QTimer::singleShot(100, this, [this] { update(); });
    if (!timing) {
        if (!reported_error_) emit renderError(QString::fromStdString(timing.error()));
        reported_error_ = true;
        return;
    }
    renderer_->blitOutput(display_output, defaultFramebufferObject(), w, h);
    if (layer_view_.view != LayerView::Realistic)
        presenter_.draw(*gl_, *renderer_, layer_view_, glm::vec3(scene_.camera.eye()), scene_.environment.exposure_stops,
                        defaultFramebufferObject(), w, h, layer_view_.split ? w / 2 : 0);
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
                     ((event->buttons() & (Qt::LeftButton | Qt::RightButton)) && (event->modifiers() & Qt::ShiftModifier));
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

std::pair<int, int> Viewport::lightProgress() const {
    return renderer_ ? renderer_->transportProgress() : std::pair<int, int>{0, 0};
}

bool Viewport::lightPending() const {
    return renderer_ && scene_.material.enamel_scattering == EnamelScattering::LayeredTransport &&
           (!optics::layeredTransportTableReady(scene_.material) || renderer_->transportPending());
}

}  // namespace opal::gui

#include "TransformTool.h"

#include "Viewport.h"

#include "opal/mesh/MeshGeometry.h"

#include <QPainter>
#include <QPainterPath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace opal::gui {

namespace {
const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const QColor axis_colours[3] = {QColor(230, 70, 70), QColor(80, 200, 90), QColor(80, 130, 240)};
constexpr double pick_pixels = 7.0;

double distanceToSegment(QPointF p, QPointF a, QPointF b) {
    const QPointF ab = b - a;
    const double length2 = QPointF::dotProduct(ab, ab);
    const double t = length2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    const QPointF d = p - (a + t * ab);
    return std::hypot(d.x(), d.y());
}

ToothMesh transformed(const ToothMesh& mesh, const glm::dmat4& m) {
    ToothMesh result = mesh;
    for (const auto v : mesh.vertices()) {
        const glm::dvec4 p = m * glm::dvec4(toGlm(mesh.point(v)), 1.0);
        result.set_point(v, {float(p.x), float(p.y), float(p.z)});
    }
    recomputeNormals(result);
    return result;
}
}  // namespace

TransformTool::TransformTool(Scene& scene, SceneEditor& editor, Viewport& viewport, std::function<int()> selected, QObject* parent)
    : QObject(parent), scene_(scene), editor_(editor), viewport_(viewport), selected_(std::move(selected)) {}

std::optional<TransformTool::Frame> TransformTool::frame() const {
    const int index = selected_();
    if (index < 0 || std::size_t(index) >= scene_.teeth.size()) return std::nullopt;
    const Tooth& tooth = scene_.teeth[std::size_t(index)];
    // The arrows cover about a sixth of the view's height, whatever the zoom.
    const glm::dvec3 centre = tooth.bounds().centre();
    const double distance = glm::length(centre - scene_.camera.eye());
    const double size = distance * std::tan(0.5 * glm::radians(scene_.camera.fovYDegrees())) / 3.0;
    return Frame{centre, size};
}

std::optional<QPointF> TransformTool::project(const glm::dvec3& point) const {
    const glm::dvec4 clip = scene_.camera.projection(viewport_.aspect()) * scene_.camera.view() * glm::dvec4(point, 1.0);
    if (!(clip.w > 1e-9)) return std::nullopt;
    return QPointF((clip.x / clip.w + 1.0) * 0.5 * viewport_.width(), (1.0 - clip.y / clip.w) * 0.5 * viewport_.height());
}

std::vector<QPointF> TransformTool::ring(int axis, const Frame& f) const {
    const glm::dvec3 u = axes[(axis + 1) % 3], w = axes[(axis + 2) % 3];
    std::vector<QPointF> points;
    for (int i = 0; i <= 64; ++i) {
        const double angle = 2.0 * M_PI * i / 64.0;
        if (const auto p = project(f.centre + 0.75 * f.size_mm * (std::cos(angle) * u + std::sin(angle) * w))) points.push_back(*p);
    }
    return points;
}

std::optional<QPointF> TransformTool::handlePoint(Handle handle) const {
    const auto f = frame();
    if (!f) return std::nullopt;
    switch (handle) {
    case Handle::MoveX: case Handle::MoveY: case Handle::MoveZ: {
        const int axis = int(handle) - int(Handle::MoveX);
        return project(f->centre + 0.9 * f->size_mm * axes[axis]);
    }
    case Handle::TurnX: case Handle::TurnY: case Handle::TurnZ: {
        // The point of the ring farthest from the centre on screen that picks this ring (the
        // rings cross each other, and the arrows cross them).
        const int axis = int(handle) - int(Handle::TurnX);
        const auto centre = project(f->centre);
        if (!centre) return std::nullopt;
        std::vector<QPointF> points = ring(axis, *f);
        const auto from_centre = [&](QPointF p) { return std::hypot(p.x() - centre->x(), p.y() - centre->y()); };
        std::sort(points.begin(), points.end(), [&](QPointF a, QPointF b) { return from_centre(a) > from_centre(b); });
        for (const QPointF& p : points)
            if (handleAt(p) == handle) return p;
        return std::nullopt;
    }
    case Handle::Scale: return project(f->centre);
    case Handle::None: break;
    }
    return std::nullopt;
}

TransformTool::Handle TransformTool::handleAt(QPointF position) const {
    const auto f = frame();
    if (!f) return Handle::None;
    const auto centre = project(f->centre);
    if (!centre) return Handle::None;
    if (std::abs(position.x() - centre->x()) <= pick_pixels && std::abs(position.y() - centre->y()) <= pick_pixels)
        return Handle::Scale;
    for (int axis = 0; axis < 3; ++axis)
        if (const auto tip = project(f->centre + f->size_mm * axes[axis]); tip && distanceToSegment(position, *centre, *tip) < pick_pixels)
            return Handle(int(Handle::MoveX) + axis);
    for (int axis = 0; axis < 3; ++axis) {
        const std::vector<QPointF> points = ring(axis, *f);
        for (std::size_t i = 1; i < points.size(); ++i)
            if (distanceToSegment(position, points[i - 1], points[i]) < pick_pixels) return Handle(int(Handle::TurnX) + axis);
    }
    return Handle::None;
}

bool TransformTool::press(const Camera::Ray&, QPointF position) {
    active_ = handleAt(position);
    if (active_ == Handle::None) return false;
    tooth_ = selected_();
    before_ = scene_.teeth;
    start_frame_ = *frame();
    press_position_ = last_position_ = position;
    accumulated_ = 0.0;
    return true;
}

void TransformTool::drag(const Camera::Ray&, QPointF position) {
    if (active_ == Handle::None) return;
    const Frame& f = start_frame_;
    const auto centre = project(f.centre);
    if (!centre) return;
    glm::dmat4 transform(1.0);
    bool rigid = true;
    if (active_ == Handle::MoveX || active_ == Handle::MoveY || active_ == Handle::MoveZ) {
        // The pointer's travel along the arrow on screen, in millimetres along the axis.
        const int axis = int(active_) - int(Handle::MoveX);
        const auto tip = project(f.centre + f.size_mm * axes[axis]);
        if (!tip) return;
        const QPointF along = *tip - *centre;
        const double pixels_per_mm = std::hypot(along.x(), along.y()) / f.size_mm;
        if (pixels_per_mm < 1e-6) return;  // the axis points at the eye
        const QPointF travel = position - press_position_;
        const double mm = QPointF::dotProduct(travel, along) / std::hypot(along.x(), along.y()) / pixels_per_mm;
        transform = glm::translate(glm::dmat4(1.0), mm * axes[axis]);
    } else if (active_ == Handle::TurnX || active_ == Handle::TurnY || active_ == Handle::TurnZ) {
        // The angle the pointer has swept about the gizmo's centre on screen; an axis pointing
        // away from the eye turns the other way on screen.
        const int axis = int(active_) - int(Handle::TurnX);
        const QPointF a = last_position_ - *centre, b = position - *centre;
        const double swept = std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
        const glm::dvec3 to_eye = scene_.camera.eye() - f.centre;
        accumulated_ += glm::dot(axes[axis], to_eye) > 0.0 ? -swept : swept;
        transform = glm::translate(glm::dmat4(1.0), f.centre) * glm::rotate(glm::dmat4(1.0), accumulated_, axes[axis]) *
                    glm::translate(glm::dmat4(1.0), -f.centre);
    } else {
        const QPointF travel = position - press_position_;
        const double factor = std::exp((travel.x() - travel.y()) / 300.0);
        transform = glm::translate(glm::dmat4(1.0), f.centre) * glm::scale(glm::dmat4(1.0), glm::dvec3(factor)) *
                    glm::translate(glm::dmat4(1.0), -f.centre);
        rigid = false;
    }
    last_position_ = position;
    apply(transform, rigid);
}

void TransformTool::apply(const glm::dmat4& transform, bool rigid) {
    if (tooth_ < 0 || std::size_t(tooth_) >= before_.size()) return;
    const Tooth& original = before_[std::size_t(tooth_)];
    const glm::dvec3 axis = glm::dvec3(transform * glm::dvec4(original.heightAxis(), 0.0));
    Tooth moved = original.withEnamel(std::make_shared<const ToothMesh>(transformed(original.enamel(), transform)), axis);
    if (original.heightAxisOverridden()) moved.overrideHeightAxis(axis);
    if (original.hasDentine())
        moved.setDentine(std::make_shared<const ToothMesh>(transformed(*original.dentineShared(), transform)),
                         original.dentineCorrespondence());
    scene_.teeth[std::size_t(tooth_)] = std::move(moved);
    emit toothTransformed(tooth_, rigid);
}

void TransformTool::release() {
    if (active_ == Handle::None) return;
    const Handle handle = active_;
    active_ = Handle::None;
    const QString text = handle == Handle::Scale ? "Scale tooth" : int(handle) >= int(Handle::TurnX) ? "Turn tooth" : "Move tooth";
    if (scene_.teeth.size() == before_.size() && scene_.teeth[std::size_t(tooth_)].enamelShared() != before_[std::size_t(tooth_)].enamelShared())
        editor_.recordTeethEdit(std::move(before_), text);
    before_.clear();
}

void TransformTool::hover(const Camera::Ray&, QPointF position) { hovered_ = handleAt(position); }

void TransformTool::paintOverlay(QPainter& painter) {
    const auto f = frame();
    if (!f) return;
    const auto centre = project(f->centre);
    if (!centre) return;
    const Handle lit = active_ != Handle::None ? active_ : hovered_;
    for (int axis = 0; axis < 3; ++axis) {
        const bool on = lit == Handle(int(Handle::TurnX) + axis);
        painter.setPen(QPen(axis_colours[axis].lighter(on ? 150 : 100), on ? 3.0 : 1.6));
        const std::vector<QPointF> points = ring(axis, *f);
        if (points.size() > 1) painter.drawPolyline(points.data(), int(points.size()));
    }
    for (int axis = 0; axis < 3; ++axis) {
        const auto tip = project(f->centre + f->size_mm * axes[axis]);
        if (!tip) continue;
        const bool on = lit == Handle(int(Handle::MoveX) + axis);
        painter.setPen(QPen(axis_colours[axis].lighter(on ? 150 : 100), on ? 4.0 : 2.5));
        painter.drawLine(*centre, *tip);
        painter.setBrush(axis_colours[axis]);
        painter.drawEllipse(*tip, 4.0, 4.0);
    }
    painter.setPen(QPen(Qt::white, lit == Handle::Scale ? 3.0 : 1.5));
    painter.setBrush(QColor(255, 255, 255, 60));
    painter.drawRect(QRectF(*centre - QPointF(pick_pixels, pick_pixels), QSizeF(2 * pick_pixels, 2 * pick_pixels)));
}

}  // namespace opal::gui

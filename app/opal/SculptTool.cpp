#include "SculptTool.h"

#include "opal/app/SceneLoading.h"

#include <QPainter>

#include <glm/geometric.hpp>

#include <memory>

namespace opal::gui {

namespace {
QString strokeName(BrushKind kind) {
    switch (kind) {
    case BrushKind::Inflate: return "Inflate stroke";
    case BrushKind::Deflate: return "Deflate stroke";
    case BrushKind::Smooth: return "Smooth stroke";
    case BrushKind::Flatten: return "Flatten stroke";
    }
    return "Stroke";
}
}  // namespace

SculptTool::SculptTool(Scene& scene, SceneEditor& editor, const PluginRegistry& plugins, QObject* parent)
    : QObject(parent), scene_(scene), editor_(editor), plugins_(plugins) {}

double SculptTool::ringPixels(double distance_mm) const { return settings_.radius_mm * focal_pixels_ / distance_mm; }

bool SculptTool::press(const Camera::Ray& ray, QPointF position) {
    pointer_ = position;
    const auto picked = pickTooth(scene_, ray);
    if (!picked) {
        tooth_.reset();
        return false;
    }
    tooth_ = static_cast<int>(picked->tooth);
    ring_pixels_ = ringPixels(picked->hit.distance);
    before_ = scene_.teeth;
    last_dab_.reset();
    dab(picked->hit.point);
    return true;
}

void SculptTool::drag(const Camera::Ray& ray, QPointF position) {
    pointer_ = position;
    if (!tooth_) return;
    const auto hit = firstHit(scene_.teeth[std::size_t(*tooth_)].enamel(), ray.origin, ray.direction);
    if (!hit) return;  // off the tooth: the stroke goes on when the pointer comes back
    ring_pixels_ = ringPixels(hit->distance);
    if (last_dab_ && glm::length(hit->point - *last_dab_) < 0.2 * settings_.radius_mm) return;
    dab(hit->point);
}

void SculptTool::hover(const Camera::Ray& ray, QPointF position) {
    pointer_ = position;
    const auto picked = pickTooth(scene_, ray);
    ring_pixels_ = picked ? ringPixels(picked->hit.distance) : 0.0;
}

void SculptTool::release() {
    if (!tooth_) return;
    tooth_.reset();
    editor_.recordTeethEdit(std::move(before_), strokeName(settings_.kind));
    before_.clear();
}

void SculptTool::dab(const glm::dvec3& centre) {
    since_dab_.start();
    Tooth& tooth = scene_.teeth[std::size_t(*tooth_)];
    const BrushDab brush{settings_.kind, centre, settings_.radius_mm, settings_.strength};
    std::vector<Tooth> edited = {tooth.withEnamel(std::make_shared<const ToothMesh>(sculpted(tooth.enamel(), brush)))};
    if (const Status dentine = buildDentine(plugins_, edited, "scaling"); !dentine) {
        emit failed(QString::fromStdString(dentine.error()));
        return;
    }
    tooth = std::move(edited.front());
    edit_ms_.push_back(static_cast<double>(since_dab_.nsecsElapsed()) * 1e-6);
    last_dab_ = centre;
    awaiting_frame_ = true;
    emit dabApplied(*tooth_);
}

void SculptTool::frameShown() {
    if (!awaiting_frame_) return;
    awaiting_frame_ = false;
    latencies_ms_.push_back(static_cast<double>(since_dab_.nsecsElapsed()) * 1e-6);
}

void SculptTool::paintOverlay(QPainter& painter) {
    // The brush's reach at the surface under the pointer; nothing off the teeth.
    if (!(ring_pixels_ > 0.0)) return;
    painter.setPen(QPen(QColor(255, 255, 255, 170), 1.5));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(pointer_, ring_pixels_, ring_pixels_);
}

}  // namespace opal::gui

#include "SurfaceBrushTool.h"

#include <QPainter>

#include <glm/geometric.hpp>

namespace opal::gui {

bool SurfaceBrushTool::press(const Camera::Ray& ray, QPointF position) {
    pointer_ = position;
    const auto picked = pickTooth(scene_, ray);
    if (!picked) {
        tooth_.reset();
        return false;
    }
    tooth_ = static_cast<int>(picked->tooth);
    ring_pixels_ = ringPixels(picked->hit.distance);
    last_dab_.reset();
    beginStroke(*tooth_);
    dabAt(picked->hit);
    return true;
}

void SurfaceBrushTool::drag(const Camera::Ray& ray, QPointF position) {
    pointer_ = position;
    if (!tooth_) return;
    const auto hit = firstHit(scene_.teeth[std::size_t(*tooth_)].enamel(), ray.origin, ray.direction);
    if (!hit) return;  // off the tooth: the stroke goes on when the pointer comes back
    ring_pixels_ = ringPixels(hit->distance);
    if (last_dab_ && glm::length(hit->point - *last_dab_) < 0.2 * radiusMm()) return;
    dabAt(*hit);
}

void SurfaceBrushTool::hover(const Camera::Ray& ray, QPointF position) {
    pointer_ = position;
    const auto picked = pickTooth(scene_, ray);
    ring_pixels_ = picked ? ringPixels(picked->hit.distance) : 0.0;
}

void SurfaceBrushTool::release() {
    if (!tooth_) return;
    const int tooth = *tooth_;
    tooth_.reset();
    endStroke(tooth);
}

void SurfaceBrushTool::dabAt(const SurfaceHit& hit) {
    last_dab_ = hit.point;
    dab(*tooth_, hit);
}

void SurfaceBrushTool::paintOverlay(QPainter& painter) {
    // The brush's reach at the surface under the pointer; nothing off the teeth.
    if (!(ring_pixels_ > 0.0)) return;
    painter.setPen(QPen(ringColour(), 1.5));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(pointer_, ring_pixels_, ring_pixels_);
}

}  // namespace opal::gui

#include "LabelTool.h"

#include "opal/mesh/SurfacePick.h"

#include <QPainter>

#include <algorithm>
#include <memory>

namespace opal::gui {

LabelTool::LabelTool(Scene& scene, SceneEditor& editor, QObject* parent) : QObject(parent), scene_(scene), editor_(editor) {}

bool LabelTool::press(const Camera::Ray& ray, QPointF position) {
    pointer_ = position;
    const auto picked = pickTooth(scene_, ray);
    if (!picked) {
        tooth_.reset();
        return false;
    }
    tooth_ = static_cast<int>(picked->tooth);
    ring_pixels_ = ringPixels(picked->hit.distance);
    before_ = scene_.teeth;
    changed_ = false;
    dab(picked->hit.point, picked->hit.face);
    return true;
}

void LabelTool::drag(const Camera::Ray& ray, QPointF position) {
    pointer_ = position;
    if (!tooth_) return;
    const auto hit = firstHit(scene_.teeth[std::size_t(*tooth_)].enamel(), ray.origin, ray.direction);
    if (!hit) return;  // off the surface: the stroke goes on when the pointer comes back
    ring_pixels_ = ringPixels(hit->distance);
    dab(hit->point, hit->face);
}

void LabelTool::hover(const Camera::Ray& ray, QPointF position) {
    pointer_ = position;
    const auto picked = pickTooth(scene_, ray);
    ring_pixels_ = picked ? ringPixels(picked->hit.distance) : 0.0;
}

void LabelTool::release() {
    if (!tooth_) return;
    tooth_.reset();
    if (changed_) editor_.recordTeethEdit(std::move(before_), "Paint region");
    before_.clear();
}

void LabelTool::dab(const glm::dvec3& centre, int face) {
    Tooth& tooth = scene_.teeth[std::size_t(*tooth_)];
    const auto& palette = labelPalette();
    const OpenMesh::Vec4uc colour = palette[std::size_t(std::clamp(settings_.label, 0, int(palette.size()) - 1))];
    std::size_t faces_painted = 0;
    auto mesh = std::make_shared<const ToothMesh>(
        paintedLabel(tooth.enamel(), {centre, face, settings_.radius_mm, colour}, tooth.hasFaceColours(), &faces_painted));
    if (faces_painted == 0 && tooth.hasFaceColours()) return;
    // The same vertices and faces: the dentine still fits, and nothing is rebuilt.
    Tooth labelled = tooth.withEnamel(std::move(mesh));
    labelled.setColourFlags(tooth.hasVertexColours(), true);
    if (tooth.hasDentine()) labelled.setDentine(tooth.dentineShared(), tooth.dentineCorrespondence());
    tooth = std::move(labelled);
    changed_ = true;
    emit painted(*tooth_);
}

void LabelTool::paintOverlay(QPainter& painter) {
    if (!(ring_pixels_ > 0.0)) return;
    const auto& palette = labelPalette();
    const OpenMesh::Vec4uc c = palette[std::size_t(std::clamp(settings_.label, 0, int(palette.size()) - 1))];
    painter.setPen(QPen(QColor(c[0], c[1], c[2], 220), 2.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(pointer_, ring_pixels_, ring_pixels_);
}

}  // namespace opal::gui

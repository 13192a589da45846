#include "LabelTool.h"

#include <algorithm>
#include <memory>

namespace opal::gui {

LabelTool::LabelTool(Scene& scene, SceneEditor& editor, QObject* parent)
    : QObject(parent), SurfaceBrushTool(scene), editor_(editor) {}

const OpenMesh::Vec4uc& LabelTool::labelColour() const {
    const auto& palette = labelPalette();
    return palette[std::size_t(std::clamp(settings_.label, 0, int(palette.size()) - 1))];
}

QColor LabelTool::ringColour() const {
    const OpenMesh::Vec4uc& c = labelColour();
    return QColor(c[0], c[1], c[2], 220);
}

void LabelTool::beginStroke(int) {
    before_ = scene_.teeth;
    changed_ = false;
}

void LabelTool::endStroke(int) {
    if (changed_) editor_.recordTeethEdit(std::move(before_), "Paint region");
    before_.clear();
}

void LabelTool::dab(int tooth_index, const SurfaceHit& hit) {
    Tooth& tooth = scene_.teeth[std::size_t(tooth_index)];
    std::size_t faces_painted = 0;
    auto mesh = std::make_shared<const ToothMesh>(paintedLabel(
        tooth.enamel(), {hit.point, hit.face, settings_.radius_mm, labelColour()}, tooth.hasFaceColours(), &faces_painted));
    if (faces_painted == 0 && tooth.hasFaceColours()) return;
    // The same vertices and faces: the dentine still fits, and nothing is rebuilt.
    Tooth labelled = tooth.withEnamel(std::move(mesh));
    labelled.setColourFlags(tooth.hasVertexColours(), true);
    if (tooth.hasDentine()) labelled.setDentine(tooth.dentineShared(), tooth.dentineCorrespondence());
    tooth = std::move(labelled);
    changed_ = true;
    emit painted(tooth_index);
}

}  // namespace opal::gui

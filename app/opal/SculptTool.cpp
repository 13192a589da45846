#include "SculptTool.h"

#include "opal/app/SceneLoading.h"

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
    : QObject(parent), SurfaceBrushTool(scene), editor_(editor), plugins_(plugins) {}

void SculptTool::beginStroke(int) { before_ = scene_.teeth; }

void SculptTool::endStroke(int) {
    editor_.recordTeethEdit(std::move(before_), strokeName(settings_.kind));
    before_.clear();
}

void SculptTool::dab(int tooth_index, const SurfaceHit& hit) {
    since_dab_.start();
    Tooth& tooth = scene_.teeth[std::size_t(tooth_index)];
    const BrushDab brush{settings_.kind, hit.point, settings_.radius_mm, settings_.strength};
    std::vector<Tooth> edited = {tooth.withEnamel(std::make_shared<const ToothMesh>(sculpted(tooth.enamel(), brush)))};
    if (const Status dentine = buildDentine(plugins_, edited, "scaling"); !dentine) {
        emit failed(QString::fromStdString(dentine.error()));
        return;
    }
    tooth = std::move(edited.front());
    edit_ms_.push_back(static_cast<double>(since_dab_.nsecsElapsed()) * 1e-6);
    awaiting_frame_ = true;
    emit dabApplied(tooth_index);
}

void SculptTool::frameShown() {
    if (!awaiting_frame_) return;
    awaiting_frame_ = false;
    latencies_ms_.push_back(static_cast<double>(since_dab_.nsecsElapsed()) * 1e-6);
}

}  // namespace opal::gui

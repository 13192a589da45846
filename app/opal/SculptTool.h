#pragma once
// The sculpt brushes (mesh/Brush.h) in the viewport, in strokes over a tooth (SurfaceBrushTool).
// Each dab gives the tooth its new enamel and, at once, the paper's scaled dentine for it (a
// millisecond), so that no frame shows an enamel with a dentine made for another; the window has
// the tooth's own dentine method rebuild it when the stroke ends. The whole stroke is one step in
// the undo history.

#include "SceneEditor.h"
#include "SurfaceBrushTool.h"

#include "opal/mesh/Brush.h"
#include "opal/plugin/PluginRegistry.h"

#include <QElapsedTimer>
#include <QObject>

#include <vector>

namespace opal::gui {

struct BrushSettings {
    BrushKind kind = BrushKind::Inflate;
    double radius_mm = 1.5;
    double strength = 0.5;  // 0..1
};

class SculptTool : public QObject, public SurfaceBrushTool {
    Q_OBJECT
public:
    SculptTool(Scene& scene, SceneEditor& editor, const PluginRegistry& plugins, QObject* parent = nullptr);

    BrushSettings& settings() { return settings_; }

    // The viewport has shown a frame: the time from the dab that asked for it is a latency.
    void frameShown();
    // From each dab's mouse event to the frame that showed it, in ms.
    const std::vector<double>& dabLatenciesMs() const { return latencies_ms_; }
    // The edit alone: the brush, the new normals and the stand-in dentine, in ms.
    const std::vector<double>& dabEditMs() const { return edit_ms_; }
    void clearLatencies() {
        latencies_ms_.clear();
        edit_ms_.clear();
    }

signals:
    void dabApplied(int tooth);
    void failed(const QString& message);

private:
    void beginStroke(int tooth) override;
    void dab(int tooth, const SurfaceHit& hit) override;
    void endStroke(int tooth) override;
    double radiusMm() const override { return settings_.radius_mm; }

    SceneEditor& editor_;
    const PluginRegistry& plugins_;
    BrushSettings settings_;
    std::vector<Tooth> before_;
    bool awaiting_frame_ = false;
    QElapsedTimer since_dab_;
    std::vector<double> latencies_ms_;
    std::vector<double> edit_ms_;
};

}  // namespace opal::gui

#pragma once
// Painting regions by hand (mesh/LabelPaint.h) in the viewport: the left button paints the
// chosen label onto the surface under it, within the brush's radius; a stroke (press, drags,
// release) is one step in the undo history. Tooth -> Split by label colours then makes one
// surface per painted tooth. The label view (View -> Layers -> Scan colours and labels) shows
// what is painted.

#include "SceneEditor.h"
#include "ViewportTool.h"

#include "opal/mesh/LabelPaint.h"

#include <QObject>

#include <optional>
#include <vector>

namespace opal::gui {

struct LabelBrushSettings {
    int label = 1;           // index into labelPalette(): 0 the gingiva, 1.. the teeth
    double radius_mm = 1.0;
};

class LabelTool : public QObject, public ViewportTool {
    Q_OBJECT
public:
    LabelTool(Scene& scene, SceneEditor& editor, QObject* parent = nullptr);

    LabelBrushSettings& settings() { return settings_; }

    bool press(const Camera::Ray& ray, QPointF position) override;
    void drag(const Camera::Ray& ray, QPointF position) override;
    void release() override;
    void hover(const Camera::Ray& ray, QPointF position) override;
    void paintOverlay(QPainter& painter) override;

signals:
    void painted(int tooth);

private:
    void dab(const glm::dvec3& centre, int face);
    double ringPixels(double distance_mm) const { return settings_.radius_mm * focal_pixels_ / distance_mm; }

    Scene& scene_;
    SceneEditor& editor_;
    LabelBrushSettings settings_;
    std::optional<int> tooth_;  // the surface being painted
    std::vector<Tooth> before_;
    bool changed_ = false;
    QPointF pointer_;
    double ring_pixels_ = 0.0;
};

}  // namespace opal::gui

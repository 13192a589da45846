#pragma once
// Painting regions by hand (mesh/LabelPaint.h) in the viewport: the left button paints the
// chosen label onto the surface under it, within the brush's radius, in strokes over one surface
// (SurfaceBrushTool); a stroke is one step in the undo history. Tooth -> Split by label colours
// then makes one surface per painted tooth. The label view (View -> Layers -> Scan colours and
// labels) shows what is painted.

#include "SceneEditor.h"
#include "SurfaceBrushTool.h"

#include "opal/mesh/LabelPaint.h"

#include <QObject>

#include <vector>

namespace opal::gui {

struct LabelBrushSettings {
    int label = 1;           // index into labelPalette(): 0 the gingiva, 1.. the teeth
    double radius_mm = 1.0;
};

class LabelTool : public QObject, public SurfaceBrushTool {
    Q_OBJECT
public:
    LabelTool(Scene& scene, SceneEditor& editor, QObject* parent = nullptr);

    LabelBrushSettings& settings() { return settings_; }

signals:
    void painted(int tooth);

private:
    void beginStroke(int tooth) override;
    void dab(int tooth, const SurfaceHit& hit) override;
    void endStroke(int tooth) override;
    double radiusMm() const override { return settings_.radius_mm; }
    QColor ringColour() const override;
    const OpenMesh::Vec4uc& labelColour() const;

    SceneEditor& editor_;
    LabelBrushSettings settings_;
    std::vector<Tooth> before_;
    bool changed_ = false;
};

}  // namespace opal::gui

#pragma once
// What the brushes on a surface share (the sculpt brushes, the region painter): a stroke is the
// press, the drags and the release of the left button over one tooth, with a dab wherever the
// pointer has moved a fifth of the brush radius over that tooth's surface, and a ring on screen
// that shows the brush's reach at the surface under the pointer.

#include "ViewportTool.h"

#include "opal/mesh/SurfacePick.h"
#include "opal/scene/Scene.h"

#include <QColor>

#include <optional>

namespace opal::gui {

class SurfaceBrushTool : public ViewportTool {
public:
    bool press(const Camera::Ray& ray, QPointF position) final;
    void drag(const Camera::Ray& ray, QPointF position) final;
    void release() final;
    void hover(const Camera::Ray& ray, QPointF position) final;
    void paintOverlay(QPainter& painter) final;

protected:
    explicit SurfaceBrushTool(Scene& scene) : scene_(scene) {}

    // What a stroke does on tooth `tooth`: it begins (at the press), dabs, and ends (at the release).
    virtual void beginStroke(int tooth) = 0;
    virtual void dab(int tooth, const SurfaceHit& hit) = 0;
    virtual void endStroke(int tooth) = 0;
    virtual double radiusMm() const = 0;
    virtual QColor ringColour() const { return QColor(255, 255, 255, 170); }

    Scene& scene_;

private:
    void dabAt(const SurfaceHit& hit);
    // The brush's radius on screen at `distance_mm` from the eye.
    double ringPixels(double distance_mm) const { return radiusMm() * focal_pixels_ / distance_mm; }

    std::optional<int> tooth_;  // the tooth being stroked
    std::optional<glm::dvec3> last_dab_;
    QPointF pointer_;
    double ring_pixels_ = 0.0;
};

}  // namespace opal::gui

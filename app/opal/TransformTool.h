#pragma once
// The gizmo: moves, turns and scales the selected tooth in the viewport. Three arrows along the
// scan's X, Y and Z axes move the tooth along them; three rings about them turn it; the square at
// the centre scales it about its centre (drag right or up to enlarge). A drag is one step in the
// undo history. Moving and turning carry the dentine with the tooth (its distance to the enamel
// does not change); scaling changes the enamel's thickness relative to the tooth, so the tooth
// gets the scaled stand-in at once and its own dentine from the worker, as after a stroke.

#include "SceneEditor.h"
#include "ViewportTool.h"

#include <QObject>

#include <glm/mat4x4.hpp>

#include <functional>
#include <optional>
#include <vector>

namespace opal::gui {

class Viewport;

class TransformTool : public QObject, public ViewportTool {
    Q_OBJECT
public:
    // `selected` gives the tooth the gizmo is on (-1: none).
    TransformTool(Scene& scene, SceneEditor& editor, Viewport& viewport, std::function<int()> selected,
                  QObject* parent = nullptr);

    enum class Handle { None, MoveX, MoveY, MoveZ, TurnX, TurnY, TurnZ, Scale };
    // The handle under a point of the widget.
    Handle handleAt(QPointF position) const;
    // Where a handle is drawn (for tests and scripting): a point on it, in widget pixels.
    std::optional<QPointF> handlePoint(Handle handle) const;

    bool press(const Camera::Ray& ray, QPointF position) override;
    void drag(const Camera::Ray& ray, QPointF position) override;
    void release() override;
    void hover(const Camera::Ray& ray, QPointF position) override;
    void paintOverlay(QPainter& painter) override;

signals:
    // The tooth moved under the gizmo (during a drag); `rigid` is false for a scale.
    void toothTransformed(int tooth, bool rigid);

private:
    struct Frame {
        glm::dvec3 centre;
        double size_mm;  // the arrows' length in the scene
    };
    std::optional<Frame> frame() const;
    std::optional<QPointF> project(const glm::dvec3& point) const;
    std::vector<QPointF> ring(int axis, const Frame& frame) const;
    void apply(const glm::dmat4& transform, bool rigid);

    Scene& scene_;
    SceneEditor& editor_;
    Viewport& viewport_;
    std::function<int()> selected_;
    Handle active_ = Handle::None, hovered_ = Handle::None;
    int tooth_ = -1;
    std::vector<Tooth> before_;
    Frame start_frame_{};
    QPointF press_position_;
    double accumulated_ = 0.0;  // the drag so far: mm, radians, or a log scale
    QPointF last_position_;
};

}  // namespace opal::gui

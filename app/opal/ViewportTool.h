#pragma once
// What the left mouse button does in the viewport besides turning the camera: a sculpt brush,
// the transform gizmo. The viewport offers each press to the active tool first; a tool that
// declines it (the press is not on a tooth, not on a handle) leaves the drag to the camera.

#include "opal/scene/Camera.h"

#include <QPointF>

class QPainter;

namespace opal::gui {

class ViewportTool {
public:
    virtual ~ViewportTool() = default;
    // `ray` is the camera ray through the pointer; `position` the pointer in widget pixels.
    virtual bool press(const Camera::Ray& ray, QPointF position) = 0;
    virtual void drag(const Camera::Ray& ray, QPointF position) = 0;
    virtual void release() = 0;
    // The pointer moved with no button down.
    virtual void hover(const Camera::Ray&, QPointF) {}
    // Drawn over the frame (handles, the brush's outline), in widget pixels.
    virtual void paintOverlay(QPainter&) {}

    // Set by the viewport before each call: how many pixels a millimetre at 1 mm from the eye
    // covers (the image height over 2 tan(fov / 2)), for sizes on screen.
    void setFocalPixels(double pixels) { focal_pixels_ = pixels; }

protected:
    double focal_pixels_ = 1000.0;
};

}  // namespace opal::gui

#pragma once
// An orbit camera in scan coordinates (millimetres): it circles a target point, which is what a
// technician turning a tooth expects. Projection is perspective, right-handed, OpenGL clip space.

#include "opal/mesh/MeshGeometry.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace opal {

class Camera {
public:
    void lookAt(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up);

    // Turns the eye about the target: yaw about the up vector, pitch about the right vector.
    void orbit(double yaw_radians, double pitch_radians);
    // Moves eye and target together in the view plane, by fractions of the view height.
    void pan(double dx_fraction, double dy_fraction);
    // Multiplies the distance to the target (factor < 1 moves closer).
    void zoom(double factor);
    // Keeps the view direction and moves so that the box fills the view with a margin.
    void fit(const Aabb& box, double aspect, double margin = 1.1);

    glm::dmat4 view() const;
    glm::dmat4 projection(double aspect) const;

    // The ray from the eye through a point of the image, given in normalised device coordinates
    // (-1..1, +y up): what a click in the viewport points at.
    struct Ray {
        glm::dvec3 origin, direction;  // direction is a unit vector
    };
    Ray rayThrough(double ndc_x, double ndc_y, double aspect) const;

    const glm::dvec3& eye() const { return eye_; }
    const glm::dvec3& target() const { return target_; }
    const glm::dvec3& up() const { return up_; }
    double distance() const;
    double fovYDegrees() const { return fov_y_degrees_; }
    void setFovYDegrees(double fov) { fov_y_degrees_ = fov; }

    // Clip planes that enclose the box with room to spare, so that nothing of the scan is cut.
    void setClipRangeFor(const Aabb& box);
    double nearPlane() const { return near_; }
    double farPlane() const { return far_; }

private:
    glm::dvec3 eye_{0.0, 0.0, 50.0};
    glm::dvec3 target_{0.0};
    glm::dvec3 up_{0.0, 1.0, 0.0};
    double fov_y_degrees_ = 30.0;
    double near_ = 0.1;
    double far_ = 1000.0;
};

}  // namespace opal

#include "opal/scene/Scene.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace opal {

Aabb Scene::bounds() const {
    Aabb box;
    for (const Tooth& tooth : teeth) box.extend(tooth.bounds());
    return box;
}

std::size_t Scene::triangleCount() const {
    std::size_t count = 0;
    for (const Tooth& tooth : teeth) count += tooth.triangleCount();
    return count;
}

std::optional<StandardView> standardViewFromString(std::string_view text) {
    if (text == "front") return StandardView::Front;
    if (text == "occlusal" || text == "incisal") return StandardView::Occlusal;
    if (text == "buccal" || text == "facial") return StandardView::Buccal;
    if (text == "lingual") return StandardView::Lingual;
    if (text == "mesial") return StandardView::Mesial;
    if (text == "distal") return StandardView::Distal;
    return std::nullopt;
}

void applyStandardView(const Scene& scene, StandardView view, double aspect, Camera& camera) {
    const Aabb box = scene.bounds();
    if (box.empty()) return;
    const glm::dvec3 crown = scene.teeth.empty() ? glm::dvec3(0, 1, 0) : scene.teeth.front().heightAxis();
    // Upper teeth hang from the jaw: show them crown down, as the patient's mouth does.
    const bool upper = !scene.teeth.empty() && scene.teeth.front().jaw() == Jaw::Upper;
    const glm::dvec3 screen_up = upper ? -crown : crown;

    // The horizontal reference: of the scan's own axes, the one most perpendicular to the crown
    // axis, made exactly perpendicular.
    glm::dvec3 forward(0.0);
    double best = 2.0;
    for (const glm::dvec3& axis : {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)}) {
        const double alignment = std::abs(glm::dot(axis, crown));
        if (alignment < best - 1e-9) best = alignment, forward = axis;
    }
    forward = glm::normalize(forward - glm::dot(forward, crown) * crown);
    const glm::dvec3 side = glm::normalize(glm::cross(crown, forward));

    const glm::dvec3 centre = box.centre();
    glm::dvec3 direction = forward;  // from the centre towards the eye
    glm::dvec3 up = screen_up;
    switch (view) {
        case StandardView::Front:
        case StandardView::Buccal: direction = forward; break;
        case StandardView::Lingual: direction = -forward; break;
        case StandardView::Mesial: direction = side; break;
        case StandardView::Distal: direction = -side; break;
        case StandardView::Occlusal: direction = crown; up = upper ? forward : -forward; break;
    }
    camera.lookAt(centre + direction * (box.diagonal() + 1.0), centre, up);
    camera.fit(box, aspect);
}

std::optional<ToothHit> pickTooth(const Scene& scene, const Camera::Ray& ray) {
    std::optional<ToothHit> nearest;
    for (std::size_t i = 0; i < scene.teeth.size(); ++i)
        if (const auto hit = firstHit(scene.teeth[i].enamel(), ray.origin, ray.direction);
            hit && (!nearest || hit->distance < nearest->hit.distance))
            nearest = ToothHit{i, *hit};
    return nearest;
}

}  // namespace opal

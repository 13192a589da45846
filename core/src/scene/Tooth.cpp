#include "opal/scene/Tooth.h"

#include "opal/scene/ToothShape.h"

#include "opal/layers/EnamelThickness.h"
#include "opal/mesh/BoundaryLoops.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

namespace opal {

Tooth::Tooth(std::string name, std::shared_ptr<const ToothMesh> enamel, ToothType type, Jaw jaw)
    : name_(std::move(name)), enamel_(std::move(enamel)), type_(type), jaw_(jaw) {
    bounds_ = boundingBox(*enamel_);
    barycentre_ = surfaceBarycentre(*enamel_);
    height_axis_ = estimateHeightAxis(*enamel_);
    enamel_thickness_ = layers::defaultEnamelThickness(type);
}

bool Tooth::dentineMatchesEnamel() const {
    return dentine_ && dentine_correspondence_ == DentineCorrespondence::VertexForVertex &&
           dentine_->n_vertices() == enamel_->n_vertices();
}

Tooth Tooth::withEnamel(std::shared_ptr<const ToothMesh> enamel) const { return withEnamel(std::move(enamel), height_axis_); }

Tooth Tooth::withEnamel(std::shared_ptr<const ToothMesh> enamel, const glm::dvec3& height_axis) const {
    Tooth edited = *this;
    edited.enamel_ = std::move(enamel);
    edited.dentine_.reset();
    edited.dentine_correspondence_ = DentineCorrespondence::Separate;
    edited.bounds_ = boundingBox(*edited.enamel_);
    edited.barycentre_ = surfaceBarycentre(*edited.enamel_);
    if (glm::length(height_axis) > 0.0) edited.height_axis_ = glm::normalize(height_axis);
    return edited;
}

void Tooth::overrideHeightAxis(const glm::dvec3& axis) {
    if (!(glm::length(axis) > 0.0)) return;
    height_axis_ = glm::normalize(axis);
    height_axis_overridden_ = true;
}

void Tooth::resetHeightAxis() {
    height_axis_ = estimateHeightAxis(*enamel_);
    height_axis_overridden_ = false;
}

namespace {

// Largest eigenvector of the covariance of the vertex positions, by power iteration.
glm::dvec3 principalAxis(const ToothMesh& mesh, const glm::dvec3& mean) {
    glm::dmat3 covariance(0.0);
    for (const auto v : mesh.vertices()) {
        const glm::dvec3 d = toGlm(mesh.point(v)) - mean;
        covariance += glm::outerProduct(d, d);
    }
    glm::dvec3 axis = glm::normalize(glm::dvec3(0.31, 0.93, 0.17));
    for (int i = 0; i < 64; ++i) {
        const glm::dvec3 next = covariance * axis;
        const double length = glm::length(next);
        if (!(length > 0.0)) break;
        axis = next / length;
    }
    return axis;
}

}  // namespace

glm::dvec3 estimateHeightAxis(const ToothMesh& mesh) {
    const glm::dvec3 barycentre = surfaceBarycentre(mesh);
    const auto loops = boundaryLoops(mesh);
    if (!loops.empty()) {
        const auto margin = std::max_element(loops.begin(), loops.end(),
                                             [](const auto& a, const auto& b) { return a.length < b.length; });
        if (glm::length(margin->newell_normal) > 0.0) {
            glm::dvec3 axis = glm::normalize(margin->newell_normal);
            if (glm::dot(axis, barycentre - margin->centroid) < 0.0) axis = -axis;
            return axis;
        }
    }
    // A closed tooth: the long axis, pointing to the end where the surface is wider (the crown;
    // roots taper towards their apices).
    glm::dvec3 mean(0.0);
    for (const auto v : mesh.vertices()) mean += toGlm(mesh.point(v));
    mean /= static_cast<double>(std::max<std::size_t>(mesh.n_vertices(), 1));
    glm::dvec3 axis = principalAxis(mesh, mean);
    double lowest = 0.0, highest = 0.0;
    for (const auto v : mesh.vertices()) {
        const double h = glm::dot(toGlm(mesh.point(v)) - mean, axis);
        lowest = std::min(lowest, h);
        highest = std::max(highest, h);
    }
    const double band = 0.25 * (highest - lowest);
    double spread_high = 0.0, spread_low = 0.0;
    std::size_t count_high = 0, count_low = 0;
    for (const auto v : mesh.vertices()) {
        const glm::dvec3 d = toGlm(mesh.point(v)) - mean;
        const double h = glm::dot(d, axis);
        const double radial = glm::length(d - h * axis);
        if (h > highest - band) { spread_high += radial; ++count_high; }
        if (h < lowest + band) { spread_low += radial; ++count_low; }
    }
    if (count_high && count_low && spread_low / count_low > spread_high / count_high) axis = -axis;
    // But an incisor's crown is wider at its cervical end than across its thin incisal edge: where
    // one end is a blade as wide as the crown and the other is not, the blade is the crown's end.
    // (A root's apex, however flat, is far narrower than the crown; ToothShape.h. Measured as a
    // crown 9 mm high, whatever the scan's unit: the test is of proportions.)
    const ToothShape shape = measureToothShape(mesh, axis, highest > lowest ? 9.0 / (highest - lowest) : 1.0);
    auto isBlade = [&](const ToothShape::End& end) { return end.flatness() < 0.45 && end.width_mm > 0.6 * shape.width_mm; };
    if (isBlade(shape.bottom_end) && shape.top_end.flatness() > 0.6) axis = -axis;
    return axis;
}

}  // namespace opal

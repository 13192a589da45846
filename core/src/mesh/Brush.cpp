#include "opal/mesh/Brush.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

namespace opal {

double brushFalloff(double distance, double radius) {
    if (!(distance < radius) || !(radius > 0.0)) return 0.0;
    return 0.5 * (1.0 + std::cos(M_PI * distance / radius));
}

ToothMesh brushed(const ToothMesh& mesh, const glm::dvec3& centre, double radius, double depth) {
    ToothMesh result = mesh;
    for (const auto v : mesh.vertices()) {
        const double falloff = brushFalloff(glm::length(toGlm(mesh.point(v)) - centre), radius);
        if (falloff == 0.0) continue;
        result.set_point(v, mesh.point(v) + static_cast<float>(depth * falloff) * mesh.normal(v));
    }
    recomputeNormals(result);
    return result;
}

std::string_view toString(BrushKind kind) {
    switch (kind) {
    case BrushKind::Inflate: return "inflate";
    case BrushKind::Deflate: return "deflate";
    case BrushKind::Smooth: return "smooth";
    case BrushKind::Flatten: return "flatten";
    }
    return "unknown";
}

namespace {
struct Weighted {
    ToothMesh::VertexHandle vertex;
    double weight;
};

std::vector<Weighted> verticesUnder(const ToothMesh& mesh, const BrushDab& dab) {
    std::vector<Weighted> under;
    for (const auto v : mesh.vertices()) {
        const double weight = brushFalloff(glm::length(toGlm(mesh.point(v)) - dab.centre), dab.radius_mm);
        if (weight > 0.0) under.push_back({v, weight});
    }
    return under;
}

// Each vertex moves towards the mean of its neighbours as they were before the dab (a Jacobi
// step), so the result does not depend on the order of the vertices.
ToothMesh smoothed(const ToothMesh& mesh, const BrushDab& dab) {
    ToothMesh result = mesh;
    for (const Weighted& w : verticesUnder(mesh, dab)) {
        if (mesh.is_boundary(w.vertex)) continue;  // a crown margin stays where the scan put it
        glm::dvec3 mean(0.0);
        int neighbours = 0;
        for (const auto n : mesh.vv_range(w.vertex)) {
            mean += toGlm(mesh.point(n));
            ++neighbours;
        }
        if (neighbours == 0) continue;
        const glm::dvec3 p = toGlm(mesh.point(w.vertex));
        const glm::dvec3 moved = p + dab.strength * w.weight * (mean / double(neighbours) - p);
        result.set_point(w.vertex, {float(moved.x), float(moved.y), float(moved.z)});
    }
    return result;
}

// The plane: through the fall-off-weighted centroid of the vertices under the brush, facing
// their weighted mean normal.
ToothMesh flattened(const ToothMesh& mesh, const BrushDab& dab) {
    const std::vector<Weighted> under = verticesUnder(mesh, dab);
    glm::dvec3 centroid(0.0), normal(0.0);
    double total = 0.0;
    for (const Weighted& w : under) {
        centroid += w.weight * toGlm(mesh.point(w.vertex));
        normal += w.weight * toGlm(mesh.normal(w.vertex));
        total += w.weight;
    }
    ToothMesh result = mesh;
    if (!(total > 0.0) || !(glm::length(normal) > 1e-12)) return result;
    centroid /= total;
    normal = glm::normalize(normal);
    for (const Weighted& w : under) {
        const glm::dvec3 p = toGlm(mesh.point(w.vertex));
        const glm::dvec3 moved = p - dab.strength * w.weight * glm::dot(p - centroid, normal) * normal;
        result.set_point(w.vertex, {float(moved.x), float(moved.y), float(moved.z)});
    }
    return result;
}
}  // namespace

ToothMesh sculpted(const ToothMesh& mesh, const BrushDab& dab) {
    const double push = 0.1 * dab.strength * dab.radius_mm;
    switch (dab.kind) {
    case BrushKind::Inflate: return brushed(mesh, dab.centre, dab.radius_mm, push);
    case BrushKind::Deflate: return brushed(mesh, dab.centre, dab.radius_mm, -push);
    case BrushKind::Smooth: {
        ToothMesh result = smoothed(mesh, dab);
        recomputeNormals(result);
        return result;
    }
    case BrushKind::Flatten: {
        ToothMesh result = flattened(mesh, dab);
        recomputeNormals(result);
        return result;
    }
    }
    return mesh;
}

}  // namespace opal

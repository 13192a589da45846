#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

namespace opal {

void Aabb::extend(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
}

void Aabb::extend(const Aabb& other) {
    if (other.empty()) return;
    extend(other.min);
    extend(other.max);
}

double Aabb::diagonal() const { return empty() ? 0.0 : glm::length(max - min); }

Aabb boundingBox(const ToothMesh& mesh) {
    Aabb box;
    for (const auto v : mesh.vertices()) box.extend(toGlm(mesh.point(v)));
    return box;
}

namespace {
template <typename Visit>
void forEachTriangle(const ToothMesh& mesh, Visit visit) {
    for (const auto f : mesh.faces()) {
        auto fv = mesh.cfv_iter(f);
        const glm::dvec3 a = toGlm(mesh.point(*fv));
        const glm::dvec3 b = toGlm(mesh.point(*++fv));
        const glm::dvec3 c = toGlm(mesh.point(*++fv));
        visit(a, b, c);
    }
}
}  // namespace

glm::dvec3 surfaceBarycentre(const ToothMesh& mesh) {
    glm::dvec3 weighted(0.0);
    double total_area = 0.0;
    forEachTriangle(mesh, [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
        const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
        weighted += area * (a + b + c) / 3.0;
        total_area += area;
    });
    if (total_area > 0.0) return weighted / total_area;
    return boundingBox(mesh).centre();
}

double surfaceArea(const ToothMesh& mesh) {
    double total = 0.0;
    forEachTriangle(mesh, [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
        total += 0.5 * glm::length(glm::cross(b - a, c - a));
    });
    return total;
}

void recomputeNormals(ToothMesh& mesh) {
    // Face normals weighted by area (the unnormalised cross product) give vertex normals that
    // do not tilt towards the side where the scanner put more, smaller triangles.
    std::vector<OpenMesh::Vec3f> accumulated(mesh.n_vertices(), OpenMesh::Vec3f(0.f));
    for (const auto f : mesh.faces()) {
        auto fv = mesh.cfv_iter(f);
        const auto va = *fv, vb = *++fv, vc = *++fv;
        const OpenMesh::Vec3f& a = mesh.point(va);
        const OpenMesh::Vec3f cross = OpenMesh::cross(mesh.point(vb) - a, mesh.point(vc) - a);
        const float length = cross.norm();
        mesh.set_normal(f, length > 0.f ? cross / length : OpenMesh::Vec3f(0.f, 0.f, 1.f));
        accumulated[va.idx()] += cross;
        accumulated[vb.idx()] += cross;
        accumulated[vc.idx()] += cross;
    }
    for (const auto v : mesh.vertices()) {
        const OpenMesh::Vec3f& n = accumulated[v.idx()];
        const float length = n.norm();
        mesh.set_normal(v, length > 0.f ? n / length : OpenMesh::Vec3f(0.f, 0.f, 1.f));
    }
}

}  // namespace opal

#include "SoupSink.h"

#include <algorithm>

namespace opal::importer {

namespace {
std::uint8_t toByte(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.f, 1.f) * 255.f + 0.5f); }
}  // namespace

bool SoupSink::validVertex(OpenMesh::VertexHandle v) const {
    return v.is_valid() && static_cast<std::size_t>(v.idx()) < soup_.positions.size();
}

void SoupSink::reserve(unsigned int nV, unsigned int, unsigned int nF) {
    // Readers pass the counts from the file header. The importer has already checked them
    // against the file size, but a cap keeps a lying header from costing memory all the same.
    constexpr unsigned int cap = 1u << 24;
    soup_.positions.reserve(std::min(nV, cap));
    soup_.triangles.reserve(std::min(nF, cap));
    faces_.reserve(std::min(nF, cap));
}

OpenMesh::VertexHandle SoupSink::add_vertex(const OpenMesh::Vec3f& p) {
    soup_.positions.push_back({p[0], p[1], p[2]});
    return OpenMesh::VertexHandle(static_cast<int>(soup_.positions.size() - 1));
}

void SoupSink::set_point(OpenMesh::VertexHandle v, const OpenMesh::Vec3f& p) {
    if (validVertex(v)) soup_.positions[v.idx()] = {p[0], p[1], p[2]};
}

void SoupSink::set_normal(OpenMesh::VertexHandle v, const OpenMesh::Vec3f& n) {
    if (!validVertex(v)) return;
    if (soup_.normals.size() < soup_.positions.size()) soup_.normals.resize(soup_.positions.size(), {0.f, 0.f, 0.f});
    soup_.normals[v.idx()] = {n[0], n[1], n[2]};
}

OpenMesh::FaceHandle SoupSink::add_face(const VHandles& indices) {
    if (indices.size() < 3) return OpenMesh::FaceHandle();
    for (const auto& v : indices) {
        if (!validVertex(v)) {
            ++soup_.faces_with_bad_indices;
            return OpenMesh::FaceHandle();
        }
    }
    PolygonSpan span{soup_.triangles.size(), indices.size() - 2};
    for (std::size_t k = 1; k + 1 < indices.size(); ++k) {
        soup_.triangles.push_back({static_cast<std::uint32_t>(indices[0].idx()),
                                   static_cast<std::uint32_t>(indices[k].idx()),
                                   static_cast<std::uint32_t>(indices[k + 1].idx())});
    }
    if (indices.size() > 3) ++soup_.polygons_triangulated;
    faces_.push_back(span);
    ++face_count_;
    return OpenMesh::FaceHandle(static_cast<int>(faces_.size() - 1));
}

void SoupSink::setFaceColour(OpenMesh::FaceHandle f, const TriangleSoup::Colour& c) {
    if (!f.is_valid() || static_cast<std::size_t>(f.idx()) >= faces_.size()) return;
    if (soup_.face_colours.size() < soup_.triangles.size())
        soup_.face_colours.resize(soup_.triangles.size(), {255, 255, 255, 255});
    const PolygonSpan& span = faces_[f.idx()];
    for (std::size_t t = span.first; t < span.first + span.count; ++t) soup_.face_colours[t] = c;
}

void SoupSink::set_color(OpenMesh::VertexHandle v, const OpenMesh::Vec4uc& c) {
    if (!validVertex(v)) return;
    if (soup_.vertex_colours.size() < soup_.positions.size())
        soup_.vertex_colours.resize(soup_.positions.size(), {255, 255, 255, 255});
    soup_.vertex_colours[v.idx()] = {c[0], c[1], c[2], c[3]};
}
void SoupSink::set_color(OpenMesh::VertexHandle v, const OpenMesh::Vec3uc& c) {
    set_color(v, OpenMesh::Vec4uc(c[0], c[1], c[2], 255));
}
void SoupSink::set_color(OpenMesh::VertexHandle v, const OpenMesh::Vec3f& c) {
    set_color(v, OpenMesh::Vec4uc(toByte(c[0]), toByte(c[1]), toByte(c[2]), 255));
}
void SoupSink::set_color(OpenMesh::VertexHandle v, const OpenMesh::Vec4f& c) {
    set_color(v, OpenMesh::Vec4uc(toByte(c[0]), toByte(c[1]), toByte(c[2]), toByte(c[3])));
}
void SoupSink::set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec4uc& c) { setFaceColour(f, {c[0], c[1], c[2], c[3]}); }
void SoupSink::set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec3uc& c) { setFaceColour(f, {c[0], c[1], c[2], 255}); }
void SoupSink::set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec3f& c) {
    setFaceColour(f, {toByte(c[0]), toByte(c[1]), toByte(c[2]), 255});
}
void SoupSink::set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec4f& c) {
    setFaceColour(f, {toByte(c[0]), toByte(c[1]), toByte(c[2]), toByte(c[3])});
}

}  // namespace opal::importer

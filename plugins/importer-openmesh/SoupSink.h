#pragma once
// An OpenMesh::IO importer that records what OpenMesh's readers parse into a TriangleSoup, instead
// of building a half-edge mesh on the fly. Building the mesh once, after welding and repair, is
// both faster (about half the time of read_mesh on a 1M-triangle STL) and more robust: a
// non-manifold face in the file cannot make the reader drop its neighbours.

#include "opal/mesh/TriangleSoup.h"

#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

namespace opal::importer {

class SoupSink final : public OpenMesh::IO::BaseImporter {
public:
    explicit SoupSink(TriangleSoup& soup) : soup_(soup) {}

    OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override;
    OpenMesh::VertexHandle add_vertex() override { return add_vertex(OpenMesh::Vec3f(0.f)); }
    OpenMesh::FaceHandle add_face(const VHandles& indices) override;
    void set_point(OpenMesh::VertexHandle v, const OpenMesh::Vec3f& p) override;
    void set_normal(OpenMesh::VertexHandle v, const OpenMesh::Vec3f& n) override;
    void set_normal(OpenMesh::VertexHandle v, const OpenMesh::Vec3d& n) override {
        set_normal(v, OpenMesh::Vec3f(n));
    }
    void set_color(OpenMesh::VertexHandle v, const OpenMesh::Vec3uc& c) override;
    void set_color(OpenMesh::VertexHandle v, const OpenMesh::Vec4uc& c) override;
    void set_color(OpenMesh::VertexHandle v, const OpenMesh::Vec3f& c) override;
    void set_color(OpenMesh::VertexHandle v, const OpenMesh::Vec4f& c) override;
    void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec3uc& c) override;
    void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec4uc& c) override;
    void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec3f& c) override;
    void set_color(OpenMesh::FaceHandle f, const OpenMesh::Vec4f& c) override;
    void reserve(unsigned int nV, unsigned int nE, unsigned int nF) override;
    bool is_triangle_mesh() const override { return true; }
    size_t n_vertices() const override { return soup_.positions.size(); }
    size_t n_faces() const override { return face_count_; }
    size_t n_edges() const override { return 0; }

    // What a soup has no use for: connectivity written by the OM format, texture coordinates,
    // stored face normals (recomputed from the winding), status flags.
    OpenMesh::HalfedgeHandle add_edge(OpenMesh::VertexHandle, OpenMesh::VertexHandle) override { return OpenMesh::HalfedgeHandle(); }
    OpenMesh::FaceHandle add_face(OpenMesh::HalfedgeHandle) override { return OpenMesh::FaceHandle(); }
    void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
    void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
    void set_face_texindex(OpenMesh::FaceHandle, int) override {}
    void set_halfedge(OpenMesh::VertexHandle, OpenMesh::HalfedgeHandle) override {}
    void set_texcoord(OpenMesh::VertexHandle, const OpenMesh::Vec2f&) override {}
    void set_status(OpenMesh::VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
    void set_next(OpenMesh::HalfedgeHandle, OpenMesh::HalfedgeHandle) override {}
    void set_face(OpenMesh::HalfedgeHandle, OpenMesh::FaceHandle) override {}
    void request_face_texcoords2D() override {}
    void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec2f&) override {}
    void set_texcoord(OpenMesh::VertexHandle, const OpenMesh::Vec3f&) override {}
    void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec3f&) override {}
    void set_status(OpenMesh::HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
    void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3uc&) override {}
    void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4uc&) override {}
    void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3f&) override {}
    void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4f&) override {}
    void set_status(OpenMesh::EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
    void set_normal(OpenMesh::FaceHandle, const OpenMesh::Vec3f&) override {}
    void set_normal(OpenMesh::FaceHandle, const OpenMesh::Vec3d&) override {}
    void set_status(OpenMesh::FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
    void add_texture_information(int, std::string) override {}

private:
    // The first triangle that a polygon face was fanned into; face colours apply to all of them.
    struct PolygonSpan {
        std::size_t first = 0;
        std::size_t count = 0;
    };
    void setFaceColour(OpenMesh::FaceHandle f, const TriangleSoup::Colour& c);
    bool validVertex(OpenMesh::VertexHandle v) const;

    TriangleSoup& soup_;
    std::vector<PolygonSpan> faces_;
    std::size_t face_count_ = 0;
};

}  // namespace opal::importer

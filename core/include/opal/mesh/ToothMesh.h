#pragma once
// The one mesh type of Opal: an OpenMesh triangle mesh with vertex normals and the colours a
// scanner may carry (per vertex or per face). CGAL works on it through its OpenMesh graph traits,
// so geometry code never copies it into another structure.

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace opal {

struct ToothMeshTraits : public OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3f;   // scan coordinates, millimetres
    using Normal = OpenMesh::Vec3f;
    using Color = OpenMesh::Vec4uc;  // RGBA, 8 bit: what PLY scanners store
    VertexAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Color |
                     OpenMesh::Attributes::Status);
    FaceAttributes(OpenMesh::Attributes::Normal | OpenMesh::Attributes::Color |
                   OpenMesh::Attributes::Status);
    EdgeAttributes(OpenMesh::Attributes::Status);
    HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
};

using ToothMesh = OpenMesh::TriMesh_ArrayKernelT<ToothMeshTraits>;

}  // namespace opal

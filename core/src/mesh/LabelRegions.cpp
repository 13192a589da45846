#include "opal/mesh/LabelRegions.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <set>

namespace opal {

namespace {
bool sameColour(const OpenMesh::Vec4uc& a, const OpenMesh::Vec4uc& b) { return a == b; }
}  // namespace

namespace {
// Counts the colours of the elements (faces or vertices), stopping past `limit`.
template <class Range>
std::size_t distinctColours(const ToothMesh& mesh, const Range& elements, std::size_t limit) {
    std::set<std::uint32_t> colours;
    for (const auto element : elements) {
        const auto c = mesh.color(element);
        colours.insert(std::uint32_t(c[0]) << 24 | std::uint32_t(c[1]) << 16 | std::uint32_t(c[2]) << 8 | c[3]);
        if (colours.size() > limit) break;
    }
    return colours.size();
}
}  // namespace

std::size_t distinctFaceColours(const ToothMesh& mesh, std::size_t limit) { return distinctColours(mesh, mesh.faces(), limit); }

std::size_t distinctVertexColours(const ToothMesh& mesh, std::size_t limit) {
    return distinctColours(mesh, mesh.vertices(), limit);
}

ToothMesh withFaceLabelsFromVertices(const ToothMesh& mesh) {
    ToothMesh labelled = mesh;
    for (const auto f : labelled.faces()) {
        OpenMesh::Vec4uc corner[3];
        int k = 0;
        for (const auto v : labelled.fv_range(f)) {
            if (k == 3) break;
            corner[k++] = labelled.color(v);
        }
        if (k != 3) continue;
        labelled.set_color(f, corner[1] == corner[2] ? corner[1] : corner[0]);
    }
    return labelled;
}

std::vector<LabelRegion> splitByFaceColour(const ToothMesh& mesh) {
    // Flood fill over edges between faces of the same colour.
    std::vector<int> region_of(mesh.n_faces(), -1);
    std::vector<std::vector<ToothMesh::FaceHandle>> regions;
    for (const auto seed : mesh.faces()) {
        if (region_of[std::size_t(seed.idx())] >= 0) continue;
        const int region = int(regions.size());
        regions.emplace_back();
        std::vector<ToothMesh::FaceHandle> stack = {seed};
        region_of[std::size_t(seed.idx())] = region;
        while (!stack.empty()) {
            const auto face = stack.back();
            stack.pop_back();
            regions.back().push_back(face);
            for (const auto neighbour : mesh.ff_range(face)) {
                if (region_of[std::size_t(neighbour.idx())] >= 0 || !sameColour(mesh.color(neighbour), mesh.color(seed))) continue;
                region_of[std::size_t(neighbour.idx())] = region;
                stack.push_back(neighbour);
            }
        }
    }
    std::vector<LabelRegion> result;
    std::vector<int> local(mesh.n_vertices(), -1);
    for (const auto& faces : regions) {
        LabelRegion out;
        out.colour = mesh.color(faces.front());
        std::vector<ToothMesh::VertexHandle> touched;
        for (const auto face : faces) {
            ToothMesh::VertexHandle corners[3];
            int k = 0;
            for (const auto v : mesh.fv_range(face)) {
                if (k == 3) break;
                int& mapped = local[std::size_t(v.idx())];
                if (mapped < 0) {
                    const auto copy = out.mesh.add_vertex(mesh.point(v));
                    out.mesh.set_color(copy, mesh.color(v));
                    mapped = copy.idx();
                    touched.push_back(v);
                }
                corners[k++] = ToothMesh::VertexHandle(mapped);
            }
            if (k != 3) continue;
            const auto added = out.mesh.add_face(corners[0], corners[1], corners[2]);
            if (added.is_valid()) out.mesh.set_color(added, out.colour);
        }
        for (const auto v : touched) local[std::size_t(v.idx())] = -1;
        recomputeNormals(out.mesh);
        out.area_mm2 = surfaceArea(out.mesh);
        result.push_back(std::move(out));
    }
    std::stable_sort(result.begin(), result.end(), [](const LabelRegion& a, const LabelRegion& b) { return a.area_mm2 > b.area_mm2; });
    return result;
}

}  // namespace opal

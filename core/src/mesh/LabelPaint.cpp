#include "opal/mesh/LabelPaint.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

namespace opal {

const std::vector<OpenMesh::Vec4uc>& labelPalette() {
    // A gingiva pink, then 16 tooth colours of well-separated hues and lightness.
    static const std::vector<OpenMesh::Vec4uc> palette = {
        {214, 140, 140, 255}, {230, 25, 75, 255},   {60, 180, 75, 255},   {255, 225, 25, 255},  {0, 130, 200, 255},
        {245, 130, 48, 255},  {145, 30, 180, 255},  {70, 240, 240, 255},  {240, 50, 230, 255},  {210, 245, 60, 255},
        {0, 128, 128, 255},   {170, 110, 40, 255},  {128, 0, 0, 255},     {170, 255, 195, 255}, {128, 128, 0, 255},
        {0, 0, 128, 255},     {220, 190, 255, 255}};
    return palette;
}

ToothMesh paintedLabel(const ToothMesh& mesh, const LabelDab& dab, bool labelled, std::size_t* painted) {
    ToothMesh result = mesh;
    if (!labelled)
        for (const auto f : result.faces()) result.set_color(f, labelPalette().front());
    std::size_t changed = 0;
    if (dab.face >= 0 && std::size_t(dab.face) < mesh.n_faces()) {
        const double reach2 = dab.radius_mm * dab.radius_mm;
        auto within = [&](ToothMesh::FaceHandle f) {
            for (const auto v : mesh.fv_range(f)) {
                const glm::dvec3 p = toGlm(mesh.point(v));
                if (glm::dot(p - dab.centre, p - dab.centre) <= reach2) return true;
            }
            return false;
        };
        std::vector<char> seen(mesh.n_faces(), 0);
        std::vector<ToothMesh::FaceHandle> stack = {ToothMesh::FaceHandle(dab.face)};
        seen[std::size_t(dab.face)] = 1;
        while (!stack.empty()) {
            const auto f = stack.back();
            stack.pop_back();
            // The hit face is painted even when the brush is smaller than it.
            if (f.idx() != dab.face && !within(f)) continue;
            if (result.color(f) != dab.colour) result.set_color(f, dab.colour), ++changed;
            for (const auto g : mesh.ff_range(f))
                if (!seen[std::size_t(g.idx())]) seen[std::size_t(g.idx())] = 1, stack.push_back(g);
        }
    }
    if (painted) *painted = changed;
    return result;
}

}  // namespace opal

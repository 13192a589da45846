#include "GridMeshes.h"

#include "opal/mesh/LabelPaint.h"
#include "opal/mesh/LabelRegions.h"
#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <set>

using namespace opal;

namespace {
// Two strips of unit squares in z = 0, side by side with a gap of 0.5 mm: x in [0,4] and
// [4.5, 8.5], y in [0,4].
ToothMesh twoStrips() {
    ToothMesh mesh;
    for (const float x0 : {0.f, 4.5f}) test::addSquareGrid(mesh, 4, 4, x0);
    recomputeNormals(mesh);
    return mesh;
}

int faceAt(const ToothMesh& mesh, const glm::dvec3& p) {
    for (const auto f : mesh.faces()) {
        glm::dvec3 centroid(0.0);
        for (const auto v : mesh.fv_range(f)) centroid += toGlm(mesh.point(v)) / 3.0;
        if (glm::distance(centroid, p) < 0.5) return f.idx();
    }
    return -1;
}
}  // namespace

TEST(LabelPaint, PaintsTheFacesWithinReachAndStartsUnlabelledFacesAsGingiva) {
    const ToothMesh mesh = twoStrips();
    const OpenMesh::Vec4uc tooth = labelPalette()[3];
    const glm::dvec3 centre(1.5, 1.5, 0.0);
    std::size_t painted = 0;
    const ToothMesh result = paintedLabel(mesh, {centre, faceAt(mesh, {1.66, 1.33, 0.0}), 1.0, tooth}, false, &painted);
    std::size_t expected = 0;
    for (const auto f : result.faces()) {
        bool near = false;
        for (const auto v : mesh.fv_range(f)) near = near || glm::distance(toGlm(mesh.point(v)), centre) <= 1.0;
        // Connected to the hit face through faces within reach: on this flat strip, all of them.
        const bool first_strip = mesh.point(*mesh.cfv_begin(f))[0] < 4.2f;
        if (near && first_strip) ++expected;
        EXPECT_EQ(result.color(f), near && first_strip ? tooth : labelPalette().front()) << f.idx();
    }
    EXPECT_EQ(painted, expected);
    EXPECT_EQ(expected, 16u);  // the faces around the four corners of the square (1,1)-(2,2), the only ones within 1 mm
}

TEST(LabelPaint, DoesNotJumpAGapToTheNextTooth) {
    const ToothMesh mesh = twoStrips();
    const OpenMesh::Vec4uc tooth = labelPalette()[1];
    // At the first strip's edge, with a reach of 2 mm that takes in the second strip's edge too.
    const ToothMesh result = paintedLabel(mesh, {{3.9, 2.0, 0.0}, faceAt(mesh, {3.66, 1.66, 0.0}), 2.0, tooth}, false);
    std::size_t on_first = 0, on_second = 0;
    for (const auto f : result.faces())
        if (result.color(f) == tooth) (mesh.point(*mesh.cfv_begin(f))[0] < 4.2f ? on_first : on_second) += 1;
    EXPECT_GT(on_first, 10u);
    EXPECT_EQ(on_second, 0u);
}

TEST(LabelPaint, PaintedRegionsSplitIntoTeethAndGingiva) {
    const ToothMesh mesh = twoStrips();
    ToothMesh labelled = paintedLabel(mesh, {{1.5, 1.5, 0.0}, faceAt(mesh, {1.66, 1.33, 0.0}), 1.2, labelPalette()[1]}, false);
    labelled = paintedLabel(labelled, {{6.0, 2.0, 0.0}, faceAt(mesh, {6.16, 1.83, 0.0}), 1.2, labelPalette()[2]}, true);
    const std::vector<LabelRegion> regions = splitByFaceColour(labelled);
    std::set<std::uint32_t> colours;
    std::size_t faces = 0;
    for (const LabelRegion& region : regions) {
        faces += region.mesh.n_faces();
        colours.insert(std::uint32_t(region.colour[0]) << 16 | std::uint32_t(region.colour[1]) << 8 | region.colour[2]);
    }
    EXPECT_EQ(faces, mesh.n_faces());
    // On each strip (a component of its own) its tooth and the unpainted rest, the gingiva.
    EXPECT_EQ(regions.size(), 4u);
    EXPECT_EQ(colours.size(), 3u);
    // A repeated dab paints nothing new.
    std::size_t painted = 1;
    (void)paintedLabel(labelled, {{6.0, 2.0, 0.0}, faceAt(mesh, {6.16, 1.83, 0.0}), 1.2, labelPalette()[2]}, true, &painted);
    EXPECT_EQ(painted, 0u);
}

#include "GridMeshes.h"

#include "opal/mesh/Brush.h"
#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace opal;

namespace {
// A flat grid of 10 x 10 unit squares in z = 0, facing +z.
ToothMesh flatGrid() {
    ToothMesh mesh;
    test::addSquareGrid(mesh, 10, 10);
    recomputeNormals(mesh);
    return mesh;
}
}  // namespace

TEST(Brush, PushesAlongTheNormalsWithACosineFallOffToTheRadius) {
    const ToothMesh flat = flatGrid();
    const ToothMesh stroked = brushed(flat, {5.0, 5.0, 0.0}, 3.0, 0.4);
    ASSERT_EQ(stroked.n_vertices(), flat.n_vertices());
    for (const auto v : flat.vertices()) {
        const glm::dvec3 before = toGlm(flat.point(v)), after = toGlm(stroked.point(v));
        const double distance = glm::length(before - glm::dvec3(5.0, 5.0, 0.0));
        const double expected = distance < 3.0 ? 0.4 * 0.5 * (1.0 + std::cos(M_PI * distance / 3.0)) : 0.0;
        EXPECT_NEAR(after.z, expected, 1e-6) << "at " << before.x << ", " << before.y;
        EXPECT_EQ(after.x, before.x);  // along the normal (+z) only
        EXPECT_EQ(after.y, before.y);
    }
    // The centre moved the full depth; a negative depth pulls in.
    EXPECT_NEAR(toGlm(brushed(flat, {5.0, 5.0, 0.0}, 3.0, -0.4).point(ToothMesh::VertexHandle(5 * 11 + 5))).z, -0.4, 1e-6);
    // Normals follow the new shape: on the bump's flank they tilt away from the centre.
    const auto flank = ToothMesh::VertexHandle(5 * 11 + 6);
    EXPECT_GT(stroked.normal(flank)[0], 0.05f);
}

namespace {
double maxAbsZ(const ToothMesh& mesh, const glm::dvec3& centre, double radius) {
    double worst = 0.0;
    for (const auto v : mesh.vertices())
        if (glm::length(toGlm(mesh.point(v)) - centre) < radius) worst = std::max(worst, std::abs(double(mesh.point(v)[2])));
    return worst;
}
}  // namespace

TEST(Brush, InflateAndDeflateMoveTheCentreByATenthOfTheRadiusTimesTheStrength) {
    const ToothMesh flat = flatGrid();
    const auto centre = ToothMesh::VertexHandle(5 * 11 + 5);
    EXPECT_NEAR(sculpted(flat, {BrushKind::Inflate, {5.0, 5.0, 0.0}, 3.0, 0.5}).point(centre)[2], 0.15, 1e-6);
    EXPECT_NEAR(sculpted(flat, {BrushKind::Deflate, {5.0, 5.0, 0.0}, 3.0, 1.0}).point(centre)[2], -0.3, 1e-6);
}

TEST(Brush, SmoothTakesOutABumpAndLeavesTheSurfaceOutsideTheRadiusAlone) {
    const ToothMesh bump = brushed(flatGrid(), {5.0, 5.0, 0.0}, 2.5, 1.0);
    // Centred on the bump's top, where the brush weighs 1.
    const ToothMesh once = sculpted(bump, {BrushKind::Smooth, {5.0, 5.0, 1.0}, 4.0, 1.0});
    ToothMesh many = once;
    for (int i = 0; i < 30; ++i) many = sculpted(many, {BrushKind::Smooth, {5.0, 5.0, 0.0}, 4.0, 1.0});
    const double before = maxAbsZ(bump, {5, 5, 0}, 4.0), after_once = maxAbsZ(once, {5, 5, 0}, 4.0),
                 after_many = maxAbsZ(many, {5, 5, 0}, 4.0);
    EXPECT_NEAR(before, 1.0, 1e-6);
    EXPECT_LT(after_once, 0.9 * before);
    EXPECT_LT(after_many, 0.25 * before);
    for (const auto v : bump.vertices()) {
        if (glm::length(toGlm(bump.point(v)) - glm::dvec3(5, 5, 0)) >= 4.0) {
            EXPECT_EQ(many.point(v), bump.point(v));
        }
    }
    // One step of the centre vertex is exactly the step towards its neighbours' mean.
    const auto centre = ToothMesh::VertexHandle(5 * 11 + 5);
    glm::dvec3 mean(0.0);
    int count = 0;
    for (const auto n : bump.vv_range(centre)) mean += toGlm(bump.point(n)), ++count;
    mean /= double(count);
    EXPECT_NEAR(once.point(centre)[2], mean.z, 1e-6);  // strength 1, weight 1 at the centre
}

TEST(Brush, SmoothLeavesABoundaryWhereItIs) {
    const ToothMesh bump = brushed(flatGrid(), {0.0, 5.0, 0.0}, 3.0, 1.0);  // on the grid's edge
    const ToothMesh smoothed = sculpted(bump, {BrushKind::Smooth, {0.0, 5.0, 0.0}, 3.0, 1.0});
    for (const auto v : bump.vertices())
        if (bump.is_boundary(v)) {
            EXPECT_EQ(smoothed.point(v), bump.point(v));
        }
}

TEST(Brush, FlattenBringsTheSurfaceUnderTheBrushOntoItsFittedPlane) {
    // A tilted plane with a bump: flattening at full strength takes the centre onto the plane
    // through the weighted centroid, facing the mean normal, and reduces every distance to it.
    const ToothMesh bump = brushed(flatGrid(), {5.0, 5.0, 0.0}, 2.0, 0.8);
    const BrushDab dab{BrushKind::Flatten, {5.0, 5.0, 0.8}, 3.0, 1.0};  // on the bump's top
    const ToothMesh flat = sculpted(bump, dab);
    glm::dvec3 centroid(0.0), normal(0.0);
    double total = 0.0;
    for (const auto v : bump.vertices()) {
        const double w = brushFalloff(glm::length(toGlm(bump.point(v)) - dab.centre), dab.radius_mm);
        centroid += w * toGlm(bump.point(v));
        normal += w * toGlm(bump.normal(v));
        total += w;
    }
    centroid /= total;
    normal = glm::normalize(normal);
    const auto centre = ToothMesh::VertexHandle(5 * 11 + 5);
    EXPECT_NEAR(glm::dot(toGlm(flat.point(centre)) - centroid, normal), 0.0, 1e-5);
    for (const auto v : bump.vertices()) {
        const double before = std::abs(glm::dot(toGlm(bump.point(v)) - centroid, normal));
        const double after = std::abs(glm::dot(toGlm(flat.point(v)) - centroid, normal));
        EXPECT_LE(after, before + 1e-6);
        if (glm::length(toGlm(bump.point(v)) - dab.centre) >= dab.radius_mm) {
            EXPECT_EQ(flat.point(v), bump.point(v));
        }
    }
    EXPECT_EQ(flat.n_vertices(), bump.n_vertices());
    EXPECT_EQ(flat.n_faces(), bump.n_faces());
}

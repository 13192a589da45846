#include "opal/mesh/MeshGeometry.h"
#include "opal/mesh/SurfacePick.h"
#include "opal/scene/Camera.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

using namespace opal;

namespace {
// An axis-aligned unit cube [0,1]^3 of twelve triangles.
ToothMesh cube() {
    ToothMesh mesh;
    std::vector<ToothMesh::VertexHandle> v;
    for (int i = 0; i < 8; ++i) v.push_back(mesh.add_vertex({float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1)}));
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        mesh.add_face(v[q[0]], v[q[1]], v[q[2]]);
        mesh.add_face(v[q[0]], v[q[2]], v[q[3]]);
    }
    recomputeNormals(mesh);
    return mesh;
}
}  // namespace

TEST(SurfacePick, FindsTheNearestFaceAlongTheRay) {
    const ToothMesh box = cube();
    const auto hit = firstHit(box, {0.25, 0.5, 5.0}, {0.0, 0.0, -1.0});
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->point.z, 1.0, 1e-12);  // the near face, not the far one at z = 0
    EXPECT_NEAR(hit->point.x, 0.25, 1e-12);
    EXPECT_NEAR(hit->distance, 4.0, 1e-12);
    EXPECT_GE(hit->face, 0);
    // From inside, the first face ahead.
    const auto inside = firstHit(box, {0.5, 0.5, 0.5}, {1.0, 0.0, 0.0});
    ASSERT_TRUE(inside);
    EXPECT_NEAR(inside->point.x, 1.0, 1e-12);
}

TEST(SurfacePick, MissesWhatIsBesideOrBehindTheRay) {
    const ToothMesh box = cube();
    EXPECT_FALSE(firstHit(box, {1.5, 0.5, 5.0}, {0.0, 0.0, -1.0}));
    EXPECT_FALSE(firstHit(box, {0.5, 0.5, 5.0}, {0.0, 0.0, 1.0}));
}

TEST(SurfacePick, TheCameraRayThroughAPixelProjectsBackOntoThatPixel) {
    Camera camera;
    camera.lookAt({10.0, 20.0, 30.0}, {1.0, -2.0, 0.5}, {0.0, 1.0, 0.0});
    const double aspect = 16.0 / 9.0;
    const auto centre = camera.rayThrough(0.0, 0.0, aspect);
    EXPECT_NEAR(glm::length(glm::cross(centre.direction, glm::normalize(camera.target() - camera.eye()))), 0.0, 1e-12);
    const glm::dmat4 clip = camera.projection(aspect) * camera.view();
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0.7, -0.4}, {-1.0, 1.0}, {0.2, 0.9}}) {
        const auto ray = camera.rayThrough(x, y, aspect);
        EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-12);
        const glm::dvec4 projected = clip * glm::dvec4(ray.origin + 17.0 * ray.direction, 1.0);
        EXPECT_NEAR(projected.x / projected.w, x, 1e-9);
        EXPECT_NEAR(projected.y / projected.w, y, 1e-9);
    }
}

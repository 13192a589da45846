// What of the sky a point of the surface sees (layers/SkyCone.h).

#include "opal/layers/InwardChord.h"
#include "opal/layers/SkyCone.h"

#include "Icosphere.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace opal;

namespace {
// The six faces of a box as twelve triangles, wound outwards, added to `surface`.
void addBox(IndexedTriangles& surface, const glm::vec3& low, const glm::vec3& high) {
    const auto first = std::uint32_t(surface.positions.size());
    for (int k = 0; k < 8; ++k)
        surface.positions.push_back({k & 1 ? high.x : low.x, k & 2 ? high.y : low.y, k & 4 ? high.z : low.z});
    // Corner k has x from bit 0, y from bit 1, z from bit 2.
    const std::uint32_t faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& f : faces)
        for (std::uint32_t c : f) surface.indices.push_back(first + c);
}
}  // namespace

TEST(SkyCone, AConvexSurfaceSeesItsWholeHemisphere) {
    const IndexedTriangles sphere = test::icosphere(4, 5.f);
    std::vector<glm::vec3> normals;
    for (const glm::vec3& p : sphere.positions) normals.push_back(glm::normalize(p));
    const std::vector<layers::SkyCone> cones = layers::skyCones(*layers::chordSurface(sphere), sphere.positions, normals);
    ASSERT_EQ(cones.size(), sphere.positions.size());
    for (std::size_t v = 0; v < cones.size(); v += 97) {
        EXPECT_FLOAT_EQ(cones[v].openness, 1.f) << v;
        // The mean of evenly spread directions over a hemisphere: its pole.
        EXPECT_GT(glm::dot(cones[v].axis, normals[v]), 0.999f) << v;
    }
}

TEST(SkyCone, BesideAWallHalfTheSkyIsLeftAndTheConeLeansAwayFromTheWall) {
    // A floor, its top at z = 0, and on it a wall from x = 0 on, far taller and wider than the
    // point is near it: the directions towards +x meet the wall. What is left is the quarter of
    // the sphere over the floor and away from the wall, whose mean direction is 45 degrees off
    // the normal: E[z] = 1/2 over a hemisphere, and E[x] = -1/2 over its half towards -x.
    IndexedTriangles scene;
    addBox(scene, {-2000.f, -2000.f, -1.f}, {2000.f, 2000.f, 0.f});
    addBox(scene, {0.f, -2000.f, 0.f}, {10.f, 2000.f, 2000.f});
    const std::vector<layers::SkyCone> cones =
        layers::skyCones(*layers::chordSurface(scene), {glm::vec3(-0.01f, 0.f, 0.f)}, {glm::vec3(0.f, 0.f, 1.f)}, 400);
    ASSERT_EQ(cones.size(), 1u);
    EXPECT_NEAR(cones[0].openness, 0.5, 0.02);
    EXPECT_NEAR(std::acos(double(cones[0].axis.z)) * 180.0 / std::numbers::pi, 45.0, 2.0);
    EXPECT_LT(cones[0].axis.x, -0.65f);
    EXPECT_NEAR(cones[0].axis.y, 0.0, 0.03);
}

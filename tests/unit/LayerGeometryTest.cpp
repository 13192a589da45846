#include "opal/layers/DentineMap.h"
#include "opal/layers/DentineScaling.h"
#include "opal/layers/EnamelThickness.h"
#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace opal;
using namespace opal::layers;

namespace {
// A closed cylinder of radius 4 mm and height 10 mm about an arbitrary axis through `base`.
ToothMesh cylinder(const glm::dvec3& base, const glm::dvec3& axis) {
    const glm::dvec3 y = glm::normalize(axis);
    const glm::dvec3 x = glm::normalize(glm::cross(y, glm::dvec3(0.3, 0.2, 0.9)));
    const glm::dvec3 z = glm::cross(x, y);
    ToothMesh mesh;
    const int rings = 20, segments = 48;
    auto point = [&](glm::dvec3 p) {
        const glm::dvec3 q = base + p.x * x + p.y * y + p.z * z;
        return mesh.add_vertex(OpenMesh::Vec3f(static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z)));
    };
    std::vector<std::vector<ToothMesh::VertexHandle>> grid(rings + 1);
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s < segments; ++s) {
            const double a = glm::two_pi<double>() * s / segments;
            grid[r].push_back(point({4.0 * std::cos(a), 10.0 * r / rings, 4.0 * std::sin(a)}));
        }
    const auto bottom = point({0, 0, 0}), top = point({0, 10, 0});
    for (int s = 0; s < segments; ++s) {
        const int t = (s + 1) % segments;
        for (int r = 0; r < rings; ++r) {
            mesh.add_face(grid[r][s], grid[r + 1][s], grid[r + 1][t]);
            mesh.add_face(grid[r][s], grid[r + 1][t], grid[r][t]);
        }
        mesh.add_face(bottom, grid[0][s], grid[0][t]);
        mesh.add_face(top, grid[rings][t], grid[rings][s]);
    }
    recomputeNormals(mesh);
    return mesh;
}
}  // namespace

TEST(EnamelThickness, GrowsLinearlyFromTheCervicalEndToTheCrown) {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(0.2, -1.0, 0.3));  // an upper tooth, crown down
    const ToothMesh mesh = cylinder({5, -20, -540}, axis);
    const ToothFrame frame = toothFrame(mesh, axis);
    EXPECT_NEAR(frame.extent().y, 10.0, 1e-4);
    const EnamelThickness range{0.5, 2.0};
    const glm::dvec3 base(5, -20, -540);
    // Mesh positions are floats: near 540 mm their spacing is 3e-5 mm.
    EXPECT_NEAR(enamelThicknessAt(frame, range, base), 0.5, 1e-5);
    EXPECT_NEAR(enamelThicknessAt(frame, range, base + 10.0 * axis), 2.0, 1e-5);
    EXPECT_NEAR(enamelThicknessAt(frame, range, base + 2.5 * axis), 0.875, 1e-5);
    const auto per_vertex = enamelThickness(mesh, frame, range);
    EXPECT_EQ(per_vertex.size(), mesh.n_vertices());
    EXPECT_NEAR(*std::min_element(per_vertex.begin(), per_vertex.end()), 0.5, 1e-5);
    EXPECT_NEAR(*std::max_element(per_vertex.begin(), per_vertex.end()), 2.0, 1e-5);
    // From the height axis alone, the same to the last bit (the heights are the frame's y), and
    // along an axis not of unit length, to its rounding.
    EXPECT_EQ(enamelThickness(mesh, axis, range), per_vertex);
    const auto along_longer_axis = enamelThickness(mesh, 3.0 * axis, range);
    ASSERT_EQ(along_longer_axis.size(), per_vertex.size());
    for (std::size_t i = 0; i < per_vertex.size(); ++i) EXPECT_NEAR(along_longer_axis[i], per_vertex[i], 1e-9);
}

TEST(DentineScaling, FollowsEquationsSixToEightOnAConvexTooth) {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(1.0, 0.5, -0.2));
    const glm::dvec3 base(-3, 7, 120);
    const ToothMesh enamel = cylinder(base, axis);
    const ToothFrame frame = toothFrame(enamel, axis);
    const EnamelThickness range{0.4, 1.2};
    const ToothMesh dentine = scaleToDentine(enamel, frame, range);
    ASSERT_EQ(dentine.n_vertices(), enamel.n_vertices());
    ASSERT_EQ(dentine.n_faces(), enamel.n_faces());
    for (const auto v : enamel.vertices()) {
        const glm::dvec3 e = toGlm(enamel.point(v)), d = toGlm(dentine.point(v));
        const double height = glm::dot(e - base, axis);
        const double t = 0.4 + 0.8 * height / 10.0;
        const glm::dvec3 radial_e = (e - base) - height * axis, radial_d = (d - base) - glm::dot(d - base, axis) * axis;
        // The wall moves in by t (radius 4 - t: the barycentre is on the axis), the height
        // shrinks by t about the cervical end.
        if (glm::length(radial_e) > 3.99) {
            EXPECT_NEAR(glm::length(radial_d), 4.0 - t, 2e-3);
        }
        EXPECT_NEAR(glm::dot(d - base, axis), height * (10.0 - t) / 10.0, 2e-3);
    }
}

TEST(DentineScaling, ALayerThickerThanHalfTheToothLeavesNoDentineThereRatherThanInvertingIt) {
    const ToothMesh enamel = cylinder({0, 0, 0}, {0, 1, 0});
    const ToothFrame frame = toothFrame(enamel, {0, 1, 0});
    const ToothMesh dentine = scaleToDentine(enamel, frame, {5.0, 5.0});
    for (const auto v : dentine.vertices()) {
        const auto p = dentine.point(v);
        EXPECT_NEAR(std::hypot(p[0], p[2]), 0.0, 1e-4);
    }
}

TEST(DentineMap, MapsEachEnamelVertexToTheNearestDentineVertex) {
    const ToothMesh enamel = cylinder({0, 0, 0}, {0, 1, 0});
    // A dentine of another topology: a thinner, shorter cylinder, shifted.
    ToothMesh dentine = cylinder({0.3, 0.5, 0.0}, {0, 1, 0});
    for (const auto v : dentine.vertices()) {
        auto p = dentine.point(v);
        p[0] *= 0.5f, p[2] *= 0.5f, p[1] *= 0.8f;
        dentine.set_point(v, p);
    }
    const auto mapped = nearestDentinePositions(enamel, dentine);
    ASSERT_EQ(mapped.size(), enamel.n_vertices());
    for (const auto v : enamel.vertices()) {
        const glm::vec3 p(enamel.point(v)[0], enamel.point(v)[1], enamel.point(v)[2]);
        float brute = std::numeric_limits<float>::max();
        for (const auto d : dentine.vertices())
            brute = std::min(brute, glm::length(glm::vec3(dentine.point(d)[0], dentine.point(d)[1], dentine.point(d)[2]) - p));
        ASSERT_NEAR(glm::length(mapped[v.idx()] - p), brute, 1e-5f);
    }
}

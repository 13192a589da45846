// Where the light through a tooth's shape is walked, and how the vertices read it
// (layers/TransportSamples.h).

#include "opal/layers/TransportSamples.h"

#include "Icosphere.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

using namespace opal;

TEST(TransportSamples, SpreadOverTheSurfaceAboutAsManyAsAskedForAndEachVertexReadsItsNeighbours) {
    const IndexedTriangles sphere = test::icosphere(5, 5.f);  // 10,242 vertices
    std::vector<glm::vec3> normals;
    for (const glm::vec3& p : sphere.positions) normals.push_back(glm::normalize(p));
    const double area = 4.0 * std::numbers::pi * 25.0;
    const layers::TransportSamples samples = layers::chooseTransportSamples(sphere.positions, normals, area, 600);
    EXPECT_GT(samples.vertices.size(), 400u);
    EXPECT_LT(samples.vertices.size(), 900u);
    EXPECT_EQ(std::set<std::uint32_t>(samples.vertices.begin(), samples.vertices.end()).size(), samples.vertices.size());
    ASSERT_EQ(samples.nearest.size(), sphere.positions.size());
    // A smooth field (the height) comes back within a sample spacing's change of it.
    std::vector<float> height;
    for (std::uint32_t v : samples.vertices) height.push_back(sphere.positions[v].z);
    const std::vector<float> read = layers::interpolateSamples(samples, height);
    double worst = 0.0;
    for (std::size_t v = 0; v < read.size(); ++v) {
        float sum = 0.f;
        for (float w : samples.weights[v]) sum += w;
        EXPECT_NEAR(sum, 1.f, 1e-5f);
        worst = std::max(worst, std::abs(double(read[v]) - sphere.positions[v].z));
    }
    EXPECT_LT(worst, samples.spacing_mm);
    EXPECT_GT(worst, 0.0);
}

TEST(TransportSamples, TheTwoSidesOfAThinEdgeKeepTheirOwnLight) {
    // A plate 0.2 mm thick: a grid of vertices on each face, facing away from each other, far
    // closer together than the samples' spacing.
    std::vector<glm::vec3> positions, normals;
    for (int side = 0; side < 2; ++side)
        for (int i = 0; i < 60; ++i)
            for (int j = 0; j < 60; ++j) {
                positions.emplace_back(0.1f * float(i), 0.1f * float(j), side ? -0.1f : 0.1f);
                normals.emplace_back(0.f, 0.f, side ? -1.f : 1.f);
            }
    const layers::TransportSamples samples = layers::chooseTransportSamples(positions, normals, 2.0 * 36.0, 100);
    ASSERT_GT(samples.spacing_mm, 0.2);
    std::vector<float> light;
    for (std::uint32_t v : samples.vertices) light.push_back(normals[v].z);
    const std::vector<float> read = layers::interpolateSamples(samples, light);
    for (std::size_t v = 0; v < read.size(); ++v) ASSERT_FLOAT_EQ(read[v], normals[v].z) << v;
}

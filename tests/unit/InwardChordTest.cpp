// layers/InwardChord.h: the tooth's depth behind each vertex, along minus its normal.
#include "opal/layers/InwardChord.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace opal::layers {
namespace {

// A latitude-longitude sphere, wound outwards, with its radial normals: one vertex at each pole
// (a pole repeated on every segment would leave triangles of no area there).
IndexedTriangles sphere(double radius, int rings, int segments, std::vector<glm::vec3>& normals) {
    IndexedTriangles s;
    auto add = [&](const glm::dvec3& n) {
        s.positions.emplace_back(radius * n);
        normals.emplace_back(n);
    };
    add({0.0, 0.0, 1.0});
    for (int i = 1; i < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            const double theta = glm::pi<double>() * i / rings, phi = 2.0 * glm::pi<double>() * j / segments;
            add({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
        }
    add({0.0, 0.0, -1.0});
    const auto south = static_cast<std::uint32_t>(s.positions.size() - 1);
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * segments + (j % segments)); };
    for (int j = 0; j < segments; ++j) {
        s.indices.insert(s.indices.end(), {0u, at(1, j), at(1, j + 1)});
        s.indices.insert(s.indices.end(), {south, at(rings - 1, j + 1), at(rings - 1, j)});
    }
    for (int i = 1; i + 1 < rings; ++i)
        for (int j = 0; j < segments; ++j) {
            s.indices.insert(s.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            s.indices.insert(s.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return s;
}

// A closed box [0, size] with each face a grid of k x k quads (its edges not welded: no ray here
// passes through them), each vertex with its face's normal.
IndexedTriangles box(glm::dvec3 size, int k, std::vector<glm::vec3>& normals) {
    IndexedTriangles b;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            glm::vec3 normal(0.f);
            normal[axis] = side ? 1.f : -1.f;
            const auto first = static_cast<std::uint32_t>(b.positions.size());
            for (int i = 0; i <= k; ++i)
                for (int j = 0; j <= k; ++j) {
                    glm::dvec3 p(0.0);
                    p[axis] = side ? size[axis] : 0.0;
                    p[u] = size[u] * i / k;
                    p[w] = size[w] * j / k;
                    b.positions.emplace_back(p);
                    normals.push_back(normal);
                }
            auto at = [&](int i, int j) { return first + static_cast<std::uint32_t>(i * (k + 1) + j); };
            for (int i = 0; i < k; ++i)
                for (int j = 0; j < k; ++j) {
                    // Counter-clockwise seen from outside: u x w is +axis, so the far side keeps
                    // the order and the near side flips it.
                    if (side) {
                        b.indices.insert(b.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
                        b.indices.insert(b.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
                    } else {
                        b.indices.insert(b.indices.end(), {at(i, j), at(i + 1, j + 1), at(i + 1, j)});
                        b.indices.insert(b.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1)});
                    }
                }
        }
    return b;
}

TEST(InwardChordTest, EveryPointOfABallSeesItsDiameter) {
    std::vector<glm::vec3> normals;
    const IndexedTriangles ball = sphere(3.0, 48, 96, normals);
    const std::vector<float> chords = inwardChords(ball, normals, 64.f);
    ASSERT_EQ(chords.size(), normals.size());
    for (std::size_t v = 0; v < chords.size(); ++v) EXPECT_NEAR(chords[v], 6.0, 0.01) << "vertex " << v;
}

TEST(InwardChordTest, APlateIsAsDeepAsItIsThickAcrossItsFacesAndAsWideAcrossItsSides) {
    std::vector<glm::vec3> normals;
    const IndexedTriangles plate = box({20.0, 12.0, 1.5}, 4, normals);
    const std::vector<float> chords = inwardChords(plate, normals, 64.f);
    int inner = 0;
    for (std::size_t v = 0; v < chords.size(); ++v) {
        const glm::dvec3 p(plate.positions[v]);
        const int axis = normals[v].x != 0.f ? 0 : normals[v].y != 0.f ? 1 : 2;
        // Only the vertices inside a face: a ray from an edge runs along the next face.
        bool on_edge = false;
        for (int other = 0; other < 3; ++other) {
            const double size = other == 0 ? 20.0 : other == 1 ? 12.0 : 1.5;
            if (other != axis && (std::abs(p[other]) < 1e-9 || std::abs(p[other] - size) < 1e-9)) on_edge = true;
        }
        if (on_edge) continue;
        ++inner;
        const double expected = axis == 0 ? 20.0 : axis == 1 ? 12.0 : 1.5;
        EXPECT_NEAR(chords[v], expected, 1e-3) << "vertex " << v << " across axis " << axis;
    }
    EXPECT_EQ(inner, 6 * 9);
}

TEST(InwardChordTest, ARayThatLeavesThroughAHoleOrHasNoDirectionGetsTheLongest) {
    std::vector<glm::vec3> normals;
    IndexedTriangles plate = box({10.0, 10.0, 2.0}, 2, normals);
    // Without the bottom face (axis z, near side: the fifth face), the top face's rays leave.
    const std::size_t per_face = 2 * 2 * 2 * 3;
    plate.indices.erase(plate.indices.begin() + 4 * per_face, plate.indices.begin() + 5 * per_face);
    normals[0] = glm::vec3(0.f);
    const std::vector<float> chords = inwardChords(plate, normals, 40.f);
    EXPECT_EQ(chords[0], 40.f);
    const std::size_t top_centre = 5 * 9 + 4;  // the far z face's middle vertex
    ASSERT_EQ(normals[top_centre], glm::vec3(0.f, 0.f, 1.f));
    EXPECT_EQ(chords[top_centre], 40.f);
    const std::size_t side_centre = 1 * 9 + 4;  // the far x face's middle vertex: still closed across
    ASSERT_EQ(normals[side_centre], glm::vec3(1.f, 0.f, 0.f));
    EXPECT_NEAR(chords[side_centre], 10.0, 1e-3);
}

TEST(InwardChordTest, AnEditCastsAgainOnlyTheRaysOfTheVerticesItMovedAndAgreesWithAWholeMeasure) {
    std::vector<glm::vec3> normals;
    IndexedTriangles ball = sphere(3.0, 48, 96, normals);
    InwardChordCache cache(64.f);
    cache.update(ball, ball.positions, normals);
    EXPECT_EQ(cache.lastCast(), ball.positions.size());

    // A dab: the vertices within 1 mm of the north pole pushed 0.3 mm outwards.
    IndexedTriangles edited = ball;
    std::size_t pushed = 0;
    for (glm::vec3& p : edited.positions)
        if (glm::distance(p, glm::vec3(0.f, 0.f, 3.f)) < 1.f) p += 0.3f * glm::normalize(p), ++pushed;
    ASSERT_GT(pushed, 10u);
    const std::vector<float> kept = cache.update(edited, edited.positions, normals);
    EXPECT_EQ(cache.lastCast(), pushed);
    const std::vector<float> whole = inwardChords(edited, normals, 64.f);
    for (std::size_t v = 0; v < whole.size(); ++v) {
        // The pushed ones: 0.3 mm longer, against the far side as it was; the rest as they were
        // (the pole's antipode sees the dab only after the next whole measure).
        EXPECT_NEAR(kept[v], whole[v], 0.31) << "vertex " << v;
        if (glm::distance(edited.positions[v], glm::vec3(0.f, 0.f, 3.3f)) < 1.f) {
            EXPECT_NEAR(kept[v], 6.3f, 0.02f) << v;
        }
    }

    // The same positions again cast nothing; a surface of another size casts every ray.
    cache.update(edited, edited.positions, normals);
    EXPECT_EQ(cache.lastCast(), 0u);
    std::vector<glm::vec3> other_normals;
    const IndexedTriangles other = sphere(2.0, 24, 48, other_normals);
    const std::vector<float> other_chords = cache.update(other, other.positions, other_normals);
    EXPECT_EQ(cache.lastCast(), other.positions.size());
    EXPECT_NEAR(other_chords[100], 4.0, 0.02);
}

}  // namespace
}  // namespace opal::layers

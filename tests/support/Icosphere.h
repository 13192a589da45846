#pragma once
// A sphere as a closed triangle surface, for the tests of what works on closed surfaces.

#include "opal/mesh/VertexClustering.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace opal::test {

// A unit sphere: an icosahedron split `levels` times, its vertices pushed onto the sphere;
// 20 * 4^levels triangles, counter-clockwise seen from outside.
inline IndexedTriangles icosphere(int levels) {
    const float p = (1.f + std::sqrt(5.f)) / 2.f;
    IndexedTriangles sphere;
    sphere.positions = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                        {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
    for (auto& v : sphere.positions) v = glm::normalize(v);
    sphere.indices = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                      3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto [it, inserted] = middle.emplace(key, static_cast<std::uint32_t>(sphere.positions.size()));
            if (inserted) sphere.positions.push_back(glm::normalize(sphere.positions[a] + sphere.positions[b]));
            return it->second;
        };
        std::vector<std::uint32_t> finer;
        for (std::size_t i = 0; i < sphere.indices.size(); i += 3) {
            const std::uint32_t a = sphere.indices[i], b = sphere.indices[i + 1], c = sphere.indices[i + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        sphere.indices = std::move(finer);
    }
    return sphere;
}

// The same scaled to `radius`.
inline IndexedTriangles icosphere(int levels, float radius) {
    IndexedTriangles sphere = icosphere(levels);
    for (glm::vec3& p : sphere.positions) p *= radius;
    return sphere;
}

}  // namespace opal::test

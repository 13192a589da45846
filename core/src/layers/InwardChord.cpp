#include "opal/layers/InwardChord.h"

#include "opal/mesh/TriangleBvh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <thread>

namespace opal::layers {

std::vector<float> inwardChords(const IndexedTriangles& closed, const std::vector<glm::vec3>& normals, float longest_mm) {
    std::vector<TriangleBvh::Triangle> triangles(closed.triangleCount());
    for (std::size_t f = 0; f < triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) triangles[f][k] = glm::dvec3(closed.positions[closed.indices[3 * f + k]]);
    const TriangleBvh bvh(std::move(triangles));

    std::vector<float> chords(normals.size(), longest_mm);
    auto measure = [&](std::size_t begin, std::size_t end) {
        for (std::size_t v = begin; v < end; ++v) {
            const glm::dvec3 n(normals[v]);
            const double length = glm::length(n);
            if (!(length > 0.0)) continue;
            const glm::dvec3 inward = -n / length;
            // The ray starts a little inside, past the triangles round its own vertex, which it
            // would otherwise meet at distance zero.
            const double start = 1e-4;
            const glm::dvec3 origin = glm::dvec3(closed.positions[v]) + start * inward;
            // A ray through a vertex or along an edge of the far side may slip between the
            // triangles there (a symmetric scan puts a vertex straight across from another): one
            // that misses is cast again a third of a degree off, twice, before it counts as
            // leaving.
            const glm::dvec3 across = glm::normalize(glm::cross(inward, std::abs(inward.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
            const glm::dvec3 other_across = glm::cross(inward, across);
            for (const glm::dvec3 tilt : {glm::dvec3(0.0), across, other_across}) {
                const auto hit = bvh.firstHit(origin, glm::normalize(inward + 0.006 * tilt), longest_mm);
                if (!hit) continue;
                chords[v] = static_cast<float>(std::min<double>(longest_mm, *hit + start));
                break;
            }
        }
    };
    const std::size_t half = normals.size() / 2;
    std::thread other(measure, half, normals.size());
    measure(0, half);
    other.join();
    return chords;
}

}  // namespace opal::layers

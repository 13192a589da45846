#include "opal/layers/InwardChord.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

namespace opal::layers {

std::shared_ptr<const TriangleBvh> chordSurface(const IndexedTriangles& closed) {
    std::vector<TriangleBvh::Triangle> triangles(closed.triangleCount());
    for (std::size_t f = 0; f < triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) triangles[f][k] = glm::dvec3(closed.positions[closed.indices[3 * f + k]]);
    return std::make_shared<const TriangleBvh>(std::move(triangles));
}

void castInwardChords(const TriangleBvh& surface, const std::vector<glm::vec3>& positions,
                      const std::vector<glm::vec3>& normals, const std::vector<std::uint32_t>& which, float longest_mm,
                      std::vector<float>& chords, const std::vector<float>* start_mm) {
    chords.resize(positions.size(), longest_mm);
    auto measure = [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const std::uint32_t v = which[k];
            chords[v] = longest_mm;
            const glm::dvec3 n(normals[v]);
            const double length = glm::length(n);
            if (!(length > 0.0)) continue;
            const glm::dvec3 inward = -n / length;
            const double start = start_mm ? std::max(1e-4, double((*start_mm)[v])) : 1e-4;
            const glm::dvec3 origin = glm::dvec3(positions[v]) + start * inward;
            // A ray through a vertex or along an edge of the far side may slip between the
            // triangles there (a symmetric scan puts a vertex straight across from another): one
            // that misses is cast again a third of a degree off, twice, before it counts as
            // leaving.
            const glm::dvec3 across =
                glm::normalize(glm::cross(inward, std::abs(inward.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
            const glm::dvec3 other_across = glm::cross(inward, across);
            for (const glm::dvec3& tilt : {glm::dvec3(0.0), across, other_across}) {
                const auto hit = surface.firstHit(origin, glm::normalize(inward + 0.006 * tilt), longest_mm);
                if (!hit) continue;
                chords[v] = static_cast<float>(std::min<double>(longest_mm, *hit + start));
                break;
            }
        }
    };
    const std::size_t half = which.size() / 2;
    if (which.size() < 512) return measure(0, which.size());
    std::thread other(measure, half, which.size());
    measure(0, half);
    other.join();
}

std::vector<float> inwardChords(const IndexedTriangles& closed, const std::vector<glm::vec3>& normals, float longest_mm) {
    const std::shared_ptr<const TriangleBvh> surface = chordSurface(closed);
    std::vector<glm::vec3> positions(closed.positions.begin(), closed.positions.begin() + std::ptrdiff_t(normals.size()));
    std::vector<std::uint32_t> all(normals.size());
    std::iota(all.begin(), all.end(), 0u);
    std::vector<float> chords;
    castInwardChords(*surface, positions, normals, all, longest_mm, chords);
    return chords;
}

const std::vector<float>& InwardChordCache::update(const IndexedTriangles& closed, std::vector<glm::vec3> positions,
                                                  std::vector<glm::vec3> normals) {
    const std::size_t n = positions.size();
    std::vector<std::uint32_t> moved;
    bool whole = !surface_ || positions_.size() != n;
    if (!whole) {
        for (std::size_t v = 0; v < n; ++v)
            if (positions[v] != positions_[v] || normals[v] != normals_[v]) moved.push_back(std::uint32_t(v));
        whole = moved_since_whole_ + moved.size() > n / 4;
    }
    if (whole) {
        surface_ = chordSurface(closed);
        moved.resize(n);
        std::iota(moved.begin(), moved.end(), 0u);
        moved_since_whole_ = 0;
        whole_positions_ = positions;
        castInwardChords(*surface_, positions, normals, moved, longest_mm_, chords_);
    } else {
        moved_since_whole_ += moved.size();
        // A vertex pushed out of the surface as measured would meet it at once: its ray starts as
        // far in as the vertex has moved.
        std::vector<float> start(n, 0.f);
        for (const std::uint32_t v : moved) start[v] = glm::distance(positions[v], whole_positions_[v]) + 1e-4f;
        castInwardChords(*surface_, positions, normals, moved, longest_mm_, chords_, &start);
    }
    last_cast_ = moved.size();
    positions_ = std::move(positions);
    normals_ = std::move(normals);
    return chords_;
}

}  // namespace opal::layers

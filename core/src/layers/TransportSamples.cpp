#include "opal/layers/TransportSamples.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace opal::layers {

namespace {
struct CellKey {
    std::int64_t x, y, z;
    bool operator==(const CellKey&) const = default;
};
struct CellHash {
    std::size_t operator()(const CellKey& k) const {
        return std::size_t(k.x * 73856093) ^ std::size_t(k.y * 19349663) ^ std::size_t(k.z * 83492791);
    }
};
CellKey cellOf(const glm::vec3& p, double h) {
    return {std::int64_t(std::floor(p.x / h)), std::int64_t(std::floor(p.y / h)), std::int64_t(std::floor(p.z / h))};
}
}  // namespace

TransportSamples chooseTransportSamples(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                                        double area_mm2, std::size_t count) {
    TransportSamples samples;
    if (positions.empty() || count == 0) return samples;
    // A surface crosses about area / h^2 cells of side h.
    const double h = std::max(std::sqrt(std::max(area_mm2, 1e-6) / double(count)), 1e-3);
    samples.spacing_mm = h;
    // The vertex nearest each cell's centre.
    std::unordered_map<CellKey, std::uint32_t, CellHash> chosen;
    std::unordered_map<CellKey, double, CellHash> best;
    for (std::size_t v = 0; v < positions.size(); ++v) {
        if (normals[v] == glm::vec3(0.f)) continue;
        const CellKey key = cellOf(positions[v], h);
        const glm::dvec3 centre = (glm::dvec3(key.x, key.y, key.z) + 0.5) * h;
        const double d = glm::length(glm::dvec3(positions[v]) - centre);
        auto [it, inserted] = best.try_emplace(key, d);
        if (inserted || d < it->second) {
            it->second = d;
            chosen[key] = std::uint32_t(v);
        }
    }
    std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> by_cell;  // sample indices per cell
    for (const auto& [key, vertex] : chosen) {
        by_cell[key].push_back(std::uint32_t(samples.vertices.size()));
        samples.vertices.push_back(vertex);
    }
    // Each vertex: the nearest samples within three cells that face its way, weighted by a
    // Gaussian of the distance (a cell and a half wide) and how far they face the same way.
    constexpr int K = TransportSamples::kNeighbours;
    samples.nearest.assign(positions.size(), {});
    samples.weights.assign(positions.size(), {});
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const CellKey key = cellOf(positions[v], h);
        std::array<std::pair<double, std::uint32_t>, K> found;
        found.fill({std::numeric_limits<double>::infinity(), 0});
        std::pair<double, std::uint32_t> nearest_any{std::numeric_limits<double>::infinity(), 0};
        for (std::int64_t dx = -3; dx <= 3; ++dx)
            for (std::int64_t dy = -3; dy <= 3; ++dy)
                for (std::int64_t dz = -3; dz <= 3; ++dz) {
                    const auto it = by_cell.find({key.x + dx, key.y + dy, key.z + dz});
                    if (it == by_cell.end()) continue;
                    for (std::uint32_t s : it->second) {
                        const std::uint32_t sv = samples.vertices[s];
                        const double d2 = double(glm::dot(positions[sv] - positions[v], positions[sv] - positions[v]));
                        if (d2 < nearest_any.first) nearest_any = {d2, s};
                        if (glm::dot(normals[sv], normals[v]) <= 0.2f) continue;
                        if (d2 < found[K - 1].first) {
                            found[K - 1] = {d2, s};
                            std::sort(found.begin(), found.end());
                        }
                    }
                }
        double sum = 0.0;
        std::array<double, K> w{};
        for (int k = 0; k < K; ++k) {
            if (!std::isfinite(found[k].first)) continue;
            const std::uint32_t sv = samples.vertices[found[k].second];
            const double facing = std::max(0.0, double(glm::dot(normals[sv], normals[v])));
            w[k] = std::exp(-found[k].first / (2.25 * h * h)) * facing * facing;
            sum += w[k];
        }
        if (sum <= 0.0) {  // no sample near that faces its way: the nearest of any
            samples.nearest[v][0] = nearest_any.second;
            samples.weights[v][0] = std::isfinite(nearest_any.first) ? 1.f : 0.f;
            continue;
        }
        for (int k = 0; k < K; ++k) {
            samples.nearest[v][k] = found[k].second;
            samples.weights[v][k] = float(w[k] / sum);
        }
    }
    return samples;
}

}  // namespace opal::layers

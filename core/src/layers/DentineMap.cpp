#include "opal/layers/DentineMap.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace opal::layers {

std::vector<glm::vec3> nearestDentinePositions(const ToothMesh& enamel, const ToothMesh& dentine) {
    std::vector<glm::vec3> mapped(enamel.n_vertices());
    if (dentine.n_vertices() == 0) {
        for (const auto v : enamel.vertices()) mapped[v.idx()] = glm::vec3(toGlm(enamel.point(v)));
        return mapped;
    }
    const Aabb box = boundingBox(dentine);
    // About four dentine vertices per cell.
    const double cells_wanted = std::max(1.0, dentine.n_vertices() / 4.0);
    const glm::dvec3 extent = glm::max(box.extent(), glm::dvec3(1e-9));
    const double cell = std::cbrt(extent.x * extent.y * extent.z / cells_wanted);
    auto cellOf = [&](const glm::dvec3& p) { return glm::ivec3(glm::floor((p - box.min) / cell)); };
    auto key = [](const glm::ivec3& c) {
        return (static_cast<std::int64_t>(c.x) * 73856093) ^ (static_cast<std::int64_t>(c.y) * 19349663) ^
               (static_cast<std::int64_t>(c.z) * 83492791);
    };
    std::unordered_map<std::int64_t, std::vector<int>> grid;
    for (const auto v : dentine.vertices()) grid[key(cellOf(toGlm(dentine.point(v))))].push_back(v.idx());
    const glm::ivec3 max_cell = cellOf(box.max);
    for (const auto v : enamel.vertices()) {
        const glm::dvec3 p = toGlm(enamel.point(v));
        const glm::ivec3 centre = glm::clamp(cellOf(p), glm::ivec3(0), max_cell);
        double best = std::numeric_limits<double>::max();
        int nearest = 0;
        // Grow the search shell until a candidate is found and no nearer cell can remain.
        for (int ring = 0; ring <= std::max({max_cell.x, max_cell.y, max_cell.z}) + 1; ++ring) {
            for (int x = -ring; x <= ring; ++x)
                for (int y = -ring; y <= ring; ++y)
                    for (int z = -ring; z <= ring; ++z) {
                        if (std::max({std::abs(x), std::abs(y), std::abs(z)}) != ring) continue;
                        const auto it = grid.find(key(centre + glm::ivec3(x, y, z)));
                        if (it == grid.end()) continue;
                        for (const int candidate : it->second) {
                            const double d = glm::length(toGlm(dentine.point(OpenMesh::VertexHandle(candidate))) - p);
                            if (d < best) best = d, nearest = candidate;
                        }
                    }
            // Every cell outside the searched shell lies at least ring * cell away from the centre cell.
            if (best < std::numeric_limits<double>::max() && best <= ring * cell) break;
        }
        mapped[v.idx()] = glm::vec3(toGlm(dentine.point(OpenMesh::VertexHandle(nearest))));
    }
    return mapped;
}

}  // namespace opal::layers

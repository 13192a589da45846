#include "opal/mesh/VertexClustering.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace opal {

namespace {
// One cell's share of the surface: the quadric of the planes of the triangles touching its
// vertices, sum over w * (n . x - n . p)^2, kept as A = sum w n n^T (symmetric: xx xy xz yy yz
// zz) and b = sum w (n . p) n; and its vertices' sum, for the fallback where the planes do not
// pin a point down (a flat or a cylindrical patch).
struct CellQuadric {
    double a[6] = {0, 0, 0, 0, 0, 0};
    double b[3] = {0, 0, 0};
    glm::dvec3 vertex_sum{0.0};
    int vertex_count = 0;
};

struct TriangleHash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& t) const {
        std::uint64_t h = t[0];
        h = h * 0x9E3779B97F4A7C15ull ^ t[1];
        h = h * 0x9E3779B97F4A7C15ull ^ t[2];
        return static_cast<std::size_t>(h ^ (h >> 29));
    }
};

// The point minimising the quadric plus lambda * |x - mean|^2, the small pull towards the
// vertices' mean that makes a flat or ridge-like cell well posed (Lindstrom's cells solve the
// same system with a pseudo-inverse).
glm::dvec3 bestPoint(const CellQuadric& q) {
    const glm::dvec3 mean = q.vertex_sum / double(std::max(1, q.vertex_count));
    const double lambda = 1e-3 * (q.a[0] + q.a[3] + q.a[5]) + 1e-12;
    const double m00 = q.a[0] + lambda, m01 = q.a[1], m02 = q.a[2];
    const double m11 = q.a[3] + lambda, m12 = q.a[4], m22 = q.a[5] + lambda;
    const glm::dvec3 r(q.b[0] + lambda * mean.x, q.b[1] + lambda * mean.y, q.b[2] + lambda * mean.z);
    const double c00 = m11 * m22 - m12 * m12, c01 = m02 * m12 - m01 * m22, c02 = m01 * m12 - m02 * m11;
    const double determinant = m00 * c00 + m01 * c01 + m02 * c02;
    if (!(std::abs(determinant) > 0.0)) return mean;
    const double c11 = m00 * m22 - m02 * m02, c12 = m01 * m02 - m00 * m12, c22 = m00 * m11 - m01 * m01;
    return glm::dvec3(c00 * r.x + c01 * r.y + c02 * r.z, c01 * r.x + c11 * r.y + c12 * r.z,
                      c02 * r.x + c12 * r.y + c22 * r.z) /
           determinant;
}

double surfaceArea(const IndexedTriangles& surface) {
    double area = 0.0;
    for (std::size_t i = 0; i + 2 < surface.indices.size(); i += 3) {
        const glm::dvec3 a = surface.positions[surface.indices[i]], b = surface.positions[surface.indices[i + 1]],
                         c = surface.positions[surface.indices[i + 2]];
        area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return area;
}
}  // namespace

double clusterCellSizeForBudget(const IndexedTriangles& surface, std::size_t triangle_budget) {
    return std::sqrt(2.0 * surfaceArea(surface) / double(std::max<std::size_t>(1, triangle_budget)));
}

IndexedTriangles clusterVertices(const IndexedTriangles& surface, double cell_size_mm) {
    if (surface.positions.empty() || surface.indices.size() < 3 || !(cell_size_mm > 0.0)) return surface;
    glm::dvec3 lower(surface.positions[0]), upper(surface.positions[0]);
    for (const glm::vec3& p : surface.positions) {
        lower = glm::min(lower, glm::dvec3(p));
        upper = glm::max(upper, glm::dvec3(p));
    }
    // 21 bits per axis in the cell key; a grid finer than that along the longest side would be
    // finer than any rasteriser could use anyway.
    const double extent = std::max({upper.x - lower.x, upper.y - lower.y, upper.z - lower.z});
    const double h = std::max(cell_size_mm, extent / double((1 << 21) - 2));

    // Each vertex's cell.
    std::unordered_map<std::uint64_t, std::uint32_t> cell_of_key;
    cell_of_key.reserve(surface.positions.size() / 2);
    std::vector<std::uint32_t> cell_of_vertex(surface.positions.size());
    std::vector<glm::dvec3> cell_lower;
    for (std::size_t v = 0; v < surface.positions.size(); ++v) {
        const glm::dvec3 grid = (glm::dvec3(surface.positions[v]) - lower) / h;
        const auto ix = static_cast<std::uint64_t>(std::max(0.0, std::floor(grid.x)));
        const auto iy = static_cast<std::uint64_t>(std::max(0.0, std::floor(grid.y)));
        const auto iz = static_cast<std::uint64_t>(std::max(0.0, std::floor(grid.z)));
        const std::uint64_t key = ix | iy << 21 | iz << 42;
        const auto [it, inserted] = cell_of_key.emplace(key, static_cast<std::uint32_t>(cell_lower.size()));
        if (inserted) cell_lower.push_back(lower + h * glm::dvec3(double(ix), double(iy), double(iz)));
        cell_of_vertex[v] = it->second;
    }

    // The quadrics: each triangle's plane, weighted by its area, goes to the cells of its corners.
    std::vector<CellQuadric> quadrics(cell_lower.size());
    for (std::size_t v = 0; v < surface.positions.size(); ++v) {
        quadrics[cell_of_vertex[v]].vertex_sum += glm::dvec3(surface.positions[v]);
        ++quadrics[cell_of_vertex[v]].vertex_count;
    }
    std::vector<std::array<std::uint32_t, 3>> kept;
    kept.reserve(surface.triangleCount() / 2);
    std::unordered_set<std::array<std::uint32_t, 3>, TriangleHash> seen;
    seen.reserve(surface.triangleCount() / 2);
    for (std::size_t i = 0; i + 2 < surface.indices.size(); i += 3) {
        const std::uint32_t corner[3] = {surface.indices[i], surface.indices[i + 1], surface.indices[i + 2]};
        const glm::dvec3 a = surface.positions[corner[0]], b = surface.positions[corner[1]], c = surface.positions[corner[2]];
        const glm::dvec3 cross = glm::cross(b - a, c - a);
        const double twice_area = glm::length(cross);
        std::array<std::uint32_t, 3> cells = {cell_of_vertex[corner[0]], cell_of_vertex[corner[1]],
                                              cell_of_vertex[corner[2]]};
        if (twice_area > 0.0) {
            const glm::dvec3 n = cross / twice_area;
            const double w = 0.5 * twice_area, d = glm::dot(n, a);
            const double terms[6] = {n.x * n.x, n.x * n.y, n.x * n.z, n.y * n.y, n.y * n.z, n.z * n.z};
            for (int k = 0; k < 3; ++k) {
                if (k > 0 && cells[k] == cells[0]) continue;
                if (k > 1 && cells[k] == cells[1]) continue;
                CellQuadric& q = quadrics[cells[k]];
                for (int j = 0; j < 6; ++j) q.a[j] += w * terms[j];
                q.b[0] += w * d * n.x;
                q.b[1] += w * d * n.y;
                q.b[2] += w * d * n.z;
            }
        }
        if (cells[0] == cells[1] || cells[1] == cells[2] || cells[0] == cells[2]) continue;
        // The same three cells in the same turn are one triangle; the opposite turn is the other
        // side of a part thinner than a cell, and stays.
        std::rotate(cells.begin(), std::min_element(cells.begin(), cells.end()), cells.end());
        if (seen.insert(cells).second) kept.push_back(cells);
    }

    // One vertex per cell that a kept triangle uses, at its quadric's best point within the cell.
    IndexedTriangles coarse;
    std::vector<std::uint32_t> output_vertex(cell_lower.size(), UINT32_MAX);
    coarse.indices.reserve(kept.size() * 3);
    for (const auto& triangle : kept) {
        for (const std::uint32_t cell : triangle) {
            if (output_vertex[cell] == UINT32_MAX) {
                output_vertex[cell] = static_cast<std::uint32_t>(coarse.positions.size());
                const glm::dvec3 point = glm::clamp(bestPoint(quadrics[cell]), cell_lower[cell], cell_lower[cell] + h);
                coarse.positions.emplace_back(point);
            }
            coarse.indices.push_back(output_vertex[cell]);
        }
    }
    return coarse;
}

std::vector<glm::vec3> vertexNormals(const IndexedTriangles& surface) {
    std::vector<glm::dvec3> sums(surface.positions.size(), glm::dvec3(0.0));
    for (std::size_t i = 0; i + 2 < surface.indices.size(); i += 3) {
        const std::uint32_t a = surface.indices[i], b = surface.indices[i + 1], c = surface.indices[i + 2];
        const glm::dvec3 cross = glm::cross(glm::dvec3(surface.positions[b]) - glm::dvec3(surface.positions[a]),
                                            glm::dvec3(surface.positions[c]) - glm::dvec3(surface.positions[a]));
        sums[a] += cross;
        sums[b] += cross;
        sums[c] += cross;
    }
    std::vector<glm::vec3> normals(surface.positions.size(), glm::vec3(0.f));
    for (std::size_t v = 0; v < sums.size(); ++v) {
        const double length = glm::length(sums[v]);
        if (length > 0.0) normals[v] = glm::vec3(sums[v] / length);
    }
    return normals;
}

}  // namespace opal

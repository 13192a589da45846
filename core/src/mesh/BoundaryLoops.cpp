#include "opal/mesh/BoundaryLoops.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <cmath>
#include <limits>

namespace opal {

std::vector<BoundaryLoop> boundaryLoops(const ToothMesh& mesh) {
    std::vector<BoundaryLoop> loops;
    std::vector<bool> visited(mesh.n_halfedges(), false);
    for (const auto start : mesh.halfedges()) {
        if (!mesh.is_boundary(start) || visited[start.idx()]) continue;
        BoundaryLoop loop;
        auto h = start;
        // The count bounds the walk should a broken mesh ever chain its boundary into a cycle
        // that does not come back to the start.
        for (std::size_t steps = 0; steps < mesh.n_halfedges(); ++steps) {
            visited[h.idx()] = true;
            const glm::dvec3 a = toGlm(mesh.point(mesh.from_vertex_handle(h)));
            const glm::dvec3 b = toGlm(mesh.point(mesh.to_vertex_handle(h)));
            loop.vertices.push_back(mesh.from_vertex_handle(h));
            loop.centroid += a;
            loop.length += glm::length(b - a);
            h = mesh.next_halfedge_handle(h);
            if (h == start) break;
        }
        loop.centroid /= static_cast<double>(loop.vertices.size());
        // The fan's normal (sum of its triangles' doubled areas) is the Newell normal of the loop
        // about any point: take the centroid for precision far from the origin.
        for (std::size_t i = 0; i < loop.vertices.size(); ++i) {
            const glm::dvec3 a = toGlm(mesh.point(loop.vertices[i])) - loop.centroid;
            const glm::dvec3 b = toGlm(mesh.point(loop.vertices[(i + 1) % loop.vertices.size()])) - loop.centroid;
            loop.newell_normal += glm::cross(a, b);
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

namespace {
double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

bool insideTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return cross2(b - a, p - a) >= 0.0 && cross2(c - b, p - b) >= 0.0 && cross2(a - c, p - c) >= 0.0;
}
}  // namespace

namespace {
// The triangulation of the loop, without new corners, of the least total area (dynamic
// programming over its chords, O(n³)): for a loop that leaves its plane far (a crown split from
// an arch, whose border climbs the sides where it touched its neighbours) it spans the loop like
// a soap film, where a triangulation of its projection would cut through the tooth.
std::vector<std::array<std::uint32_t, 3>> leastAreaTriangles(const std::vector<glm::dvec3>& p) {
    const std::size_t n = p.size();
    std::vector<double> area(n * n, 0.0);
    std::vector<std::uint32_t> split(n * n, 0);
    for (std::size_t span = 2; span < n; ++span)
        for (std::size_t i = 0; i + span < n; ++i) {
            const std::size_t j = i + span;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t k = i + 1; k < j; ++k) {
                const double a = area[i * n + k] + area[k * n + j] + 0.5 * glm::length(glm::cross(p[k] - p[i], p[j] - p[i]));
                if (a < best) best = a, split[i * n + j] = std::uint32_t(k);
            }
            area[i * n + j] = best;
        }
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::pair<std::size_t, std::size_t>> pending = {{0, n - 1}};
    while (!pending.empty()) {
        const auto [i, j] = pending.back();
        pending.pop_back();
        if (j < i + 2) continue;
        const std::size_t k = split[i * n + j];
        triangles.push_back({std::uint32_t(i), std::uint32_t(k), std::uint32_t(j)});
        pending.push_back({i, k});
        pending.push_back({k, j});
    }
    return triangles;
}

// Loops up to this many corners get the least-area cap (n³/6 area terms: 0.7M, a few ms, at most).
// Longer ones, the ear clipping: a crown shell's cervical margin (200-300 corners, within a fifth
// of its width of its plane) or the flat base of a cast, whose projections cap them well.
constexpr std::size_t kLeastAreaCorners = 160;
}  // namespace

std::vector<std::array<std::uint32_t, 3>> capTriangles(const ToothMesh& mesh, const BoundaryLoop& loop) {
    std::vector<std::array<std::uint32_t, 3>> triangles;
    const std::size_t n = loop.vertices.size();
    if (n < 3) return triangles;
    if (n <= kLeastAreaCorners) {
        std::vector<glm::dvec3> corners(n);
        for (std::size_t i = 0; i < n; ++i) corners[i] = toGlm(mesh.point(loop.vertices[i])) - loop.centroid;
        return leastAreaTriangles(corners);
    }
    // A frame in the loop's plane in which the loop runs counter-clockwise.
    const double area2 = glm::length(loop.newell_normal);
    const glm::dvec3 normal = area2 > 0.0 ? loop.newell_normal / area2 : glm::dvec3(0.0, 0.0, 1.0);
    const glm::dvec3 helper = std::abs(normal.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, normal));
    const glm::dvec3 v = glm::cross(normal, u);
    std::vector<glm::dvec2> points(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 p = toGlm(mesh.point(loop.vertices[i])) - loop.centroid;
        points[i] = {glm::dot(p, u), glm::dot(p, v)};
    }

    std::vector<std::uint32_t> polygon(n);
    for (std::size_t i = 0; i < n; ++i) polygon[i] = static_cast<std::uint32_t>(i);
    auto corner = [&](std::size_t i) {
        const std::size_t m = polygon.size();
        return std::array<std::uint32_t, 3>{polygon[(i + m - 1) % m], polygon[i], polygon[(i + 1) % m]};
    };
    auto turn = [&](const std::array<std::uint32_t, 3>& c) {
        return cross2(points[c[1]] - points[c[0]], points[c[2]] - points[c[1]]);
    };
    std::size_t start = 0;
    while (polygon.size() > 3) {
        const std::size_t m = polygon.size();
        std::size_t ear = m;
        for (std::size_t step = 0; step < m && ear == m; ++step) {
            const std::size_t i = (start + step) % m;
            const auto c = corner(i);
            if (turn(c) <= 0.0) continue;  // a reflex (or straight) corner is no ear
            bool empty = true;
            for (std::size_t j = 0; j < m && empty; ++j) {
                const std::uint32_t q = polygon[j];
                if (q == c[0] || q == c[1] || q == c[2]) continue;
                empty = !insideTriangle(points[q], points[c[0]], points[c[1]], points[c[2]]);
            }
            if (empty) ear = i;
        }
        if (ear == m) {
            // No ear: the projection crosses itself. Cut the most convex corner.
            double best = -std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < m; ++i)
                if (const double t = turn(corner(i)); t > best) best = t, ear = i;
        }
        triangles.push_back(corner(ear));
        polygon.erase(polygon.begin() + static_cast<std::ptrdiff_t>(ear));
        // Ears cluster: resume the search next to the one just cut.
        start = ear == 0 ? 0 : ear - 1;
    }
    triangles.push_back({polygon[0], polygon[1], polygon[2]});
    return triangles;
}

double cappedSignedVolume(const ToothMesh& mesh) {
    // Tetrahedra from a point near the surface rather than the origin, for precision with scans
    // far from their coordinate origin.
    const glm::dvec3 reference = boundingBox(mesh).centre();
    double volume = 0.0;
    auto tetrahedron = [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
        volume += glm::dot(a - reference, glm::cross(b - reference, c - reference)) / 6.0;
    };
    for (const auto f : mesh.faces()) {
        auto fv = mesh.cfv_iter(f);
        const glm::dvec3 a = toGlm(mesh.point(*fv)), b = toGlm(mesh.point(*++fv)), c = toGlm(mesh.point(*++fv));
        tetrahedron(a, b, c);
    }
    for (const BoundaryLoop& loop : boundaryLoops(mesh))
        for (std::size_t i = 0; i < loop.vertices.size(); ++i)
            tetrahedron(toGlm(mesh.point(loop.vertices[i])),
                        toGlm(mesh.point(loop.vertices[(i + 1) % loop.vertices.size()])), loop.centroid);
    return volume;
}

}  // namespace opal

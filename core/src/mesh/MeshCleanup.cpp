#include "opal/mesh/MeshCleanup.h"

#include "opal/mesh/BoundaryLoops.h"
#include "opal/mesh/MeshGeometry.h"
#include "opal/mesh/VertexFans.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <limits>
#include <sstream>

namespace opal {

std::string CleanupReport::summary() const {
    std::ostringstream out;
    out << input_triangles << " triangles in " << components << (components == 1 ? " component" : " components");
    if (vertices_welded) out << "; welded " << vertices_welded << " vertices";
    if (degenerate_faces_removed) out << "; dropped " << degenerate_faces_removed << " degenerate faces";
    if (non_manifold_faces_removed) out << "; dropped " << non_manifold_faces_removed << " non-manifold faces";
    if (bowtie_vertices_split) out << "; split " << bowtie_vertices_split << " vertices where parts of the surface touched at a point";
    if (islands_removed)
        out << "; dropped " << islands_removed << " floating islands (" << island_faces_removed << " faces)";
    if (components_reversed) out << "; turned " << components_reversed << " inside-out parts outward";
    return out.str();
}

namespace {

using Triangle = std::array<std::uint32_t, 3>;

struct GridKey {
    std::int64_t x, y, z;
    bool operator==(const GridKey&) const = default;
};
struct GridKeyHash {
    std::size_t operator()(const GridKey& k) const {
        std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        return static_cast<std::size_t>(h);
    }
};

// Maps every input vertex to the first vertex that fell into the same grid cell. An open-
// addressing table (linear probing, a power of two at least twice the vertex count) keeps the
// cells in one allocation: a node-based map spends most of its time in the allocator here.
std::vector<std::uint32_t> weldVertices(const TriangleSoup& soup, double tolerance, std::size_t& welded) {
    const std::size_t count = soup.positions.size();
    std::vector<std::uint32_t> representative(count);
    std::size_t capacity = 16;
    while (capacity < 2 * count) capacity <<= 1;
    constexpr std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> slots(capacity, empty);
    std::vector<GridKey> keys(count);
    const double inverse = 1.0 / tolerance;
    const GridKeyHash hash;
    for (std::uint32_t i = 0; i < count; ++i) {
        const auto& p = soup.positions[i];
        keys[i] = {std::llround(p[0] * inverse), std::llround(p[1] * inverse), std::llround(p[2] * inverse)};
        std::size_t slot = hash(keys[i]) & (capacity - 1);
        while (slots[slot] != empty && !(keys[slots[slot]] == keys[i])) slot = (slot + 1) & (capacity - 1);
        if (slots[slot] == empty) {
            slots[slot] = i;
            representative[i] = i;
        } else {
            representative[i] = slots[slot];
            ++welded;
        }
    }
    return representative;
}

struct UnionFind {
    std::vector<std::uint32_t> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    std::uint32_t find(std::uint32_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    }
    void unite(std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

glm::dvec3 position(const TriangleSoup& soup, std::uint32_t i) {
    const auto& p = soup.positions[i];
    return {p[0], p[1], p[2]};
}

struct ComponentBuild {
    ToothMesh mesh;
    std::size_t non_manifold = 0;
    std::size_t vertices_split = 0;
};

// The corners of a component's triangles, with each vertex where two or more fans of faces meet
// at one point (a "bowtie": an open sheet's cut edge that touches itself) given one vertex per
// fan. A shared point is no edge: on it, the dentine offset and any outside check would take two
// faces that only touch for a crossing. Copies get ids from `first_new` on; `source` says whose.
struct SplitCorners {
    std::vector<Triangle> corners;
    std::vector<std::uint32_t> source;  // for id first_new + k, the soup vertex it copies
};

SplitCorners splitBowtieVertices(const std::vector<std::size_t>& triangles, const std::vector<Triangle>& welded, std::uint32_t first_new) {
    SplitCorners split;
    split.corners.reserve(triangles.size());
    for (const std::size_t t : triangles) split.corners.push_back(welded[t]);
    // The corners sorted by vertex: each vertex's faces in one run.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> by_vertex;  // (vertex, face)
    by_vertex.reserve(3 * split.corners.size());
    for (std::uint32_t k = 0; k < split.corners.size(); ++k)
        for (const std::uint32_t v : split.corners[k]) by_vertex.emplace_back(v, k);
    std::sort(by_vertex.begin(), by_vertex.end());
    std::vector<std::uint32_t> faces, id_of_fan;
    std::vector<Triangle> corners;
    std::vector<int> fan;
    for (std::size_t run = 0; run < by_vertex.size();) {
        const std::uint32_t v = by_vertex[run].first;
        faces.clear();
        for (; run < by_vertex.size() && by_vertex[run].first == v; ++run) faces.push_back(by_vertex[run].second);
        if (faces.size() < 2) continue;
        corners.resize(faces.size());
        for (std::size_t i = 0; i < faces.size(); ++i) corners[i] = split.corners[faces[i]];
        const int fans = vertexFans(v, corners, fan);
        // The first fan keeps the vertex; each other gets a copy.
        id_of_fan.assign(std::size_t(fans), UINT32_MAX);
        id_of_fan[std::size_t(fan[0])] = v;
        for (std::size_t i = 1; i < faces.size(); ++i) {
            std::uint32_t& id = id_of_fan[std::size_t(fan[i])];
            if (id == UINT32_MAX) {
                id = first_new + std::uint32_t(split.source.size());
                split.source.push_back(v);
            }
            for (std::uint32_t& corner : split.corners[faces[i]])
                if (corner == v) corner = id;
        }
    }
    return split;
}

// `local` maps soup vertices to this component's vertices; it is shared between components (each
// touches only its own vertices) so that it is allocated once per scan, not once per component.
ComponentBuild buildComponent(const TriangleSoup& soup, const std::vector<std::size_t>& triangles,
                              const std::vector<Triangle>& welded, bool reverse, std::vector<int>& local,
                              bool rebuild_without_rejected = true) {
    ComponentBuild build;
    ToothMesh& mesh = build.mesh;
    const bool vertex_colours = !soup.vertex_colours.empty();
    const bool face_colours = !soup.face_colours.empty();
    std::vector<std::uint32_t> touched;
    const auto first_new = static_cast<std::uint32_t>(soup.positions.size());
    const SplitCorners split = splitBowtieVertices(triangles, welded, first_new);
    build.vertices_split = split.source.size();
    std::vector<int> copies(split.source.size(), -1);
    auto vertexFor = [&](std::uint32_t id) {
        int& slot = id < first_new ? local[id] : copies[id - first_new];
        if (slot < 0) {
            const std::uint32_t i = id < first_new ? id : split.source[id - first_new];
            const auto& p = soup.positions[i];
            const auto v = mesh.add_vertex(OpenMesh::Vec3f(p[0], p[1], p[2]));
            const auto c = vertex_colours ? soup.vertex_colours[i] : TriangleSoup::Colour{255, 255, 255, 255};
            mesh.set_color(v, OpenMesh::Vec4uc(c[0], c[1], c[2], c[3]));
            slot = v.idx();
            if (id < first_new) touched.push_back(id);
        }
        return OpenMesh::VertexHandle(slot);
    };
    mesh.reserve(triangles.size() / 2 + 16, triangles.size() * 3 / 2 + 16, triangles.size());
    std::vector<std::size_t> rejected;  // places in `triangles`
    for (std::size_t k = 0; k < triangles.size(); ++k) {
        const std::size_t t = triangles[k];
        const Triangle& tri = split.corners[k];
        auto a = vertexFor(tri[0]), b = vertexFor(tri[1]), c = vertexFor(tri[2]);
        if (reverse) std::swap(b, c);
        const auto face = mesh.add_face(a, b, c);
        if (!face.is_valid()) {
            ++build.non_manifold;
            rejected.push_back(k);
            continue;
        }
        const auto fc = face_colours ? soup.face_colours[t] : TriangleSoup::Colour{255, 255, 255, 255};
        mesh.set_color(face, OpenMesh::Vec4uc(fc[0], fc[1], fc[2], fc[3]));
    }
    for (const std::uint32_t i : touched) local[i] = -1;
    // A face rejected as non-manifold can leave two fans meeting at one of its corners: built
    // again from the faces kept, whose fans are then split.
    if (!rejected.empty() && rebuild_without_rejected) {
        std::vector<std::size_t> kept;
        kept.reserve(triangles.size() - rejected.size());
        for (std::size_t k = 0, r = 0; k < triangles.size(); ++k) {
            if (r < rejected.size() && rejected[r] == k) {
                ++r;
                continue;
            }
            kept.push_back(triangles[k]);
        }
        ComponentBuild again = buildComponent(soup, kept, welded, reverse, local, false);
        again.non_manifold += build.non_manifold;
        return again;
    }
    // Vertices whose every face was rejected as non-manifold would float alone: remove them.
    bool isolated = false;
    for (const auto v : mesh.vertices()) {
        if (mesh.is_isolated(v)) {
            mesh.delete_vertex(v, false);
            isolated = true;
        }
    }
    if (isolated) mesh.garbage_collection();
    recomputeNormals(mesh);
    return build;
}

bool isClosed(const ToothMesh& mesh) {
    for (const auto h : mesh.halfedges())
        if (mesh.is_boundary(h)) return false;
    return true;
}

// For open scans the file's own normals, when it has them, say which side is outside.
double agreementWithStoredNormals(const TriangleSoup& soup,
                                  const std::vector<std::size_t>& triangles, const std::vector<Triangle>& welded) {
    double agreement = 0.0;
    for (const std::size_t t : triangles) {
        const Triangle& tri = welded[t];
        const glm::dvec3 a = position(soup, tri[0]), b = position(soup, tri[1]), c = position(soup, tri[2]);
        const glm::dvec3 winding = glm::cross(b - a, c - a);
        for (const std::uint32_t i : tri) {
            const auto& n = soup.normals[i];
            agreement += glm::dot(winding, glm::dvec3(n[0], n[1], n[2]));
        }
    }
    return agreement;
}

}  // namespace

Result<CleanedScan> cleanScan(const TriangleSoup& soup, const CleanupOptions& options) {
    CleanedScan scan;
    CleanupReport& report = scan.report;
    report.input_vertices = soup.positions.size();
    report.input_triangles = soup.triangles.size();
    scan.has_vertex_colours = !soup.vertex_colours.empty();
    scan.has_face_colours = !soup.face_colours.empty();

    if (soup.triangles.empty()) return makeError("the file contains no faces");

    std::size_t non_finite = 0;
    Aabb box;
    for (const auto& p : soup.positions) {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
            ++non_finite;
            continue;
        }
        box.extend(glm::dvec3(p[0], p[1], p[2]));
    }
    if (non_finite > 0)
        return makeError(std::to_string(non_finite) + " of " + std::to_string(soup.positions.size()) +
                         " vertices have NaN or infinite coordinates");
    const double diagonal = box.diagonal();
    if (!(diagonal > 0.0)) return makeError("all vertices lie at one point");

    const double tolerance = std::max(diagonal * options.weld_tolerance_relative, 1e-30);
    const std::vector<std::uint32_t> representative = weldVertices(soup, tolerance, report.vertices_welded);

    // Degenerate faces: repeated corners after welding, or no area. The area threshold is
    // relative, so that a scan in metres and one in micrometres are treated alike.
    const double min_double_area = 1e-14 * diagonal * diagonal;
    std::vector<Triangle> welded(soup.triangles.size());
    std::vector<std::size_t> kept;
    kept.reserve(soup.triangles.size());
    UnionFind components(soup.positions.size());
    for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
        const auto& tri = soup.triangles[t];
        const Triangle w{representative[tri[0]], representative[tri[1]], representative[tri[2]]};
        welded[t] = w;
        if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) {
            ++report.degenerate_faces_removed;
            continue;
        }
        const glm::dvec3 a = position(soup, w[0]);
        if (glm::length(glm::cross(position(soup, w[1]) - a, position(soup, w[2]) - a)) <= min_double_area) {
            ++report.degenerate_faces_removed;
            continue;
        }
        kept.push_back(t);
        components.unite(w[0], w[1]);
        components.unite(w[1], w[2]);
    }
    if (kept.empty()) return makeError("every face is degenerate (zero area)");

    std::unordered_map<std::uint32_t, std::vector<std::size_t>> by_root;
    for (const std::size_t t : kept) by_root[components.find(welded[t][0])].push_back(t);
    std::vector<std::vector<std::size_t>> parts;
    parts.reserve(by_root.size());
    for (auto& [root, triangles] : by_root) parts.push_back(std::move(triangles));
    std::sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) {
        return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
    });

    const double min_faces = options.min_island_fraction * static_cast<double>(parts.front().size());
    std::vector<int> local(soup.positions.size(), -1);
    for (const auto& part : parts) {
        const bool largest = &part == &parts.front();  // always kept, whatever the fraction
        if (!largest && static_cast<double>(part.size()) < min_faces) {
            ++report.islands_removed;
            report.island_faces_removed += part.size();
            continue;
        }
        ComponentBuild build = buildComponent(soup, part, welded, false, local);
        const bool closed = isClosed(build.mesh);
        // A closed part is inside out when it encloses a negative volume; an open one when the
        // file's normals disagree with its winding or, without normals, when it encloses a
        // negative volume once its holes are capped (a crown shell wound inward).
        const bool inside_out = closed || soup.normals.empty()
                                    ? cappedSignedVolume(build.mesh) < 0.0
                                    : agreementWithStoredNormals(soup, part, welded) < 0.0;
        if (inside_out) {
            build = buildComponent(soup, part, welded, true, local);
            ++report.components_reversed;
        }
        report.non_manifold_faces_removed += build.non_manifold;
        report.bowtie_vertices_split += build.vertices_split;
        if (build.mesh.n_faces() > 0) scan.components.push_back(std::move(build.mesh));
    }
    report.components = scan.components.size();
    if (scan.components.empty()) return makeError("no valid faces are left after removing non-manifold faces");
    return scan;
}

}  // namespace opal

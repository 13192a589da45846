#include "opal/mesh/LabelRegions.h"

#include "opal/mesh/MeshGeometry.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <map>
#include <set>

namespace opal {

namespace {
bool sameColour(const OpenMesh::Vec4uc& a, const OpenMesh::Vec4uc& b) { return a == b; }
}  // namespace

namespace {
// Counts the colours of the elements (faces or vertices), stopping past `limit`.
template <class Range>
std::size_t distinctColours(const ToothMesh& mesh, const Range& elements, std::size_t limit) {
    std::set<std::uint32_t> colours;
    for (const auto element : elements) {
        const auto c = mesh.color(element);
        colours.insert(std::uint32_t(c[0]) << 24 | std::uint32_t(c[1]) << 16 | std::uint32_t(c[2]) << 8 | c[3]);
        if (colours.size() > limit) break;
    }
    return colours.size();
}
}  // namespace

std::size_t distinctFaceColours(const ToothMesh& mesh, std::size_t limit) { return distinctColours(mesh, mesh.faces(), limit); }

std::size_t distinctVertexColours(const ToothMesh& mesh, std::size_t limit) {
    return distinctColours(mesh, mesh.vertices(), limit);
}

ToothMesh withFaceLabelsFromVertices(const ToothMesh& mesh) {
    ToothMesh labelled = mesh;
    for (const auto f : labelled.faces()) {
        OpenMesh::Vec4uc corner[3];
        int k = 0;
        for (const auto v : labelled.fv_range(f)) {
            if (k == 3) break;
            corner[k++] = labelled.color(v);
        }
        if (k != 3) continue;
        labelled.set_color(f, corner[1] == corner[2] ? corner[1] : corner[0]);
    }
    return labelled;
}

namespace {
// Flood fill over edges between faces that `same` says belong together.
template <class Same>
std::vector<std::vector<ToothMesh::FaceHandle>> connectedFaceSets(const ToothMesh& mesh, Same same) {
    std::vector<char> reached(mesh.n_faces(), 0);
    std::vector<std::vector<ToothMesh::FaceHandle>> sets;
    for (const auto seed : mesh.faces()) {
        if (reached[std::size_t(seed.idx())]) continue;
        sets.emplace_back();
        std::vector<ToothMesh::FaceHandle> stack = {seed};
        reached[std::size_t(seed.idx())] = 1;
        while (!stack.empty()) {
            const auto face = stack.back();
            stack.pop_back();
            sets.back().push_back(face);
            for (const auto neighbour : mesh.ff_range(face)) {
                if (reached[std::size_t(neighbour.idx())] || !same(neighbour, seed)) continue;
                reached[std::size_t(neighbour.idx())] = 1;
                stack.push_back(neighbour);
            }
        }
    }
    return sets;
}

// Label borders drawn face by face (a segmentation painted on a decimated scan) pinch: a region
// meets itself at a single vertex, in two fans around it, or keeps a lone triangle. A region with
// such a vertex has no simple boundary loops, so its holes cannot be capped into a closed
// surface and it has no inside for its dentine to stay in. Each pinch is undone by giving the
// smaller fans to the region beside them, each lone triangle to the region around it, round after
// round until no region pinches (each move only grows a neighbour's fan, so few rounds do).
// Returns how many faces changed region.
std::size_t unpinchRegionBorders(const ToothMesh& mesh, std::vector<int>& region_of) {
    auto regionOf = [&](ToothMesh::FaceHandle f) { return f.is_valid() ? region_of[std::size_t(f.idx())] : -1; };
    std::size_t moved = 0;
    for (int round = 0; round < 32; ++round) {
        std::size_t moved_this_round = 0;
        for (const auto f : mesh.faces()) {
            int neighbours[3] = {-1, -1, -1}, k = 0, same = 0;
            for (const auto h : mesh.fh_range(f)) {
                if (k == 3) break;
                neighbours[k] = regionOf(mesh.face_handle(mesh.opposite_halfedge_handle(h)));
                same += neighbours[k++] == regionOf(f);
            }
            if (same > 0) continue;
            // A lone triangle: to the region of most of its neighbours (of the first, failing that).
            int target = neighbours[0] >= 0 ? neighbours[0] : neighbours[1] >= 0 ? neighbours[1] : neighbours[2];
            if (neighbours[1] >= 0 && neighbours[1] == neighbours[2]) target = neighbours[1];
            if (target >= 0) region_of[std::size_t(f.idx())] = target, ++moved_this_round;
        }
        for (const auto v : mesh.vertices()) {
            // The faces around v in order; an invalid handle where the scan itself has a border.
            std::vector<ToothMesh::FaceHandle> ring;
            for (const auto h : mesh.voh_range(v)) ring.push_back(mesh.face_handle(h));
            const std::size_t n = ring.size();
            if (n < 2) continue;
            // The runs of consecutive faces of one region, around the ring.
            struct Run {
                int region;
                std::size_t first, count;
            };
            std::vector<Run> runs;
            std::size_t start = 0;  // a place where a run begins
            while (start < n && regionOf(ring[start]) == regionOf(ring[(start + n - 1) % n])) ++start;
            if (start == n) continue;  // one region all round
            for (std::size_t i = 0; i < n; ++i) {
                const std::size_t at = (start + i) % n;
                if (i == 0 || regionOf(ring[at]) != regionOf(ring[(at + n - 1) % n]))
                    runs.push_back({regionOf(ring[at]), at, 0});
                ++runs.back().count;
            }
            // A region with two runs or more around v pinches there. The first such region's
            // first run stays if none of its others is larger, and its next run goes instead;
            // one run per visit, to the region before it (the ring has changed after a move).
            const Run* moving = nullptr;
            for (std::size_t r = 0; r < runs.size() && !moving; ++r) {
                const int region = runs[r].region;
                if (region < 0) continue;
                std::size_t next = r + 1;
                while (next < runs.size() && runs[next].region != region) ++next;
                if (next == runs.size()) continue;  // one run: no pinch
                bool largest = true;
                for (const Run& other : runs) largest = largest && !(other.region == region && other.count > runs[r].count);
                moving = &runs[largest ? next : r];
            }
            if (!moving) continue;
            int target = regionOf(ring[(moving->first + n - 1) % n]);
            if (target < 0) target = regionOf(ring[(moving->first + moving->count) % n]);
            if (target < 0) continue;
            for (std::size_t i = 0; i < moving->count; ++i) region_of[std::size_t(ring[(moving->first + i) % n].idx())] = target;
            moved_this_round += moving->count;
        }
        moved += moved_this_round;
        if (moved_this_round == 0) break;
    }
    return moved;
}
}  // namespace

std::vector<LabelRegion> splitByFaceColour(const ToothMesh& mesh) {
    // The label of each face, then its borders unpinched, then one region per connected label.
    std::vector<int> label_of(mesh.n_faces(), -1);
    {
        const auto labels = connectedFaceSets(
            mesh, [&](ToothMesh::FaceHandle a, ToothMesh::FaceHandle b) { return sameColour(mesh.color(a), mesh.color(b)); });
        for (std::size_t l = 0; l < labels.size(); ++l)
            for (const auto f : labels[l]) label_of[std::size_t(f.idx())] = int(l);
    }
    unpinchRegionBorders(mesh, label_of);
    const std::vector<std::vector<ToothMesh::FaceHandle>> regions = connectedFaceSets(
        mesh, [&](ToothMesh::FaceHandle a, ToothMesh::FaceHandle b) {
            return label_of[std::size_t(a.idx())] == label_of[std::size_t(b.idx())];
        });
    // A region takes the colour most of its faces had.
    auto regionColour = [&](const std::vector<ToothMesh::FaceHandle>& faces) {
        std::map<std::uint32_t, std::size_t> votes;
        OpenMesh::Vec4uc best = mesh.color(faces.front());
        std::size_t most = 0;
        for (const auto f : faces) {
            const auto c = mesh.color(f);
            const std::size_t n = ++votes[std::uint32_t(c[0]) << 24 | std::uint32_t(c[1]) << 16 | std::uint32_t(c[2]) << 8 | c[3]];
            if (n > most) most = n, best = c;
        }
        return best;
    };
    std::vector<LabelRegion> result;
    std::vector<int> local(mesh.n_vertices(), -1);
    for (const auto& faces : regions) {
        LabelRegion out;
        out.colour = regionColour(faces);
        std::vector<ToothMesh::VertexHandle> touched;
        for (const auto face : faces) {
            ToothMesh::VertexHandle corners[3];
            int k = 0;
            for (const auto v : mesh.fv_range(face)) {
                if (k == 3) break;
                int& mapped = local[std::size_t(v.idx())];
                if (mapped < 0) {
                    const auto copy = out.mesh.add_vertex(mesh.point(v));
                    out.mesh.set_color(copy, mesh.color(v));
                    mapped = copy.idx();
                    touched.push_back(v);
                }
                corners[k++] = ToothMesh::VertexHandle(mapped);
            }
            if (k != 3) continue;
            const auto added = out.mesh.add_face(corners[0], corners[1], corners[2]);
            if (added.is_valid()) out.mesh.set_color(added, out.colour);
        }
        for (const auto v : touched) local[std::size_t(v.idx())] = -1;
        recomputeNormals(out.mesh);
        out.area_mm2 = surfaceArea(out.mesh);
        result.push_back(std::move(out));
    }
    std::stable_sort(result.begin(), result.end(), [](const LabelRegion& a, const LabelRegion& b) { return a.area_mm2 > b.area_mm2; });
    return result;
}

}  // namespace opal

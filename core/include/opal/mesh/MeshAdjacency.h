#pragma once
// A triangle mesh's neighbourhoods as flat arrays of indices, read once from the half-edge
// structure. Loops that visit each vertex's neighbours many times over (the dentine's
// untangling smooths a region tens of times per build) read contiguous integers instead of
// walking half-edges: several times faster, and safe to share between threads.

#include "opal/mesh/ToothMesh.h"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace opal {

class MeshAdjacency {
public:
    explicit MeshAdjacency(const ToothMesh& mesh);

    // The vertices joined to `v` by an edge, and the faces with `v` as a corner, in the order
    // OpenMesh's circulators give them.
    std::span<const int> neighbours(int v) const { return range(neighbour_start_, neighbours_, v); }
    std::span<const int> faces(int v) const { return range(face_start_, faces_, v); }
    // A face's corners, and the face across each of its edges (corner k to corner k + 1); -1
    // across a boundary edge.
    const std::array<int, 3>& corners(int f) const { return corners_[std::size_t(f)]; }
    const std::array<int, 3>& across(int f) const { return across_[std::size_t(f)]; }

    std::size_t vertexCount() const { return neighbour_start_.size() - 1; }
    std::size_t faceCount() const { return corners_.size(); }

private:
    static std::span<const int> range(const std::vector<std::uint32_t>& start, const std::vector<int>& items, int v) {
        return {items.data() + start[std::size_t(v)], items.data() + start[std::size_t(v) + 1]};
    }

    std::vector<std::uint32_t> neighbour_start_, face_start_;
    std::vector<int> neighbours_, faces_;
    std::vector<std::array<int, 3>> corners_, across_;
};

}  // namespace opal

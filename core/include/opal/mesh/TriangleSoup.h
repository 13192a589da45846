#pragma once
// What a scan file holds before it is cleaned: indexed triangles with optional per-vertex
// normals and colours and per-face colours, exactly as the file stored them. Importers fill it;
// cleanScan() (MeshCleanup.h) welds, repairs and splits it into ToothMesh components.

#include <array>
#include <cstdint>
#include <vector>

namespace opal {

struct TriangleSoup {
    using Colour = std::array<std::uint8_t, 4>;  // RGBA

    std::vector<std::array<float, 3>> positions;
    std::vector<std::array<float, 3>> normals;       // empty, or one per position
    std::vector<Colour> vertex_colours;              // empty, or one per position
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<Colour> face_colours;                // empty, or one per triangle

    // Polygons with more than three corners arrive fanned into triangles; this counts them.
    std::size_t polygons_triangulated = 0;
    // Faces that referred to a vertex index outside the file's vertex list.
    std::size_t faces_with_bad_indices = 0;
};

}  // namespace opal

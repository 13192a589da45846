#pragma once
// Turns the raw triangles of a scan into clean tooth meshes: weld coincident vertices, drop
// degenerate and non-manifold faces and tiny floating islands, orient every part outward,
// recompute normals, and split into connected components. The positions themselves are never
// moved, so the meshes stay in the scanner's coordinates.

#include "opal/mesh/ToothMesh.h"
#include "opal/mesh/TriangleSoup.h"
#include "opal/util/Result.h"

#include <string>
#include <vector>

namespace opal {

struct CleanupOptions {
    // Vertices closer than this fraction of the scan's bounding-box diagonal are one vertex.
    double weld_tolerance_relative = 1e-7;
    // A connected component with fewer faces than this fraction of the largest one is a floating
    // island (scanner debris) and is dropped. The largest component is always kept.
    double min_island_fraction = 0.01;
};

struct CleanupReport {
    std::size_t input_vertices = 0;
    std::size_t input_triangles = 0;
    std::size_t vertices_welded = 0;
    std::size_t degenerate_faces_removed = 0;
    std::size_t non_manifold_faces_removed = 0;
    std::size_t bowtie_vertices_split = 0;  // copies made where fans of faces met at one vertex
    std::size_t islands_removed = 0;
    std::size_t island_faces_removed = 0;
    std::size_t components_reversed = 0;  // parts whose winding pointed inward
    std::size_t components = 0;

    // One line for logs and the status bar: "16000 triangles; welded 12 vertices; ...".
    std::string summary() const;
};

struct CleanedScan {
    std::vector<ToothMesh> components;  // largest first
    bool has_vertex_colours = false;
    bool has_face_colours = false;
    CleanupReport report;
};

// Fails (with a message that the importer prefixes with the file name) when the soup holds no
// triangles, non-finite coordinates, or nothing is left after cleaning.
Result<CleanedScan> cleanScan(const TriangleSoup& soup, const CleanupOptions& options = {});

}  // namespace opal

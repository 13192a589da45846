#pragma once
// A coarse copy of a surface for the layers nobody looks at directly: the farthest enamel and
// both dentine layers are seen only through the thicknesses and the scattering kernel, whose
// taps lie millimetres apart, so they need not carry a scan's tenth-of-a-millimetre triangles.
// On a software rasteriser each triangle costs the layer draws 60-120 ns whatever its size, and
// those draws are the only part of a frame that grows with the scan.
//
// The method is quadric vertex clustering (Lindstrom 2000, "Out-of-core simplification of large
// polygonal models"): the vertices are binned on a grid of cubic cells, each cell's vertices
// become one, placed where it best fits the planes of the triangles around them (their area-
// weighted quadric, solved in the cell), and the triangles whose corners fall in three different
// cells are kept, with their winding. One pass over the mesh, no half-edge structure: a few
// milliseconds for 100k triangles, so it runs whenever a mesh changes, as everything else in
// Opal does. The result covers what the surface covers to within a cell, may be non-manifold
// where thin parts collapse, and keeps every surface closed that was closed.

#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace opal {

struct IndexedTriangles {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise seen from outside
    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Every output vertex lies in the grid cell of the input vertices it stands for, so no point
// moves by more than the cell's diagonal, sqrt(3) * cell_size_mm.
IndexedTriangles clusterVertices(const IndexedTriangles& surface, double cell_size_mm);

// The cell size for which a surface of this area clusters into about `triangle_budget` triangles
// (a surface crosses about area / h^2 cells, with two triangles per cell).
double clusterCellSizeForBudget(const IndexedTriangles& surface, std::size_t triangle_budget);

// Area-weighted vertex normals of a surface (unit length; zero for an unused vertex).
std::vector<glm::vec3> vertexNormals(const IndexedTriangles& surface);

}  // namespace opal

#pragma once
// Flat test surfaces: grids of unit squares in the z = 0 plane, facing +z.

#include "opal/mesh/ToothMesh.h"

#include <vector>

namespace opal::test {

// Adds to `mesh` a width x height grid of unit squares from (x0, 0), each split along its
// diagonal from (x, y) to (x + 1, y + 1) into its lower triangle and then its upper one. The faces
// come back in that order, row by row: square (x, y)'s triangle k is face 2 (y width + x) + k.
inline std::vector<ToothMesh::FaceHandle> addSquareGrid(ToothMesh& mesh, int width, int height, float x0 = 0.f) {
    std::vector<ToothMesh::VertexHandle> grid;
    for (int y = 0; y <= height; ++y)
        for (int x = 0; x <= width; ++x) grid.push_back(mesh.add_vertex({x0 + float(x), float(y), 0.f}));
    const int row = width + 1;
    std::vector<ToothMesh::FaceHandle> faces;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const auto a = grid[y * row + x], b = grid[y * row + x + 1], c = grid[(y + 1) * row + x + 1], d = grid[(y + 1) * row + x];
            faces.push_back(mesh.add_face(a, b, c));
            faces.push_back(mesh.add_face(a, c, d));
        }
    return faces;
}

}  // namespace opal::test

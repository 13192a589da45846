#include "SmoothedNormals.h"

#include "opal/mesh/MeshGeometry.h"
#include "opal/util/ParallelFor.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace opal::dentine {

namespace {
// A regular grid of vectors with trilinear splatting and reading.
class VectorGrid {
public:
    VectorGrid(const Aabb& box, double spacing) : spacing_(spacing) {
        // Two cells of margin on each side, for the blur.
        origin_ = box.min - 2.0 * spacing;
        const glm::dvec3 extent = box.extent() + 4.0 * spacing;
        for (int a = 0; a < 3; ++a) size_[a] = std::max(2, int(std::ceil(extent[a] / spacing)) + 1);
        cells_.assign(std::size_t(size_[0]) * size_[1] * size_[2], glm::vec3(0.0f));
    }

    void splat(const glm::dvec3& p, const glm::dvec3& value) {
        visit(p, [&](std::size_t index, double weight) { cells_[index] += glm::vec3(weight * value); });
    }

    glm::dvec3 read(const glm::dvec3& p) const {
        glm::dvec3 sum(0.0);
        visit(p, [&](std::size_t index, double weight) { sum += weight * glm::dvec3(cells_[index]); });
        return sum;
    }

    // The binomial kernel [1 8 28 56 70 56 28 8 1]/256 along each axis: four passes of
    // [1 2 1]/4 in one. Through the cells in memory order (a line along the slowest axis would
    // miss the cache at every cell), cells outside the grid counting as zero. A row of cells
    // (along x) whose taps all fall in rows of zeros stays zero and is skipped: most of an arch's
    // grid is empty space around a thin surface.
    void blur() {
        static constexpr std::array<float, 9> kWeights = {1 / 256.f,  8 / 256.f,  28 / 256.f, 56 / 256.f, 70 / 256.f,
                                                          56 / 256.f, 28 / 256.f, 8 / 256.f,  1 / 256.f};
        std::vector<glm::vec3> source;
        std::vector<char> row_used(std::size_t(size_[1]) * size_[2]);
        const std::array<std::ptrdiff_t, 3> stride = {1, size_[0], std::ptrdiff_t(size_[0]) * size_[1]};
        for (int a = 0; a < 3; ++a) {
            source = cells_;
            for (std::size_t row = 0; row < row_used.size(); ++row)
                row_used[row] = std::any_of(source.begin() + std::ptrdiff_t(row) * size_[0],
                                            source.begin() + std::ptrdiff_t(row + 1) * size_[0],
                                            [](const glm::vec3& c) { return c != glm::vec3(0.0f); });
            // Whether any of the rows the taps of row (y, z) read has a cell that is not zero.
            auto tapsUsed = [&](int y, int z) {
                if (a == 0) return row_used[std::size_t(z) * size_[1] + y] != 0;
                const int along = a == 1 ? y : z;
                for (int j = std::max(0, along - 4); j <= std::min(size_[a] - 1, along + 4); ++j)
                    if (row_used[a == 1 ? std::size_t(z) * size_[1] + j : std::size_t(j) * size_[1] + y]) return true;
                return false;
            };
            std::ptrdiff_t i = 0;
            for (int z = 0; z < size_[2]; ++z)
                for (int y = 0; y < size_[1]; ++y) {
                    if (!tapsUsed(y, z)) {  // its own row among them: already zero
                        i += size_[0];
                        continue;
                    }
                    for (int x = 0; x < size_[0]; ++x, ++i) {
                        const int along = a == 0 ? x : a == 1 ? y : z;
                        const int first = std::max(0, along - 4), last = std::min(size_[a] - 1, along + 4);
                        glm::vec3 sum(0.0f);
                        for (int j = first; j <= last; ++j) sum += kWeights[j - along + 4] * source[i + (j - along) * stride[a]];
                        cells_[i] = sum;
                    }
                }
        }
    }

private:
    std::size_t index(const std::array<int, 3>& at) const {
        return (std::size_t(at[2]) * size_[1] + at[1]) * size_[0] + at[0];
    }

    template <class Visit>
    void visit(const glm::dvec3& p, Visit&& visit_cell) const {
        const glm::dvec3 u = (p - origin_) / spacing_;
        std::array<int, 3> base{};
        glm::dvec3 fraction(0.0);
        for (int a = 0; a < 3; ++a) {
            base[a] = std::clamp(int(std::floor(u[a])), 0, size_[a] - 2);
            fraction[a] = std::clamp(u[a] - base[a], 0.0, 1.0);
        }
        for (int corner = 0; corner < 8; ++corner) {
            std::array<int, 3> at{};
            double weight = 1.0;
            for (int a = 0; a < 3; ++a) {
                const int bit = (corner >> a) & 1;
                at[a] = base[a] + bit;
                weight *= bit ? fraction[a] : 1.0 - fraction[a];
            }
            visit_cell(index(at), weight);
        }
    }

    double spacing_;
    glm::dvec3 origin_{0.0};
    std::array<int, 3> size_{};
    std::vector<glm::vec3> cells_;  // floats: the blur is bound by memory, and normals need no more
};
double meanEdgeLength(const ToothMesh& mesh) {
    double sum = 0.0;
    for (const auto e : mesh.edges()) sum += mesh.calc_edge_length(e);
    return mesh.n_edges() ? sum / double(mesh.n_edges()) : 0.0;
}
}  // namespace

FaceNormalSamples faceNormalSamples(const ToothMesh& mesh, const MeshAdjacency& adjacency,
                                    const std::vector<ToothMesh::FaceHandle>& faces) {
    FaceNormalSamples samples;
    samples.faces = faces.empty() ? std::vector<ToothMesh::FaceHandle>(mesh.faces_begin(), mesh.faces_end()) : faces;
    const std::size_t n = samples.faces.size();
    samples.centre.resize(n), samples.area_normal.resize(n);
    // (On all cores: the corners in the order the mesh's circulators give them, so that the sums
    // are the same to the last bit however they are read.)
    parallelFor(n, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const std::array<int, 3>& c = adjacency.corners(samples.faces[k].idx());
            const glm::dvec3 p0 = toGlm(mesh.point(ToothMesh::VertexHandle(c[0]))), p1 = toGlm(mesh.point(ToothMesh::VertexHandle(c[1]))),
                             p2 = toGlm(mesh.point(ToothMesh::VertexHandle(c[2])));
            samples.centre[k] = (p0 + p1 + p2) / 3.0;
            // Half the cross product: the face's area times its unit normal.
            samples.area_normal[k] = 0.5 * glm::cross(p1 - p0, p2 - p0);
        }
    }, 4096);
    for (const auto f : samples.faces)
        for (const int v : adjacency.corners(f.idx())) samples.bounds.extend(toGlm(mesh.point(ToothMesh::VertexHandle(v))));
    samples.mean_edge_length = meanEdgeLength(mesh);
    return samples;
}

std::vector<glm::dvec3> smoothedNormals(const ToothMesh& mesh, const FaceNormalSamples& samples, double scale,
                                        const std::vector<char>& wanted) {
    Aabb box = samples.bounds;
    // The blur (four passes of [1 2 1]) and the trilinear splat and read give a standard
    // deviation of about 1.5 cells. A grid finer than half the mesh's triangles smooths nothing
    // more (a scale below the triangles leaves the normals as they are), and the grid is kept
    // under about a million cells (an arch's grid is then still finer than its teeth).
    constexpr double kCellsPerScale = 1.0 / 1.5;
    double spacing = std::max({scale * kCellsPerScale, 0.5 * samples.mean_edge_length, 1e-9});
    const glm::dvec3 extent = box.extent();
    const double cells = (extent.x / spacing + 5) * (extent.y / spacing + 5) * (extent.z / spacing + 5);
    if (cells > 1e6) spacing *= std::cbrt(cells / 1e6);
    // Only some vertices wanted (near an edit): the grid covers them and the six cells around
    // them from which a face can reach them (splat, blur and read), nothing more.
    if (!wanted.empty()) {
        Aabb around;
        for (const auto v : mesh.vertices())
            if (wanted[v.idx()]) around.extend(toGlm(mesh.point(v)));
        if (around.empty()) {  // none: each vertex keeps its own normal
            std::vector<glm::dvec3> own(mesh.n_vertices());
            for (const auto v : mesh.vertices()) own[v.idx()] = glm::normalize(toGlm(mesh.normal(v)));
            return own;
        }
        box.min = glm::max(box.min, around.min - glm::dvec3(6.0 * spacing));
        box.max = glm::min(box.max, around.max + glm::dvec3(6.0 * spacing));
    }
    VectorGrid grid(box, spacing);
    for (std::size_t k = 0; k < samples.faces.size(); ++k) {
        const glm::dvec3& centre = samples.centre[k];
        if (glm::any(glm::lessThan(centre, box.min)) || glm::any(glm::greaterThan(centre, box.max))) continue;
        grid.splat(centre, samples.area_normal[k]);
    }
    grid.blur();
    // (On one core: a build asks for its two scales side by side, one on each.)
    std::vector<glm::dvec3> normals(mesh.n_vertices());
    for (const auto v : mesh.vertices()) {
        const glm::dvec3 own = glm::normalize(toGlm(mesh.normal(v)));
        if (!wanted.empty() && !wanted[v.idx()]) {
            normals[v.idx()] = own;
            continue;
        }
        const glm::dvec3 sum = grid.read(toGlm(mesh.point(v)));
        const double length = glm::length(sum);
        normals[v.idx()] = length > 0.0 ? sum / length : own;
    }
    return normals;
}

}  // namespace opal::dentine

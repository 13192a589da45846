#include "MeshIntersections.h"

#include "opal/util/ParallelFor.h"
#include "opal/util/UnfilledVector.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <type_traits>
#include <unordered_map>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace opal::dentine {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, int>;

Kernel::Triangle_3 triangle(const ToothMesh& mesh, ToothMesh::FaceHandle f) {
    std::array<Kernel::Point_3, 3> p;
    int k = 0;
    for (const auto v : mesh.fv_range(f)) {
        const auto& q = mesh.point(v);
        p[k++] = Kernel::Point_3(q[0], q[1], q[2]);
    }
    return {p[0], p[1], p[2]};
}

// The face's box, from its corners as they are stored (no triangle made).
CGAL::Bbox_3 faceBox(const ToothMesh& mesh, ToothMesh::FaceHandle f) {
    auto h = mesh.halfedge_handle(f);
    const auto& a = mesh.point(mesh.to_vertex_handle(h));
    h = mesh.next_halfedge_handle(h);
    const auto& b = mesh.point(mesh.to_vertex_handle(h));
    const auto& c = mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(h)));
    return {std::min({a[0], b[0], c[0]}), std::min({a[1], b[1], c[1]}), std::min({a[2], b[2], c[2]}),
            std::max({a[0], b[0], c[0]}), std::max({a[1], b[1], c[1]}), std::max({a[2], b[2], c[2]})};
}

template <class Faces>
std::vector<Box> faceBoxes(const ToothMesh& mesh, const Faces& faces) {
    std::vector<Box> boxes;
    for (const auto f : faces) boxes.emplace_back(faceBox(mesh, f), f.idx());
    return boxes;
}

// Boxes on a uniform hash grid whose cells are about as large as the typical box: which of them a
// box overlaps costs a few cell lookups.
class BoxGrid {
public:
    explicit BoxGrid(const std::vector<Box>& boxes) : boxes_(boxes) {
        std::vector<double> extents;
        for (const Box& box : boxes)
            for (int axis = 0; axis < 3; ++axis) extents.push_back(box.max_coord(axis) - box.min_coord(axis));
        std::nth_element(extents.begin(), extents.begin() + extents.size() / 2, extents.end());
        cell_ = std::max(2.0 * extents[extents.size() / 2], 1e-9);
        for (const Box& box : boxes) all_ += box.bbox();
        for (std::size_t k = 0; k < boxes.size(); ++k) {
            // (A box over many cells, a long sliver's, is kept aside and tested against each box.)
            if (cellsOf(boxes[k].bbox()) > 64)
                oversized_.push_back(int(k));
            else
                forCells(boxes[k].bbox(), [&](std::uint64_t key) {
                    cells_[key].push_back(int(k));
                    return false;
                });
        }
    }

    // Calls `visit(k)` for each box k that overlaps `box` (a box in several cells may come more
    // than once), until it returns true; whether it did.
    template <class Visit>
    bool forEachOverlap(const CGAL::Bbox_3& box, Visit visit) const {
        if (!CGAL::do_overlap(box, all_)) return false;  // most boxes, after a local edit
        for (const int k : oversized_)
            if (CGAL::do_overlap(box, boxes_[k].bbox()) && visit(k)) return true;
        if (cellsOf(box) > 64) {  // a box larger than the cells: against each box
            for (std::size_t k = 0; k < boxes_.size(); ++k)
                if (CGAL::do_overlap(box, boxes_[k].bbox()) && visit(int(k))) return true;
            return false;
        }
        return forCells(box, [&](std::uint64_t key) {
            const auto found = cells_.find(key);
            if (found != cells_.end())
                for (const int k : found->second)
                    if (CGAL::do_overlap(box, boxes_[k].bbox()) && visit(k)) return true;
            return false;
        });
    }

private:
    double cellsOf(const CGAL::Bbox_3& box) const {
        double count = 1.0;
        for (int axis = 0; axis < 3; ++axis)
            count *= std::floor(box.max(axis) / cell_) - std::floor(box.min(axis) / cell_) + 1.0;
        return count;
    }

    // Calls `visit` with the key of each cell the box overlaps, until it returns true.
    template <class Visit>
    bool forCells(const CGAL::Bbox_3& box, Visit visit) const {
        auto cell = [&](double x) { return std::int64_t(std::floor(x / cell_)); };
        const std::int64_t x0 = cell(box.xmin()), x1 = cell(box.xmax()), y0 = cell(box.ymin()), y1 = cell(box.ymax()),
                           z0 = cell(box.zmin()), z1 = cell(box.zmax());
        for (std::int64_t x = x0; x <= x1; ++x)
            for (std::int64_t y = y0; y <= y1; ++y)
                for (std::int64_t z = z0; z <= z1; ++z) {
                    const std::uint64_t key = (std::uint64_t(x & 0x1fffff) << 42) | (std::uint64_t(y & 0x1fffff) << 21) |
                                              std::uint64_t(z & 0x1fffff);
                    if (visit(key)) return true;
                }
        return false;
    }

    const std::vector<Box>& boxes_;
    CGAL::Bbox_3 all_;  // around all of them
    double cell_ = 1.0;
    std::unordered_map<std::uint64_t, std::vector<int>> cells_;
    std::vector<int> oversized_;
};

// A box in floats, as a mesh's corners are stored (so a face's is exact).
struct FloatBox {
    float low[3], high[3];
};
bool overlap(const FloatBox& a, const FloatBox& b) {  // closed: boxes that touch overlap
    return a.low[0] <= b.high[0] && b.low[0] <= a.high[0] && a.low[1] <= b.high[1] && b.low[1] <= a.high[1] &&
           a.low[2] <= b.high[2] && b.low[2] <= a.high[2];
}

// A uniform grid over boxes of a surface: cells twice the typical box (a surface's faces are
// alike in size), larger where that would make more cells than asked for, and never more than
// about two million (an arch's grid). Which cell a
// coordinate falls in along an axis is the same wherever it is asked and never decreases along
// the axis (clamped to the grid), so two boxes that overlap share the cell of the lowest corner of
// where they do.
struct UniformCells {
    FloatBox bounds{};  // of all the boxes
    double origin[3] = {0.0, 0.0, 0.0}, per_cell = 1.0;  // cells per unit of length
    std::int32_t size[3] = {1, 1, 1};

    UniformCells() = default;
    // At most `most_cells` cells (and two million).
    UniformCells(const std::vector<FloatBox>& boxes, double most_cells) {
        most_cells = std::min(most_cells, 2e6);
        if (boxes.empty()) return;
        std::vector<float> extents;
        extents.reserve(boxes.size());
        bounds = boxes[0];
        for (const FloatBox& box : boxes) {
            extents.push_back(std::max({box.high[0] - box.low[0], box.high[1] - box.low[1], box.high[2] - box.low[2]}));
            for (int a = 0; a < 3; ++a) bounds.low[a] = std::min(bounds.low[a], box.low[a]), bounds.high[a] = std::max(bounds.high[a], box.high[a]);
        }
        std::nth_element(extents.begin(), extents.begin() + std::ptrdiff_t(extents.size() / 2), extents.end());
        double cell_size = std::max(2.0 * double(extents[extents.size() / 2]), 1e-30);
        for (int grown = 0; grown < 100; ++grown) {  // (a bound, for boxes that are not finite)
            double cells = 1.0;
            for (int a = 0; a < 3; ++a) cells *= std::floor((double(bounds.high[a]) - double(bounds.low[a])) / cell_size) + 1.0;
            if (cells <= most_cells) break;
            cell_size *= std::max(1.01, std::cbrt(cells / most_cells));
        }
        if (!std::isfinite(cell_size)) cell_size = std::numeric_limits<double>::max();
        per_cell = 1.0 / cell_size;
        for (int a = 0; a < 3; ++a) {
            origin[a] = bounds.low[a];
            const double cells = std::floor((double(bounds.high[a]) - double(bounds.low[a])) * per_cell) + 1.0;
            size[a] = cells >= 1.0 && cells <= 2e6 ? std::int32_t(cells) : 1;
        }
    }

    std::size_t count() const { return std::size_t(size[0]) * std::size_t(size[1]) * std::size_t(size[2]); }

    // The cell along `axis` of a coordinate (truncated: its floor).
    std::int32_t cellOf(float x, int axis) const {
        const double along = (double(x) - origin[axis]) * per_cell;
        if (!(along > 0.0)) return 0;  // (and a coordinate that is no number)
        return along < double(size[axis] - 1) ? std::int32_t(along) : size[axis] - 1;
    }

    // A box's cells, from its lowest corner's to its highest's (x, y, z low, then high), and how
    // many they are.
    std::int64_t spanOf(const FloatBox& box, std::int32_t span[6]) const {
        std::int64_t cells = 1;
        for (int a = 0; a < 3; ++a) {
            span[a] = cellOf(box.low[a], a), span[a + 3] = cellOf(box.high[a], a);
            cells *= span[a + 3] - span[a] + 1;
        }
        return cells;
    }

    // Calls `visit(cell)` for the span's cells, in memory order, until it returns true; whether it
    // did. (Or `visit(cell, home)`, with bits 1, 2, 4 set where along x, y, z the cell is the
    // span's first.)
    template <class Visit>
    bool forCells(const std::int32_t span[6], Visit&& visit) const {
        for (std::int32_t z = span[2]; z <= span[5]; ++z)
            for (std::int32_t y = span[1]; y <= span[4]; ++y)
                for (std::int32_t x = span[0]; x <= span[3]; ++x) {
                    const std::size_t cell = (std::size_t(z) * std::size_t(size[1]) + std::size_t(y)) * std::size_t(size[0]) + std::size_t(x);
                    if constexpr (std::is_invocable_v<Visit, std::size_t, int>) {
                        if (visit(cell, (x == span[0] ? 1 : 0) | (y == span[1] ? 2 : 0) | (z == span[2] ? 4 : 0))) return true;
                    } else if (visit(cell)) {
                        return true;
                    }
                }
        return false;
    }
};

// The boxes' places in the order of their low x (a radix sort of the floats' bits, made to sort
// as the numbers do: three passes of eleven bits, a few times faster than a comparison sort of a
// crown's boxes).
UnfilledVector<std::uint32_t> orderOfLowX(const std::vector<FloatBox>& boxes) {
    const std::size_t n = boxes.size();
    UnfilledVector<std::uint32_t> key(n), order(n), next_key(n), next_order(n);
    for (std::size_t k = 0; k < n; ++k) {
        std::uint32_t bits;
        std::memcpy(&bits, &boxes[k].low[0], sizeof bits);
        // Negative numbers (sign bit set) in reverse, below the positive ones.
        key[k] = bits & 0x80000000u ? ~bits : bits | 0x80000000u;
        order[k] = std::uint32_t(k);
    }
    constexpr int kBits = 11;
    constexpr std::uint32_t kMask = (1u << kBits) - 1;
    for (int shift = 0; shift < 32; shift += kBits) {
        std::array<std::uint32_t, (1u << kBits) + 1> start{};
        for (std::size_t k = 0; k < n; ++k) ++start[((key[k] >> shift) & kMask) + 1];
        for (std::size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
        for (std::size_t k = 0; k < n; ++k) {
            const std::uint32_t at = start[(key[k] >> shift) & kMask]++;
            next_key[at] = key[k], next_order[at] = order[k];
        }
        key.swap(next_key), order.swap(next_order);
    }
    return order;
}

// The boxes of a surface's faces on a uniform grid, to find each two that overlap. A surface's
// faces are alike in size and spread over it, so that a grid whose cells are twice the typical
// box holds a handful in each cell it crosses: the pairs of a cell are all its overlaps there,
// and a pair is taken in the one cell that holds the lowest corner of where the two boxes
// overlap (both lie in it), so once. (CGAL's box intersection, which sorts the boxes and scans
// them along one axis after another, took three times as long on a crown's 48,000 faces.) The
// grid is dense, its cells counted and filled in two passes, each on all cores over its share of
// the boxes (each share filed after the one before it in every cell: the order of one pass); a
// box over many cells (a long sliver's) is kept aside and tested against every box. Within a
// cell the boxes lie in the order of their low x and each is swept against those that begin
// before it ends.
//
// Each box comes with its face's corners, a corner whose star is embedded (starIsEmbedded)
// flagged: two faces that share such a corner meet only along what they share, and are dropped
// in the sweep, before anything else is read of them (on a dentine, most of the overlaps).
class SurfaceGrid {
public:
    static constexpr std::uint32_t kEmbedded = 0x80000000u;  // a corner's flag
    using Corners = std::array<std::uint32_t, 3>;

    // (A few cells a box: a set of faces scattered over a tooth, those around a repair's crossings,
    // has its grid's empty cells swept, not the tooth's.)
    SurfaceGrid(const std::vector<FloatBox>& boxes, const std::vector<Corners>& corners)
        : boxes_(boxes), corners_(corners), grid_(boxes, std::max(4096.0, 8.0 * double(boxes.size()))) {
        if (boxes.empty()) return;
        const std::size_t n = boxes.size(), cells = grid_.count();
        UnfilledVector<std::array<std::int32_t, 6>> spans(n);
        oversized_.assign(n, 0);
        parallelFor(n, [&](std::size_t begin, std::size_t end) {
            for (std::size_t k = begin; k < end; ++k) oversized_[k] = grid_.spanOf(boxes[k], spans[k].data()) > 64;
        }, 4096);
        for (std::size_t k = 0; k < n; ++k)
            if (oversized_[k]) oversized_list_.push_back(std::uint32_t(k));
        // The boxes in the order of their low x: filed in that order, each cell's lie in it, as
        // the sweep takes them (a box is compared only with the ones after it that begin before it
        // ends, not with all of the cell's).
        const UnfilledVector<std::uint32_t> order = orderOfLowX(boxes);
        // The boxes in shares of that order, one a core; each share's count of entries in each cell.
        const std::size_t shares = n >= 8192 ? std::max(1u, std::thread::hardware_concurrency()) : 1;
        std::vector<std::vector<std::uint32_t>> count(shares);
        auto share = [&](std::size_t s) { return std::pair<std::size_t, std::size_t>{n * s / shares, n * (s + 1) / shares}; };
        auto eachShare = [&](auto&& body) { parallelTasks(shares, body); };
        eachShare([&](std::size_t s) {
            count[s].assign(cells, 0);
            const auto [first, last] = share(s);
            for (std::size_t o = first; o < last; ++o)
                if (const std::uint32_t k = order[o]; !oversized_[k])
                    grid_.forCells(spans[k].data(), [&](std::size_t cell) { return ++count[s][cell], false; });
        });
        // Where each cell's entries begin, and within it where each share's do.
        start_.assign(cells + 1, 0);
        for (std::size_t c = 0; c < cells; ++c) {
            std::uint32_t at = start_[c];
            for (std::size_t s = 0; s < shares; ++s) {
                const std::uint32_t entries = count[s][c];
                count[s][c] = at, at += entries;
            }
            start_[c + 1] = at;
        }
        lanes_.resize(start_.back());
        eachShare([&](std::size_t s) {
            const auto [first, last] = share(s);
            for (std::size_t o = first; o < last; ++o)
                if (const std::uint32_t k = order[o]; !oversized_[k])
                    grid_.forCells(spans[k].data(), [&](std::size_t cell, int home) {
                        return lanes_.set(count[s][cell]++, k, boxes[k], corners[k], home), false;
                    });
        });
    }

    // Calls `visit(pairs)` with the pairs (i, j) of overlapping boxes that share no flagged corner
    // and that `keep(i, j)` keeps, each pair once, a batch at a time from several threads at once.
    // (`keep` is asked as each pair is found, so that those it drops are never gathered.)
    template <class Keep, class Visit>
    void forEachOverlap(Keep&& keep, Visit&& visit) const {
        if (boxes_.empty()) return;
        const std::size_t cells = start_.size() - 1;
        parallelFor(cells, [&](std::size_t begin, std::size_t end) {
            std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
            for (std::size_t c = begin; c < end; ++c) {
                const std::uint32_t first = start_[c], last = start_[c + 1];
                if (last - first < 2) continue;
                for (std::uint32_t i = first; i < last; ++i)
                    lanes_.sweep(i, last, [&](std::uint32_t j) {
                        const std::uint32_t f = lanes_.index[i], g = lanes_.index[j];
                        if (keep(f, g)) pairs.emplace_back(f, g);
                    });
            }
            if (!pairs.empty()) visit(pairs);
        }, 4096);
        // The oversized boxes against every box (against each other once).
        std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
        for (const std::uint32_t k : oversized_list_)
            for (std::uint32_t j = 0; j < boxes_.size(); ++j)
                if (j != k && (!oversized_[j] || j > k) && overlap(boxes_[k], boxes_[j]) && !shareAFlaggedCorner(corners_[k], corners_[j]) &&
                    keep(k, j))
                    pairs.emplace_back(k, j);
        if (!pairs.empty()) visit(pairs);
    }

private:
    // The boxes as filed in the cells, each of their fields in an array of its own, so that the
    // sweep compares a box with four others at once: its box, which box it is, its face's corners,
    // and a field for the cell's test (whether a box's lowest
    // corner lies in the cell along each axis, a bit each: both lie in it, so a pair's overlap
    // has its lowest corner there when along each axis one of them has).
    struct Lanes {
        static constexpr std::size_t kPadding = 4;  // beyond the end, for the last loads
        UnfilledVector<float> low_x, high_x, low_y, high_y, low_z, high_z;
        UnfilledVector<std::int32_t> home;
        UnfilledVector<std::uint32_t> index, corner[3];

        // For n entries, which are set on all cores (the padding is set here: read, and ignored).
        void resize(std::size_t n) {
            for (auto* lane : {&low_x, &high_x, &low_y, &high_y, &low_z, &high_z}) {
                lane->resize(n + kPadding);
                std::fill(lane->begin() + std::ptrdiff_t(n), lane->end(), 0.0f);
            }
            home.resize(n + kPadding);
            std::fill(home.begin() + std::ptrdiff_t(n), home.end(), 0);
            for (auto* lane : {&index, &corner[0], &corner[1], &corner[2]}) {
                lane->resize(n + kPadding);
                std::fill(lane->begin() + std::ptrdiff_t(n), lane->end(), 0u);
            }
        }
        // Entry e: box k, in a cell whose `home` bits say along which axes it holds the box's
        // lowest corner.
        void set(std::size_t e, std::uint32_t k, const FloatBox& box, const Corners& corners, int home_bits) {
            low_x[e] = box.low[0], high_x[e] = box.high[0], low_y[e] = box.low[1], high_y[e] = box.high[1], low_z[e] = box.low[2],
            high_z[e] = box.high[2], index[e] = k, home[e] = home_bits;
            for (int c = 0; c < 3; ++c) corner[c][e] = corners[std::size_t(c)];
        }

        // Calls `overlapping(j)` for each entry j after i of its cell (which ends at `last`) whose
        // box overlaps i's, whose pair with i is the cell's to take, and which shares no flagged
        // corner with i, in order.
        template <class Overlapping>
        void sweep(std::uint32_t i, std::uint32_t last, Overlapping&& overlapping) const {
            std::uint32_t j = i + 1;
#if defined(__SSE2__)
            const __m128 a_high_x = _mm_set1_ps(high_x[i]), a_low_y = _mm_set1_ps(low_y[i]), a_high_y = _mm_set1_ps(high_y[i]),
                         a_low_z = _mm_set1_ps(low_z[i]), a_high_z = _mm_set1_ps(high_z[i]);
            const __m128i a_home = _mm_set1_epi32(home[i]), all_axes = _mm_set1_epi32(7);
            // i's flagged corners (an unflagged one as a number no corner has: a flagged corner
            // is below it).
            __m128i a_flagged[3];
            for (int c = 0; c < 3; ++c)
                a_flagged[c] = _mm_set1_epi32(int(corner[c][i] & kEmbedded ? corner[c][i] : 0xffffffffu));
            for (; j < last; j += 4) {
                // (In x they overlap: b begins after a does, and before a ends; the boxes lie in
                // the order of their low x, so the first that begins after a ends ends the sweep.)
                const int begun = _mm_movemask_ps(_mm_cmple_ps(_mm_loadu_ps(&low_x[j]), a_high_x)) & ((1 << std::min(4u, last - j)) - 1);
                if (begun == 0) return;
                const __m128 in_y = _mm_and_ps(_mm_cmple_ps(a_low_y, _mm_loadu_ps(&high_y[j])), _mm_cmple_ps(_mm_loadu_ps(&low_y[j]), a_high_y));
                const __m128 in_z = _mm_and_ps(_mm_cmple_ps(a_low_z, _mm_loadu_ps(&high_z[j])), _mm_cmple_ps(_mm_loadu_ps(&low_z[j]), a_high_z));
                const __m128i ours = _mm_cmpeq_epi32(
                    _mm_or_si128(a_home, _mm_loadu_si128(reinterpret_cast<const __m128i*>(&home[j]))), all_axes);
                __m128i shared = _mm_setzero_si128();
                for (int c = 0; c < 3; ++c) {
                    const __m128i b_corner = _mm_loadu_si128(reinterpret_cast<const __m128i*>(&corner[c][j]));
                    for (int d = 0; d < 3; ++d) shared = _mm_or_si128(shared, _mm_cmpeq_epi32(a_flagged[d], b_corner));
                }
                const __m128 taken = _mm_andnot_ps(_mm_castsi128_ps(shared), _mm_castsi128_ps(ours));
                int found = begun & _mm_movemask_ps(_mm_and_ps(_mm_and_ps(in_y, in_z), taken));
                for (; found; found &= found - 1) overlapping(j + std::uint32_t(__builtin_ctz(unsigned(found))));
                if (begun != 15) return;
            }
#else
            for (; j < last && low_x[j] <= high_x[i]; ++j)
                if (low_y[i] <= high_y[j] && low_y[j] <= high_y[i] && low_z[i] <= high_z[j] && low_z[j] <= high_z[i] &&
                    (home[i] | home[j]) == 7 && !shareAFlaggedCorner({corner[0][i], corner[1][i], corner[2][i]}, {corner[0][j], corner[1][j], corner[2][j]}))
                    overlapping(j);
#endif
        }
    };

    static bool shareAFlaggedCorner(const Corners& f, const Corners& g) {
        for (const std::uint32_t u : f)
            if ((u & kEmbedded) && (u == g[0] || u == g[1] || u == g[2])) return true;
        return false;
    }

    const std::vector<FloatBox>& boxes_;
    const std::vector<Corners>& corners_;
    UniformCells grid_;
    std::vector<std::uint32_t> start_;  // per cell, where its entries begin (one more at the end)
    Lanes lanes_;                       // the boxes in each cell, cell after cell
    std::vector<char> oversized_;               // per box: kept aside, not filed in the cells
    std::vector<std::uint32_t> oversized_list_;  // those boxes
};

// The box in floats of the mesh's points at `corners` (so exact: the points are floats).
FloatBox floatBoxOf(const ToothMesh& mesh, const std::array<int, 3>& corners) {
    const auto &a = mesh.point(ToothMesh::VertexHandle(corners[0])), &b = mesh.point(ToothMesh::VertexHandle(corners[1])),
               &c = mesh.point(ToothMesh::VertexHandle(corners[2]));
    FloatBox box{};
    for (int axis = 0; axis < 3; ++axis)
        box.low[axis] = std::min({a[axis], b[axis], c[axis]}), box.high[axis] = std::max({a[axis], b[axis], c[axis]});
    return box;
}

// A face's box in floats, from its corners as they are stored.
FloatBox floatFaceBox(const ToothMesh& mesh, ToothMesh::FaceHandle f) {
    std::array<int, 3> corners{};
    int k = 0;
    for (const auto v : mesh.fv_range(f)) corners[std::size_t(k++)] = v.idx();
    return floatBoxOf(mesh, corners);
}

// The cells of a uniform grid that some boxes cover, as flags: a box that overlaps one of them
// shares a cell with it (the cell of the lowest corner of where they overlap), so a box in no
// covered cell overlaps none of them, which a few flags tell. (A box over very many cells is
// kept aside and tried against each box; a box asked about over very many cells may overlap.)
class CoveredCells {
public:
    explicit CoveredCells(const std::vector<FloatBox>& boxes) : grid_(boxes, 2e6) {
        if (boxes.empty()) return;
        covered_.assign(grid_.count(), 0);
        for (const FloatBox& box : boxes) {
            std::int32_t span[6];
            if (grid_.spanOf(box, span) > 4096) {
                large_.push_back(box);
                continue;
            }
            grid_.forCells(span, [&](std::size_t cell) { return covered_[cell] = 1, false; });
        }
    }

    // False only where `box` overlaps none of the boxes.
    bool mayOverlap(const FloatBox& box) const {
        for (const FloatBox& other : large_)
            if (overlap(box, other)) return true;
        if (covered_.empty() || !overlap(box, grid_.bounds)) return false;
        std::int32_t span[6];
        if (grid_.spanOf(box, span) > 4096) return true;
        return grid_.forCells(span, [&](std::size_t cell) { return covered_[cell] != 0; });
    }

private:
    UniformCells grid_;
    std::vector<char> covered_;
    std::vector<FloatBox> large_;
};

// A face's corners in the order CGAL's self-intersection test reads them (the target of its
// half-edge, the next target, the half-edge's source), by index and as points.
struct FaceCorners {
    std::array<int, 3> index;
    std::array<Kernel::Point_3, 3> point;
};

// Whether two faces intersect other than along the edge or at the corner they share: CGAL's
// do_faces_intersect (Polygon_mesh_processing/self_intersections.h), the same exact tests in
// the same order, on corners read once. Faces that share one corner are first tried with two
// orientation tests: where the other face's far corners lie strictly on one side of this one's
// plane, that face meets the plane only at the shared corner, and CGAL's four or more tests of
// the two far edges against the faces would say no too.
bool facesIntersect(const FaceCorners& f, const FaceCorners& g) {
    const auto& hv = f.index;
    const auto& gv = g.index;
    auto inG = [&](int v) { return v == gv[0] || v == gv[1] || v == gv[2]; };
    // A shared edge: the first of f's edges (from corner i + 2 to corner i) whose ends g has.
    for (std::size_t i = 0; i < 3; ++i) {
        const std::size_t from = (i + 2) % 3, to = i, third = (i + 1) % 3;
        if (!inG(hv[from]) || !inG(hv[to])) continue;
        // g's corner across the edge (of two faces on the same three corners, f's third).
        std::size_t across = 0;
        while (across < 2 && (gv[across] == hv[from] || gv[across] == hv[to])) ++across;
        const Kernel::Point_3& d = g.point[across];
        return CGAL::coplanar(f.point[to], f.point[third], f.point[from], d) &&
               CGAL::coplanar_orientation(f.point[from], f.point[to], f.point[third], d) == CGAL::POSITIVE;
    }
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) {
            if (hv[i] != gv[j]) continue;
            const std::size_t g1 = (j + 1) % 3, g2 = (j + 2) % 3, f1 = (i + 1) % 3, f2 = (i + 2) % 3;
            const CGAL::Orientation c = CGAL::orientation(f.point[0], f.point[1], f.point[2], g.point[g1]);
            if (c != CGAL::COPLANAR && c == CGAL::orientation(f.point[0], f.point[1], f.point[2], g.point[g2])) return false;
            const Kernel::Triangle_3 t1(f.point[0], f.point[1], f.point[2]), t2(g.point[0], g.point[1], g.point[2]);
            return CGAL::do_intersect(t1, Kernel::Segment_3(g.point[g1], g.point[g2])) ||
                   CGAL::do_intersect(t2, Kernel::Segment_3(f.point[f1], f.point[f2]));
        }
    return CGAL::do_intersect(Kernel::Triangle_3(f.point[0], f.point[1], f.point[2]),
                              Kernel::Triangle_3(g.point[0], g.point[1], g.point[2]));
}

// Whether the faces around vertex v, projected along their mean normal, lie side by side around
// it without overlapping: each turns the same way around v (counter-clockwise seen from the
// normal's side), and a direction inside the first lies inside no other, so that together they
// go once around. The projection is then one to one on them, and no two of them meet other than
// along the edge or at the corner they share: CGAL's test of each such pair would say no. Only
// an inner vertex, whose faces close around it, is asked (one of a border has a gap, and a fan
// that turns more than once could overlap where its gap is). Decided in doubles on the corners
// as stored, where every sign is clear by a wide margin; a fan where one is not is not vouched
// for (its pairs are tested).
bool starIsEmbedded(const ToothMesh& mesh, ToothMesh::VertexHandle v) {
    if (mesh.is_boundary(v)) return false;
    auto at = [&](ToothMesh::VertexHandle w) {
        const auto& q = mesh.point(w);
        return std::array<double, 3>{double(q[0]), double(q[1]), double(q[2])};
    };
    auto minus = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
        return std::array<double, 3>{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
    };
    auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
        return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    };
    auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    auto length = [&](const std::array<double, 3>& a) { return std::sqrt(dot(a, a)); };
    // Each face around v as the two edges leaving v, in the face's own order.
    struct Wedge {
        std::array<double, 3> from, to;
    };
    std::array<Wedge, 32> wedges;
    std::size_t count = 0;
    const std::array<double, 3> centre = at(v);
    std::array<double, 3> normal{0.0, 0.0, 0.0};
    for (const auto h : mesh.voh_range(v)) {
        if (mesh.is_boundary(h)) return false;
        if (count == wedges.size()) return false;  // a vertex of unusual valence: tested pair by pair
        Wedge& wedge = wedges[count++];
        wedge.from = minus(at(mesh.to_vertex_handle(h)), centre);
        wedge.to = minus(at(mesh.to_vertex_handle(mesh.next_halfedge_handle(h))), centre);
        const std::array<double, 3> n = cross(wedge.from, wedge.to);
        for (int a = 0; a < 3; ++a) normal[a] += n[a];
    }
    if (count < 3) return false;
    // The rounding of these few products is below 1e-15 of the magnitudes multiplied: a sign
    // counts when the value exceeds 1e-12 of them (compared squared, without roots).
    constexpr double kClear2 = 1e-24;
    const double normal2 = dot(normal, normal);
    if (!(normal2 > 0.0)) return false;
    auto clearlyPositive = [&](double value, const std::array<double, 3>& a, const std::array<double, 3>& b) {
        return value > 0.0 && value * value > kClear2 * normal2 * dot(a, a) * dot(b, b);
    };
    // Each turns counter-clockwise about the normal, by less than half a turn.
    for (std::size_t k = 0; k < count; ++k)
        if (!clearlyPositive(dot(normal, cross(wedges[k].from, wedges[k].to)), wedges[k].from, wedges[k].to)) return false;
    // A direction strictly inside the first (its edges' unit vectors summed) lies inside no other.
    const Wedge& first = wedges[0];
    const double from_length = length(first.from), to_length = length(first.to);
    const std::array<double, 3> inside{first.from[0] / from_length + first.to[0] / to_length, first.from[1] / from_length + first.to[1] / to_length,
                                       first.from[2] / from_length + first.to[2] / to_length};
    std::size_t containing = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const Wedge& wedge = wedges[k];
        const double after_from = dot(normal, cross(wedge.from, inside)), before_to = dot(normal, cross(inside, wedge.to));
        const bool from_side = clearlyPositive(after_from, wedge.from, inside), to_side = clearlyPositive(before_to, inside, wedge.to);
        // Near an edge (neither clearly on one side nor on the other) it is unclear.
        if ((!from_side && !clearlyPositive(-after_from, wedge.from, inside)) || (!to_side && !clearlyPositive(-before_to, inside, wedge.to)))
            return false;
        if (from_side && to_side) ++containing;
    }
    return containing == 1;
}

// The pairs among `faces` that intersect other than along the edges and corners they share, as
// CGAL's self_intersections finds them (a degenerate face as a pair with itself; then each two
// faces whose boxes overlap, closed, tested as CGAL tests them, with each face's corners read
// once instead of through the mesh's half-edges at every pair), but with the boxes met on a
// uniform grid (SurfaceGrid) rather than by CGAL's box intersection, and with a pair of faces
// around a vertex whose star is `embedded` (starIsEmbedded) ruled out without a test: on a
// dentine, four pairs in five. On all cores.
std::vector<FacePair> selfIntersectionsAmong(const ToothMesh& mesh, const std::vector<ToothMesh::FaceHandle>& faces,
                                             const std::vector<char>& embedded) {
    // Each face's corners, box and plane, on all cores; then the degenerate ones set aside, in
    // the faces' order. (The corners by index only: their points are read again from the mesh
    // for the few pairs tested.)
    UnfilledVector<std::array<int, 3>> corners(faces.size());
    UnfilledVector<FloatBox> face_boxes(faces.size());
    std::vector<char> degenerate(faces.size(), 0);
    // Each face's plane, for a first look at two faces apart: where one lies clearly on one
    // side of the other's plane they do not meet, as CGAL's test would find with its first three
    // orientations. "Clearly": beyond a bound on the rounding of the height, which is below
    // 1e-15 of the product of the edges' and the offset's lengths (the corners are floats, their
    // differences nearly exact in doubles); lengths as sums of magnitudes, which are longer.
    struct Plane {
        double corner[3], normal[3], scale;
    };
    UnfilledVector<Plane> planes(faces.size());
    parallelFor(faces.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const auto h = mesh.halfedge_handle(faces[k]);
            const std::array<ToothMesh::VertexHandle, 3> v = {mesh.to_vertex_handle(h), mesh.to_vertex_handle(mesh.next_halfedge_handle(h)),
                                                              mesh.from_vertex_handle(h)};
            FaceCorners face;
            for (std::size_t c = 0; c < 3; ++c) {
                const auto& q = mesh.point(v[c]);
                face.index[c] = v[c].idx();
                face.point[c] = Kernel::Point_3(q[0], q[1], q[2]);
            }
            corners[k] = face.index;
            face_boxes[k] = floatBoxOf(mesh, face.index);
            const auto& p = face.point;
            degenerate[k] = CGAL::collinear(p[0], p[1], p[2]);
            Plane& plane = planes[k];
            double e1[3], e2[3];
            for (int a = 0; a < 3; ++a) plane.corner[a] = p[0][a], e1[a] = p[1][a] - p[0][a], e2[a] = p[2][a] - p[0][a];
            plane.normal[0] = e1[1] * e2[2] - e1[2] * e2[1], plane.normal[1] = e1[2] * e2[0] - e1[0] * e2[2],
            plane.normal[2] = e1[0] * e2[1] - e1[1] * e2[0];
            plane.scale = 1e-13 * (std::abs(e1[0]) + std::abs(e1[1]) + std::abs(e1[2])) * (std::abs(e2[0]) + std::abs(e2[1]) + std::abs(e2[2]));
        }
    }, 2048);
    std::vector<FacePair> pairs;
    std::vector<FloatBox> boxes;
    std::vector<SurfaceGrid::Corners> box_corners;  // with the embedded ones flagged
    std::vector<std::uint32_t> boxed;  // the faces (places in `faces`) with a box: all but the degenerate
    boxes.reserve(faces.size()), box_corners.reserve(faces.size()), boxed.reserve(faces.size());
    for (std::size_t k = 0; k < faces.size(); ++k) {
        if (degenerate[k]) {
            pairs.emplace_back(faces[k], faces[k]);
            continue;
        }
        SurfaceGrid::Corners tagged;
        for (std::size_t c = 0; c < 3; ++c) {
            const int u = corners[k][c];
            tagged[c] = std::uint32_t(u) | (embedded[std::size_t(u)] ? SurfaceGrid::kEmbedded : 0u);
        }
        boxes.push_back(face_boxes[k]), box_corners.push_back(tagged), boxed.push_back(std::uint32_t(k));
    }
    auto clearlyAside = [&](std::uint32_t f, std::uint32_t g) {
        const Plane& plane = planes[f];
        int above = 0, below = 0;
        for (const int corner : corners[g]) {
            const auto& q = mesh.point(ToothMesh::VertexHandle(corner));
            const double d[3] = {q[0] - plane.corner[0], q[1] - plane.corner[1], q[2] - plane.corner[2]};
            const double height = plane.normal[0] * d[0] + plane.normal[1] * d[1] + plane.normal[2] * d[2];
            const double bound = plane.scale * (std::abs(d[0]) + std::abs(d[1]) + std::abs(d[2]));
            above += height > bound, below += height < -bound;
        }
        return above == 3 || below == 3;
    };
    // A pair is tested unless it is ruled out: faces around an embedded star (the grid drops
    // those), or faces apart that lie clearly aside.
    auto mayMeet = [&](std::uint32_t i, std::uint32_t j) {
        const std::uint32_t a = boxed[i], b = boxed[j];
        const std::array<int, 3> &f = corners[a], &g = corners[b];
        for (const int u : f)
            if (u == g[0] || u == g[1] || u == g[2]) return true;
        return !(clearlyAside(a, b) || clearlyAside(b, a));
    };
    auto cornersOf = [&](std::uint32_t k) {
        FaceCorners face;
        face.index = corners[k];
        for (std::size_t c = 0; c < 3; ++c) {
            const auto& q = mesh.point(ToothMesh::VertexHandle(corners[k][c]));
            face.point[c] = Kernel::Point_3(q[0], q[1], q[2]);
        }
        return face;
    };
    std::mutex found;
    SurfaceGrid(boxes, box_corners).forEachOverlap(mayMeet, [&](std::vector<std::pair<std::uint32_t, std::uint32_t>>& overlapping) {
        std::vector<FacePair> crossing;
        for (const auto& [i, j] : overlapping) {
            const std::uint32_t a = boxed[i], b = boxed[j];
            if (facesIntersect(cornersOf(a), cornersOf(b))) crossing.emplace_back(faces[a], faces[b]);
        }
        const std::lock_guard<std::mutex> lock(found);
        pairs.insert(pairs.end(), crossing.begin(), crossing.end());
    });
    return pairs;
}

// Per vertex of `faces`, whether its star is embedded (starIsEmbedded); 0 for the others.
std::vector<char> embeddedStars(const ToothMesh& mesh, const std::vector<ToothMesh::FaceHandle>& faces) {
    std::vector<char> asked(mesh.n_vertices(), 0);
    std::vector<ToothMesh::VertexHandle> vertices;
    for (const auto f : faces)
        for (const auto v : mesh.fv_range(f))
            if (!asked[std::size_t(v.idx())]) asked[std::size_t(v.idx())] = 1, vertices.push_back(v);
    std::vector<char> embedded(mesh.n_vertices(), 0);
    parallelFor(vertices.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) embedded[std::size_t(vertices[k].idx())] = starIsEmbedded(mesh, vertices[k]);
    }, 2048);
    return embedded;
}
}  // namespace

std::vector<FacePair> selfIntersections(const ToothMesh& mesh, const std::vector<ToothMesh::FaceHandle>& faces) {
    return selfIntersectionsAmong(mesh, faces, embeddedStars(mesh, faces));
}

std::vector<FacePair> selfIntersections(const ToothMesh& mesh) {
    return selfIntersections(mesh, std::vector<ToothMesh::FaceHandle>(mesh.faces_begin(), mesh.faces_end()));
}

std::vector<FacePair> selfIntersectionsOf(const ToothMesh& mesh, const std::vector<ToothMesh::FaceHandle>& moved,
                                          const std::vector<ToothMesh::FaceHandle>& scope, const MeshAdjacency* neighbourhoods) {
    if (moved.empty()) return {};
    // The moved faces and the faces of the scope that may overlap them, tested as one set (as
    // CGAL would, knowing how faces that share an edge or a corner may meet); of its pairs, those
    // with a moved face are kept. "May": whose boxes share a cell of a grid with a moved face's
    // box (CoveredCells); a few more faces than those whose boxes overlap one, and a pair with a
    // moved face that crosses is among their pairs all the same.
    std::vector<char> is_moved(mesh.n_faces(), 0), in_set(mesh.n_faces(), 0);
    std::vector<ToothMesh::FaceHandle> set;
    std::vector<FloatBox> moved_boxes;
    for (const auto f : moved)
        if (!in_set[f.idx()]) is_moved[f.idx()] = in_set[f.idx()] = 1, set.push_back(f), moved_boxes.push_back(floatFaceBox(mesh, f));
    const CoveredCells covered(moved_boxes);
    // (The scope's boxes asked on all cores: after a repair round, thousands of times as many as
    // were moved. Then taken in the scope's order.)
    std::vector<char> overlapping(scope.size(), 0);
    parallelFor(scope.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k)
            overlapping[k] = !in_set[scope[k].idx()] &&
                             covered.mayOverlap(neighbourhoods ? floatBoxOf(mesh, neighbourhoods->corners(scope[k].idx())) : floatFaceBox(mesh, scope[k]));
    }, 4096);
    for (std::size_t k = 0; k < scope.size(); ++k)
        if (overlapping[k] && !in_set[scope[k].idx()]) in_set[scope[k].idx()] = 1, set.push_back(scope[k]);
    std::vector<FacePair> pairs = selfIntersections(mesh, set);
    pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                               [&](const FacePair& pair) { return !is_moved[pair.first.idx()] && !is_moved[pair.second.idx()]; }),
                pairs.end());
    return pairs;
}

std::vector<ToothMesh::FaceHandle> facesCrossing(const ToothMesh& inner, const std::vector<ToothMesh::FaceHandle>& faces,
                                                 const ToothMesh& outer) {
    const std::vector<Box> inner_boxes = faceBoxes(inner, faces);
    if (inner_boxes.empty()) return {};
    // The outer faces meet the inner ones on a hash grid of the inner boxes: after a local repair
    // those are few, and scattered over the tooth.
    const BoxGrid grid(inner_boxes);
    // The outer faces on all cores; an inner face found crossing is not tested again (by any).
    const std::unique_ptr<std::atomic<bool>[]> crossing(new std::atomic<bool>[inner.n_faces()]);
    for (std::size_t i = 0; i < inner.n_faces(); ++i) crossing[i].store(false, std::memory_order_relaxed);
    parallelFor(outer.n_faces(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t index = begin; index < end; ++index) {
            const ToothMesh::FaceHandle g{int(index)};
            std::optional<Kernel::Triangle_3> outer_triangle;  // made for the first box it overlaps
            grid.forEachOverlap(faceBox(outer, g), [&](int k) {
                const int f = inner_boxes[std::size_t(k)].info();
                if (crossing[std::size_t(f)].load(std::memory_order_relaxed)) return false;
                if (!outer_triangle) outer_triangle = triangle(outer, g);
                if (CGAL::do_intersect(triangle(inner, ToothMesh::FaceHandle(f)), *outer_triangle))
                    crossing[std::size_t(f)].store(true, std::memory_order_relaxed);
                return false;
            });
        }
    }, 4096);
    std::vector<ToothMesh::FaceHandle> crossing_faces;
    for (std::size_t i = 0; i < inner.n_faces(); ++i)
        if (crossing[i].load(std::memory_order_relaxed)) crossing_faces.emplace_back(int(i));
    return crossing_faces;
}

}  // namespace opal::dentine

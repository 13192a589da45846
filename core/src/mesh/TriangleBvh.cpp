#include "opal/mesh/TriangleBvh.h"

#include "opal/util/ParallelFor.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <future>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace opal {

namespace {
constexpr std::uint32_t kLeafSize = 4;
// Fewer triangles than this are built on one core (a thread costs more than it saves).
constexpr std::size_t kParallelBuild = 8192;

// The squared distance from p to the box (0 inside it).
inline __attribute__((always_inline)) double squaredDistanceToBox(const glm::dvec3& p, const glm::dvec3& min, const glm::dvec3& max) {
    const glm::dvec3 outside = glm::max(glm::max(min - p, p - max), glm::dvec3(0.0));
    return glm::dot(outside, outside);
}
// The float at or below (above) each coordinate, moved out by `padding`: a box rounded outwards.
glm::vec3 roundedDown(const glm::dvec3& p, float padding) {
    glm::vec3 f(p);
    for (int a = 0; a < 3; ++a)
        if (double(f[a]) > p[a]) f[a] = std::nextafter(f[a], -std::numeric_limits<float>::infinity());
    return f - padding;
}
glm::vec3 roundedUp(const glm::dvec3& p, float padding) {
    glm::vec3 f(p);
    for (int a = 0; a < 3; ++a)
        if (double(f[a]) < p[a]) f[a] = std::nextafter(f[a], std::numeric_limits<float>::infinity());
    return f + padding;
}

// Up to four slots of a wide node in the order of a key (a box's distance, where a ray enters
// it), the nearest first.
struct SlotsNearestFirst {
    int slot[4];
    double key[4];
    int size = 0;
    void add(int k, double d) {
        int j = size++;
        for (; j > 0 && key[j - 1] > d; --j) slot[j] = slot[j - 1], key[j] = key[j - 1];
        slot[j] = k, key[j] = d;
    }
};
}  // namespace

glm::dvec3 closestPointOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0.0 && d2 <= 0.0) return a;
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const double denominator = va + vb + vc;
    if (!(denominator > 0.0)) return a;  // a degenerate triangle: its corner will do
    const double v = vb / denominator, w = vc / denominator;
    return a + v * ab + w * ac;
}

// What the build sorts: each triangle's box (in floats, rounded outwards) and centroid, with its
// index, moved about by the partitions themselves rather than reached through an index, so that
// binning reads them in memory order (the triangles, nine doubles each, are laid out once at the
// end in the order the build left them). The binary hierarchy over the 48k-triangle U3 crown
// takes 4.8 ms so, against 11 ms through indices into doubles binned one coordinate at a time.
struct TriangleBvh::Builder {
    // Four floats to a vector (the fourth unused, or, of the centre, the triangle's index), so
    // that a bin takes a triangle in four vector minima and maxima: taken one coordinate at a
    // time, the triangles of a range, which fall in runs into the same bin, wait on one another's
    // twelve stores.
    struct alignas(16) Ref {
        float min[4], max[4], centre[4];
        std::uint32_t index() const {
            std::uint32_t i;
            std::memcpy(&i, &centre[3], sizeof i);
            return i;
        }
    };
    static Ref refOf(const Triangle& t, std::uint32_t index) {
        Ref ref{};
        const glm::vec3 low = roundedDown(glm::min(glm::min(t[0], t[1]), t[2]), 0.0f), high = roundedUp(glm::max(glm::max(t[0], t[1]), t[2]), 0.0f);
        const glm::vec3 centre((t[0] + t[1] + t[2]) / 3.0);
        for (int a = 0; a < 3; ++a) ref.min[a] = low[a], ref.max[a] = high[a], ref.centre[a] = centre[a];
        std::memcpy(&ref.centre[3], &index, sizeof index);
        return ref;
    }
    UnfilledVector<Ref> refs;

    // The bounds of a range of triangles: of their boxes, and of their centroids (min, max; low,
    // high).
    struct alignas(16) Bounds {
        float min[4], max[4], low[4], high[4];
        Bounds() {
            for (int a = 0; a < 4; ++a)
                min[a] = low[a] = std::numeric_limits<float>::infinity(), max[a] = high[a] = -std::numeric_limits<float>::infinity();
        }
        // Each of the four floats of `to` lowered (or raised) to that of `from` where it is less
        // (greater).
        template <bool kLower>
        static void reach(float* to, const float* from) {
#if defined(__SSE__)
            const __m128 a = _mm_load_ps(to), b = _mm_load_ps(from);
            _mm_store_ps(to, kLower ? _mm_min_ps(a, b) : _mm_max_ps(a, b));
#else
            for (int k = 0; k < 4; ++k) to[k] = kLower ? std::min(to[k], from[k]) : std::max(to[k], from[k]);
#endif
        }
        void add(const float* box_min, const float* box_max, const float* centre_low, const float* centre_high) {
            reach<true>(min, box_min), reach<false>(max, box_max), reach<true>(low, centre_low), reach<false>(high, centre_high);
        }
        void add(const Ref& ref) { add(ref.min, ref.max, ref.centre, ref.centre); }
        void add(const Bounds& other) { add(other.min, other.max, other.low, other.high); }
        glm::vec3 boxMin() const { return {min[0], min[1], min[2]}; }
        glm::vec3 boxMax() const { return {max[0], max[1], max[2]}; }
    };
    Bounds boundsOf(std::uint32_t begin, std::uint32_t end) const {
        Bounds bounds;
        for (std::uint32_t i = begin; i < end; ++i) bounds.add(refs[i]);
        return bounds;
    }

    // The nodes of the subtree over refs[begin, end), depth first, with their second children's
    // indices local to `nodes` (they are offset when the subtree is appended to another).
    // `bounds`: the range's, as the split above it found them from its bins.
    void build(std::uint32_t begin, std::uint32_t end, std::vector<Node>& nodes, const Bounds& bounds) {
        const std::uint32_t index = std::uint32_t(nodes.size());
        nodes.emplace_back();
        Bounds first_bounds, second_bounds;
        const std::uint32_t middle = split(begin, end, nodes[index], bounds, first_bounds, second_bounds);
        if (middle == begin) return;  // a leaf
        build(begin, middle, nodes, first_bounds);  // the first child follows its parent
        const std::uint32_t second = std::uint32_t(nodes.size());
        build(middle, end, nodes, second_bounds);
        nodes[index].first = second, nodes[index].count = 0;
    }

    // Bounds `node` over refs[begin, end) (whose bounds are `bounds`) and, unless it is small
    // enough for a leaf (then it becomes one, and `begin` is returned), splits the range along the
    // longest axis of the centroids: refs[begin, middle) lie below the split, and the two sides'
    // bounds are given back, from the bins of the split (a pass over the triangles the less at
    // every level of the tree).
    std::uint32_t split(std::uint32_t begin, std::uint32_t end, Node& node, const Bounds& bounds, Bounds& below, Bounds& above) {
        node.min = glm::dvec3(bounds.boxMin()), node.max = glm::dvec3(bounds.boxMax());
        if (end - begin <= kLeafSize) {
            node.first = begin, node.count = end - begin;
            return begin;
        }
        const glm::vec3 extent(bounds.high[0] - bounds.low[0], bounds.high[1] - bounds.low[1], bounds.high[2] - bounds.low[2]);
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
        if (const std::uint32_t middle = splitBySurfaceArea(begin, end, axis, bounds.low[axis], extent[axis], below, above); middle != 0)
            return middle;
        const std::uint32_t middle = begin + (end - begin) / 2;
        std::nth_element(refs.begin() + begin, refs.begin() + middle, refs.begin() + end,
                         [axis](const Ref& a, const Ref& b) { return a.centre[axis] < b.centre[axis]; });
        below = boundsOf(begin, middle), above = boundsOf(middle, end);
        return middle;
    }

    // The split along `axis` between bins of the centroids that least costs a search: the
    // surface area of each side's box times its triangles (a box is entered about as often as its
    // area says), over sixteen bins. Returns 0 where all centroids fall in one bin.
    std::uint32_t splitBySurfaceArea(std::uint32_t begin, std::uint32_t end, int axis, float low, float extent, Bounds& below,
                                     Bounds& above) {
        constexpr int kBins = 16;
        if (!(extent > 0.0f)) return 0;
        struct Bin {
            std::uint32_t count = 0;
            Bounds bounds;  // of its triangles' boxes and centroids
        };
        std::array<Bin, kBins> bins;
        const float scale = kBins / extent;
        auto binOf = [&](const Ref& ref) { return std::min(kBins - 1, int((ref.centre[axis] - low) * scale)); };
        for (std::uint32_t i = begin; i < end; ++i) {
            Bin& bin = bins[std::size_t(binOf(refs[i]))];
            bin.bounds.add(refs[i]), ++bin.count;
        }
        auto area = [](const glm::vec3& min, const glm::vec3& max) {
            const glm::vec3 d = glm::max(max - min, glm::vec3(0.0f));
            return double(d.x) * d.y + double(d.y) * d.z + double(d.z) * d.x;
        };
        auto boxMin = [&](int b) { return bins[std::size_t(b)].bounds.boxMin(); };
        auto boxMax = [&](int b) { return bins[std::size_t(b)].bounds.boxMax(); };
        // The cost of the left side up to each plane, then of the right side from it.
        std::array<double, kBins> left_cost{};
        glm::vec3 min(std::numeric_limits<float>::infinity()), max = -min;
        std::uint32_t count = 0;
        for (int b = 0; b + 1 < kBins; ++b) {
            min = glm::min(min, boxMin(b)), max = glm::max(max, boxMax(b));
            count += bins[std::size_t(b)].count;
            left_cost[std::size_t(b)] = count ? area(min, max) * count : 0.0;
        }
        min = glm::vec3(std::numeric_limits<float>::infinity()), max = -min, count = 0;
        double best = std::numeric_limits<double>::infinity();
        int best_plane = -1;
        for (int b = kBins - 1; b > 0; --b) {
            min = glm::min(min, boxMin(b)), max = glm::max(max, boxMax(b));
            count += bins[std::size_t(b)].count;
            const std::uint32_t left_count = (end - begin) - count;
            if (count == 0 || left_count == 0) continue;
            const double cost = left_cost[std::size_t(b - 1)] + area(min, max) * count;
            if (cost < best) best = cost, best_plane = b;
        }
        if (best_plane < 0) return 0;
        const auto middle = std::partition(refs.begin() + begin, refs.begin() + end, [&](const Ref& ref) { return binOf(ref) < best_plane; });
        below = Bounds(), above = Bounds();
        for (int b = 0; b < kBins; ++b) (b < best_plane ? below : above).add(bins[std::size_t(b)].bounds);
        return std::uint32_t(middle - refs.begin());
    }
};

TriangleBvh::TriangleBvh(std::vector<Triangle> triangles) {
    if (triangles.empty()) return;
    const std::size_t n = triangles.size();
    Builder builder;
    builder.refs.resize(n);
    parallelFor(n, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Triangle& t = triangles[i];
            builder.refs[i] = Builder::refOf(t, std::uint32_t(i));
        }
    }, 8192);
    nodes_.reserve(2 * n / kLeafSize + 1);
    const std::uint32_t count = std::uint32_t(n);
    const Builder::Bounds all = builder.boundsOf(0, std::uint32_t(n));
    if (n <= kParallelBuild) {
        builder.build(0, count, nodes_, all);
    } else {
        // The root's two subtrees side by side, one on each of two cores: they sort disjoint
        // ranges of the triangles. The second's nodes follow the first's, their links offset.
        nodes_.emplace_back();
        Builder::Bounds first_bounds, second_bounds;
        const std::uint32_t middle = builder.split(0, count, nodes_[0], all, first_bounds, second_bounds);
        std::vector<Node> second_nodes;
        second_nodes.reserve(n / kLeafSize + 1);
        std::future<void> second = std::async(std::launch::async, [&] { builder.build(middle, count, second_nodes, second_bounds); });
        builder.build(0, middle, nodes_, first_bounds);
        second.get();
        const std::uint32_t offset = std::uint32_t(nodes_.size());
        for (Node node : second_nodes) {
            if (node.count == 0) node.first += offset;
            nodes_.push_back(node);
        }
        nodes_[0].first = offset, nodes_[0].count = 0;
    }
    triangles_.resize(n);
    slot_.resize(n);
    parallelFor(n, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            const std::uint32_t i = builder.refs[k].index();
            slot_[i] = std::uint32_t(k);
            makeAt(triangles_, k, item(triangles[i], int(i)));
        }
    }, 8192);
    // A query point rounded to floats moves by up to half a unit in the last place of its
    // largest coordinate: the boxes are padded by eight such units of the root box's, so that a
    // search never skips a box it should open (far away, the slack in comparing distances
    // covers it).
    const glm::dvec3 extent = glm::max(glm::abs(nodes_[0].min), glm::abs(nodes_[0].max));
    const float largest = float(std::max({extent.x, extent.y, extent.z}));
    query_padding_ = 8.0f * (std::nextafter(largest, std::numeric_limits<float>::infinity()) - largest);
    wide_.reserve(nodes_.size() / 3 + 1);
    buildWide(0);
    fitWideBoxes();
}

std::uint32_t TriangleBvh::buildWide(std::uint32_t binary) {
    const std::uint32_t index = std::uint32_t(wide_.size());
    wide_.emplace_back();
    std::array<std::uint32_t, 4> slots{};
    int used = 0;
    if (nodes_[binary].count > 0) {
        slots[used++] = binary;  // a tree of one leaf
    } else {
        slots[used++] = binary + 1, slots[used++] = nodes_[binary].first;
    }
    // While a slot is free, the inner child with the largest box gives way to its two children.
    while (used < 4) {
        int widest = -1;
        double widest_area = -1.0;
        for (int k = 0; k < used; ++k) {
            const Node& node = nodes_[slots[std::size_t(k)]];
            if (node.count > 0) continue;
            const glm::dvec3 d = node.max - node.min;
            const double area = d.x * d.y + d.y * d.z + d.z * d.x;
            if (area > widest_area) widest_area = area, widest = k;
        }
        if (widest < 0) break;
        const std::uint32_t opened = slots[std::size_t(widest)];
        slots[std::size_t(widest)] = opened + 1;
        slots[std::size_t(used++)] = nodes_[opened].first;
    }
    std::array<std::uint32_t, 4> child{}, count{}, source{};
    for (std::size_t k = 0; k < 4; ++k) {
        source[k] = k < std::size_t(used) ? slots[k] : kEmptySlot;
        if (source[k] == kEmptySlot) continue;
        const Node& node = nodes_[slots[k]];
        if (node.count > 0) child[k] = node.first, count[k] = node.count;
        else child[k] = buildWide(slots[k]);
    }
    WideNode& wide = wide_[index];  // only now: the recursion grows wide_
    for (std::size_t k = 0; k < 4; ++k) wide.child[k] = child[k], wide.count[k] = count[k], wide.source[k] = source[k];
    return index;
}

void TriangleBvh::fitWideBoxes() {
    const float inf = std::numeric_limits<float>::infinity();
    // Each binary node's triangles, a range of triangles_ (the build laid them out depth
    // first), and the sum of their normals weighted by their areas, from the
    // leaves up.
    struct Span {
        std::uint32_t begin = 0, end = 0;
        glm::dvec3 weighted_normal{0.0};
        double area = 0.0;
    };
    std::vector<Span> spans(nodes_.size());
    for (std::size_t k = nodes_.size(); k-- > 0;) {
        const Node& node = nodes_[k];
        Span& span = spans[k];
        if (node.count > 0) {
            span.begin = node.first, span.end = node.first + node.count;
            for (std::uint32_t i = span.begin; i < span.end; ++i) {
                const Triangle& t = triangles_[i].corners;
                const glm::dvec3 cross = glm::cross(t[1] - t[0], t[2] - t[0]);
                span.weighted_normal += cross, span.area += glm::length(cross);
            }
        } else {
            const Span &first = spans[k + 1], &second = spans[node.first];
            span = {first.begin, second.end, first.weighted_normal + second.weighted_normal, first.area + second.area};
        }
    }
    // The planes are padded like the boxes, for the arithmetic of their heights (the search
    // allows for its own, in floats).
    const double slab_padding = double(query_padding_);
    auto fit = [&](WideNode& wide, std::size_t k) {
        // An empty slot's box lies infinitely far from every point.
        glm::vec3 min(inf), max(-inf);
        if (wide.source[k] != kEmptySlot) {
            min = roundedDown(nodes_[wide.source[k]].min, query_padding_);
            max = roundedUp(nodes_[wide.source[k]].max, query_padding_);
        }
        wide.min_x[k] = min.x, wide.min_y[k] = min.y, wide.min_z[k] = min.z;
        wide.max_x[k] = max.x, wide.max_y[k] = max.y, wide.max_z[k] = max.z;
        glm::vec3 normal(0.0f);
        if (wide.source[k] != kEmptySlot) {
            const Span& span = spans[wide.source[k]];
            // The mean normal where the triangles agree on one (their summed normal more than
            // half their area).
            if (glm::length(span.weighted_normal) > 0.5 * span.area) normal = glm::vec3(glm::normalize(span.weighted_normal));
        }
        wide.normal_x[k] = normal.x, wide.normal_y[k] = normal.y, wide.normal_z[k] = normal.z;
        if (normal == glm::vec3(0.0f)) {  // no slab
            wide.plane_low[k] = -inf, wide.plane_high[k] = inf;
            return;
        }
        const Span& span = spans[wide.source[k]];
        const glm::dvec3 across(normal);
        double low = std::numeric_limits<double>::infinity(), high = -low;
        for (std::uint32_t i = span.begin; i < span.end; ++i)
            for (const glm::dvec3& corner : triangles_[i].corners) {
                const double height = glm::dot(across, corner);
                low = std::min(low, height), high = std::max(high, height);
            }
        wide.plane_low[k] = roundedDown(glm::dvec3(low - slab_padding), 0.0f).x;
        wide.plane_high[k] = roundedUp(glm::dvec3(high + slab_padding), 0.0f).x;
    };
    // The slots' triangles are measured at every level but the top ones (whose triangles face
    // every way): a few passes over the corners, on all cores.
    parallelFor(wide_.size(), [&](std::size_t first, std::size_t last) {
        for (std::size_t w = first; w < last; ++w)
            for (std::size_t k = 0; k < 4; ++k) fit(wide_[w], k);
    }, 256);
}

TriangleBvh::Item TriangleBvh::item(const Triangle& corners, int original) {
    const glm::dvec3 cross = glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
    const double length = glm::length(cross);
    return {corners, length > 0.0 ? cross / length : glm::dvec3(0.0), original};
}

namespace {
// The queries' filters: every triangle, or all but those flagged.
struct SkipNone {
    bool operator()(int) const { return false; }
};
struct SkipFlagged {
    const std::vector<char>& flagged;
    bool operator()(int original) const { return flagged[std::size_t(original)] != 0; }
};
}  // namespace

TriangleBvh::Closest TriangleBvh::closest(const glm::dvec3& p, double bound2, double tolerance) const {
    return closest(p, bound2, tolerance, SkipNone{});
}

TriangleBvh::Closest TriangleBvh::closest(const glm::dvec3& p, double bound2, const std::vector<char>& skipped, double tolerance) const {
    return closest(p, bound2, tolerance, SkipFlagged{skipped});
}

std::optional<double> TriangleBvh::firstHit(const glm::dvec3& origin, const glm::dvec3& direction, double farthest) const {
    return firstHit(origin, direction, farthest, SkipNone{});
}

std::optional<TriangleBvh::Hit> TriangleBvh::firstHitTriangle(const glm::dvec3& origin, const glm::dvec3& direction,
                                                              double farthest) const {
    int triangle = -1;
    const std::optional<double> distance = firstHit(origin, direction, farthest, SkipNone{}, &triangle);
    if (!distance) return std::nullopt;
    return Hit{*distance, triangle};
}

std::optional<double> TriangleBvh::firstHit(const glm::dvec3& origin, const glm::dvec3& direction, double farthest,
                                            const std::vector<char>& skipped) const {
    return firstHit(origin, direction, farthest, SkipFlagged{skipped});
}

int TriangleBvh::signedCrossings(const glm::dvec3& origin, const glm::dvec3& direction) const {
    return signedCrossings(origin, direction, SkipNone{});
}

int TriangleBvh::signedCrossings(const glm::dvec3& origin, const glm::dvec3& direction, const std::vector<char>& skipped) const {
    return signedCrossings(origin, direction, SkipFlagged{skipped});
}

template <class Skip>
TriangleBvh::Closest TriangleBvh::closest(const glm::dvec3& p, double bound2, double tolerance, const Skip& skip) const {
    Closest best;
    best.squared_distance = bound2;
    if (wide_.empty()) return best;
    // What is sought lies nearer than sqrt(`within`): the bound until a triangle is found, then
    // (1 - tolerance) times the best distance so far.
    const double shrink = (1.0 - tolerance) * (1.0 - tolerance);
    double within = bound2;
    // The squared distances from the query point to a node's four slots, side by side: to each
    // box, or to its slab where that is farther. In floats, they may come out a little short,
    // never long: the boxes are padded for the point's rounding, the heights across a slab are
    // taken short by their rounding's bound, and the slack of kShortBy covers the arithmetic's.
    constexpr double kShortBy = 1.0 - 1e-6;
    const glm::vec3 q(p);
    // The point's height across a slab, measured in floats from the point rounded to floats, is
    // off by less than 2^-22 of the sum of its coordinates' magnitudes (the rounding of the point,
    // then of three products and two sums): the height is taken that much less.
    const float slab_slack = std::ldexp(std::abs(q.x) + std::abs(q.y) + std::abs(q.z), -21);
    auto boxDistances = [&q, slab_slack](const WideNode& node, float out[4]) {
#if defined(__SSE__)
        const __m128 zero = _mm_setzero_ps();
        auto along = [&](const float* min, const float* max, float c) {
            const __m128 at = _mm_set1_ps(c);
            const __m128 d = _mm_max_ps(_mm_max_ps(_mm_sub_ps(_mm_load_ps(min), at), _mm_sub_ps(at, _mm_load_ps(max))), zero);
            return _mm_mul_ps(d, d);
        };
        const __m128 to_box =
            _mm_add_ps(_mm_add_ps(along(node.min_x, node.max_x, q.x), along(node.min_y, node.max_y, q.y)), along(node.min_z, node.max_z, q.z));
        const __m128 height = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_load_ps(node.normal_x), _mm_set1_ps(q.x)),
                                                    _mm_mul_ps(_mm_load_ps(node.normal_y), _mm_set1_ps(q.y))),
                                         _mm_mul_ps(_mm_load_ps(node.normal_z), _mm_set1_ps(q.z)));
        const __m128 beyond = _mm_max_ps(
            _mm_sub_ps(_mm_max_ps(_mm_sub_ps(_mm_load_ps(node.plane_low), height), _mm_sub_ps(height, _mm_load_ps(node.plane_high))),
                       _mm_set1_ps(slab_slack)),
            zero);
        _mm_storeu_ps(out, _mm_max_ps(to_box, _mm_mul_ps(beyond, beyond)));
#else
        for (int k = 0; k < 4; ++k) {
            const float dx = std::max({node.min_x[k] - q.x, q.x - node.max_x[k], 0.0f});
            const float dy = std::max({node.min_y[k] - q.y, q.y - node.max_y[k], 0.0f});
            const float dz = std::max({node.min_z[k] - q.z, q.z - node.max_z[k], 0.0f});
            const float height = node.normal_x[k] * q.x + node.normal_y[k] * q.y + node.normal_z[k] * q.z;
            const float beyond = std::max(std::max(node.plane_low[k] - height, height - node.plane_high[k]) - slab_slack, 0.0f);
            out[k] = std::max(dx * dx + dy * dy + dz * dz, beyond * beyond);
        }
#endif
    };
    // Each node on the stack with its box's distance, found when its parent was opened: a node
    // is dropped when it is popped if the best distance has come below it since. A node pushes
    // at most three more than it pops.
    struct Pending {
        std::uint32_t node;
        double squared_distance;
    };
    Pending stack[3 * 64 + 1];
    int top = 0;
    stack[top++] = {0, 0.0};
    while (top > 0) {
        const Pending pending = stack[--top];
        if (pending.squared_distance >= within) continue;
        const WideNode& node = wide_[pending.node];
        alignas(16) float box[4];
        boxDistances(node, box);
        // The slots within the bound, nearest first.
        SlotsNearestFirst near;
        for (int k = 0; k < 4; ++k)
            if (const double d = double(box[k]) * kShortBy; d < within) near.add(k, d);
        // Inner children onto the stack, the nearest on top; leaves searched at once, nearest first.
        for (int j = near.size - 1; j >= 0; --j)
            if (node.count[near.slot[j]] == 0) stack[top++] = {node.child[near.slot[j]], near.key[j]};
        for (int j = 0; j < near.size; ++j) {
            const int k = near.slot[j];
            if (node.count[k] == 0 || near.key[j] >= within) continue;
            for (std::uint32_t i = node.child[k]; i < node.child[k] + node.count[k]; ++i) {
                if (skip(triangles_[i].original)) continue;
                const Triangle& t = triangles_[i].corners;
                const double to_plane = glm::dot(p - t[0], triangles_[i].normal);
                if (to_plane * to_plane >= within) continue;
                const glm::dvec3 c = closestPointOnTriangle(p, t[0], t[1], t[2]);
                const double d2 = glm::dot(c - p, c - p);
                if (d2 < best.squared_distance) best = {c, d2, triangles_[i].original}, within = d2 * shrink;
            }
        }
    }
    return best;
}

namespace {
struct RayHit {
    double distance;  // along the ray (negative: behind its origin)
    bool leaving;     // through the triangle's front (its corners counter-clockwise seen from there)
};

// Where the ray meets the triangle's plane inside it (Möller-Trumbore); nullopt if it runs along
// the plane or passes beside the triangle.
std::optional<RayHit> rayMeets(const TriangleBvh::Triangle& t, const glm::dvec3& origin, const glm::dvec3& direction) {
    const glm::dvec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
    const glm::dvec3 p = glm::cross(direction, e2);
    // dot(e1, direction x e2) = -dot(direction, e1 x e2): negative where the ray leaves through
    // the front.
    const double determinant = glm::dot(e1, p);
    if (std::abs(determinant) < 1e-300) return std::nullopt;
    const glm::dvec3 s = origin - t[0];
    const double u = glm::dot(s, p) / determinant;
    if (u < 0.0 || u > 1.0) return std::nullopt;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(direction, q) / determinant;
    if (v < 0.0 || u + v > 1.0) return std::nullopt;
    return RayHit{glm::dot(e2, q) / determinant, determinant < 0.0};
}
}  // namespace

template <class Skip>
std::optional<double> TriangleBvh::firstHit(const glm::dvec3& origin, const glm::dvec3& direction, double farthest,
                                            const Skip& skip, int* hit_triangle) const {
    if (wide_.empty()) return std::nullopt;
    // The slabs of a node's four boxes side by side, in floats. An axis the ray runs across gets
    // a step too small to matter rather than an infinite one (whose product with zero is no
    // number). The boxes are padded for the origin's rounding; a slack of a few units in the
    // last place covers the arithmetic's, so that a box the ray meets is never missed.
    const glm::vec3 o(origin);
    glm::vec3 inverse;
    for (int a = 0; a < 3; ++a) {
        float d = float(direction[a]);
        if (std::abs(d) < 1e-12f) d = std::copysign(1e-12f, d);
        inverse[a] = 1.0f / d;
    }
    auto slabs = [&](const WideNode& node, float enter[4], float leave[4]) {
#if defined(__SSE__)
        __m128 near = _mm_setzero_ps(), far = _mm_set1_ps(std::numeric_limits<float>::infinity());
        auto along = [&](const float* min, const float* max, float from, float step) {
            const __m128 at = _mm_set1_ps(from), by = _mm_set1_ps(step);
            const __m128 t0 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(min), at), by), t1 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(max), at), by);
            near = _mm_max_ps(near, _mm_min_ps(t0, t1)), far = _mm_min_ps(far, _mm_max_ps(t0, t1));
        };
        along(node.min_x, node.max_x, o.x, inverse.x);
        along(node.min_y, node.max_y, o.y, inverse.y);
        along(node.min_z, node.max_z, o.z, inverse.z);
        _mm_storeu_ps(enter, near), _mm_storeu_ps(leave, far);
#else
        for (int k = 0; k < 4; ++k) {
            const float min[3] = {node.min_x[k], node.min_y[k], node.min_z[k]}, max[3] = {node.max_x[k], node.max_y[k], node.max_z[k]};
            enter[k] = 0.0f, leave[k] = std::numeric_limits<float>::infinity();
            for (int a = 0; a < 3; ++a) {
                const float t0 = (min[a] - o[a]) * inverse[a], t1 = (max[a] - o[a]) * inverse[a];
                enter[k] = std::max(enter[k], std::min(t0, t1)), leave[k] = std::min(leave[k], std::max(t0, t1));
            }
        }
#endif
    };
    const double slack = 2.0 * double(query_padding_);
    double best = farthest;
    bool found = false;
    // Each node on the stack with where the ray enters its box, found when its parent was opened.
    struct Pending {
        std::uint32_t node;
        double enter;
    };
    Pending stack[3 * 64 + 1];
    int top = 0;
    stack[top++] = {0, 0.0};
    while (top > 0) {
        const Pending pending = stack[--top];
        if (pending.enter > best) continue;
        const WideNode& node = wide_[pending.node];
        alignas(16) float enter_at[4], leave_at[4];
        slabs(node, enter_at, leave_at);
        // The boxes the ray meets before the best hit so far, nearest first.
        SlotsNearestFirst met;
        for (int k = 0; k < 4; ++k) {
            if (node.source[k] == kEmptySlot) continue;
            const double e = double(enter_at[k]), l = double(leave_at[k]);
            const double margin = slack + 1e-6 * (std::abs(e) + std::abs(l));
            if (e <= l + margin && e - margin <= best) met.add(k, std::max(0.0, e - margin));
        }
        for (int j = met.size - 1; j >= 0; --j)
            if (node.count[met.slot[j]] == 0) stack[top++] = {node.child[met.slot[j]], met.key[j]};
        for (int j = 0; j < met.size; ++j) {
            const int k = met.slot[j];
            if (node.count[k] == 0 || met.key[j] > best) continue;
            for (std::uint32_t i = node.child[k]; i < node.child[k] + node.count[k]; ++i)
                if (skip(triangles_[i].original)) continue;
                else if (const std::optional<RayHit> hit = rayMeets(triangles_[i].corners, origin, direction);
                         hit && hit->distance >= 0.0 && hit->distance <= best) {
                    best = hit->distance, found = true;
                    if (hit_triangle) *hit_triangle = triangles_[i].original;
                }
        }
    }
    if (!found) return std::nullopt;
    return best;
}

template <class Skip>
int TriangleBvh::signedCrossings(const glm::dvec3& origin, const glm::dvec3& direction, const Skip& skip) const {
    if (nodes_.empty()) return 0;
    const glm::dvec3 inverse = 1.0 / direction;
    auto meets = [&](const Node& node) {
        const glm::dvec3 t0 = (node.min - origin) * inverse, t1 = (node.max - origin) * inverse;
        const glm::dvec3 near = glm::min(t0, t1), far = glm::max(t0, t1);
        return std::max({near.x, near.y, near.z, 0.0}) <= std::min({far.x, far.y, far.z});
    };
    int crossings = 0;
    std::uint32_t stack[64];
    int top = 0;
    if (meets(nodes_[0])) stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        const Node& node = nodes_[index];
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                if (skip(triangles_[i].original)) continue;
                else if (const std::optional<RayHit> hit = rayMeets(triangles_[i].corners, origin, direction); hit && hit->distance > 0.0)
                    crossings += hit->leaving ? 1 : -1;
            continue;
        }
        const std::uint32_t first = index + 1, second = node.first;
        if (meets(nodes_[first])) stack[top++] = first;
        if (meets(nodes_[second])) stack[top++] = second;
    }
    return crossings;
}

}  // namespace opal

#include "opal/mesh/TriangleBvh.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace opal {

namespace {
constexpr std::uint32_t kLeafSize = 4;

// The squared distance from p to the box (0 inside it).
double squaredDistanceToBox(const glm::dvec3& p, const glm::dvec3& min, const glm::dvec3& max) {
    const glm::dvec3 outside = glm::max(glm::max(min - p, p - max), glm::dvec3(0.0));
    return glm::dot(outside, outside);
}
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

TriangleBvh::TriangleBvh(std::vector<Triangle> triangles) {
    triangles_.reserve(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) triangles_.push_back({triangles[i], int(i)});
    if (triangles_.empty()) return;
    nodes_.reserve(2 * triangles_.size() / kLeafSize + 1);
    build(0, std::uint32_t(triangles_.size()));
}

std::uint32_t TriangleBvh::build(std::uint32_t begin, std::uint32_t end) {
    const std::uint32_t index = std::uint32_t(nodes_.size());
    nodes_.push_back({});
    glm::dvec3 min(std::numeric_limits<double>::infinity()), max(-std::numeric_limits<double>::infinity());
    glm::dvec3 centre_min = min, centre_max = max;
    for (std::uint32_t i = begin; i < end; ++i) {
        const Triangle& t = triangles_[i].corners;
        for (const glm::dvec3& corner : t) min = glm::min(min, corner), max = glm::max(max, corner);
        const glm::dvec3 centre = (t[0] + t[1] + t[2]) / 3.0;
        centre_min = glm::min(centre_min, centre), centre_max = glm::max(centre_max, centre);
    }
    nodes_[index].min = min, nodes_[index].max = max;
    if (end - begin <= kLeafSize) {
        nodes_[index].first = begin, nodes_[index].count = end - begin;
        return index;
    }
    const glm::dvec3 extent = centre_max - centre_min;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
    const std::uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(triangles_.begin() + begin, triangles_.begin() + middle, triangles_.begin() + end,
                     [axis](const Item& a, const Item& b) {
                         return a.corners[0][axis] + a.corners[1][axis] + a.corners[2][axis] <
                                b.corners[0][axis] + b.corners[1][axis] + b.corners[2][axis];
                     });
    build(begin, middle);  // the first child follows its parent
    const std::uint32_t second = build(middle, end);
    nodes_[index].first = second, nodes_[index].count = 0;
    return index;
}

TriangleBvh::Closest TriangleBvh::closest(const glm::dvec3& p, double bound2) const {
    Closest best;
    best.squared_distance = bound2;
    if (nodes_.empty()) return best;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        if (squaredDistanceToBox(p, node.min, node.max) >= best.squared_distance) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const Triangle& t = triangles_[i].corners;
                const glm::dvec3 q = closestPointOnTriangle(p, t[0], t[1], t[2]);
                const double d2 = glm::dot(q - p, q - p);
                if (d2 < best.squared_distance) best = {q, d2, triangles_[i].original};
            }
            continue;
        }
        const std::uint32_t first = std::uint32_t(&node - nodes_.data()) + 1, second = node.first;
        const double d_first = squaredDistanceToBox(p, nodes_[first].min, nodes_[first].max);
        const double d_second = squaredDistanceToBox(p, nodes_[second].min, nodes_[second].max);
        // The nearer child last on the stack, so that it is searched first.
        if (d_first <= d_second) {
            if (d_second < best.squared_distance) stack[top++] = second;
            if (d_first < best.squared_distance) stack[top++] = first;
        } else {
            if (d_first < best.squared_distance) stack[top++] = first;
            if (d_second < best.squared_distance) stack[top++] = second;
        }
    }
    return best;
}

std::optional<double> TriangleBvh::firstHit(const glm::dvec3& origin, const glm::dvec3& direction, double farthest) const {
    if (nodes_.empty()) return std::nullopt;
    const glm::dvec3 inverse = 1.0 / direction;  // infinite along an axis the ray runs across
    // The distances along the ray at which it enters and leaves the box (enter > leave: a miss).
    auto entry = [&](const Node& node, double& enter) {
        const glm::dvec3 t0 = (node.min - origin) * inverse, t1 = (node.max - origin) * inverse;
        const glm::dvec3 near = glm::min(t0, t1), far = glm::max(t0, t1);
        enter = std::max({near.x, near.y, near.z, 0.0});
        const double leave = std::min({far.x, far.y, far.z});
        return enter <= leave;
    };
    double best = farthest;
    bool found = false;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        double enter = 0.0;
        if (!entry(node, enter) || enter > best) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const Triangle& t = triangles_[i].corners;
                const glm::dvec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
                const glm::dvec3 p = glm::cross(direction, e2);
                const double determinant = glm::dot(e1, p);
                if (std::abs(determinant) < 1e-300) continue;
                const glm::dvec3 s = origin - t[0];
                const double u = glm::dot(s, p) / determinant;
                if (u < 0.0 || u > 1.0) continue;
                const glm::dvec3 q = glm::cross(s, e1);
                const double v = glm::dot(direction, q) / determinant;
                if (v < 0.0 || u + v > 1.0) continue;
                const double distance = glm::dot(e2, q) / determinant;
                if (distance >= 0.0 && distance <= best) best = distance, found = true;
            }
            continue;
        }
        const std::uint32_t first = std::uint32_t(&node - nodes_.data()) + 1, second = node.first;
        double enter_first = 0.0, enter_second = 0.0;
        const bool hits_first = entry(nodes_[first], enter_first), hits_second = entry(nodes_[second], enter_second);
        // The nearer child last on the stack, so that it is searched first.
        if (enter_first <= enter_second) {
            if (hits_second) stack[top++] = second;
            if (hits_first) stack[top++] = first;
        } else {
            if (hits_first) stack[top++] = first;
            if (hits_second) stack[top++] = second;
        }
    }
    if (!found) return std::nullopt;
    return best;
}

}  // namespace opal

#include "EditReach.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>

namespace opal::dentine {

EditReach::EditReach(const std::vector<glm::dvec3>& seeds, double distance, const glm::dvec3& box_min,
                     const glm::dvec3& box_max)
    : cell_(std::max(distance / 6.0, 1e-9)) {
    // The grid covers the seeds and the distance around them (within the box): nothing beyond
    // is reached, and a local edit's grid stays small however large the tooth.
    glm::dvec3 low = box_max, high = box_min;
    for (const glm::dvec3& seed : seeds) low = glm::min(low, seed), high = glm::max(high, seed);
    low = glm::max(low - glm::dvec3(distance), box_min), high = glm::min(high + glm::dvec3(distance), box_max);
    if (seeds.empty()) low = high = box_min;
    origin_ = low - glm::dvec3(cell_);
    for (int a = 0; a < 3; ++a) size_[a] = std::max(1, int(std::ceil((high[a] - origin_[a]) / cell_)) + 2);
    end_ = origin_ + glm::dvec3(size_[0], size_[1], size_[2]) * cell_;
    reached_.assign(std::size_t(size_[0]) * size_[1] * size_[2], 0);
    std::vector<char> seeded(reached_.size(), 0);
    auto index = [&](int x, int y, int z) { return (std::size_t(z) * size_[1] + y) * size_[0] + x; };
    for (const glm::dvec3& seed : seeds) {
        const auto c = cellOf(seed);
        seeded[index(c[0], c[1], c[2])] = 1;
    }
    // A point within `distance` of a seed lies in a cell whose centre is within distance plus a
    // cell's diagonal of the seed's cell's centre: 6 + √3 cells.
    const double radius = 6.0 + std::sqrt(3.0);
    const int k = int(std::ceil(radius));
    for (int z = 0; z < size_[2]; ++z)
        for (int y = 0; y < size_[1]; ++y)
            for (int x = 0; x < size_[0]; ++x) {
                if (!seeded[index(x, y, z)]) continue;
                // The ball as runs along x, one per (y, z).
                for (int dz = -k; dz <= k; ++dz)
                    for (int dy = -k; dy <= k; ++dy) {
                        const double left = radius * radius - double(dy * dy + dz * dz);
                        const int cy = y + dy, cz = z + dz;
                        if (left < 0.0 || cy < 0 || cz < 0 || cy >= size_[1] || cz >= size_[2]) continue;
                        const int half = int(std::floor(std::sqrt(left)));
                        const int from = std::max(0, x - half), to = std::min(size_[0] - 1, x + half);
                        if (from <= to) std::fill_n(reached_.begin() + std::ptrdiff_t(index(from, cy, cz)), to - from + 1, char(1));
                    }
            }
}

std::array<int, 3> EditReach::cellOf(const glm::dvec3& p) const {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(std::floor((p[a] - origin_[a]) / cell_)), 0, size_[a] - 1);
    return c;
}

bool EditReach::reaches(const glm::dvec3& p) const {
    for (int a = 0; a < 3; ++a)
        if (p[a] < origin_[a] || p[a] >= end_[a]) return false;
    const auto c = cellOf(p);
    return reached_[(std::size_t(c[2]) * size_[1] + c[1]) * size_[0] + c[0]] != 0;
}

}  // namespace opal::dentine

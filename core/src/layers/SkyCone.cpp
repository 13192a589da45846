#include "opal/layers/SkyCone.h"

#include "opal/util/ParallelFor.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace opal::layers {

std::vector<SkyCone> skyCones(const TriangleBvh& surface, const std::vector<glm::vec3>& positions,
                              const std::vector<glm::vec3>& normals, int rays) {
    std::vector<SkyCone> cones(positions.size());
    // The golden angle: successive directions of the spiral as far apart in azimuth as can be.
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    parallelFor(positions.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const glm::dvec3 n(normals[i]);
            const double length = glm::length(n);
            if (!(length > 0.0)) continue;
            const glm::dvec3 z = n / length;
            const glm::dvec3 x = glm::normalize(glm::cross(z, std::abs(z.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
            const glm::dvec3 y = glm::cross(z, x);
            // Off the surface by a micrometre, so that the triangles round the point are not met.
            const glm::dvec3 origin = glm::dvec3(positions[i]) + 1e-3 * z;
            const double turn = 2.0 * std::numbers::pi * std::fmod(double(i) * 0.6180339887498949, 1.0);
            glm::dvec3 open_sum(0.0);
            int open = 0;
            for (int k = 0; k < rays; ++k) {
                // Equal solid angles: cos theta evenly spaced over (0, 1].
                const double cos_theta = 1.0 - (k + 0.5) / rays, sin_theta = std::sqrt(1.0 - cos_theta * cos_theta);
                const double phi = turn + golden * k;
                const glm::dvec3 d = sin_theta * (std::cos(phi) * x + std::sin(phi) * y) + cos_theta * z;
                if (surface.firstHit(origin, d)) continue;
                open_sum += d;
                ++open;
            }
            const double sum_length = glm::length(open_sum);
            cones[i].axis = open > 0 && sum_length > 0.0 ? glm::vec3(open_sum / sum_length) : glm::vec3(z);
            cones[i].openness = float(open) / float(rays);
        }
    }, 64);
    return cones;
}

}  // namespace opal::layers

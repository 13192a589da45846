#pragma once
// The steps every Monte Carlo walk of light through the tooth's layers takes, whatever the
// shape it walks: the slab and the ball (LayeredSlab.cpp) and the tooth's own surfaces
// (SurfaceTransport.cpp). Private to the optics.

#include "opal/optics/LayeredSlab.h"
#include "opal/optics/PhaseFunction.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>

namespace opal::optics::walk_steps {

// splitmix64 seeded per path (seed, path index): every shape walks its paths from the same
// random numbers, so a table of shapes, or the points of one surface, vary smoothly.
class PathRandom {
public:
    PathRandom(std::uint64_t seed, std::uint64_t path) : state_(seed * 0x9E3779B97F4A7C15ull ^ (path + 0x632BE59BD9B4E019ull)) {
        next();
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

private:
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    std::uint64_t state_;
};

// A medium as the walk sees it: its extinction, single-scattering albedo, phase function and index.
struct Medium {
    double sigma_t = 0.0, albedo = 0.0, g = 0.0, eta = 1.0;
};

// The medium of coefficients sigma_a, sigma_s and asymmetry g, walked through the similarity
// relation at `similar_g` where g is above it (negative: never): sigma_s* = sigma_s (1 - g) / (1 - g*).
inline Medium medium(double sigma_a, double sigma_s, double g, double eta, double similar_g) {
    if (similar_g >= 0.0 && g > similar_g) {
        sigma_s *= (1.0 - g) / (1.0 - similar_g);
        g = similar_g;
    }
    const double sigma_t = sigma_a + sigma_s;
    return Medium{sigma_t, sigma_t > 0.0 ? sigma_s / sigma_t : 0.0, g, eta};
}

// The distance to the next scattering event (infinite in a clear medium).
inline double freePath(const Medium& m, PathRandom& random) {
    return m.sigma_t > 0.0 ? -std::log(1.0 - random.uniform()) / m.sigma_t : std::numeric_limits<double>::infinity();
}

// Russian roulette once little of a path's weight is left: unbiased, and it ends the long walks
// in dentine. False where the path ends.
inline bool survivesRoulette(double& weight, PathRandom& random) {
    if (weight >= 1e-3) return true;
    if (random.uniform() >= 0.1) return false;
    weight *= 10.0;
    return true;
}

// A new direction at angle acos(cos_theta) from `d`, turned by phi about it.
inline glm::dvec3 turn(const glm::dvec3& d, double cos_theta, double phi) {
    const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
    const glm::dvec3 helper = std::abs(d.z) < 0.9 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(1.0, 0.0, 0.0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, d));
    const glm::dvec3 v = glm::cross(d, u);
    return glm::normalize(sin_theta * (std::cos(phi) * u + std::sin(phi) * v) + cos_theta * d);
}

// Scattering in a medium: the new direction from its phase function.
inline glm::dvec3 scatter(const Medium& m, const glm::dvec3& d, PathRandom& random) {
    const double cos_theta = sampleHenyeyGreensteinCosine(m.g, random.uniform());
    return turn(d, cos_theta, 2.0 * std::numbers::pi * random.uniform());
}

// The cosine outside of light leaving the enamel at cos_inside (a coat of no thickness bends
// nothing: Snell's invariant carries through it), or nothing at total internal reflection.
inline std::optional<double> outsideCosine(const SlabChannel& o, double cos_inside) {
    const double sin_outside = o.enamel_eta * std::sqrt(std::max(0.0, 1.0 - cos_inside * cos_inside));
    if (sin_outside >= 1.0) return std::nullopt;
    return std::sqrt(1.0 - sin_outside * sin_outside);
}

// A direction of uniform diffuse light entering the front face (normal +z, the light going to
// +z inside), and the share of its flux that crosses the face.
inline glm::dvec3 enteringDirection(const SlabChannel& o, PathRandom& random, double& crossing) {
    const double cos_outside = std::sqrt(random.uniform());
    const double phi = 2.0 * std::numbers::pi * random.uniform();
    crossing = frontFaceTransmittance(o, cos_outside);
    const double sin_inside = std::sqrt(std::max(0.0, 1.0 - cos_outside * cos_outside)) / o.enamel_eta;
    return {sin_inside * std::cos(phi), sin_inside * std::sin(phi), std::sqrt(1.0 - sin_inside * sin_inside)};
}

}  // namespace opal::optics::walk_steps

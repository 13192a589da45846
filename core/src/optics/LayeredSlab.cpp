#include "opal/optics/LayeredSlab.h"

#include "opal/optics/Fresnel.h"
#include "opal/optics/PhaseFunction.h"
#include "WalkSteps.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace opal::optics {

namespace {

using walk_steps::enteringDirection;
using walk_steps::freePath;
using walk_steps::outsideCosine;
using walk_steps::PathRandom;
using walk_steps::survivesRoulette;
using walk_steps::turn;

struct Layer : walk_steps::Medium {
    double top = 0.0, bottom = 0.0;  // z from the front face, top < bottom
    bool dentine = false;
};

// The slab's layers from the front: enamel, dentine, enamel; without dentine one enamel layer
// of twice the thickness (a junction with nothing behind it would reflect light for nothing).
std::vector<Layer> slabLayers(const SlabChannel& o, double enamel_mm, double dentine_mm, const SlabWalkSettings& settings) {
    auto layer = [&](double top, double bottom, double sigma_a, double sigma_s, double g, double eta, bool dentine) {
        Layer l;
        static_cast<walk_steps::Medium&>(l) =
            walk_steps::medium(sigma_a, sigma_s, g, eta, dentine ? settings.dentine_similarity_g : settings.enamel_similarity_g);
        l.top = top, l.bottom = bottom, l.dentine = dentine;
        return l;
    };
    if (dentine_mm <= 0.0)
        return {layer(0.0, 2.0 * enamel_mm, o.enamel_sigma_a, o.enamel_sigma_s, o.enamel_g, o.enamel_eta, false)};
    return {layer(0.0, enamel_mm, o.enamel_sigma_a, o.enamel_sigma_s, o.enamel_g, o.enamel_eta, false),
            layer(enamel_mm, enamel_mm + dentine_mm, o.dentine_sigma_a, o.dentine_sigma_s, o.dentine_g, o.dentine_eta, true),
            layer(enamel_mm + dentine_mm, 2.0 * enamel_mm + dentine_mm, o.enamel_sigma_a, o.enamel_sigma_s, o.enamel_g,
                  o.enamel_eta, false)};
}

// One path from `position` along `direction` (inside the first layer, going in), carrying
// `weight`. At the outer faces the escaping share is tallied and the rest reflected (no
// sampling: the dominant noise of a layer lit through a dielectric); at the junction reflection
// or refraction is chosen at random.
template <class FrontExit>
void walk(const std::vector<Layer>& layers, const SlabChannel& o, glm::dvec3 position, glm::dvec3 direction, double weight,
          PathRandom& random, SlabResponse& tally, FrontExit&& on_front_exit) {
    std::size_t index = 0;
    bool visited_dentine = false;
    for (int events = 0; events < 100000 && weight > 0.0; ++events) {
        const Layer& layer = layers[index];
        const double free_path = freePath(layer, random);
        double to_boundary = std::numeric_limits<double>::infinity();
        if (direction.z > 0.0) to_boundary = (layer.bottom - position.z) / direction.z;
        else if (direction.z < 0.0) to_boundary = (layer.top - position.z) / direction.z;
        if (free_path < to_boundary) {
            position += free_path * direction;
            weight *= layer.albedo;
            const double cos_theta = sampleHenyeyGreensteinCosine(layer.g, random.uniform());
            direction = turn(direction, cos_theta, 2.0 * std::numbers::pi * random.uniform());
            if (!survivesRoulette(weight, random)) return;
            continue;
        }
        position += to_boundary * direction;
        const bool going_back = direction.z > 0.0;
        position.z = going_back ? layer.bottom : layer.top;
        const double cos_i = std::abs(direction.z);
        const bool outer = going_back ? index + 1 == layers.size() : index == 0;
        if (outer) {
            const std::optional<double> cos_outside = outsideCosine(o, cos_i);
            const double escaping = cos_outside ? weight * frontFaceTransmittance(o, *cos_outside) : 0.0;
            if (escaping > 0.0) {
                if (going_back) {
                    tally.transmitted += escaping;
                } else {
                    (visited_dentine ? tally.reflected_dentine : tally.reflected_enamel) += escaping;
                    on_front_exit(position, escaping);
                }
            }
            weight -= escaping;
            direction.z = -direction.z;
            continue;
        }
        const Layer& next = layers[going_back ? index + 1 : index - 1];
        const double reflectance = fresnelReflectance(cos_i, layer.eta, next.eta);
        if (random.uniform() < reflectance) {
            direction.z = -direction.z;
            continue;
        }
        const double ratio = layer.eta / next.eta;
        const double tx = direction.x * ratio, ty = direction.y * ratio;
        const double cos_t = std::sqrt(std::max(0.0, 1.0 - tx * tx - ty * ty));
        direction = glm::dvec3(tx, ty, going_back ? cos_t : -cos_t);
        index = going_back ? index + 1 : index - 1;
        visited_dentine = visited_dentine || next.dentine;
    }
}

}  // namespace

SlabChannel slabChannel(const Material& m, int c) {
    SlabChannel s;
    s.enamel_sigma_a = m.enamel.sigma_a[c];
    s.enamel_sigma_s = m.enamel.sigma_s[c];
    s.enamel_g = m.enamel.g;
    s.enamel_eta = m.enamel.eta;
    s.dentine_sigma_a = m.dentine.sigma_a[c];
    s.dentine_sigma_s = m.dentine.sigma_s[c];
    s.dentine_g = m.dentine.g;
    s.dentine_eta = m.dentine.eta;
    s.saliva = m.saliva;
    s.saliva_eta = m.saliva_eta;
    return s;
}

double frontFaceTransmittance(const SlabChannel& o, double cos_outside) {
    if (!o.saliva) return fresnelTransmittance(cos_outside, 1.0, o.enamel_eta);
    const double coat_reflectance = fresnelReflectance(cos_outside, 1.0, o.saliva_eta);
    const double cos_coat = refractedCosine(cos_outside, 1.0, o.saliva_eta);
    const double enamel_reflectance = fresnelReflectance(cos_coat, o.saliva_eta, o.enamel_eta);
    // Incoherent sum of the bounces inside a coat of no thickness.
    return (1.0 - coat_reflectance) * (1.0 - enamel_reflectance) / (1.0 - coat_reflectance * enamel_reflectance);
}

double frontFaceDiffuseTransmittance(const SlabChannel& o) {
    constexpr int steps = 512;
    double sum = 0.0;
    for (int i = 0; i < steps; ++i) {
        const double mu = (i + 0.5) / steps;
        sum += frontFaceTransmittance(o, mu) * mu;
    }
    return 2.0 * sum / steps;
}

SlabResponse simulateSlab(const SlabChannel& o, double enamel_mm, double dentine_mm, const SlabWalkSettings& settings) {
    const std::vector<Layer> layers = slabLayers(o, enamel_mm, dentine_mm, settings);
    SlabResponse tally;
    for (int p = 0; p < settings.paths; ++p) {
        PathRandom random(settings.seed, static_cast<std::uint64_t>(p));
        double crossing = 0.0;
        const glm::dvec3 direction = enteringDirection(o, random, crossing);
        walk(layers, o, glm::dvec3(0.0), direction, crossing, random, tally, [](const glm::dvec3&, double) {});
    }
    const double n = settings.paths;
    tally.reflected_enamel /= n;
    tally.reflected_dentine /= n;
    tally.transmitted /= n;
    return tally;
}

namespace {
// The nearest crossing ahead of p along unit d with the sphere of radius r about the origin.
std::optional<double> sphereCrossing(const glm::dvec3& p, const glm::dvec3& d, double r) {
    const double b = glm::dot(p, d), c = glm::dot(p, p) - r * r;
    const double discriminant = b * b - c;
    if (discriminant < 0.0) return std::nullopt;
    const double root = std::sqrt(discriminant);
    constexpr double epsilon = 1e-9;
    if (-b - root > epsilon) return -b - root;
    if (-b + root > epsilon) return -b + root;
    return std::nullopt;
}
}  // namespace

BallResponse simulateBall(const SlabChannel& o, double enamel_mm, double radius_mm, const SlabWalkSettings& settings) {
    const std::vector<Layer> layers = slabLayers(o, enamel_mm, 1.0, settings);  // [0] enamel, [1] dentine
    const Layer& enamel = layers[0];
    const Layer& dentine = layers[1];
    const double inner = radius_mm - enamel_mm;  // the dentine ball's radius (none where <= 0)
    BallResponse tally;
    const glm::dvec3 entry_normal(0.0, 0.0, 1.0);
    for (int path = 0; path < settings.paths; ++path) {
        PathRandom random(settings.seed, static_cast<std::uint64_t>(path));
        double weight = 0.0;
        glm::dvec3 d = enteringDirection(o, random, weight);
        d.z = -d.z;  // into the ball at its north pole
        glm::dvec3 p(0.0, 0.0, radius_mm);
        bool in_dentine = false, visited_dentine = false;
        for (int events = 0; events < 100000 && weight > 0.0; ++events) {
            const Layer& layer = in_dentine ? dentine : enamel;
            const double free_path = freePath(layer, random);
            // The surfaces ahead: from the dentine only its own; from the enamel the outer sphere
            // and the dentine's.
            double to_surface = std::numeric_limits<double>::infinity();
            bool outer_hit = false;
            if (in_dentine) {
                if (auto t = sphereCrossing(p, d, inner)) to_surface = *t;
            } else {
                if (auto t = sphereCrossing(p, d, radius_mm)) {
                    to_surface = *t;
                    outer_hit = true;
                }
                if (inner > 0.0)
                    if (auto t = sphereCrossing(p, d, inner); t && *t < to_surface) {
                        to_surface = *t;
                        outer_hit = false;
                    }
            }
            if (free_path < to_surface) {
                p += free_path * d;
                weight *= layer.albedo;
                d = turn(d, sampleHenyeyGreensteinCosine(layer.g, random.uniform()), 2.0 * std::numbers::pi * random.uniform());
                if (!survivesRoulette(weight, random)) break;
                continue;
            }
            p += to_surface * d;
            const glm::dvec3 n = glm::normalize(p);  // outward
            const double cos_i = std::abs(glm::dot(d, n));
            if (outer_hit) {
                p = n * radius_mm;
                const std::optional<double> cos_outside = outsideCosine(o, cos_i);
                const double escaping = cos_outside ? weight * frontFaceTransmittance(o, *cos_outside) : 0.0;
                if (escaping > 0.0) {
                    const double cos_psi = glm::dot(n, entry_normal);
                    BallPart& part = cos_psi < 0.0 ? tally.far : visited_dentine ? tally.near_dentine : tally.near_enamel;
                    part.share += escaping;
                    part.p1 += escaping * cos_psi;
                    part.p2 += escaping * (1.5 * cos_psi * cos_psi - 0.5);
                    part.exit_cosine += escaping * *cos_outside;
                }
                weight -= escaping;
                d = glm::normalize(glm::reflect(d, n));
                continue;
            }
            // The junction: reflect or refract at random.
            p = n * inner;
            const Layer& next = in_dentine ? enamel : dentine;
            if (random.uniform() < fresnelReflectance(cos_i, layer.eta, next.eta)) {
                d = glm::normalize(glm::reflect(d, n));
                continue;
            }
            const glm::dvec3 facing = glm::dot(d, n) < 0.0 ? n : -n;  // against the travel
            if (auto refracted = refract(d, facing, layer.eta, next.eta)) d = glm::normalize(*refracted);
            in_dentine = !in_dentine;
            visited_dentine = true;
        }
    }
    for (BallPart* part : {&tally.near_enamel, &tally.near_dentine, &tally.far}) {
        if (part->share > 0.0) {
            part->p1 /= part->share;
            part->p2 /= part->share;
            part->exit_cosine /= part->share;
        }
        part->share /= settings.paths;
    }
    return tally;
}

std::array<double, 3> frontFaceMoments(const SlabChannel& optics) {
    constexpr int steps = 2048;
    std::array<double, 3> m{};
    for (int i = 0; i < steps; ++i) {
        const double mu = (i + 0.5) / steps, t = frontFaceTransmittance(optics, mu) / steps;
        m[0] += t * mu, m[1] += t * mu * mu, m[2] += t * mu * mu * mu;
    }
    return m;
}

ExitSpread exitSpread(const std::array<double, 3>& m, double mean_cosine) {
    // The ends: T mu (a = 0) is the most forward spread, T (1 - mu) (a + b = 0) the least.
    const double least = (m[1] - m[2]) / (m[0] - m[1]), most = m[2] / m[1];
    const double c = std::clamp(mean_cosine, least, most);
    // a (M2 - c M1) + b (M3 - c M2) = 0 makes (a, b) a multiple of (M3 - c M2, c M1 - M2); the
    // normalisation's denominator is M1 M3 - M2^2 > 0 (Cauchy-Schwarz).
    const double p = m[1] - c * m[0], q = m[2] - c * m[1];
    const double scale = 1.0 / (2.0 * (q * m[0] - p * m[1]));
    return {q * scale, -p * scale};
}

std::vector<double> slabExitProfile(const SlabChannel& o, double enamel_mm, double max_radius_mm, int bins,
                                    const SlabWalkSettings& settings) {
    // Dentine thick enough to be semi-infinite for the walk (its transport length is well under 1 mm).
    const std::vector<Layer> layers = slabLayers(o, enamel_mm, 40.0, settings);
    std::vector<double> rings(static_cast<std::size_t>(bins), 0.0);
    SlabResponse tally;
    double total = 0.0;
    for (int p = 0; p < settings.paths; ++p) {
        PathRandom random(settings.seed, static_cast<std::uint64_t>(p));
        double crossing = 0.0;
        const glm::dvec3 direction = enteringDirection(o, random, crossing);
        walk(layers, o, glm::dvec3(0.0), direction, crossing, random, tally, [&](const glm::dvec3& at, double w) {
            const double r = std::hypot(at.x, at.y);
            const auto ring = std::min<std::size_t>(static_cast<std::size_t>(r / max_radius_mm * bins), rings.size() - 1);
            rings[ring] += w;
            total += w;
        });
    }
    if (total > 0.0)
        for (double& ring : rings) ring /= total;
    return rings;
}

}  // namespace opal::optics

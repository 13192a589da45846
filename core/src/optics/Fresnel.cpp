#include "opal/optics/Fresnel.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace opal::optics {

double refractedCosine(double cos_i, double eta_i, double eta_t) {
    const double sin2_t = (eta_i / eta_t) * (eta_i / eta_t) * std::max(0.0, 1.0 - cos_i * cos_i);
    return sin2_t >= 1.0 ? 0.0 : std::sqrt(1.0 - sin2_t);
}

double fresnelReflectance(double cos_i, double eta_i, double eta_t) {
    cos_i = std::clamp(cos_i, 0.0, 1.0);
    const double sin2_t = (eta_i / eta_t) * (eta_i / eta_t) * (1.0 - cos_i * cos_i);
    if (sin2_t >= 1.0) return 1.0;
    const double cos_t = std::sqrt(1.0 - sin2_t);
    const double rs = (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t);
    const double rp = (eta_t * cos_i - eta_i * cos_t) / (eta_t * cos_i + eta_i * cos_t);
    return 0.5 * (rs * rs + rp * rp);
}

double fresnelTransmittance(double cos_i, double eta_i, double eta_t) {
    return 1.0 - fresnelReflectance(cos_i, eta_i, eta_t);
}

double roughReflectance(double cos_i, double eta_i, double eta_t, double exponent) {
    return std::pow(fresnelReflectance(cos_i, eta_i, eta_t), exponent);
}

double roughTransmittance(double cos_i, double eta_i, double eta_t, double exponent) {
    return 1.0 - roughReflectance(cos_i, eta_i, eta_t, exponent);
}

std::optional<glm::dvec3> refract(const glm::dvec3& incident, const glm::dvec3& normal, double eta_i, double eta_t) {
    const double ratio = eta_i / eta_t;
    const double cos_i = -glm::dot(incident, normal);
    const double sin2_t = ratio * ratio * std::max(0.0, 1.0 - cos_i * cos_i);
    if (sin2_t >= 1.0) return std::nullopt;
    return ratio * incident + (ratio * cos_i - std::sqrt(1.0 - sin2_t)) * normal;
}

}  // namespace opal::optics

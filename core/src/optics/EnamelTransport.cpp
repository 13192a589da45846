#include "opal/optics/EnamelTransport.h"

#include "opal/optics/KubelkaMunk.h"
#include "opal/optics/PhaseFunction.h"

#include <cmath>

namespace opal::optics {

glm::dvec3 enamelTransport(const LayerOptics& enamel, EnamelScattering model, double path_mm) {
    glm::dvec3 result(0.0);
    for (int c = 0; c < 3; ++c) {
        const double sigma_a = enamel.sigma_a[c], sigma_s = enamel.sigma_s[c];
        if (model == EnamelScattering::KubelkaMunk) {
            result[c] = kubelkaMunkLayer(kubelkaMunkK(sigma_a), kubelkaMunkS(sigma_a, sigma_s, enamel.g), path_mm).transmittance;
        } else {
            const double sigma_t = sigma_a + sigma_s;
            const double tau = sigma_t * path_mm;
            const double albedo = sigma_t > 0.0 ? sigma_s / sigma_t : 0.0;
            result[c] = std::exp(-tau) + albedo * henyeyGreensteinForwardFraction(enamel.g) * tau * std::exp(-tau);
        }
    }
    return result;
}

std::vector<glm::vec3> enamelTransportTable(const LayerOptics& enamel, EnamelScattering model, double max_path_mm,
                                            int samples) {
    std::vector<glm::vec3> table(static_cast<std::size_t>(samples));
    for (int i = 0; i < samples; ++i)
        table[i] = glm::vec3(enamelTransport(enamel, model, max_path_mm * i / std::max(samples - 1, 1)));
    return table;
}

}  // namespace opal::optics

#include "opal/optics/Dipole.h"

#include <cmath>

namespace opal::optics {

double diffuseFresnelReflectance(double eta) {
    // Two fits (Egan and Hilgeman 1979): the one Jensen et al. give for eta > 1, and its twin for
    // a medium optically thinner than its surroundings, such as dentine under enamel.
    if (eta >= 1.0) return -1.440 / (eta * eta) + 0.710 / eta + 0.668 + 0.0636 * eta;
    return -0.4399 + 0.7099 / eta - 0.3319 / (eta * eta) + 0.0636 / (eta * eta * eta);
}

Dipole::Dipole(double sigma_a, double sigma_s, double g, double eta) {
    sigma_s_prime = sigma_s * (1.0 - g);
    sigma_t_prime = sigma_s_prime + sigma_a;
    alpha_prime = sigma_t_prime > 0.0 ? sigma_s_prime / sigma_t_prime : 0.0;
    sigma_tr = std::sqrt(3.0 * sigma_a * sigma_t_prime);
    fdr = diffuseFresnelReflectance(eta);
    a = (1.0 + fdr) / (1.0 - fdr);
    z_r = 1.0 / sigma_t_prime;
    z_v = z_r * (1.0 + 4.0 * a / 3.0);
}

double Dipole::reflectance(double r) const {
    const double d_r = std::sqrt(r * r + z_r * z_r);
    const double d_v = std::sqrt(r * r + z_v * z_v);
    return alpha_prime / (4.0 * M_PI) *
           (z_r * (sigma_tr * d_r + 1.0) * std::exp(-sigma_tr * d_r) / (d_r * d_r * d_r) +
            z_v * (sigma_tr * d_v + 1.0) * std::exp(-sigma_tr * d_v) / (d_v * d_v * d_v));
}

double Dipole::reflectanceWithin(double r) const {
    // With d = sqrt(r^2 + z^2), r dr = d dd and z (s d + 1) e^(-s d) / d^2 is the derivative of
    // -z e^(-s d) / d: each source integrates in closed form.
    const double d_r = std::sqrt(r * r + z_r * z_r);
    const double d_v = std::sqrt(r * r + z_v * z_v);
    return 0.5 * alpha_prime *
           (std::exp(-sigma_tr * z_r) - z_r * std::exp(-sigma_tr * d_r) / d_r + std::exp(-sigma_tr * z_v) -
            z_v * std::exp(-sigma_tr * d_v) / d_v);
}

double Dipole::totalReflectance() const {
    const double root = std::sqrt(3.0 * (1.0 - alpha_prime));
    return 0.5 * alpha_prime * (1.0 + std::exp(-4.0 / 3.0 * a * root)) * std::exp(-root);
}

}  // namespace opal::optics

#include "StainOptics.h"

#include <algorithm>
#include <cmath>

namespace opal::stains {

namespace {
constexpr double euler_gamma = 0.57721566490153286;

// E1 by its power series below 1 and by its continued fraction above (Numerical Recipes 6.3).
double exponentialIntegral1(double x) {
    if (x < 1.0) {
        double sum = 0.0, term = 1.0;
        for (int k = 1; k < 40; ++k) {
            term *= -x / k;
            sum += term / k;
        }
        return -euler_gamma - std::log(x) - sum;
    }
    double b = x + 1.0, c = 1e300, d = 1.0 / b, h = d;
    for (int i = 1; i < 200; ++i) {
        const double a = -static_cast<double>(i) * i;
        b += 2.0;
        d = 1.0 / (a * d + b);
        c = b + a / c;
        const double delta = c * d;
        h *= delta;
        if (std::abs(delta - 1.0) < 1e-15) break;
    }
    return h * std::exp(-x);
}
}  // namespace

double exponentialIntegral(int n, double x) {
    // E_{n+1}(x) = (exp(-x) - x E_n(x)) / n.
    double e = exponentialIntegral1(x);
    for (int k = 1; k < n; ++k) e = (std::exp(-x) - x * e) / k;
    return e;
}

double diffuseTransmittance(double tau) { return tau <= 0.0 ? 1.0 : 2.0 * exponentialIntegral(3, tau); }

double directionalTransmittance(double tau, double mu) { return std::exp(-tau / std::max(mu, 1e-3)); }

glm::dvec3 stainedRadiance(const glm::dvec3& radiance, const glm::dvec3& saliva_reflection,
                           const glm::dvec3& enamel_reflection, const glm::dvec3& tau, double mu) {
    glm::dvec3 out;
    for (int c = 0; c < 3; ++c) {
        const double beneath = radiance[c] - saliva_reflection[c] - enamel_reflection[c];
        const double out_of_film = directionalTransmittance(tau[c], mu);
        out[c] = saliva_reflection[c] + enamel_reflection[c] * out_of_film * out_of_film +
                 beneath * diffuseTransmittance(tau[c]) * out_of_film;
    }
    return out;
}

double stainAmount(double height, double margin, double band, double overall) {
    if (height < margin) return 0.0;
    const double t = std::clamp((height - margin) / band, 0.0, 1.0);
    const double cervical = 1.0 - t * t * (3.0 - 2.0 * t);  // 1 - smoothstep(0, band, height)
    return std::clamp(overall + cervical, 0.0, 1.0);
}

}  // namespace opal::stains

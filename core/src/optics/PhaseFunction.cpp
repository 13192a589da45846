#include "opal/optics/PhaseFunction.h"

#include <cmath>

namespace opal::optics {

double henyeyGreenstein(double cos_theta, double g) {
    const double denominator = 1.0 + g * g - 2.0 * g * cos_theta;
    return (1.0 - g * g) / (4.0 * M_PI * denominator * std::sqrt(denominator));
}

double henyeyGreensteinForwardFraction(double g) {
    if (std::abs(g) < 1e-9) return 0.5;
    // 2 pi * integral of p dmu = (1 - g^2) / (2g) [ (1 + g^2 - 2 g mu)^(-1/2) ] from 0 to 1.
    return (1.0 - g * g) / (2.0 * g) * (1.0 / (1.0 - g) - 1.0 / std::sqrt(1.0 + g * g));
}

double sampleHenyeyGreensteinCosine(double g, double u) {
    if (std::abs(g) < 1e-6) return 1.0 - 2.0 * u;
    const double s = (1.0 - g * g) / (1.0 - g + 2.0 * g * u);
    return (1.0 + g * g - s * s) / (2.0 * g);
}

}  // namespace opal::optics

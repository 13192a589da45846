#include "opal/optics/PhaseFunction.h"

#include <cmath>

namespace opal::optics {

double henyeyGreenstein(double cos_theta, double g) {
    const double denominator = 1.0 + g * g - 2.0 * g * cos_theta;
    return (1.0 - g * g) / (4.0 * M_PI * denominator * std::sqrt(denominator));
}

double sampleHenyeyGreensteinCosine(double g, double u) {
    if (std::abs(g) < 1e-6) return 1.0 - 2.0 * u;
    const double s = (1.0 - g * g) / (1.0 - g + 2.0 * g * u);
    return (1.0 + g * g - s * s) / (2.0 * g);
}

}  // namespace opal::optics

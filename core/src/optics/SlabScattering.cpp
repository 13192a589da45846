#include "opal/optics/SlabScattering.h"

#include "opal/optics/PhaseFunction.h"

#include <cmath>

namespace opal::optics {

double reducedIntensity(double transmittance_in, double transmittance_out, double tau, double mu0) {
    if (mu0 <= 0.0) return 0.0;
    return transmittance_in * transmittance_out * std::exp(-tau / mu0);
}

double inwardSingleScattering(double transmittance_in, double transmittance_out, const SlabMedium& medium,
                              double thickness_mm, double mu0, double mu, double cos_scatter) {
    if (mu0 <= 0.0 || mu <= 0.0) return 0.0;
    const double tau = medium.sigmaT() * thickness_mm;
    const double common = transmittance_in * transmittance_out * medium.albedo() * henyeyGreenstein(cos_scatter, medium.g);
    if (std::abs(mu0 - mu) <= 1e-6 * mu) return common * (tau / mu) * std::exp(-tau / mu);  // eq. 4
    return common * mu0 / (mu0 - mu) * (std::exp(-tau / mu0) - std::exp(-tau / mu));        // eq. 2
}

double outwardSingleScattering(double transmittance_in, double transmittance_out, const SlabMedium& medium,
                               double thickness_mm, double mu0, double mu, double cos_scatter) {
    if (mu0 <= 0.0 || mu <= 0.0) return 0.0;
    const double tau = medium.sigmaT() * thickness_mm;
    return transmittance_in * transmittance_out * medium.albedo() * henyeyGreenstein(cos_scatter, medium.g) * mu0 /
           (mu0 + mu) * (1.0 - std::exp(-tau * (1.0 / mu0 + 1.0 / mu)));
}

}  // namespace opal::optics

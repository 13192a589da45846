#include "opal/optics/ScatteringKernel.h"

#include <cmath>

namespace opal::optics {

namespace {
constexpr double captured_fraction = 0.99;
constexpr double golden_angle = 2.39996322972865332;

// The radius within which `dipole` reflects `target` (a fraction of flux), by bisection.
double radiusHolding(const Dipole& dipole, double target) {
    double low = 0.0, high = 1.0;
    while (dipole.reflectanceWithin(high) < target && high < 1e6) high *= 2.0;
    for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (low + high);
        (dipole.reflectanceWithin(mid) < target ? low : high) = mid;
    }
    return 0.5 * (low + high);
}
}  // namespace

std::array<Dipole, 3> dipolesFor(const LayerOptics& layer, double eta_outside) {
    const double eta = layer.eta / eta_outside;
    return {Dipole(layer.sigma_a[0], layer.sigma_s[0], layer.g, eta), Dipole(layer.sigma_a[1], layer.sigma_s[1], layer.g, eta),
            Dipole(layer.sigma_a[2], layer.sigma_s[2], layer.g, eta)};
}

ScatteringKernel buildScatteringKernel(const std::array<Dipole, 3>& channels) {
    ScatteringKernel kernel;
    int widest = 0;
    double widest_radius = 0.0;
    for (int c = 0; c < 3; ++c) {
        kernel.total_rd[c] = channels[c].totalReflectance();
        const double radius = radiusHolding(channels[c], captured_fraction * kernel.total_rd[c]);
        if (radius > widest_radius) widest_radius = radius, widest = c;
    }
    const Dipole& reference = channels[widest];
    const double share = captured_fraction * kernel.total_rd[widest] / 12.0;
    double inner = 0.0;
    for (int k = 0; k < 12; ++k) {
        const double outer = k == 11 ? widest_radius : radiusHolding(reference, share * (k + 1));
        const double radius = radiusHolding(reference, share * (k + 0.5));
        const double angle = golden_angle * k;
        KernelTap& tap = kernel.taps[k];
        tap.offset_mm = radius * glm::dvec2(std::cos(angle), std::sin(angle));
        for (int c = 0; c < 3; ++c) tap.weight[c] = channels[c].reflectanceWithin(outer) - channels[c].reflectanceWithin(inner);
        inner = outer;
    }
    kernel.radius_mm = widest_radius;
    return kernel;
}

std::vector<glm::vec3> diffuseReflectanceTable(const std::array<Dipole, 3>& channels, double radius_mm, int samples) {
    std::vector<glm::vec3> table(static_cast<std::size_t>(samples));
    for (int i = 0; i < samples; ++i) {
        const double r = radius_mm * i / std::max(samples - 1, 1);
        for (int c = 0; c < 3; ++c) table[i][c] = static_cast<float>(channels[c].reflectance(r));
    }
    return table;
}

}  // namespace opal::optics

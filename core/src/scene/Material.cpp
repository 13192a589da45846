#include "opal/scene/Material.h"

#include <cmath>

namespace opal {

namespace {
constexpr double per_cm_to_per_mm = 0.1;
constexpr double red_nm = 632.0, green_nm = 543.0, blue_nm = 460.0;

// sigma(lambda) = sigma_green (green/lambda)^b, with b fitted through the red and green values.
double extendPowerLaw(double sigma_red, double sigma_green) {
    const double b = std::log(sigma_green / sigma_red) / std::log(red_nm / green_nm);
    return sigma_green * std::pow(green_nm / blue_nm, b);
}
}  // namespace

Material Material::paperDefaults() {
    Material m;
    // Enamel: eta 1.63, sigma_a < 1 cm^-1 (we take 0.5), sigma_s 60 / 105 cm^-1, g 0.96.
    m.enamel.eta = 1.63;
    m.enamel.sigma_a = glm::dvec3(0.5 * per_cm_to_per_mm);
    const double enamel_red = 60.0 * per_cm_to_per_mm, enamel_green = 105.0 * per_cm_to_per_mm;
    m.enamel.sigma_s = {enamel_red, enamel_green, extendPowerLaw(enamel_red, enamel_green)};
    m.enamel.g = 0.96;
    // Dentine: eta 1.49, sigma_a 3.5 cm^-1, sigma_s 280 / 280 cm^-1, g 0.93.
    m.dentine.eta = 1.49;
    m.dentine.sigma_a = glm::dvec3(3.5 * per_cm_to_per_mm);
    const double dentine = 280.0 * per_cm_to_per_mm;
    m.dentine.sigma_s = {dentine, dentine, extendPowerLaw(dentine, dentine)};
    m.dentine.g = 0.93;
    return m;
}

}  // namespace opal

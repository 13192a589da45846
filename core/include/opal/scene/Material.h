#pragma once
// The optical parameters of the layered tooth model (Larsen et al. 2012, section 2.2 and Table 1),
// in millimetres: coefficients in mm^-1, thicknesses in mm. Channels are (R, G, B).

#include <glm/vec3.hpp>

namespace opal {

struct LayerOptics {
    double eta = 1.0;              // index of refraction
    glm::dvec3 sigma_a{0.0};       // absorption coefficient, mm^-1
    glm::dvec3 sigma_s{0.0};       // scattering coefficient, mm^-1
    double g = 0.0;                // Henyey-Greenstein asymmetry parameter
    bool operator==(const LayerOptics&) const = default;
};

// How light crosses the enamel. Paper: reduced intensity and single scattering only (eqs. 1-4).
// KubelkaMunk (the default): the enamel's multiple scattering as a two-flux layer, which gives
// the backscatter and forward transport that single scattering misses (optics/KubelkaMunk.h).
enum class EnamelScattering { Paper = 1, KubelkaMunk };

struct Material {
    LayerOptics enamel;
    LayerOptics dentine;
    double saliva_eta = 1.33;
    bool saliva = true;
    double p_t = 0.5;                         // edge attenuation a = p_t t^2 (section 2.4)
    double fresnel_roughness_exponent = 1.3;  // section 2.5
    EnamelScattering enamel_scattering = EnamelScattering::KubelkaMunk;

    // Table 1 of the paper in mm^-1, its wavelengths mapped onto R, G, B as optics/ToothOptics.h
    // describes.
    static Material paperDefaults();
    bool operator==(const Material&) const = default;
};

}  // namespace opal

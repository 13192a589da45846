#pragma once
// The translucency parameter (TP) as dentistry measures it: a slab of one tissue, 1 mm thick as
// a rule, is measured over a black and over a white backing, and TP is the CIELAB difference of
// the two colours (Johnston, Ma and Kienle 1995). Human enamel measures about 15-19 at 1 mm and
// dentine about 16 (Yu, Ahn and Lee 2009, Acta Odontol Scand 67).
//
// Here the slab is the tissue's optics between two smooth faces in air, lit by uniform diffuse
// light, walked by Monte Carlo (optics/LayeredSlab.h) for its diffuse reflectance R and
// transmittance T per channel. The backing is a Lambertian tile of reflectance rho behind an air
// gap; what it sends back is diffuse, and the slab is the same seen from either face, so the
// bounces between slab and tile add up exactly:
//     R_total = R + T rho T / (1 - rho (F + R)),
// where F is the face's mirror reflectance of diffuse light (towards the tile it counts).
// The colour is the specular-excluded reflectance (the surface's mirror reflection is left out,
// as a 45/0 or SCE instrument leaves it out) of each channel as linear Rec.709 under D65, in
// CIELAB against the perfect white diffuser.

#include "opal/scene/Material.h"

#include <glm/vec3.hpp>

namespace opal::optics {

enum class Tissue { Enamel, Dentine };

struct Backings {
    // A black tile reads L* about 1-3, a white one about 95: reflectances 0.002 and 0.88.
    double black = 0.002;
    double white = 0.88;
};

struct TranslucencyMeasurement {
    glm::dvec3 reflectance{0.0};    // R of the slab alone, per channel (specular excluded)
    glm::dvec3 transmittance{0.0};  // T, per channel
    double face_reflectance = 0.0;  // F: the faces' mirror share of diffuse light
    glm::dvec3 lab_over_black{0.0}, lab_over_white{0.0};
    double tp = 0.0;                // |lab_over_white - lab_over_black| (CIE76, as TP is defined)
};

// Reflectance of a slab (R, T, F) over a backing of reflectance rho: the adding equation above.
double reflectanceOverBacking(double slab_reflectance, double slab_transmittance, double face_reflectance,
                              double backing_reflectance);

// TP of a slab of the material's enamel or dentine, `thickness_mm` thick, walked with `paths`
// paths a channel (the same random numbers for every call: a slider moved does not flicker).
TranslucencyMeasurement translucencyParameter(const Material& material, Tissue tissue, double thickness_mm = 1.0,
                                              const Backings& backings = {}, int paths = 20000);

}  // namespace opal::optics

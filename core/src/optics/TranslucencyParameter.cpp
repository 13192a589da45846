#include "opal/optics/TranslucencyParameter.h"

#include "opal/colour/Cielab.h"
#include "opal/optics/LayeredSlab.h"

#include <glm/geometric.hpp>

namespace opal::optics {

double reflectanceOverBacking(double slab_reflectance, double slab_transmittance, double face_reflectance,
                              double backing_reflectance) {
    return slab_reflectance + slab_transmittance * backing_reflectance * slab_transmittance /
                                  (1.0 - backing_reflectance * (face_reflectance + slab_reflectance));
}

TranslucencyMeasurement translucencyParameter(const Material& material, Tissue tissue, double thickness_mm,
                                              const Backings& backings, int paths) {
    SlabWalkSettings settings;
    settings.paths = paths;
    TranslucencyMeasurement m;
    glm::dvec3 over_black(0.0), over_white(0.0);
    for (int c = 0; c < 3; ++c) {
        SlabChannel o = slabChannel(material, c);
        o.saliva = false;  // a specimen is measured dry
        if (tissue == Tissue::Dentine) {
            // The slab's one layer takes the dentine's optics (a slab without dentine is one
            // layer of "enamel" between two faces in air).
            o.enamel_sigma_a = o.dentine_sigma_a;
            o.enamel_sigma_s = o.dentine_sigma_s;
            o.enamel_g = o.dentine_g;
            o.enamel_eta = o.dentine_eta;
        }
        // One layer of twice the "enamel" thickness (LayeredSlab.h: no dentine, no junction).
        const SlabResponse slab = simulateSlab(o, 0.5 * thickness_mm, 0.0, settings);
        const double face = 1.0 - frontFaceDiffuseTransmittance(o);
        m.face_reflectance = face;
        m.reflectance[c] = slab.reflected();
        m.transmittance[c] = slab.transmitted;
        over_black[c] = reflectanceOverBacking(slab.reflected(), slab.transmitted, face, backings.black);
        over_white[c] = reflectanceOverBacking(slab.reflected(), slab.transmitted, face, backings.white);
    }
    m.lab_over_black = colour::linearRec709ToLab(over_black);
    m.lab_over_white = colour::linearRec709ToLab(over_white);
    m.tp = glm::distance(m.lab_over_black, m.lab_over_white);
    return m;
}

}  // namespace opal::optics

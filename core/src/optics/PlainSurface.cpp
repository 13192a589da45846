#include "opal/optics/PlainSurface.h"

#include "opal/optics/Fresnel.h"

namespace opal::optics {

PlainSurface plainSurfaceOf(SurfaceRole role) {
    switch (role) {
    case SurfaceRole::Gingiva: return {{0.62, 0.25, 0.25}, 1.38, 1.0};
    case SurfaceRole::CastBase: return {{0.66, 0.60, 0.47}, 1.50, 0.12};
    case SurfaceRole::Tooth: break;
    }
    return {};
}

glm::dvec3 plainSurfaceRadiance(const PlainSurface& surface, double cos_view, const glm::dvec3& irradiance_over_pi,
                                const glm::dvec3& mirrored) {
    const double f = fresnelReflectance(cos_view, 1.0, surface.eta);
    return surface.gloss * f * mirrored + (1.0 - f) * surface.albedo * irradiance_over_pi;
}

}  // namespace opal::optics

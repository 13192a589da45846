#pragma once
// The fraction of light that crosses a path of `path_mm` through the enamel, per channel, as the
// tooth-shading pass uses it (to the dentine along the normal, back out along the view):
//  - EnamelScattering::Paper: reduced intensity (eq. 1) plus forward single scattering (eq. 4),
//    the phase function taken over the forward hemisphere, exp(-tau) + a f_HG tau exp(-tau);
//  - EnamelScattering::KubelkaMunk: the diffuse transmittance of a Kubelka-Munk layer.
// Both depend on the path only (thickness / cosine), so the pass tabulates this function once per
// material in a texture rather than evaluating it at every tap.

#include "opal/scene/Material.h"

#include <glm/vec3.hpp>

#include <vector>

namespace opal::optics {

glm::dvec3 enamelTransport(const LayerOptics& enamel, EnamelScattering model, double path_mm);

// `samples` values for paths spaced evenly from 0 to `max_path_mm`.
std::vector<glm::vec3> enamelTransportTable(const LayerOptics& enamel, EnamelScattering model, double max_path_mm,
                                            int samples);

}  // namespace opal::optics

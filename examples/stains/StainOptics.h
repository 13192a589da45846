#pragma once
// The optics of an extrinsic stain, on the CPU in double precision: the reference the stain
// shader is tested against.
//
// Coffee, tea and tobacco leave chromogens in the pellicle, the protein film on the enamel,
// under the saliva. The film absorbs and hardly scatters, and it is far thinner than a pixel, so
// it is a slab of optical depth tau (per channel) that light crosses twice:
//  - in, from the diffuse light around: the transmittance of a slab for uniform (cosine
//    weighted) incidence is 2 E3(tau), with E3 the exponential integral of order 3;
//  - out, towards the eye at cos(theta) = mu: exp(-tau / mu).
// The reflection off the saliva is above the film and stays; the reflection off the enamel is
// below it and crosses the film along the mirror direction twice: exp(-2 tau / mu).

#include <glm/vec3.hpp>

namespace opal::stains {

// E_n(x) = integral from 1 to infinity of exp(-x t) / t^n dt, for x > 0 and n = 1, 2, 3.
double exponentialIntegral(int n, double x);

// The film's transmittance for diffuse incident light: 2 E3(tau); 1 at tau = 0.
double diffuseTransmittance(double tau);
// Along one direction at cos(theta) = mu.
double directionalTransmittance(double tau, double mu);

// The radiance leaving a stained tooth, from the unstained frame's terms: the whole radiance,
// and its saliva and enamel reflections, at a view cosine mu.
glm::dvec3 stainedRadiance(const glm::dvec3& radiance, const glm::dvec3& saliva_reflection,
                           const glm::dvec3& enamel_reflection, const glm::dvec3& tau, double mu);

// How much stain lies where (0 to 1), before patchiness. Height is the tooth's own, from its
// cervical end (0) to the occlusal end (1), as eq. 5 of the layer model measures it. The
// gingival margin is at `margin` (0 for a crown scan, cut at the gum; about 0.4 for a whole
// tooth with its roots); below it, in the gum, there is no stain. Above it the cervical band,
// where brushing reaches least, fades from full at the margin to none `band` higher; `overall`
// is stain everywhere above the margin.
double stainAmount(double height, double margin, double band, double overall);

}  // namespace opal::stains

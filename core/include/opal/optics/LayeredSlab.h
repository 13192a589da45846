#pragma once
// Light transport in a plane-parallel tooth, by Monte Carlo: enamel of thickness e over dentine
// of thickness D over enamel of thickness e again (the layers a view ray crosses through a
// tooth), with smooth dielectric interfaces (air or a saliva coat outside, the enamel-dentine
// junction between), Henyey-Greenstein scattering in the enamel and the dentine.
//
// This is the physics that the paper's single scattering (eqs. 1-4) and dipole approximate, and
// where they fail (section 5: enamel is too thin for diffusion and scatters too much for single
// scattering): the walk has every order of scattering and every internal reflection. The shading
// pass reads it from tables made once per material (LayeredTransportTable), lit by the
// environment's irradiance; back-lit transmission and all-enamel edges come from the same walk.
//
// Everything is per wavelength (one channel's coefficients); the tables run it per channel.

#include "opal/scene/Material.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace opal::optics {

// One channel's optics of the layered slab.
struct SlabChannel {
    double enamel_sigma_a = 0.0, enamel_sigma_s = 0.0, enamel_g = 0.0, enamel_eta = 1.63;
    double dentine_sigma_a = 0.0, dentine_sigma_s = 0.0, dentine_g = 0.0, dentine_eta = 1.49;
    bool saliva = false;  // a coat of no thickness between the enamel and the air
    double saliva_eta = 1.33;
};

SlabChannel slabChannel(const Material& material, int channel);

// Fractions of the flux of uniform diffuse light falling on the front face (the specular
// reflection at the front face, which the shader adds itself, included in the denominator).
struct SlabResponse {
    double reflected_enamel = 0.0;   // leaves the front after scattering in the enamel alone
    double reflected_dentine = 0.0;  // leaves the front, having entered the dentine
    double transmitted = 0.0;        // leaves the back face
    double reflected() const { return reflected_enamel + reflected_dentine; }
};

struct SlabWalkSettings {
    int paths = 4096;
    std::uint64_t seed = 1;  // the same seed for every slab: tables smooth in e and D
    // The similarity relation (Wyman et al. 1989): a layer of asymmetry g above these is walked
    // with g* and sigma_s* = sigma_s (1 - g) / (1 - g*), the same reduced scattering coefficient,
    // which leaves what diffuses out of it as it was and takes a fraction of the steps. Negative:
    // the layer's own phase function.
    double enamel_similarity_g = -1.0;
    double dentine_similarity_g = -1.0;
};

SlabResponse simulateSlab(const SlabChannel& optics, double enamel_mm, double dentine_mm, const SlabWalkSettings& settings);

// The share of the flux that crosses the front face (air, or the coat, into enamel) for light
// arriving with cosine cos_i outside, or leaving with cosine cos_i inside the enamel (reciprocal
// in the flux sense): the coat after Jensen et al. 1999, two interfaces of no thickness with the
// reflections between them summed.
double frontFaceTransmittance(const SlabChannel& optics, double cos_outside);

// The same averaged over diffuse light, 2 int (1 - R(mu)) mu dmu, outside.
double frontFaceDiffuseTransmittance(const SlabChannel& optics);

// The response of a ball: an enamel shell of thickness enamel_mm over a dentine ball, of outer
// radius radius_mm. Where a tooth curves, the enamel's light guide meets less dentine than under
// a flat face and leaks out round the curve: a slab's figures are far off (a 6 mm ball with
// 1.3 mm of enamel looks 45% brighter than the slab, in the walk and in the path tracer alike).
//
// The light that leaves a point of the ball entered elsewhere, at an angle psi between the two
// normals. Lit by an irradiance E(n) of the low spherical-harmonic bands only (as irradiance
// nearly is, Ramamoorthi and Hanrahan 2001), a point of normal n sends out
//     share * (E0 + <P1> E1(n) + <P2> E2(n)),
// E0 the mean, E1 and E2 the bands 1 and 2 of E, and <P1>, <P2> the means of the Legendre
// polynomials P1(cos psi), P2(cos psi) over the light that leaves. Each part of the light keeps
// its share and moments: what entered on the near hemisphere (psi < 90 degrees) having scattered
// in the enamel alone or having entered the dentine, and what entered on the far one.
struct BallPart {
    double share = 0.0;  // of the flux of uniform diffuse light falling on the ball
    double p1 = 0.0;     // <P1(cos psi)>
    double p2 = 0.0;     // <P2(cos psi)>
    double exit_cosine = 0.0;  // the mean cosine outside of the directions it leaves in, by flux
};
struct BallResponse {
    BallPart near_enamel, near_dentine, far;
};

BallResponse simulateBall(const SlabChannel& optics, double enamel_mm, double radius_mm, const SlabWalkSettings& settings);

// How the light that leaves a layered surface spreads over the directions, per unit of its
// exitance: S(mu) = T(mu) (a + b mu), T the front face's transmittance, with 2 int S mu dmu = 1
// (so the exitance is pi times the share, as T / T_diffuse alone gives) and a flux-weighted mean
// cosine int S mu^2 / int S mu equal to `mean_cosine`, clamped to where a + b mu stays positive
// on [0, 1]. Light from forward-scattering enamel leaves less along the normal and more at a
// slant than T alone spreads it (BallPart::exit_cosine says by how much).
struct ExitSpread {
    double a = 1.0, b = 0.0;
};
// int_0^1 T(mu) mu^k dmu for k = 1, 2, 3.
std::array<double, 3> frontFaceMoments(const SlabChannel& optics);
ExitSpread exitSpread(const std::array<double, 3>& moments, double mean_cosine);

// The radial distribution of the light that a pencil beam of diffuse light entering the front at
// one point sends back out of the front (enamel of `enamel_mm` over thick dentine): the share of
// the reflected flux that leaves within each of `bins` rings of width max_radius_mm / bins.
std::vector<double> slabExitProfile(const SlabChannel& optics, double enamel_mm, double max_radius_mm, int bins,
                                    const SlabWalkSettings& settings);

}  // namespace opal::optics

#pragma once
// Light through a homogeneous, plane-parallel layer (section 2.1, after Hanrahan and Krueger
// 1993): reduced intensity (eq. 1), inward single scattering (eq. 2, and eq. 4 where mu = mu0)
// and outward single scattering (eq. 3). All of them return the factor that multiplies the
// incident radiance L_i, including the Fresnel transmittances the caller passes in.
//
// mu0: cosine of the refracted incident direction with the inward normal;
// mu:  cosine of the refracted view direction with the normal;
// cos_scatter: cosine of the scattering angle between them; tau = sigma_t * thickness.
// Radiance is not compressed by eta^2 at the interfaces: the paper's equations leave it out,
// and the renderer follows them.

namespace opal::optics {

struct SlabMedium {
    double sigma_a = 0.0;  // mm^-1
    double sigma_s = 0.0;  // mm^-1
    double g = 0.0;
    double sigmaT() const { return sigma_a + sigma_s; }
    double albedo() const { return sigmaT() > 0.0 ? sigma_s / sigmaT() : 0.0; }
};

// Eq. 1: F_t^12 F_t^23 exp(-tau / mu0).
double reducedIntensity(double transmittance_in, double transmittance_out, double tau, double mu0);

// Eq. 2 for mu != mu0 and eq. 4 where they meet (within a relative 1e-6, where eq. 2 loses
// its digits to cancellation).
double inwardSingleScattering(double transmittance_in, double transmittance_out, const SlabMedium& medium,
                              double thickness_mm, double mu0, double mu, double cos_scatter);

// Eq. 3: scattered once and leaving through the surface it entered.
double outwardSingleScattering(double transmittance_in, double transmittance_out, const SlabMedium& medium,
                               double thickness_mm, double mu0, double mu, double cos_scatter);

}  // namespace opal::optics

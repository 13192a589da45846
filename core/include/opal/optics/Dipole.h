#pragma once
// The dipole diffusion approximation of Jensen, Marschner, Levoy and Hanrahan (SIGGRAPH 2001),
// the paper's [18]: the diffuse reflectance Rd(r) at distance r from where light enters a
// semi-infinite medium, and its integral over the plane, the total diffuse reflectance.

namespace opal::optics {

struct Dipole {
    // eta is the medium's index relative to the outside (1.49 / 1.63 for dentine under enamel).
    Dipole(double sigma_a, double sigma_s, double g, double eta);

    double reducedScattering() const { return sigma_s_prime; }
    double reducedAlbedo() const { return alpha_prime; }
    double effectiveTransport() const { return sigma_tr; }

    // Rd(r) in mm^-2: the fraction of incident flux that leaves per unit area at distance r (mm).
    double reflectance(double r_mm) const;
    // 2 pi * integral_0^r Rd(s) s ds: the fraction that leaves within radius r, exactly.
    double reflectanceWithin(double r_mm) const;
    // The whole integral, in closed form: Rd = (a'/2) (1 + e^(-4/3 A sqrt(3(1-a')))) e^(-sqrt(3(1-a'))).
    double totalReflectance() const;

    double sigma_s_prime, sigma_t_prime, alpha_prime, sigma_tr;
    double fdr, a, z_r, z_v;
};

// The average Fresnel reflectance over the hemisphere, as fitted for the dipole: for eta >= 1
// -1.440/eta^2 + 0.710/eta + 0.668 + 0.0636 eta, for eta < 1 -0.4399 + 0.7099/eta - 0.3319/eta^2 + 0.0636/eta^3.
double diffuseFresnelReflectance(double eta);

}  // namespace opal::optics
